"""The runtime under the real-time clock with both real models inferring, on this CPU.

1. Workers: two controller calls back to back vs at once on two threads vs two
   processes (torch 1 thread each): does inference of the two models truly overlap?
2. The 20 Hz loop while both models infer (a question answered during an action, a
   stop, a switch), side by side in one run (``VARIANTS``, each trial under every variant
   in turn): the camera images rendered in the control loop at CPython's 5 ms GIL switch
   interval (the configuration before), against the camera thread at 1 ms with a new
   frame per call, with frames up to a tick old (the library's default, model threads),
   and that with each model in a process of its own (``workers="process"``, the CLI's
   real-clock default; ``--variants`` picks some): missed
   deadlines (a tick whose work overran the period, or that started a period late), tick jitter (start lateness, p50 / p99 / max) and tick work (wall, and
   the loop thread's CPU time: the gap is waiting for the GIL or a core); each missed
   tick is listed with its scenario, seed, timing and any collection that overlapped it.
3. Latency: stop (utterance -> commanded stop) against the controller's own decision
   latency + 1 tick; the e-stop input (model-free) in ticks; the voice answer while
   acting against the idle voice answer (ratio), at the tick it starts playing and, not
   tick-quantised, when its text was complete (the core speaks a reply once it is).
4. The GIL: one tick of physics (25 ``mj_step`` calls) beside a thread running Python,
   at the default switch interval against the runtime's.
5. Garbage collection: a full collection with the two models loaded, with every object
   tracked (the baseline) against after ``gc.freeze()`` (what the real-time runtime does
   at start), and the longest collection pause during the real-time trials.

    MUJOCO_GL=egl python benchmarks/realtime_runtime.py [--trials 5] [--variants 3,4] [--json]
"""

from __future__ import annotations

import argparse
import gc
import json
import multiprocessing as mp
import os
import statistics
import threading
import time
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from vita_e.runtime import ModelInstance

ROOT = Path(__file__).resolve().parents[1]
TEXTS = [f"could you tell me what you see {i}" for i in range(64)]


def _proc(n: int, offset: int, barrier, out) -> None:
    """One model in its own process: load, wait for the other, then time ``n`` calls."""
    import torch

    from vita_e.policy.controller import TorchController
    from vita_e.policy.protocols import ControllerInput

    torch.set_num_threads(1)
    ctrl = TorchController.load()
    image = np.zeros((224, 224, 3), np.uint8)
    ctrl.generate(ControllerInput(image, "warm up"))
    barrier.wait()
    t0 = time.perf_counter()
    for i in range(n):
        ctrl.generate(ControllerInput(image, TEXTS[(offset + i) % len(TEXTS)]))
    out.put(time.perf_counter() - t0)


def overlap(n: int = 20) -> dict[str, float]:
    import torch

    from vita_e.policy.controller import TorchController
    from vita_e.policy.protocols import ControllerInput

    torch.set_num_threads(1)
    ctrls = [TorchController.load(threads=1) for _ in range(2)]
    image = np.zeros((224, 224, 3), np.uint8)
    for c in ctrls:
        c.generate(ControllerInput(image, "warm up"))

    def run(c, offset):
        for i in range(n):
            c.generate(ControllerInput(image, TEXTS[(offset + i) % len(TEXTS)]))

    t0 = time.perf_counter()
    run(ctrls[0], 0)
    run(ctrls[1], 32)
    serial = time.perf_counter() - t0
    threads = [threading.Thread(target=run, args=(c, 32 * k)) for k, c in enumerate(ctrls)]
    t0 = time.perf_counter()
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    threaded = time.perf_counter() - t0
    ctx = mp.get_context("spawn")
    barrier, out = ctx.Barrier(2), ctx.Queue()
    procs = [ctx.Process(target=_proc, args=(n, 32 * k, barrier, out)) for k in range(2)]
    for p in procs:
        p.start()
    per_proc = [out.get(timeout=300) for _ in procs]
    for p in procs:
        p.join()
    return {"serial_s": serial, "threads_s": threaded, "threads_speedup": serial / threaded,
            "process_each_s": max(per_proc), "process_speedup": serial / max(per_proc)}


