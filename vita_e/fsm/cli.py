"""``vita-e verify``, ``vita-e diagram`` and ``vita-e trace check``."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from vita_e.errors import InputError


def register(sub: Any) -> None:
    p = sub.add_parser("verify", help="explore every reachable state of the spec and check its invariants")
    p.add_argument("spec", nargs="?", default=None, help="spec file (default: the shipped spec/vita_e.yaml)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--mutants", action="store_true",
                   help="generate spec mutants and report which invariant kills each")
    p.add_argument("--only", default=None, help="with --mutants: only mutants whose id contains this")
    p.add_argument("--events-per-tick", type=int, default=None,
                   help="environment bound: events between two ticks (default: each world's own)")
    p.add_argument("--world", action="append", default=None, metavar="NAME",
                   help="explore this world (repeatable; default: base). One of: " + ", ".join(_world_names()))
    p.add_argument("--deployments", action="store_true",
                   help="explore the worlds once for every combination of deadlines in the spec's "
                        "deployment range (what a deployment may set; minutes)")
    p.add_argument("--deep", action="store_true",
                   help="explore every focused world and three arrivals a tick (what CI runs; minutes)")
    p.add_argument("--max-states", type=int, default=2_000_000, metavar="N",
                   help="give up a world past N states (default 2,000,000); a world not explored whole "
                        "is no proof: the command then exits 1")
    p.set_defaults(func=_verify)

    p = sub.add_parser("diagram", help="write Mermaid and Graphviz DOT diagrams of the machines")
    p.add_argument("spec", nargs="?", default=None, help="spec file (default: the shipped spec)")
    p.add_argument("--format", choices=("mermaid", "dot", "both"), default="both",
                   help="which diagram language to write")
    p.add_argument("--out", default=None, help="directory to write vita_e.mmd / vita_e.dot (default: stdout)")
    p.set_defaults(func=_diagram)

    p = sub.add_parser("trace", help="work with JSON-lines traces")
    tsub = p.add_subparsers(dest="trace_command", required=True, parser_class=type(p))
    c = tsub.add_parser("check", help="replay a trace against the spec; name the first violated invariant")
    c.add_argument("file", help="the JSON-lines trace to check")
    c.add_argument("--spec", default=None, help="spec file to judge it by (default: the shipped spec)")
    c.add_argument("--json", action="store_true", help="print one JSON object")
    c.add_argument("--no-conformance", action="store_true",
                   help="only run the monitors (the trace must record views)")
    c.set_defaults(func=_trace_check)


def _world_names() -> list[str]:
    from vita_e.fsm.environment import WORLDS

    return [name for name in WORLDS if name != "product"]


def _bounds(args: argparse.Namespace) -> Any:
    from vita_e.fsm.environment import EnvBounds

    if _events_per_tick(args) is None:
        return None  # the checker's defaults, derived from the spec
    return EnvBounds(events_per_tick=args.events_per_tick)


def _events_per_tick(args: argparse.Namespace) -> int | None:
    if args.events_per_tick is not None and args.events_per_tick < 1:
        raise InputError(f"--events-per-tick: must be >= 1, got {args.events_per_tick}")
    value: int | None = args.events_per_tick
    return value


def _worlds(args: argparse.Namespace) -> dict[str, Any]:
    """The worlds to explore: --world names, --deep's, or the default; --events-per-tick applies to each."""
    import dataclasses

    from vita_e.fsm.environment import DEEP_WORLDS, DEFAULT_WORLDS, WORLDS

    _events_per_tick(args)
    names = args.world or (DEEP_WORLDS if args.deep else DEFAULT_WORLDS)
    for name in names:
        if name not in _world_names():
            raise InputError(f"--world: unknown world {name!r} (one of: {', '.join(_world_names())})")
    if args.events_per_tick is None:
        return {name: WORLDS[name] for name in names}
    return {f"{name}, {args.events_per_tick} a tick": dataclasses.replace(WORLDS[name], events_per_tick=args.events_per_tick)
            for name in names}


def _verify(args: argparse.Namespace) -> int:
    from vita_e.fsm.checker import check_worlds
    from vita_e.fsm.spec import load_spec_data, spec_from_data

    if args.mutants:
        return _verify_mutants(args)
    if args.max_states < 1:
        raise InputError(f"--max-states: must be >= 1, got {args.max_states}")
    data, source = load_spec_data(args.spec)
    spec = spec_from_data(data, source)
    if args.deployments:
        return _verify_deployments(args, spec, source)
    result = check_worlds(spec, _worlds(args), max_states=args.max_states)
    if args.json:
        print(json.dumps(result.to_json()))
    else:
        print(f"spec {source} (version {spec.spec_version})")
        for name, w in result.worlds.items():
            print(f"world {name}: {w['states']} states, {w['transitions']} transitions, {w['seconds']:.2f} s"
                  + ("" if w["complete"] else " (INCOMPLETE)"))
        print(f"explored {result.states} states and {result.transitions} transitions in {result.seconds:.2f} s "
              f"in {len(result.worlds)} world(s) (`vita-e verify --deep` explores more; docs/verification.md)")
        for inv in spec.invariants:
            status = result.invariants[inv.id]
            mark = "ok  " if status == "holds" else "FAIL"
            bound = f" (within {inv.within_ticks} ticks)" if inv.within_ticks else ""
            print(f"  {mark} {inv.id}: {inv.statement}{bound}")
            if status != "holds":
                print(f"       {result.violated_detail.get(inv.id, '')}")
        if result.counterexample:
            print("shortest counterexample (events):")
            for i, e in enumerate(result.counterexample, 1):
                print(f"  {i:3d}. {json.dumps(e)}")
        if not result.complete:
            unfinished = ", ".join(n for n, w in result.worlds.items() if not w["complete"])
            print(f"INCOMPLETE: {unfinished} not explored whole (past --max-states {args.max_states}): "
                  "no proof; a state that grows without bound (a leak) looks like this")
    return 0 if result.ok and result.complete else 1


