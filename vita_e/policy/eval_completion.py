"""Completion judged in closed loop: does the controller say ``[END]`` only once the task is done?

Utterance sets judge the controller on single frames. Here it judges a whole episode as the
runtime runs it: the arm works on a task from the seed's scene, and at every chunk request
the controller makes its silent progress check on the fresh camera frame, with the image the
task was accepted on as its reference. The runtime ends a task after ``confirmations``
consecutive ``[END]`` checks (``RuntimeConfig.end_confirmations``). A spoken check-in ("are
you done?") is a user turn: the spec speaks its ``[END]`` ("done, the task is complete.")
and leaves the task to the acting model's own checks, so one premature ``[END]`` there does
not stop the arm, it tells the user the task is done when it is not.

Per episode it records the simulator's success tick and, for both forms:

* **premature** - before the simulator's success, the runtime would have ended the task
  (silent: ``confirmations`` consecutive ``[END]``s) or told the user it is done (spoken:
  one ``[END]``). Target 0;
* **delay** - from the success to that ``[END]``, in seconds;
* **missed** - success, but no ``[END]`` within ``after_s`` seconds.

The arm is driven by the learned expert (the shipped one, as the runtime does; episodes it
fails count for premature ``[END]`` only) or by the scripted expert (``driver="scripted"``:
every episode succeeds, so delay and missed are measured on every one).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from vita_e.fsm.control_language import parse
from vita_e.intervals import wilson
from vita_e.policy.protocols import ControllerInput

# What a user says to check in; not the generator's wording (vita_e.policy.phrasing_addressed).
CHECK_INS = ("are you done?", "is it finished?", "all done?", "how is it going?",
             "did you do it?", "is that it, are you finished?")
SPOKEN_EVERY = 3  # a spoken check-in at every third silent check (they cost a decode each)


@dataclass(frozen=True)
class FormRecord:
    """How one form of the check ([END] to the silent check, or to a spoken check-in) went in
    an episode. Ticks are control ticks from the start of the task (None: never)."""

    end_tick: int | None  # the check whose [END] ended the task (silent) or said it is done
    premature: bool  # that [END] came before the success (or with no success at all)
    end_answers_before_success: int  # single [END] answers before the success
    checks_before_success: int


@dataclass(frozen=True)
class CompletionEpisode:
    task: str
    seed: int
    success_tick: int | None
    silent: FormRecord
    spoken: FormRecord


class _FormJudge:
    """Counts one form's answers; ``needed`` consecutive [END]s are the [END] that counts
    (the runtime's confirmations for the silent check, 1 for a check-in)."""

    def __init__(self, needed: int) -> None:
        self.needed = needed
        self.votes = self.early_answers = self.early_checks = 0
        self.end_tick: int | None = None

    def answer(self, said_end: bool, tick: int, succeeded: bool) -> None:
        if not succeeded:
            self.early_checks += 1
            self.early_answers += said_end
        self.votes = self.votes + 1 if said_end else 0
        if self.votes >= self.needed:
            self.end_tick = tick

    def record(self, success: int | None) -> FormRecord:
        premature = self.end_tick is not None and (success is None or self.end_tick < success)
        return FormRecord(self.end_tick, premature, self.early_answers, self.early_checks)


class _ScriptedDrive:
    """The scripted expert, one action a tick (the demonstrations' driver)."""

    def __init__(self, robot: Any, task: Any) -> None:
        from vita_e.robot.expert import ScriptedExpert

        robot.begin_task(task.instruction)
        self.robot, self.expert = robot, ScriptedExpert(robot, task)

    def step(self, tick: int) -> None:
        self.robot.step(self.expert.act())


def _said_end(controller: Any, image: np.ndarray, text: str, task: str,
              reference: np.ndarray) -> bool:
    out = controller.generate(ControllerInput(image, text, task, reference=reference))
    return parse(out).decision == "end"


def run_completion_episode(robot: Any, task: Any, seed: int, controller: Any, expert: Any | None,
                           *, confirmations: int = 4, max_seconds: float = 20.0,
                           after_s: float = 3.0) -> CompletionEpisode:
    """``expert`` None: the scripted expert drives, every tick; else the runtime's chunking."""
    from vita_e.robot.episode import episode_scene
    from vita_e.runtime.closed_loop import REPLAN_TICKS, RuntimeChunking

    robot.reset(episode_scene(task, seed))
    reference = robot.observe(render=True).images["front"]  # the scene the task was accepted on
    if expert is None:
        drive: Any = _ScriptedDrive(robot, task)
    else:
        drive = RuntimeChunking(robot, task, controller, expert)
    monitor = task.monitor()
    hz = robot.config.control_hz
    success: int | None = None
    silent, spoken = _FormJudge(confirmations), _FormJudge(1)
    checks = 0
    try:
        for tick in range(int(max_seconds * hz)):
            drive.step(tick)
            if success is None and monitor.update(robot):
                success = tick
            if tick % REPLAN_TICKS == 0:
                image = robot.observe(render=True).images["front"]
                checks += 1
                if silent.end_tick is None:
                    silent.answer(_said_end(controller, image, "", task.instruction, reference),
                                  tick, success is not None)
                if spoken.end_tick is None and checks % SPOKEN_EVERY == 0:
                    text = CHECK_INS[(checks // SPOKEN_EVERY) % len(CHECK_INS)]
                    spoken.answer(_said_end(controller, image, text, task.instruction, reference),
                                  tick, success is not None)
            # the arm keeps going after an [END] until the success tick is known: that is what
            # an [END] is judged against
            decided = silent.end_tick is not None and spoken.end_tick is not None
            if success is not None and (decided or tick - success > after_s * hz):
                break
    finally:
        robot.end_task()
    return CompletionEpisode(task.name, seed, success, silent.record(success), spoken.record(success))


def summarise(episodes: Sequence[CompletionEpisode], hz: float, after_s: float) -> dict[str, Any]:
    """Premature, missed and delay for both forms, with counts and Wilson intervals."""
    out: dict[str, Any] = {"episodes": len(episodes),
                           "successes": sum(e.success_tick is not None for e in episodes)}
    done = [e for e in episodes if e.success_tick is not None]
    for form in ("silent", "spoken"):
        records = [getattr(e, form) for e in episodes]
        premature = sum(r.premature for r in records)
        delays = [(getattr(e, form).end_tick - e.success_tick) / hz for e in done
                  if not getattr(e, form).premature and getattr(e, form).end_tick is not None]
        missed = sum(getattr(e, form).end_tick is None for e in done)
        answers = sum(r.end_answers_before_success for r in records)
        asked = sum(r.checks_before_success for r in records)
        out[form] = {
            "premature": [premature, len(episodes)],
            "premature_ci95": [round(x, 4) for x in wilson(premature, len(episodes))],
            "missed": [missed, len(done)],
            "delay_s_median": round(float(np.median(delays)), 3) if delays else None,
            "delay_s_max": round(max(delays), 3) if delays else None,
            "end_answers_before_success": [answers, asked],
            "after_s": after_s,
        }
    return out


def evaluate_completion(tasks: Sequence[str], trials: int, *, seed: int = 100000,
                        driver: str = "learned", controller: str | Path | None = None,
                        expert: str | Path | None = None, confirmations: int = 4,
                        after_s: float = 3.0, progress: bool = False) -> dict[str, Any]:
    from vita_e.policy.action_expert import FlowMatchingExpert
    from vita_e.policy.controller import TorchController
    from vita_e.policy.progress import Progress
    from vita_e.robot.episode import episode_scene
    from vita_e.robot.sim import MujocoRobot
    from vita_e.robot.tasks import get_task

    resolved = [get_task(t, "--task") for t in tasks]
    ctrl = TorchController.load(controller)
    robot = MujocoRobot(episode_scene(resolved[0], seed))
    bar = Progress(len(resolved) * trials, "eval completion") if progress else None
    result: dict[str, Any] = {"driver": driver, "trials": trials, "seed": seed,
                              "confirmations": confirmations, "tasks": {}}
    done = on_time = 0
    try:
        for task in resolved:
            episodes = []
            for k in range(trials):
                exp = None if driver == "scripted" else FlowMatchingExpert.load(expert, seed=seed + k)
                episodes.append(run_completion_episode(robot, task, seed + k, ctrl, exp,
                                                       confirmations=confirmations, after_s=after_s))
                done += 1
                on_time += not episodes[-1].silent.premature and not episodes[-1].spoken.premature
                if bar is not None:
                    bar.update(done, right=on_time)  # episodes with no premature [END]
            result["tasks"][task.name] = {**summarise(episodes, robot.config.control_hz, after_s),
                                          "per_episode": [asdict(e) for e in episodes]}
    finally:
        robot.close()
        if bar is not None:
            bar.close()
    return result


def format_completion_table(result: dict[str, Any]) -> str:
    lines = [f"completion in closed loop ({result['driver']} expert drives, {result['trials']} "
             f"episodes per task, seeds {result['seed']}+; silent: {result['confirmations']} "
             "consecutive [END] checks end the task, spoken: one [END] says it is done)",
             f"{'task':<28}{'success':>9}{'form':>8}{'premature [95 %]':>22}{'missed':>9}"
             f"{'delay median/max s':>20}{'[END] answers early':>21}"]
    for name, r in result["tasks"].items():
        for form in ("silent", "spoken"):
            f = r[form]
            k, n = f["premature"]
            lo, hi = f["premature_ci95"]
            delay = ("-" if f["delay_s_median"] is None
                     else f"{f['delay_s_median']:.2f} / {f['delay_s_max']:.2f}")
            a, b = f["end_answers_before_success"]
            lines.append(f"{name if form == 'silent' else '':<28}"
                         f"{(str(r['successes']) + '/' + str(r['episodes'])) if form == 'silent' else '':>9}"
                         f"{form:>8}{f'{k}/{n} [{lo:.2f}, {hi:.2f}]':>22}"
                         f"{str(f['missed'][0]) + '/' + str(f['missed'][1]):>9}{delay:>20}{f'{a}/{b}':>21}")
    return "\n".join(lines)
