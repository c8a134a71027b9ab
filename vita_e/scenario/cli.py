"""``vita-e scenario run ...`` and ``vita-e demo``. Registered by :mod:`vita_e.cli`."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from vita_e.errors import InputError, positive
from vita_e.fsm.shipped_files import spec_file


def runtime_config(args: argparse.Namespace):  # -> RuntimeConfig
    """The runtime's configuration from the flags. ``--workers`` left out: a process per
    model on the real clock (measured the better, docs/runtime.md), none on the simulated
    one (its calls run in the loop's thread)."""
    from vita_e.runtime import RuntimeConfig

    workers = args.workers or ("process" if args.clock == "real" else "thread")
    stops = stop_options(args)
    try:  # the flags' combinations are checked once, by the config itself
        return RuntimeConfig(clock=args.clock, mode=getattr(args, "mode", "dual"),
                             workers=workers, **stops)
    except ValueError as exc:
        raise InputError(f"--workers {args.workers} --clock {args.clock}: {exc}") from None


def add_stop_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--stop-phrases", action="append", metavar="FILE", default=None,
                   help="add a stop vocabulary file to the shipped spec/stop_phrases.yaml (repeatable)")
    p.add_argument("--stop-detector", choices=("words+meaning", "words", "off"), default="words+meaning",
                   help="the model-free stop path on every utterance: words and an embedding (default), "
                        "words only, or off (stops are the controllers' [HALT] alone)")


def stop_options(args: argparse.Namespace) -> dict:
    """The stop detector's RuntimeConfig fields; a vocabulary file is read (and so checked) now."""
    from vita_e.hearing.stop_phrases import load_vocabulary

    files = tuple(getattr(args, "stop_phrases", None) or ())
    load_vocabulary(files)
    return {"stop_phrases": files, "stop_detector": getattr(args, "stop_detector", "words+meaning")}


def add_deadline_options(p: argparse.ArgumentParser) -> None:
    for what, owed in (("decision", "a turn's decision"), ("chunk", "a requested chunk")):
        p.add_argument(f"--{what}-deadline-ticks", type=int, default=None, metavar="N",
                       help=f"ticks (of the control period) the core waits for {owed} before it "
                            f"declares the model hung: any value in the spec's deployment range "
                            f"(deployment.{what}_deadline_ticks; `vita-e verify --deployments` "
                            "proves each). Default: the spec's own on the simulated clock, the "
                            "range's widest on the real one (a loaded machine is slow, not hung: "
                            "past the slow bound it is only warned about)")


def deadline_spec(args: argparse.Namespace, clock: str, spec=None):  # -> Spec
    """The spec with the deadlines of the flags (docs/runtime.md, "Deadlines that fit the machine")."""
    from vita_e.runtime.deployment import deployed_spec

    return deployed_spec(clock, getattr(args, "decision_deadline_ticks", None),  # type: ignore[arg-type]
                         getattr(args, "chunk_deadline_ticks", None), spec)


def add_workers_option(p: argparse.ArgumentParser) -> None:
    p.add_argument("--workers", choices=("thread", "process"), default=None,
                   help="--clock real: each model instance in a process of its own "
                        "(default), or on a thread of this process (docs/runtime.md)")


SHIPPED = "shipped"  # the files argument that names every scenario the package ships


def scenario_files(names: list[str]) -> list[Path]:
    """Files and folders as given; ``shipped``, or the name of a scenario the package ships
    (``concurrency``) where no such file is here, is the shipped one: an installed wheel
    runs them from any directory."""
    shipped = spec_file("scenarios")
    files: list[Path] = []
    for name in names:
        p = Path(name)
        if name == SHIPPED and not p.exists():
            p = shipped
        elif not p.exists() and (shipped / f"{p.stem}.yaml").is_file() and p.parent == Path():
            p = shipped / f"{p.stem}.yaml"
        files.extend(sorted(p.glob("*.yaml")) if p.is_dir() else [p])
    return files


def cmd_scenario_run(args: argparse.Namespace) -> int:
    from vita_e.scenario.runner import ScenarioSession, load_models
    from vita_e.scenario.schema import load_scenario
    from vita_e.scenario.table import render_table, summarise

    trials = positive(args.trials, "--trials", 1000)
    config = runtime_config(args)
    files = scenario_files(args.files)
    scenarios = [load_scenario(f) for f in files]
    if not scenarios:
        raise InputError(f"{' '.join(args.files)}: no scenario files")
    if args.audio:
        from vita_e.runtime.speech import espeak_available

        if not espeak_available():
            raise InputError("--audio: espeak-ng is not installed (Debian: apt-get install espeak-ng)")
    out = Path(args.out)
    spec = deadline_spec(args, args.clock)
    session = ScenarioSession(load_models(args.controller, args.expert), config=config, spec=spec)
    results = []
    try:
        for scn in scenarios:
            for k in range(trials):
                seed = args.seed + k
                r = session.run(scn, seed, out / scn.name / f"seed{seed}", video=args.video,
                                audio=args.audio, picture=not args.no_picture)
                results.append(r)
                if not args.json:
                    mark = "ok  " if r.success else "FAIL"
                    extra = "" if r.success else f"  ({r.failures[0]})"
                    print(f"{mark} {scn.name} seed {seed}{extra}", file=sys.stderr, flush=True)
    finally:
        session.close()
    summary = summarise(results)
    summary["clock"], summary["mode"], summary["out"] = args.clock, args.mode, str(out)
    if args.json:
        print(json.dumps(summary))
    else:
        print(render_table(summary))
        print(f"\ntraces, records and timeline pictures: {out}/<scenario>/seed<S>/")
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    from vita_e.runtime.runtime import MODES

    p = sub.add_parser("scenario", help="run spec-driven interaction scenarios")
    ssub = p.add_subparsers(dest="scenario_command", required=True, parser_class=type(p))
    q = ssub.add_parser("run", help="run scenario files with the real models and MuJoCo")
    q.add_argument("files", nargs="+",
                   help=f"scenario YAML files or folders of them; '{SHIPPED}' runs every scenario "
                        "the package ships, and a shipped scenario's name (e.g. 'concurrency') "
                        "runs that one")
    q.add_argument("--trials", type=int, default=1, help="trials of each file, seeds 0..N-1")
    q.add_argument("--seed", type=int, default=0, help="first trial seed")
    q.add_argument("--clock", choices=("sim", "real"), default="sim",
                   help="simulated clock (deterministic, faster than real time) or the wall clock at 20 Hz")
    add_workers_option(q)
    add_deadline_options(q)
    add_stop_options(q)
    q.add_argument("--mode", choices=MODES, default="dual",
                   help="dual (ours) or a baseline: sequential, chunk_halt")
    q.add_argument("--out", default="runs/scenarios", help="folder for records, traces and pictures")
    q.add_argument("--video", action="store_true", help="write camera.mp4 per trial")
    q.add_argument("--audio", action="store_true", help="render speech.wav with espeak-ng")
    q.add_argument("--no-picture", action="store_true", help="skip the timeline PNG")
    q.add_argument("--controller", default=None, help="controller checkpoint (default: shipped)")
    q.add_argument("--expert", default=None, help="action expert checkpoint (default: shipped)")
    q.add_argument("--json", action="store_true", help="print one JSON object instead of the table")
    q.set_defaults(func=cmd_scenario_run)

    from vita_e.scenario.demo import register_demo

    register_demo(sub)


__all__ = ["register"]