class GcPauses:
    """Times every collection the interpreter runs (``gc.callbacks``)."""

    def __init__(self) -> None:
        self.pauses: list[tuple[int, float, float]] = []  # (generation, seconds, started at)
        self._t0 = 0.0

    def __call__(self, phase: str, info: dict) -> None:
        if phase == "start":
            self._t0 = time.perf_counter()
        else:
            self.pauses.append((int(info["generation"]), time.perf_counter() - self._t0,
                                self._t0))

    def __enter__(self) -> GcPauses:
        gc.callbacks.append(self)
        return self

    def __exit__(self, *exc: object) -> None:
        gc.callbacks.remove(self)


def full_collection(repeats: int = 5) -> dict[str, float]:
    """A full collection with the models loaded (the caller holds them): every object
    tracked vs frozen."""

    def timed() -> float:
        ts = []
        for _ in range(repeats):
            t0 = time.perf_counter()
            gc.collect()
            ts.append(time.perf_counter() - t0)
        return float(np.median(ts))

    gc.unfreeze()
    tracked = len(gc.get_objects())
    unfrozen = timed()
    gc.freeze()
    frozen = timed()
    gc.unfreeze()
    return {"objects": tracked, "full_ms": unfrozen * 1e3, "frozen_ms": frozen * 1e3,
            "ratio": unfrozen / max(frozen, 1e-9)}


def _sched() -> tuple[float, float, float, float]:
    """(this thread's on-CPU s, its run-queue wait s, the machine's steal s, the process's
    major page faults) so far, from /proc (Linux; zeros elsewhere). Steal is time the
    hypervisor gave our virtual CPUs to someone else; run-queue wait is time the thread
    was ready but had no core; a major fault waited for the disk."""
    try:
        with open("/proc/thread-self/schedstat") as f:
            on_cpu, runq, _ = (int(x) for x in f.read().split())
        with open("/proc/stat") as f:
            steal = int(f.readline().split()[8])
        with open("/proc/self/stat") as f:
            majflt = int(f.read().rsplit(")", 1)[1].split()[9])
    except (OSError, ValueError, IndexError):
        return 0.0, 0.0, 0.0, 0.0
    return on_cpu * 1e-9, runq * 1e-9, steal / os.sysconf("SC_CLK_TCK"), float(majflt)


class SchedProbe:
    """Where a late or long tick's time went: the loop thread's on-CPU time, run-queue
    wait and the machine's steal, over the wait before the tick and over its work (the
    rest of the wall time: blocked, i.e. waiting for the GIL or sleeping). Patches
    :class:`Runtime` for the benchmark only; each record gets ``probe[tick]``."""

    def __enter__(self) -> SchedProbe:
        from vita_e.runtime.runtime import Runtime

        self._orig = (Runtime.step, Runtime._wait_for_tick)
        step, wait = self._orig

        def probed_wait(rt, t):
            rt._probe_before = _sched()
            start = wait(rt, t)
            rt._probe_start = _sched()
            return start

        def probed_step(rt):
            tick = rt.tick
            step(rt)
            if rt.clock.realtime and hasattr(rt, "_probe_start"):
                end = _sched()
                a, b = rt._probe_before, rt._probe_start
                probe = rt.record.__dict__.setdefault("probe", {})
                probe[tick] = {"wait": tuple(y - x for x, y in zip(a, b, strict=True)),
                               "work": tuple(y - x for x, y in zip(b, end, strict=True))}

        Runtime.step, Runtime._wait_for_tick = probed_step, probed_wait
        return self

    def __exit__(self, *exc: object) -> None:
        from vita_e.runtime.runtime import Runtime

        Runtime.step, Runtime._wait_for_tick = self._orig


