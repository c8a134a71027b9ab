"""Run scenario trials with the real models and MuJoCo, under either clock.

One :class:`ScenarioSession` holds the two loaded model instances and the robot
and runs trial after trial: trial ``k`` with seed ``S + k`` uses the scene
placed from ``scene.seed + S + k`` and seeds both experts' noise with it, so
under the simulated clock the same seed gives the same trace.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from vita_e.fsm import events as ev
from vita_e.runtime import ModelInstance, Runtime, RuntimeConfig
from vita_e.runtime.process_worker import live_processes, stop_processes
from vita_e.runtime.record import RunRecord
from vita_e.runtime.workers import seed_expert
from vita_e.scenario.judge import Verdict, judge
from vita_e.scenario.schema import Scenario
from vita_e.scenario.stepper import Timeline


@dataclass
class TrialResult:
    scenario: str
    kind: str
    seed: int
    success: bool
    failures: list[str]
    metrics: dict[str, float]
    verdicts: list[Any] = field(default_factory=list)
    files: dict[str, str] = field(default_factory=dict)
    seconds: float = 0.0  # simulated (or real) seconds the trial ran
    record: RunRecord | None = None

    def to_dict(self) -> dict[str, Any]:
        return {"scenario": self.scenario, "kind": self.kind, "seed": self.seed,
                "success": self.success, "failures": self.failures,
                "metrics": {k: round(v, 4) for k, v in self.metrics.items()},
                "verdicts": [v.__dict__ for v in self.verdicts],
                "files": self.files, "seconds": round(self.seconds, 3)}


def load_models(controller: str | None = None, expert: str | None = None,
                threads: int | None = 1) -> tuple[ModelInstance, ModelInstance]:
    """Two independent instances of the shipped (or given) checkpoints."""
    from vita_e.policy.action_expert import FlowMatchingExpert
    from vita_e.policy.controller import TorchController

    return tuple(ModelInstance(TorchController.load(controller, threads=threads),  # type: ignore[return-value]
                               FlowMatchingExpert.load(expert, seed=i)) for i in range(2))


def _condition(rt: Runtime, cond: str) -> bool:
    view = rt.core.view()
    states = set(view["states"].values())
    if cond == "idle":
        return states == {"idle"} and not rt.speech.speaking
    if cond == "acting":
        return "acting" in states and rt.driver.buffer is not None
    if cond == "speaking":
        return rt.speech.speaking
    if cond == "retracting":
        return "retracting" in states
    if cond == "thinking":
        return "thinking" in states
    raise ValueError(cond)


def _expert_seed(seed: int, k: int) -> int:
    """The noise seed of model instance ``k`` (0: I, 1: II) in the trial of ``seed``."""
    return seed + k * 1_000_003


class ScenarioSession:
    """Loaded models + one robot, reused across trials."""

    def __init__(self, models: tuple[ModelInstance, ModelInstance] | None = None,
                 config: RuntimeConfig | None = None, spec: Any = None) -> None:
        self.models = models or load_models(threads=1)
        self.config = config or RuntimeConfig()
        self.spec = spec
        self._robot = None
        self._processes: dict[str, Any] = {}  # workers "process": started once, per session

    def close(self) -> None:
        stop_processes(self._processes)
        self._processes = {}
        if self._robot is not None:
            self._robot.close()
            self._robot = None

    def _robot_for(self, scene: Any) -> Any:
        from vita_e.robot.sim import MujocoRobot

        if self._robot is None:
            self._robot = MujocoRobot(scene)
        else:
            self._robot.reset(scene)
        return self._robot

    def _processes_for(self, robot: Any, seed: int) -> dict[str, Any] | None:
        """Workers "process": the session's two children (started on first use, again
        if one has died), their experts seeded for this trial as the in-process ones."""
        if self.config.clock != "real" or self.config.workers != "process":
            return None
        self._processes = live_processes(self._processes, self.models,
                                         lambda: robot.observe(render=True))
        for k, proc in enumerate(self._processes.values()):
            proc.seed(_expert_seed(seed, k))
        return self._processes

    def run(self, scenario: Scenario, seed: int, out_dir: str | Path | None = None, *,
            video: bool = False, audio: bool = False, picture: bool = True,
            narrate: Any = None) -> TrialResult:
        from vita_e.robot.scene import make_scene

        scene = make_scene(scenario.scene.objects, scenario.scene.seed + seed)
        robot = self._robot_for(scene)
        for inst in self.models:
            seed_expert(inst, _expert_seed(seed, 0 if inst is self.models[0] else 1))
        out = Path(out_dir) if out_dir is not None else None
        trace_path = out / "trace.jsonl" if out is not None else None
        cfg = self.config
        if video and not cfg.frame_every:
            from dataclasses import replace

            cfg = replace(cfg, frame_every=2)
        rt = Runtime(self.models, robot, config=cfg, spec=self.spec, trace=trace_path,
                     processes=self._processes_for(robot, seed))
        timeline = Timeline(scenario.timeline, condition=_condition)
        idle_since: float | None = None
        seen = 0
        try:
            while rt.now < scenario.max_seconds:
                timeline.poll(rt)
                rt.step()
                if narrate is not None:
                    seen = narrate(rt, seen)
                if timeline.done and _condition(rt, "idle") and not rt.record.loops_live():
                    idle_since = rt.now if idle_since is None else idle_since
                    if rt.now - idle_since >= scenario.settle_seconds:
                        break
                else:
                    idle_since = None
        finally:
            rt.close()
        rec = rt.record
        verdicts, metrics = judge(rec, scenario)
        if not timeline.done:
            verdicts.insert(0, Verdict("timeline", None, False, f"timeline stopped at step "
                                       f"{timeline.i + 1}: its trigger never held"))
        failures = [v.why for v in verdicts if not v.passed]
        result = TrialResult(scenario.name, scenario.kind, seed, not failures, failures, metrics,
                             verdicts, seconds=rt.now, record=rec)
        if out is not None:
            result.files["trace"] = str(trace_path)
            result.files["record"] = str(rec.write(out / "record.json"))
            if picture:
                from vita_e.scenario.timeline import draw_timeline

                result.files["timeline"] = str(draw_timeline(
                    rec, out / "timeline.png", title=f"{scenario.name} (seed {seed})"))
            if video and rt.frames:
                from vita_e.robot.video import write_video

                result.files["video"] = str(write_video(out / "camera.mp4", rt.frames,
                                                        fps=1.0 / (rec.period * cfg.frame_every)))
            if audio:
                from vita_e.runtime.speech import render_wav

                result.files["audio"] = str(render_wav(rec.speech, out / "speech.wav", rt.now,
                                                       rt.speech.rate))
            (out / "result.json").write_text(json.dumps(result.to_dict(), indent=1) + "\n")
        return result


__all__ = ["ScenarioSession", "TrialResult", "load_models", "ev"]
