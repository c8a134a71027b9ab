"""Judge a trial's record against its scenario's expectations, and measure it.

Everything here reads the :class:`~vita_e.runtime.record.RunRecord`: the times of
user input, commands, speech segments and the robot's per-tick motion.
Each expectation returns (passed, why-not, metrics).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from vita_e.fsm import events as ev
from vita_e.runtime.record import RunRecord, UserInput
from vita_e.scenario import schema as sc

Result = tuple[bool, str, dict[str, float]]


def _first(rec: RunRecord, kind: type, after: float, pred: Any = None) -> float | None:
    c = rec.first(kind, after, pred)
    return c.t if c is not None else None


def _progress(rec: RunRecord, t0: float, t1: float) -> float:
    window = [s for s in rec.ticks if t0 - 1e-9 <= s.t <= t1 + 1e-9]
    return sum(s.moving for s in window) / len(window) if window else 0.0


def answered(rec: RunRecord, e: sc.Answered, inp: UserInput) -> Result:
    started = rec.answer_start(inp.uid or -1)
    if started is None:
        d = rec.decided(inp.uid or -1)
        return False, f"{inp.label!r} got no spoken answer (decision {d.outcome if d else None})", {}
    lat = started - inp.t
    m = {"voice_latency_s": lat}
    if lat > e.within_s:
        return False, f"answer to {inp.label!r} after {lat:.2f} s > {e.within_s} s", m
    return True, "", m


def answered_while_acting(rec: RunRecord, e: sc.AnsweredWhileActing, inp: UserInput) -> Result:
    ok, why, m = answered(rec, sc.Answered(type="answered", within_s=e.within_s), inp)
    if not ok:
        return ok, why, m
    t_ans = inp.t + m["voice_latency_s"]
    live = [ep for ep, (_, _, t) in rec.loops.items() if t <= inp.t]
    if not live:
        return False, f"no action was running when {inp.label!r} came", m
    stopped = _first(rec, ev.Halt, inp.t)
    cancelled = _first(rec, ev.CancelActionLoop, inp.t)
    end = t_ans + 1.0
    for t in (stopped, cancelled):
        if t is not None and t <= end:
            return False, f"the action was stopped at {t:.2f} s while answering {inp.label!r}", m
    m["action_progress"] = _progress(rec, inp.t, end)
    if m["action_progress"] < e.min_progress:
        return False, (f"the robot moved in only {m['action_progress']:.0%} of the ticks while "
                       f"answering {inp.label!r}"), m
    return True, "", m


def halted(rec: RunRecord, e: sc.Halted, inp: UserInput) -> Result:
    t = _first(rec, ev.Halt, inp.t)
    if t is None:
        d = rec.decided(inp.uid or -1)
        return False, f"no stop after {inp.label!r} (decision {d.outcome if d else None})", {}
    robot_t = rec.robot_stop_after(t)
    t = robot_t if robot_t is not None else t
    m = {"stop_commanded_s": t - inp.t}
    if t - inp.t > e.within_ticks * rec.period + 1e-9:
        return False, f"stop commanded {t - inp.t:.3f} s after {inp.label!r}", m
    still = rec.first_stopped_after(t)
    if still is None:
        return False, f"the robot never came to rest after {inp.label!r}", m
    m["stopped_s"] = still - inp.t
    if still - inp.t > e.stopped_within_s:
        return False, f"the robot stopped {still - inp.t:.2f} s after {inp.label!r}", m
    moved = [s.t for s in rec.ticks if s.t > still and s.moving]
    new_act = _first(rec, ev.StartActionLoop, t)
    if moved and (new_act is None or moved[0] < new_act):
        return False, f"the robot moved again at {moved[0]:.2f} s without a new instruction", m
    return True, "", m


def speech_cut(rec: RunRecord, e: sc.SpeechCut, inp: UserInput) -> Result:
    # a voice cut at the very tick the input came (the model-free stop path cuts at the tick the
    # utterance is delivered at) was being said when it came
    live = [s for s in rec.speech if s.start <= inp.t < s.end or (s.cut_at is not None and abs(s.cut_at - inp.t) < 1e-9)]
    if not live:
        return False, f"nothing was being said when {inp.label!r} came", {}
    seg = live[0]
    if seg.cut_at is None:
        return False, f"speech {seg.text!r} was not cut by {inp.label!r}", {}
    m = {"speech_cut_s": seg.cut_at - inp.t, "words_spoken": float(len(seg.spoken.split()))}
    if seg.cut_at - inp.t > e.within_ticks * rec.period + 1e-9:
        return False, f"speech cut {seg.cut_at - inp.t:.3f} s after {inp.label!r}", m
    return True, "", m


def switched(rec: RunRecord, e: sc.Switched, inp: UserInput) -> Result:
    from vita_e.robot.tasks import get_task

    task = get_task(e.task).instruction
    t_retract = _first(rec, ev.Retract, inp.t)
    done = [s for s in rec.events if isinstance(s.item, ev.RetractionDone) and s.t >= inp.t]
    loops = [(ep, t) for ep, (_, name, t) in rec.loops.items() if name == task and t >= inp.t]
    if t_retract is None:
        d = rec.decided(inp.uid or -1)
        return False, f"no retraction after {inp.label!r} (decision {d.outcome if d else None})", {}
    if not done:
        return False, f"the retraction after {inp.label!r} never finished", {}
    if not loops:
        return False, f"{task!r} never started after {inp.label!r}", {}
    ep, t_loop = loops[0]
    first_chunk = _first(rec, ev.ExecuteChunk, t_loop, lambda c: c.epoch == ep)
    if first_chunk is None or first_chunk < done[0].t - 1e-9:
        return False, f"{task!r} did not move after the retraction", {}
    m = {"retraction_s": done[0].t - t_retract, "switch_s": first_chunk - inp.t}
    if first_chunk - inp.t > e.within_s:
        return False, f"switch to {task!r} took {first_chunk - inp.t:.2f} s", m
    return True, "", m


def task_completed(rec: RunRecord, e: sc.TaskCompleted, inp: UserInput | None) -> Result:
    from vita_e.robot.tasks import get_task

    task = get_task(e.task).instruction
    after = inp.t if inp is not None else 0.0
    loops = [ep for ep, (_, name, t) in rec.loops.items() if name == task and t >= after]
    if not loops:
        return False, f"{task!r} never started", {}
    ep = loops[-1]
    t0 = rec.loops[ep][2]
    if ep not in rec.successes:
        return False, f"{task!r} was not completed (judged by the simulator)", {}
    m = {"completion_s": rec.successes[ep] - t0}
    if m["completion_s"] > e.within_s:
        return False, f"{task!r} took {m['completion_s']:.1f} s", m
    if e.end_spoken:
        ends = [s for s in rec.events if isinstance(s.item, ev.TaskComplete) and s.item.epoch == ep]
        said = [c for c in rec.commands if isinstance(c.item, ev.Speak) and ends
                and c.t >= ends[0].t]
        if not ends or not said:
            return False, f"{task!r} was done but [END] was not spoken", m
        m["end_after_done_s"] = ends[0].t - rec.successes[ep]
    return True, "", m


def ignored(rec: RunRecord, e: sc.Ignored, inp: UserInput) -> Result:
    d = rec.decided(inp.uid or -1)
    if d is None or d.outcome != "ignored":
        return False, f"{inp.label!r} was not ignored (decision {d.outcome if d else None})", {}
    t_dec = next(c.t for c in rec.commands if isinstance(c.item, ev.Decided) and c.item.uid == inp.uid)
    for kind in (ev.Halt, ev.CancelActionLoop, ev.StopSpeech, ev.Retract):
        t = _first(rec, kind, inp.t)
        if t is not None and t <= t_dec + rec.period:
            return False, f"{inp.label!r} preempted something ({kind.__name__} at {t:.2f} s)", {}
    return True, "", {"decision_s": t_dec - inp.t}


def estop_stopped(rec: RunRecord, e: sc.EstopStopped, inp: UserInput) -> Result:
    t = _first(rec, ev.Halt, inp.t, lambda h: h.category == 0)
    if t is None:
        return False, "no category-0 stop after the e-stop", {}
    m = {"stop_commanded_s": t - inp.t}
    if t - inp.t > e.within_ticks * rec.period + 1e-9:
        return False, f"e-stop commanded {t - inp.t:.3f} s after the press", m
    still = rec.first_stopped_after(t)
    if still is None:
        return False, "the robot never came to rest after the e-stop", m
    m["stopped_s"] = still - inp.t
    moved = [s.t for s in rec.ticks if s.t > still and s.moving]
    new_act = _first(rec, ev.StartActionLoop, t)
    if moved and (new_act is None or moved[0] < new_act):
        return False, f"the robot moved again at {moved[0]:.2f} s without a new instruction", m
    return True, "", m


JUDGES = {"answered": answered, "answered_while_acting": answered_while_acting, "halted": halted,
          "speech_cut": speech_cut, "switched": switched, "task_completed": task_completed,
          "ignored": ignored, "estop_stopped": estop_stopped}


@dataclass(frozen=True)
class Verdict:
    """One expectation's outcome (``type`` "monitor" / "fault" for the implicit ones)."""

    type: str
    after: str | None
    passed: bool
    why: str = ""