def _where(p: dict | None, key: str) -> str:
    if not p:
        return "not probed"
    cpu, runq, steal = (x * 1e3 for x in p[key][:3])
    return (f"on CPU {cpu:.1f}, run queue {runq:.1f}, machine steal {steal:.0f} ms, "
            f"{p[key][3]:.0f} major page faults")


class _Tally:
    """What one runtime configuration measured over the trials."""

    def __init__(self) -> None:
        self.lateness: list[float] = []
        self.duration: list[float] = []
        self.cpu: list[float] = []
        self.missed: list[dict[str, object]] = []
        self.ticks = 0
        self.major_faults = 0.0  # the process's, during the loops
        self.trials_with_faults = 0
        self.stop: list[float] = []
        self.ctrl_decision: list[float] = []
        self.estop_ticks: list[float] = []
        self.voice_idle: list[float] = []
        self.voice_acting: list[float] = []
        self.ready_idle: list[float] = []  # the answer's first words ready (not tick-quantised)
        self.ready_acting: list[float] = []
        self.successes: dict[str, list[bool]] = {}
        self.why: dict[str, set[str]] = {}  # distinct reasons trials failed
        self.windows: list[tuple[float, float]] = []  # each trial's loop (perf_counter)

    def add(self, name: str, seed: int, r, pauses: GcPauses) -> None:
        from vita_e.fsm import events as ev

        rec = r.record
        self.successes.setdefault(name, []).append(r.success)
        if not r.success:
            self.why.setdefault(name, set()).update(r.failures)
        period = rec.period
        faults = sum(p["wait"][3] + p["work"][3] for p in rec.__dict__.get("probe", {}).values())
        self.major_faults += faults
        self.trials_with_faults += faults > 0
        for s in rec.ticks[2:]:
            self.lateness.append(s.lateness)
            self.duration.append(s.duration)
            self.cpu.append(s.cpu)
            if s.lateness > period or s.duration > period:
                a = (rec.clock_origin or 0.0) + s.t  # when it should have started
                b = a + s.lateness + s.duration
                gcs = [f"gen {g} {d * 1e3:.0f} ms" for g, d, t0 in pauses.pauses
                       if t0 < b and t0 + d > a - period]
                probe = rec.__dict__.get("probe", {}).get(s.tick)
                self.missed.append({"scenario": name, "seed": seed, "tick": s.tick,
                                    "late_ms": round(s.lateness * 1e3, 1),
                                    "work_ms": round(s.duration * 1e3, 1),
                                    "loop_cpu_ms": round(s.cpu * 1e3, 1), "collections": gcs,
                                    "before_tick": _where(probe, "wait"),
                                    "during_tick": _where(probe, "work")})
            self.ticks += 1
        for inp in rec.inputs:
            if inp.kind == "estop":
                h = [c.tick for c in rec.commands
                     if isinstance(c.item, ev.Halt) and c.item.category == 0]
                self.estop_ticks.append(h[0] - inp.tick if h else float("inf"))
                continue
            d = rec.decided(inp.uid or -1)
            if d is None:
                continue
            if d.outcome == "halted":
                halt = rec.first(ev.Halt, inp.t)
                first = next(e.arrived for e in rec.events if isinstance(e.item, ev.ModelOutput)
                             and e.item.turn == d.turn)
                self.stop.append(halt.t - inp.t)
                self.ctrl_decision.append(first - inp.t)  # [HALT] is its first piece
            started = rec.answer_start(inp.uid or -1)
            if d.outcome == "answered" and started is not None:
                acting = any(t <= inp.t for _, _, t in rec.loops.values())
                (self.voice_acting if acting else self.voice_idle).append(started - inp.t)
                # what let it start: the latest of the turn's pieces handled in that tick
                tick = round(started / rec.period)
                ready = max(e.arrived for e in rec.events if isinstance(e.item, ev.ModelOutput)
                            and e.item.turn == d.turn and e.tick == tick and e.arrived is not None)
                (self.ready_acting if acting else self.ready_idle).append(ready - inp.t)

    def summary(self, pauses: GcPauses) -> dict[str, object]:
        lat, dur, cpu = (np.asarray(x) * 1e3 for x in (self.lateness, self.duration, self.cpu))
        inside = [p for p in pauses.pauses if any(a <= p[2] <= b for a, b in self.windows)]
        longest = max(inside, key=lambda p: p[1], default=(0, 0.0, 0.0))

        def pct(x: np.ndarray) -> dict[str, float]:
            return {"p50": float(np.median(x)), "p99": float(np.percentile(x, 99)),
                    "max": float(x.max())}

        return {
            "ticks": self.ticks, "missed_deadlines": len(self.missed), "missed": self.missed,
            "major_faults": self.major_faults, "trials_with_major_faults": self.trials_with_faults,
            "trials": sum(len(v) for v in self.successes.values()),
            "lateness_ms": pct(lat), "tick_work_ms": pct(dur), "loop_cpu_ms": pct(cpu),
            "ticks_over_half_period": int((dur > 25.0).sum()),
            "stop_s": self.stop, "stop_decision_s": self.ctrl_decision,
            "stop_within_decision_plus_tick": all(
                s <= d + 0.05 + 1e-6 for s, d in zip(self.stop, self.ctrl_decision, strict=True)),
            "estop_ticks": self.estop_ticks,
            "voice_idle_s": self.voice_idle, "voice_acting_s": self.voice_acting,
            "voice_ratio": (statistics.median(self.voice_acting) / statistics.median(self.voice_idle)
                            if self.voice_idle and self.voice_acting else None),
            "ready_idle_s": self.ready_idle, "ready_acting_s": self.ready_acting,
            "ready_ratio": (statistics.median(self.ready_acting) / statistics.median(self.ready_idle)
                            if self.ready_idle and self.ready_acting else None),
            "success": {k: f"{sum(v)}/{len(v)}" for k, v in self.successes.items()},
            "failures": {k: sorted(v) for k, v in self.why.items()},
            "gc": {"collections": len(inside), "longest_ms": longest[1] * 1e3,
                   "longest_generation": longest[0]},
        }


