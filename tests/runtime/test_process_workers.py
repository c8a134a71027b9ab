"""The real-time runtime with each model instance in a process of its own
(``RuntimeConfig(workers="process")``): the same behaviour as the worker threads -
both models infer at once while the loop keeps its rate, a cancel stops the child within
one piece, a raising model is a fault - and what only a process can have: a worker that
dies is a fault of its model (the standby takes over), a hung one is killed at close."""

from __future__ import annotations

import os
import signal
import time
from pathlib import Path

import numpy as np
import pytest

from tests.runtime.conftest import (
    REPLIES,
    WIDE_DEADLINES,
    WIDE_PACE_TICKS,
    DriftExpert,
    PreparingController,
    RaisingController,
    SeedNotingExpert,
    SleepingController,
    SlowController,
    StampingController,
    UnloadableController,
    assert_a_cancel_stops_the_turn_within_one_piece,
)
from vita_e.fsm import events as ev
from vita_e.runtime import ModelInstance, Runtime, RuntimeConfig, start_processes

PROC = RuntimeConfig(clock="real", workers="process")
# for the tests whose subject is not a deadline (see conftest.spec_with_deadlines): a stall
# of a loaded machine is then no fault, and a death is seen as a death, not as a late chunk
PROC_PACED = RuntimeConfig(clock="real", workers="process", chunk_pace_ticks=WIDE_PACE_TICKS)
WIDE = {"config": PROC_PACED, "spec": WIDE_DEADLINES}


def _stamps(path: Path) -> list[tuple[int, float, str]]:
    if not path.exists():
        return []
    rows = [line.split(" ", 2) for line in path.read_text().splitlines()]
    return [(int(p), float(t), text) for p, t, text in rows]


def _faults(rt: Runtime) -> list[ev.FaultRecorded]:
    return [c.item for c in rt.record.commands if isinstance(c.item, ev.FaultRecorded)]


def test_both_models_infer_at_once_in_their_own_processes(robot, tmp_path) -> None:
    stamp = tmp_path / "pieces.txt"
    models = tuple(ModelInstance(StampingController(dict(REPLIES), str(stamp), piece_s=0.006),
                                 DriftExpert(delay_s=0.03)) for _ in range(2))
    with Runtime(models, robot, **WIDE) as rt:
        pids = {rt._workers[m].process.process.pid for m in ("I", "II")}
        rt.say("pick up the can")
        rt.run_for(0.6)
        for _ in range(3):
            rt.say("what do you see")
            rt.run_for(0.4)
    chunks = [c for c in rt.record.calls if c["kind"] == "chunk"]
    turns = [c for c in rt.record.calls if c["kind"] == "turn" and c["start"] > 0.5]
    assert chunks and turns
    assert {c["model"] for c in chunks} != {t["model"] for t in turns}
    assert any(min(c["end"], t["end"]) - max(c["start"], t["start"]) > 0.01
               for c in chunks for t in turns)  # truly concurrent
    # the models computed in the two children, never here: this process's copies are idle
    assert {p for p, _, _ in _stamps(stamp)} == pids and os.getpid() not in pids
    assert all(m.expert.calls == 0 for m in models)
    assert any(isinstance(c.item, ev.Speak) for c in rt.record.commands)
    ticks = rt.record.ticks[5:]
    assert len(ticks) > 30
    work = np.array([s.duration for s in ticks])
    late = np.array([s.lateness for s in ticks])
    assert np.median(work) < 0.015 and np.percentile(late, 90) < 0.02
    assert not rt.record.faults
    assert all(not rt._workers[m].process.process.is_alive() for m in ("I", "II"))


def test_a_child_encodes_a_turn_s_words_before_its_image_is_sent(robot, tmp_path) -> None:
    notes = tmp_path / "prepared.txt"
    models = (ModelInstance(PreparingController(dict(REPLIES), piece_s=0.002, prepare_s=0.01,
                                                note_file=str(notes)), DriftExpert()),
              ModelInstance(SlowController(dict(REPLIES)), DriftExpert()))
    with Runtime(models, robot, **WIDE) as rt:
        pid = rt._workers["I"].process.process.pid
        rt.say("what do you see")
        rt.run_for(0.5)
    assert notes.read_text().splitlines() == [f"{pid} what do you see"]
    assert models[0].controller.prepared == []  # this process's copy stayed idle
    speaks = [c.item for c in rt.record.commands if isinstance(c.item, ev.Speak)]
    assert speaks and speaks[0].text.startswith("I can see") and not rt.record.faults


def test_a_cancel_stops_the_child_within_one_piece(robot, tmp_path) -> None:
    assert_a_cancel_stops_the_turn_within_one_piece(robot, PROC, tmp_path)


def test_children_started_once_serve_one_runtime_after_another_seeded_per_run(
        robot, tmp_path) -> None:
    stamp, seeds = tmp_path / "pieces.txt", tmp_path / "seeds.txt"
    models = tuple(ModelInstance(StampingController(dict(REPLIES), str(stamp), piece_s=0.004),
                                 SeedNotingExpert(str(seeds), delay_s=0.01)) for _ in range(2))
    procs = start_processes({"I": models[0], "II": models[1]})
    pids = {p.process.pid for p in procs.values()}
    try:
        for run_seed in (5, 6):
            for offset, proc in zip((0, 1000), procs.values(), strict=True):
                proc.seed(run_seed + offset)
            seeds.write_text("")
            with Runtime(models, robot, processes=procs, **WIDE) as rt:
                rt.say("pick up the can")
                rt.run_for(0.8)
            assert any(isinstance(c.item, ev.Speak) for c in rt.record.commands)
            assert [c for c in rt.record.calls if c["kind"] == "chunk"]
            assert all(p.alive for p in procs.values())  # the runtime left them running
            used = {int(x) for x in seeds.read_text().split()}
            assert used and used <= {run_seed, run_seed + 1000}
    finally:
        for proc in procs.values():
            proc.stop()
    used_pids = {p for p, _, _ in _stamps(stamp)}
    assert used_pids and used_pids <= pids  # both runs were served by the same children
    assert all(not p.alive for p in procs.values())