def judge(rec: RunRecord, scenario: sc.Scenario) -> tuple[list[Verdict], dict[str, float]]:
    """Every expectation, plus the implicit ones: no monitor violation, no fault (but those the
    scenario's ``fault`` steps cause)."""
    verdicts: list[Verdict] = []
    metrics: dict[str, float] = {}
    said = {i.label for i in rec.inputs}
    for e in scenario.expect:
        if e.after is not None and e.after not in said:
            verdicts.append(Verdict(e.type, e.after, False, f"{e.after!r} was never said "
                                    "(the timeline stopped before it)"))
            continue
        inp = rec.input(e.after) if e.after is not None else None
        if inp is None and e.type != "task_completed":
            said_by_user = [i for i in rec.inputs if i.kind != "stop_heard"]  # not the detector's
            if not said_by_user:
                verdicts.append(Verdict(e.type, None, False, "no user input happened"))
                continue
            inp = said_by_user[-1]
        ok, why, m = JUDGES[e.type](rec, e, inp)  # type: ignore[operator]
        for k, v in m.items():
            metrics.setdefault(k, v)
        verdicts.append(Verdict(e.type, e.after, ok, why))
    for v in rec.violations:
        verdicts.append(Verdict("monitor", None, False, f"monitor: {v['invariant']}: {v['detail']}"))
    planted = [i.text for i in rec.inputs if i.kind == "fault"]  # the scenario's own fault steps
    for f in rec.faults:
        if not any(p in f["reason"] for p in planted):
            verdicts.append(Verdict("fault", None, False, f"fault: {f['reason']}"))
    return verdicts, metrics


__all__ = ["judge", "JUDGES", "Verdict"]