VARIANTS = {  # name -> RuntimeConfig fields; the first is the baseline
    "render in the loop, 5 ms GIL switch (before)": {"render_off_loop": False,
                                                     "switch_interval_s": None,
                                                     "frame_reuse_ticks": 0},
    "camera thread, 1 ms GIL switch, a new frame per call": {"frame_reuse_ticks": 0},
    "camera thread, 1 ms GIL switch, frames up to a tick old, model threads "
    "(the library's default)": {},
    "the same, each model in a process of its own (the CLI's real-clock default)":
        {"workers": "process"},
    "the shipped one with a fixed one-tick wait before a chunk observes (before)":
        {"chunk_pace_ticks": 1},
}


def gil_convoy(ticks: int = 40) -> dict[str, float]:
    """One tick of physics (25 ``mj_step`` calls, each releasing the GIL) beside a thread
    that runs pure Python, at CPython's default switch interval against the runtime's."""
    import sys

    from vita_e.robot.episode import episode_scene
    from vita_e.robot.sim import MujocoRobot
    from vita_e.robot.tasks import get_task
    from vita_e.runtime import RuntimeConfig

    robot = MujocoRobot(episode_scene(get_task("pick up the can", "instruction"), 0))
    stop = threading.Event()

    def spin() -> None:
        x = 0
        while not stop.is_set():
            x += 1

    def timed() -> list[float]:
        out = []
        for _ in range(ticks):
            t0 = time.perf_counter()
            robot.step(None)
            out.append(time.perf_counter() - t0)
        return out

    old = sys.getswitchinterval()
    alone = timed()
    th = threading.Thread(target=spin, daemon=True)
    th.start()
    result = {"alone_ms": float(np.median(alone) * 1e3)}
    try:
        for name, interval in (("default", 0.005),
                               ("runtime", RuntimeConfig().switch_interval_s or old)):
            sys.setswitchinterval(interval)
            ts = np.asarray(timed()) * 1e3
            result[f"{name}_interval_ms"] = interval * 1e3
            result[f"{name}_median_ms"], result[f"{name}_max_ms"] = float(np.median(ts)), float(ts.max())
    finally:
        sys.setswitchinterval(old)
        stop.set()
        th.join()
        robot.close()
    return result


