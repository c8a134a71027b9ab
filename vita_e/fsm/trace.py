"""JSON-lines traces of a run, and checking them against the spec.

One line per step: ``{"step": n, "event": {...}, "commands": [{...}, ...], "view": {...}}``
(``view`` optional: the roles, model states, robot motion and latches after the step).
An optional first line ``{"spec_version": ...}`` names the spec. Checking a
trace does two things: the monitors judge the recorded events and commands
(so a trace from any implementation can be checked), and the core built from
the spec replays the events; a command the spec does not produce is a
conformance failure.
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import IO, Any, cast

from vita_e.errors import InputError
from vita_e.fsm import events as ev
from vita_e.fsm.core import Core
from vita_e.fsm.monitors import Monitor, Violation
from vita_e.fsm.spec import DEADLINES, Spec


@dataclass(frozen=True, slots=True)
class TraceStep:
    step: int
    event: ev.Event
    commands: tuple[ev.Command, ...]
    view: ev.View | None = None


class TraceWriter:
    """Append steps to a JSON-lines file (or any text stream)."""

    def __init__(self, stream: IO[str], spec: Spec | None = None) -> None:
        self._stream = stream
        self._step = 0
        if spec is not None:  # the deadlines it was deployed with: the monitors' bounds follow them
            stream.write(json.dumps({"spec_version": spec.spec_version, "spec": spec.name,
                                     "deadlines": deadlines_of(spec)}) + "\n")

    def write(self, event: ev.Event, commands: Iterable[ev.Command], view: ev.View | None = None) -> None:
        self._step += 1
        record: dict[str, Any] = {"step": self._step, "event": event.to_dict(),
                                  "commands": [c.to_dict() for c in commands]}
        if view is not None:
            record["view"] = view
        self._stream.write(json.dumps(record) + "\n")


def deadlines_of(spec: Spec) -> dict[str, int]:
    return {key: getattr(spec.timing, key) for key in DEADLINES}


def trace_deadlines(path: str | Path) -> dict[str, int] | None:
    """The deadlines a trace's header says its run was deployed with (None: no header, or
    one written before deadlines were a deployment's to set)."""
    try:
        with Path(path).open(encoding="utf-8") as handle:
            first = handle.readline()
        header = json.loads(first)
    except (OSError, ValueError):
        return None  # read_trace names what is wrong with the file
    found = header.get("deadlines") if isinstance(header, dict) and "event" not in header else None
    if not isinstance(found, dict) or set(found) != set(DEADLINES) \
            or not all(type(v) is int for v in found.values()):
        return None if found is None else {"invalid": 0}
    return found


def read_trace(path: str | Path) -> Iterator[TraceStep]:
    p = Path(path)
    try:
        handle = p.open(encoding="utf-8")
    except OSError as exc:
        raise InputError(f"{p}: cannot open trace ({exc.strerror or type(exc).__name__})") from None
    with handle:
        for lineno, line in enumerate(handle, 1):
            line = line.strip()
            if not line:
                continue
            try:
                record = json.loads(line)
            except json.JSONDecodeError as exc:
                raise InputError(f"{p}:{lineno}: not JSON ({exc.msg})") from None
            if not isinstance(record, dict):
                raise InputError(f"{p}:{lineno}: expected an object, got {type(record).__name__}")
            if "spec_version" in record and "event" not in record:
                continue
            try:
                event = ev.event_from_dict(record.get("event"))
                commands = tuple(ev.command_from_dict(c) for c in record.get("commands", []))
            except ValueError as exc:
                raise InputError(f"{p}:{lineno}: {exc}") from None
            view = record.get("view")
            if view is not None and not (isinstance(view, dict) and {"roles", "states", "modes", "robot"} <= set(view)):
                raise InputError(f"{p}:{lineno}: view must have roles, states, modes and robot")
            # (the monitors read no other key: a recorded view may leave the rest out)
            yield TraceStep(int(record.get("step", lineno)), event, commands, cast("ev.View | None", view))


@dataclass
class TraceReport:
    steps: int
    violations: list[Violation]
    conformance: list[str]

    @property
    def ok(self) -> bool:
        return not self.violations and not self.conformance

    def to_json(self) -> dict[str, Any]:
        first = self.violations[0] if self.violations else None
        return {
            "steps": self.steps,
            "ok": self.ok,
            "first_violation": None if first is None else {
                "invariant": first.invariant, "statement": first.statement, "step": first.step,
                "detail": first.detail},
            "violations": [v.invariant for v in self.violations],
            "conformance": self.conformance[:20],
        }


def check_trace(spec: Spec, steps: Iterable[TraceStep], conformance: bool = True) -> TraceReport:
    monitor = Monitor(spec)
    core = Core(spec) if conformance else None
    violations: list[Violation] = []
    mismatches: list[str] = []
    n = 0
    for item in steps:
        n += 1
        view = item.view
        if core is not None:
            expected = core.handle(item.event)
            view = view or core.view()
            if list(expected) != list(item.commands) and len(mismatches) < 50:
                mismatches.append(f"step {item.step}: the spec gives {[c.to_dict() for c in expected]} "
                                  f"but the trace has {[c.to_dict() for c in item.commands]}")
        if view is None:
            raise InputError(f"step {item.step}: no view recorded; check with conformance replay")
        violations.extend(monitor.step(item.event, item.commands, view))
    return TraceReport(n, violations, mismatches)
