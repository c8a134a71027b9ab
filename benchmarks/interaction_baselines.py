"""The dual-model runtime beside two baselines, on the same scenarios and seeds, in one run.

* ``sequential``: one model; input is handled only once the current action or speech
  has ended (the static VLA interaction the paper improves on).
* ``chunk_halt``: dual model, but [HALT] waits for the 16-action chunk in progress
  (the authors' client stops only between chunks).
* ``dual``: ours -- the Standby model takes new input at once; HALT acts at the next tick.

Measured per trial from the run record (simulated clock, declared model latency):
stop latency (utterance end -> commanded stop, and -> robot at rest), voice response
latency while acting, task switching time (utterance -> first chunk of the new task).
A metric a baseline never reached within the scenario's time is counted at that limit
and marked ">".

    MUJOCO_GL=egl python benchmarks/interaction_baselines.py [--trials 10] [--json]
"""

from __future__ import annotations

import argparse
import json
import statistics
from pathlib import Path

from vita_e.fsm import events as ev
from vita_e.runtime import RuntimeConfig
from vita_e.runtime.record import RunRecord
from vita_e.scenario.runner import ScenarioSession, load_models
from vita_e.scenario.schema import load_scenario

ROOT = Path(__file__).resolve().parents[1]
SCN = ROOT / "spec" / "scenarios"
CASES = {  # metric -> (scenario file, label of the utterance it is about)
    "stop_commanded_s": ("emergency_stop_during_action.yaml", "stop"),
    "stopped_s": ("emergency_stop_during_action.yaml", "stop"),
    "voice_while_acting_s": ("concurrency.yaml", "question"),
    "switch_s": ("action_switching_can_to_toy.yaml", "switch"),
}
MODES = ("dual", "chunk_halt", "sequential")


def _metric(rec: RunRecord, metric: str, label: str, task: str | None, limit: float
            ) -> tuple[float, bool]:
    """(value, reached) for one trial."""
    if label not in {i.label for i in rec.inputs}:  # the timeline never got there
        return limit, False
    inp = rec.input(label)
    if metric in ("stop_commanded_s", "stopped_s"):
        halt = rec.robot_stop_after(inp.t)  # robot.stop() itself (a baseline may defer it)
        if halt is None:
            return limit - inp.t, False
        if metric == "stop_commanded_s":
            return halt - inp.t, True
        still = rec.first_stopped_after(halt)
        return (still - inp.t, True) if still is not None else (limit - inp.t, False)
    if metric == "voice_while_acting_s":
        started = rec.answer_start(inp.uid or -1)
        return (started - inp.t, True) if started is not None else (limit - inp.t, False)
    if metric == "switch_s":
        loops = [(ep, t) for ep, (_, name, t) in rec.loops.items() if name == task and t >= inp.t]
        for ep, _ in loops:
            first = [c.t for c in rec.commands if isinstance(c.item, ev.ExecuteChunk)
                     and c.item.epoch == ep]
            if first:
                return first[0] - inp.t, True
        return limit - inp.t, False
    raise ValueError(metric)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--trials", type=int, default=10)
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--controller", default=None, help="controller checkpoint (default: shipped)")
    ap.add_argument("--expert", default=None, help="expert checkpoint (default: shipped)")
    args = ap.parse_args()
    models = load_models(args.controller, args.expert, threads=1)
    results: dict[str, dict[str, list[tuple[float, bool]]]] = {m: {} for m in MODES}
    for mode in MODES:
        session = ScenarioSession(models, RuntimeConfig(mode=mode))
        cache: dict[tuple[str, int], RunRecord] = {}
        for metric, (fname, label) in CASES.items():
            scn = load_scenario(SCN / fname)
            task = next((e.task for e in scn.expect if e.type == "switched"), None)
            for seed in range(args.trials):
                key = (fname, seed)
                if key not in cache:
                    cache[key] = session.run(scn, seed, picture=False).record  # type: ignore[assignment]
                results[mode].setdefault(metric, []).append(
                    _metric(cache[key], metric, label, task, scn.max_seconds))
        session.close()
    table = {}
    for metric in CASES:
        row = {}
        for mode in MODES:
            vals = results[mode][metric]
            row[mode] = {"median": statistics.median(v for v, _ in vals),
                         "reached": sum(ok for _, ok in vals), "trials": len(vals)}
        ours = row["dual"]["median"]
        for mode in ("chunk_halt", "sequential"):
            row[mode]["ratio_vs_dual"] = row[mode]["median"] / ours if ours > 0 else float("inf")
        table[metric] = row
    if args.json:
        print(json.dumps({"trials": args.trials, "metrics": table}))
        return
    print(f"interaction latency, median over {args.trials} trials per scenario "
          "(simulated clock, declared model latency)")
    print(f"{'metric':24} " + " ".join(f"{m:>18}" for m in MODES) + "   baseline / dual")
    for metric, row in table.items():
        cells = []
        for m in MODES:
            c = row[m]
            mark = ">" if c["reached"] < c["trials"] else " "
            cells.append(f"{mark}{c['median'] * 1000:9.0f} ms ({c['reached']}/{c['trials']})")
        ratios = "  ".join(f"{m}: {row[m]['ratio_vs_dual']:.1f}x" for m in ("chunk_halt", "sequential"))
        print(f"{metric:24} " + " ".join(f"{c:>18}" for c in cells) + "   " + ratios)


if __name__ == "__main__":
    main()