def realtime(trials: int, models: tuple[ModelInstance, ModelInstance],
             variants: dict[str, dict[str, object]] = VARIANTS) -> dict[str, dict[str, object]]:
    """Every trial under each variant in turn (interleaved, so both see the same machine)."""
    from vita_e.runtime import RuntimeConfig
    from vita_e.scenario.runner import ScenarioSession
    from vita_e.scenario.schema import load_scenario

    scn_dir = ROOT / "spec" / "scenarios"
    names = ["concurrency.yaml", "emergency_stop_during_action.yaml",
             "action_switching_can_to_toy.yaml", "estop_input.yaml"]
    sessions = {v: ScenarioSession(models, RuntimeConfig(clock="real", **kw))  # type: ignore[arg-type]
                for v, kw in variants.items()}
    tallies = {v: _Tally() for v in variants}
    try:
        with GcPauses() as pauses, SchedProbe():
            for name in names:
                scn = load_scenario(scn_dir / name)
                for seed in range(trials):
                    for v, session in sessions.items():
                        r = session.run(scn, seed, picture=False)
                        # the loop's run: from its clock's start (the warm-up's collection,
                        # freeze_heap, is before it) to the end of its last tick
                        t0 = r.record.clock_origin or 0.0
                        tallies[v].windows.append((t0, t0 + len(r.record.ticks) * r.record.period))
                        tallies[v].add(scn.name, seed, r, pauses)
    finally:
        for session in sessions.values():
            session.close()
    return {v: t.summary(pauses) for v, t in tallies.items()}