def _verify_deployments(args: argparse.Namespace, spec: Any, source: str) -> int:
    """Every deadline combination the spec lets a deployment set, each explored whole."""
    from vita_e.fsm.checker import check_worlds

    worlds = _worlds(args)
    rows: list[dict[str, Any]] = []
    if not args.json:
        print(f"spec {source}: {len(spec.deployment.combinations())} deadline combinations, "
              f"world(s) {', '.join(worlds)}", flush=True)
    for decision, chunk in spec.deployment.combinations():
        result = check_worlds(spec.with_deadlines(decision, chunk, source), worlds, max_states=args.max_states)
        violated = sorted(k for k, v in result.invariants.items() if v != "holds")
        row = {"decision_deadline_ticks": decision, "chunk_deadline_ticks": chunk, "states": result.states,
               "transitions": result.transitions, "seconds": round(result.seconds, 2),
               "complete": result.complete, "violated": violated}
        rows.append(row)
        if not args.json:
            verdict = ("every invariant holds" if not violated else f"VIOLATED: {', '.join(violated)}") \
                + ("" if result.complete else f" (INCOMPLETE past --max-states {args.max_states}: no proof)")
            print(f"  decision {decision:2d}, chunk {chunk:2d} ticks: {result.states:9d} states, "
                  f"{result.seconds:7.1f} s: {verdict}", flush=True)
    ok = all(r["complete"] and not r["violated"] for r in rows)
    if args.json:
        print(json.dumps({"deployments": rows, "ok": ok}))
    else:
        print(f"{'every' if ok else 'NOT every'} deployment proven: {sum(r['states'] for r in rows)} states "
              f"in {sum(r['seconds'] for r in rows):.0f} s")
    return 0 if ok else 1


def _verify_mutants(args: argparse.Namespace) -> int:
    from vita_e.fsm.mutants import run_mutants
    from vita_e.fsm.spec import load_spec_data, spec_from_data

    data, source = load_spec_data(args.spec)
    spec_from_data(data, source)  # the original must be valid
    results = []
    for r in run_mutants(data, _bounds(args), only=args.only):
        results.append(r)
        if not args.json:
            if r.killed_by:
                print(f"killed     {r.mutant.id}  by {', '.join(r.killed_by)}", flush=True)
            elif r.equivalent:
                print(f"equivalent {r.mutant.id}  ({r.equivalent})", flush=True)
            else:
                print(f"SURVIVED   {r.mutant.id}  ({r.states} states explored)", flush=True)
    survivors = [r for r in results if not r.killed_by and r.equivalent is None]
    equivalent = [r for r in results if not r.killed_by and r.equivalent is not None]
    killed = [r for r in results if r.killed_by]
    if args.json:
        print(json.dumps({
            "mutants": len(results), "killed": len(killed),
            "survivors": [r.mutant.id for r in survivors],
            "equivalent": {r.mutant.id: r.equivalent for r in equivalent},
            "kills": {r.mutant.id: r.killed_by for r in killed},
        }))
    else:
        print(f"{len(results)} mutants: {len(killed)} killed, {len(equivalent)} equivalent (excluded with a reason), "
              f"{len(survivors)} survivors")
    return 0 if not survivors else 1


def _diagram(args: argparse.Namespace) -> int:
    from vita_e.fsm.diagram import dot, mermaid
    from vita_e.fsm.spec import load_spec

    spec = load_spec(args.spec)
    outputs = []
    if args.format in ("mermaid", "both"):
        outputs.append(("vita_e.mmd", mermaid(spec)))
    if args.format in ("dot", "both"):
        outputs.append(("vita_e.dot", dot(spec)))
    if args.out is None:
        for _, text in outputs:
            sys.stdout.write(text)
        return 0
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise InputError(f"--out: {out} exists and is not a directory")
    out.mkdir(parents=True, exist_ok=True)
    for name, text in outputs:
        (out / name).write_text(text, encoding="utf-8")
        print(out / name)
    return 0


def _trace_check(args: argparse.Namespace) -> int:
    from vita_e.fsm.spec import DEADLINES, SpecError, load_spec
    from vita_e.fsm.trace import check_trace, read_trace, trace_deadlines

    spec = load_spec(args.spec)
    deadlines = trace_deadlines(args.file)
    if deadlines is not None:  # judged by the bounds of the deployment that ran it
        if "invalid" in deadlines:
            raise InputError(f"{args.file}:1: header field 'deadlines' must map "
                             f"{' and '.join(DEADLINES)} to whole numbers of ticks")
        try:
            spec = spec.with_deadlines(deadlines["decision_deadline_ticks"], deadlines["chunk_deadline_ticks"],
                                       source=f"{args.file}:1 (header 'deadlines')")
        except SpecError as exc:
            raise InputError(str(exc)) from None
    report = check_trace(spec, read_trace(args.file), conformance=not args.no_conformance)
    if args.json:
        print(json.dumps(report.to_json()))
    elif report.ok:
        print(f"{args.file}: {report.steps} steps, every invariant holds, conforms to the spec")
    else:
        if report.violations:
            v = report.violations[0]
            print(f"{args.file}: step {v.step}: invariant {v.invariant} violated: {v.statement} ({v.detail})")
        for line in report.conformance[:3]:
            print(f"{args.file}: conformance: {line}")
    return 0 if report.ok else 1
