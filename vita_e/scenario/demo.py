"""``vita-e demo``: one continuous session in the MuJoCo scene, narrated.

A question; an action; a question during the action; a switch to a second task
(with retraction); a stop; a final task to completion with ``[END]``. Runs the
shipped checkpoints under the simulated clock (deterministic) unless ``--clock
real``; writes the camera video, the timeline picture, the trace and the record.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from vita_e.fsm import events as ev
from vita_e.fsm.shipped_files import spec_file

DEMO_FILE = spec_file("demo.yaml")


def narrator(stream=None):  # -> callable(rt, seen) -> seen
    """Print what happens as it happens: user input, decisions, speech, robot commands."""
    state = {"inputs": 0, "events": 0}

    def say(t: float, who: str, what: str) -> None:
        print(f"[{t:6.2f}s] {who:<18} {what}", file=stream or sys.stdout, flush=True)

    def narrate(rt, seen: int) -> int:
        rec = rt.record
        while state["inputs"] < len(rec.inputs):
            i = rec.inputs[state["inputs"]]
            if i.kind == "stop_heard":  # the model-free stop path, not something the user said
                say(i.t, "stop detector", f"stop heard: {i.text}")
            else:
                say(i.t, "user", f'"{i.text}"' if i.kind == "utterance" else i.kind.upper())
            state["inputs"] += 1
        for c in rec.commands[seen:]:
            x = c.item
            if isinstance(x, ev.Decided) and x.model is not None:
                say(c.t, f"Model {x.model}", f"decision: {x.outcome}")
            elif isinstance(x, ev.Speak):
                say(c.t, f"Model {x.model} ({x.role})", f'speaks: "{x.text}"')
            elif isinstance(x, ev.StopSpeech):
                seg = next((s for s in rec.speech if s.stream == x.stream), None)
                said = f' after "{seg.spoken}"' if seg is not None else ""
                say(c.t, "speech", f"cut{said}")
            elif isinstance(x, ev.StartActionLoop):
                say(c.t, f"Model {x.model}", f"acts: {x.instruction}")
            elif isinstance(x, ev.Retract):
                say(c.t, "robot", "retracting along the action stack")
            elif isinstance(x, ev.Halt):
                say(c.t, "robot", f"STOP (category {x.category}, {x.reason})")
            elif isinstance(x, ev.FaultRecorded):
                say(c.t, "fault", x.reason)
        for e in rec.events[state["events"]:]:
            if isinstance(e.item, ev.RetractionDone):
                say(e.t, "robot", "retraction done")
        state["events"] = len(rec.events)
        return len(rec.commands)

    return narrate


def cmd_demo(args: argparse.Namespace) -> int:
    from vita_e.scenario.cli import deadline_spec, runtime_config
    from vita_e.scenario.runner import ScenarioSession
    from vita_e.scenario.schema import load_scenario

    config = runtime_config(args)
    scn = load_scenario(args.scenario)
    out = Path(args.out)
    print(f"VITA-E demo: {scn.description.strip()}")
    print("loading two model instances (controller + action expert each) and the MuJoCo scene ...",
          flush=True)
    session = ScenarioSession(config=config, spec=deadline_spec(args, args.clock))
    try:
        r = session.run(scn, args.seed, out, video=not args.no_video, audio=args.audio,
                        narrate=narrator())
    finally:
        session.close()
    print()
    for line in r.failures:
        print(f"expectation not met: {line}")
    print(f"demo {'passed every expectation' if r.success else 'FAILED some expectations'} "
          f"({r.seconds:.1f} s of {'simulated' if args.clock == 'sim' else 'real'} time)")
    for k, v in sorted(r.metrics.items()):
        print(f"  {k:22} {v * 1000:8.0f} ms" if k.endswith("_s") else f"  {k:22} {v:8.2f}")
    print("files:")
    for k, v in r.files.items():
        print(f"  {k:9} {v}")
    return 0 if r.success else 1


def register_demo(sub: argparse._SubParsersAction) -> None:
    from vita_e.scenario.cli import add_deadline_options, add_stop_options, add_workers_option

    p = sub.add_parser("demo", help="one narrated session: question, action, switch, stop, [END]")
    p.add_argument("--out", default="runs/demo", help="where the video, picture and trace go")
    p.add_argument("--clock", choices=("sim", "real"), default="sim",
                   help="simulated clock (deterministic) or the wall clock at 20 Hz")
    add_workers_option(p)
    add_deadline_options(p)
    add_stop_options(p)
    # the shipped session: scene seed 0 + 3 with the experts' noise seeded 3 (another seed
    # is another table layout; the learned expert does not finish every one of them: with
    # the shipped models, and the final task retracting first, seeds 0, 3, 4 and 5 complete
    # every step, 1 and 2 knock the can over in the final pick-up - docs/runtime.md)
    p.add_argument("--seed", type=int, default=3, help="scene seed (default: 3)")
    p.add_argument("--scenario", default=str(DEMO_FILE), help=argparse.SUPPRESS)
    p.add_argument("--no-video", action="store_true", help="do not write camera.mp4 (faster)")
    p.add_argument("--audio", action="store_true", help="also render speech.wav (espeak-ng)")
    p.set_defaults(func=cmd_demo)


__all__ = ["register_demo", "narrator"]