def test_a_model_that_raises_in_its_process_is_a_fault_with_its_message(robot) -> None:
    models = (ModelInstance(RaisingController(dict(REPLIES)), DriftExpert()),
              ModelInstance(SlowController(dict(REPLIES), piece_s=0.001), DriftExpert()))
    with Runtime(models, robot, **WIDE) as rt:
        rt.say("boom")
        rt.run_for(0.4)
        faults = _faults(rt)
        assert faults and faults[0].model == "I"
        assert faults[0].reason == "RuntimeError: model crashed"
        assert rt.core.view()["roles"]["II"] == "active"


def test_a_worker_process_that_dies_is_a_fault_and_the_standby_takes_over(robot) -> None:
    models = tuple(ModelInstance(SlowController(dict(REPLIES), piece_s=0.004),
                                 DriftExpert(delay_s=0.02)) for _ in range(2))
    with Runtime(models, robot, **WIDE) as rt:
        rt.say("pick up the can")
        rt.run_for(0.8)
        acting = rt.core.view()["roles"]
        active = next(m for m, r in acting.items() if r == "active")
        os.kill(rt._workers[active].process.process.pid, signal.SIGKILL)
        rt.run_for(1.0)
        faults = _faults(rt)
        assert faults and faults[0].model == active
        assert "died (exit code -9)" in faults[0].reason
        roles = rt.core.view()["roles"]
        assert roles[active] != "active" and "active" in roles.values()
        assert any(t for t, _ in rt.record.robot_stops if t >= 0.8)  # the arm was stopped
        other = next(m for m in roles if m != active)
        rt.say("what do you see")  # the healthy model serves
        rt.run_for(0.6)
        speaks = [c.item for c in rt.record.commands if isinstance(c.item, ev.Speak)]
        assert speaks and speaks[-1].model == other


def test_a_hung_worker_process_is_a_deadline_fault_and_is_killed_at_close(robot) -> None:
    models = (ModelInstance(SleepingController(dict(REPLIES), hang_s=60.0), DriftExpert()),
              ModelInstance(SlowController(dict(REPLIES), piece_s=0.001), DriftExpert()))
    rt = Runtime(models, robot, config=PROC)
    with rt:
        rt.say("hang")
        rt.run_for(0.5)
        faults = _faults(rt)
        assert faults and faults[0].model == "I" and "deadline" in faults[0].reason
        assert rt.core.view()["roles"]["II"] == "active"
        child = rt._workers["I"].process.process
        t0 = time.perf_counter()
    assert time.perf_counter() - t0 < 10.0  # close() did not wait out the 60 s
    assert not child.is_alive()


def test_a_model_that_cannot_go_to_a_process_is_refused_by_name(robot) -> None:
    import threading

    ctrl = SlowController(dict(REPLIES))
    ctrl.lock = threading.Lock()  # type: ignore[attr-defined]  # not picklable
    models = (ModelInstance(ctrl, DriftExpert()), ModelInstance(SlowController(dict(REPLIES)),
                                                                DriftExpert()))
    with pytest.raises(ValueError, match="model I: .*picklable"):
        Runtime(models, robot, config=PROC)


def test_a_model_that_fails_to_load_in_its_process_is_an_error_at_start(robot) -> None:
    models = (ModelInstance(SlowController(dict(REPLIES)), DriftExpert()),
              ModelInstance(UnloadableController(dict(REPLIES)), DriftExpert()))
    t0 = time.perf_counter()
    with pytest.raises(RuntimeError, match="model II: worker process failed to start: "
                                           "RuntimeError: checkpoint not found"):
        Runtime(models, robot, config=PROC)
    assert time.perf_counter() - t0 < 30.0


def test_process_workers_need_the_real_clock() -> None:
    with pytest.raises(ValueError, match="workers 'process' needs clock 'real'"):
        RuntimeConfig(workers="process")
    with pytest.raises(ValueError, match="workers 'fork'"):
        RuntimeConfig(clock="real", workers="fork")  # type: ignore[arg-type]


def test_a_cancel_reaches_the_child_only_for_the_job_it_has() -> None:
    from types import SimpleNamespace

    from vita_e.runtime.process_worker import _LinkedCancel, _SharedCancel

    proc = SimpleNamespace(current=-1, cancelled=SimpleNamespace(value=-1))
    done, running, queued = (_LinkedCancel(proc, t) for t in (7, 8, 9))  # type: ignore[arg-type]
    proc.current = 8
    done.set()  # a finished job (the core cancels a whole loop's jobs): not the child's
    queued.set()  # a queued one: the proxy never sends it
    assert proc.cancelled.value == -1 and done.is_set() and queued.is_set()
    assert not _SharedCancel(proc.cancelled, 8).is_set()
    running.set()
    assert _SharedCancel(proc.cancelled, 8).is_set()
    assert not _SharedCancel(proc.cancelled, 9).is_set()