def _print_variant(name: str, rt: dict, trials: int) -> None:
    med = statistics.median
    print(f"{name}: real-time loop over {rt['ticks']} ticks ({trials} trials x 4 scenarios)")
    print(f"  missed 20 Hz deadlines: {rt['missed_deadlines']}; major page faults during the "
          f"loops: {rt['major_faults']:.0f}, in {rt['trials_with_major_faults']} of {rt['trials']} trials")
    for m in rt["missed"]:
        print(f"    missed: {m['scenario']} seed {m['seed']} tick {m['tick']}: started "
              f"{m['late_ms']} ms late, work {m['work_ms']} ms (loop CPU {m['loop_cpu_ms']} ms); "
              f"collections overlapping: {', '.join(m['collections']) or 'none'}")
        print(f"      the wait before it: {m['before_tick']}; its work: {m['during_tick']}")
    lm, tw, lc = rt["lateness_ms"], rt["tick_work_ms"], rt["loop_cpu_ms"]
    print(f"  tick start lateness p50 {lm['p50']:.2f} ms, p99 {lm['p99']:.2f} ms, max {lm['max']:.2f} ms")
    print(f"  tick work p50 {tw['p50']:.2f} ms, p99 {tw['p99']:.2f} ms, max {tw['max']:.2f} ms "
          f"(period 50 ms; {rt['ticks_over_half_period']} ticks over 25 ms); loop CPU p50 "
          f"{lc['p50']:.2f}, p99 {lc['p99']:.2f}, max {lc['max']:.2f} ms")
    if rt["stop_s"]:
        print(f"  stop latency median {med(rt['stop_s']) * 1e3:.0f} ms vs the controller's decision "
              f"{med(rt['stop_decision_s']) * 1e3:.0f} ms; every stop <= decision + 1 tick: "
              f"{rt['stop_within_decision_plus_tick']}")
    if rt["estop_ticks"]:
        print(f"  e-stop input -> category-0 stop: max {max(rt['estop_ticks'])} tick(s)")
    if rt["voice_ratio"] is not None:
        print(f"  voice answer idle median {med(rt['voice_idle_s']) * 1e3:.0f} ms, while acting "
              f"{med(rt['voice_acting_s']) * 1e3:.0f} ms: ratio {rt['voice_ratio']:.2f}x (at the "
              f"tick it starts); its first words ready idle {med(rt['ready_idle_s']) * 1e3:.0f} ms, "
              f"while acting {med(rt['ready_acting_s']) * 1e3:.0f} ms: ratio {rt['ready_ratio']:.2f}x")
    g = rt["gc"]
    print(f"  garbage collections while the loops ran: {g['collections']}, longest "
          f"{g['longest_ms']:.1f} ms (generation {g['longest_generation']})")
    print(f"  scenario successes: {rt['success']}")
    for scn, reasons in rt["failures"].items():
        print(f"    {scn} failed: {'; '.join(reasons)}")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--trials", type=int, default=5)
    ap.add_argument("--calls", type=int, default=20)
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--variants", default=None,
                    help="comma-separated numbers of the variants to run (1 = the first; "
                         "default: all): " + "; ".join(f"{i} {v}" for i, v in
                                                        enumerate(VARIANTS, 1)))
    ap.add_argument("--controller", default=None, help="controller checkpoint (default: shipped)")
    ap.add_argument("--expert", default=None, help="expert checkpoint (default: shipped)")
    args = ap.parse_args()
    from vita_e.scenario.runner import load_models

    ov = overlap(args.calls)
    convoy = gil_convoy()
    models = load_models(args.controller, args.expert, threads=1)
    full = full_collection()
    variants = VARIANTS
    if args.variants:
        try:
            picked = [list(VARIANTS)[int(i) - 1] for i in args.variants.split(",")]
        except (ValueError, IndexError):
            ap.error(f"--variants {args.variants!r}: numbers 1-{len(VARIANTS)}, comma-separated")
        variants = {v: VARIANTS[v] for v in picked}
    rt = realtime(args.trials, models, variants)
    if args.json:
        print(json.dumps({"overlap": ov, "gil_convoy": convoy, "gc_full_collection": full,
                          "realtime": rt}))
        return
    print(f"workers ({args.calls} controller calls per model, torch 1 thread each)")
    print(f"  back to back {ov['serial_s']:.2f} s | two threads {ov['threads_s']:.2f} s "
          f"(speed-up {ov['threads_speedup']:.2f}x) | two processes {ov['process_each_s']:.2f} s "
          f"(speed-up {ov['process_speedup']:.2f}x)")
    print(f"one tick of physics (25 mj_step): alone {convoy['alone_ms']:.1f} ms; beside a thread "
          f"running Python: {convoy['default_median_ms']:.1f} ms median, {convoy['default_max_ms']:.1f} "
          f"max at the default {convoy['default_interval_ms']:.0f} ms GIL switch interval | "
          f"{convoy['runtime_median_ms']:.1f} / {convoy['runtime_max_ms']:.1f} ms at the runtime's "
          f"{convoy['runtime_interval_ms']:g} ms")
    print(f"full garbage collection, models loaded ({full['objects']:,} objects): "
          f"{full['full_ms']:.1f} ms all tracked | {full['frozen_ms']:.2f} ms after gc.freeze() "
          f"(the baseline walks them all; frozen, only new objects)")
    for name, result in rt.items():
        _print_variant(name, result, args.trials)
    (base, b), *_, (ours, o) = rt.items()
    bw, ow = b["tick_work_ms"], o["tick_work_ms"]
    print(f"{ours} vs {base}: missed deadlines {o['missed_deadlines']} vs {b['missed_deadlines']}; "
          f"tick work p99 {bw['p99'] / ow['p99']:.1f}x lower, max {bw['max'] / ow['max']:.1f}x lower")

if __name__ == "__main__":
    main()
