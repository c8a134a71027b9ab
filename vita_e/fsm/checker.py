"""Exhaustive exploration of the abstract system: the real core (built from the spec),
the abstract world of :mod:`vita_e.fsm.environment`, and the spec's monitors.

Breadth-first, so the first violation found for an invariant has a shortest
event sequence. States are canonical: identifiers are renumbered by order (the
core only compares them), and the two models are named so that the Active one
is ``I`` (the per-model machine does not know its name, so this is a symmetry).
Leads-to invariants are checked on the explored graph by backward reachability.
"""

from __future__ import annotations

import dataclasses
import hashlib
import re
import time
from collections import deque
from dataclasses import dataclass, field
from typing import Any

from vita_e.fsm import events as ev
from vita_e.fsm.core import ID_KINDS, Core, Id, UttId
from vita_e.fsm.environment import EnvBounds, World
from vita_e.fsm.monitors import Monitor
from vita_e.fsm.spec import Spec


@dataclass
class CheckResult:
    states: int
    transitions: int
    seconds: float
    invariants: dict[str, str]
    counterexample: list[dict[str, Any]] | None
    violated_detail: dict[str, str] = field(default_factory=dict)
    counterexamples: dict[str, list[dict[str, Any]]] = field(default_factory=dict)
    complete: bool = True
    bounds: dict[str, Any] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        return all(v == "holds" for v in self.invariants.values())

    def to_json(self) -> dict[str, Any]:
        return {"states": self.states, "transitions": self.transitions, "seconds": round(self.seconds, 3),
                "invariants": self.invariants, "counterexample": self.counterexample}


_SWAP = {"I": "II", "II": "I"}
_ID_RE = re.compile(r"([A-Z])#(\d+)")
_KIND_BY_TAG = {k.tag: k for k in ID_KINDS}


def _swap_names(x: Any) -> Any:
    if type(x) is str:
        return _SWAP.get(x, x)
    if type(x) is tuple:
        return tuple(_swap_names(y) for y in x)
    return x


def present_ids(*parts: Any) -> set[tuple[type, int]]:
    """Every (id kind, value) in some snapshots, read off their text."""
    return {(_KIND_BY_TAG[t], int(v)) for t, v in _ID_RE.findall(repr(parts))}


@dataclass(frozen=True, slots=True)
class Canonical:
    """A state's canonical key and how the concrete state's ids map onto it."""

    key: bytes
    table: dict[tuple[str, int], int]  # (kind tag, concrete value) -> canonical value
    swapped: bool
    max_id: int  # largest canonical id
    max_raw: int  # largest id in the concrete state


class Explorer:
    """One core, one monitor and one world, restored and stepped for every transition."""

    def __init__(self, spec: Spec, bounds: EnvBounds | None = None) -> None:
        self.spec = spec
        self.bounds = bounds or EnvBounds()
        self.core = Core(spec)
        self.monitor = Monitor(spec)

    def initial(self) -> tuple[Any, ...]:
        return (self.core.snapshot(), World().snapshot(), self.monitor.snapshot())

    def canonical(self, state: tuple[Any, ...]) -> Canonical:
        """Key equal for states equal up to renumbering ids (per kind) and naming the models."""
        core_snap, world_snap, mon_snap = state
        slots = core_snap[0]
        swapped = slots[0][1] != "active" and slots[1][1] == "active"
        if swapped:  # name the Active model I
            core_snap = _swap_names(core_snap)
            core_snap = ((core_snap[0][1], core_snap[0][0]), *core_snap[1:])
            world_snap = _swap_names(world_snap)
            world_snap = (tuple(sorted(world_snap[0])), tuple(sorted(world_snap[1])), *world_snap[2:])
            mon_snap = Monitor.swapped(mon_snap, _swap_names)
        text = repr((core_snap, world_snap, mon_snap))
        found = _ID_RE.findall(text)
        values: dict[str, set[int]] = {}
        for tag, value in found:
            values.setdefault(tag, set()).add(int(value))
        table = {(tag, v): i for tag, vs in values.items() for i, v in enumerate(sorted(vs), 1)}
        canon = _ID_RE.sub(lambda m: f"{m.group(1)}#{table[(m.group(1), int(m.group(2)))]}", text)
        max_id = max(table.values(), default=0)
        max_raw = max((v for _, v in table), default=0)
        return Canonical(hashlib.blake2b(canon.encode(), digest_size=16).digest(), table, swapped, max_id,
                         max_raw)

    def successors(self, state: tuple[Any, ...], max_id: int
                   ) -> list[tuple[Any, tuple[Any, ...] | None, list[Any]]]:
        """[(event, next concrete state or None if it violates, violations)]."""
        core_snap, world_snap, mon_snap = state
        world = World.from_snapshot(world_snap)
        next_id = max_id + 1
        self.core.restore(core_snap, next_id)
        view = self.core.view()
        out = []
        for event in list(world.enabled(view, next_id, self.bounds)):
            if isinstance(event, ev.Utterance):
                event = ev.Utterance(UttId(next_id), event.text)
            self.core.restore(core_snap, next_id + 1)
            self.monitor.restore(mon_snap)
            commands = self.core.handle(event)
            violations = self.monitor.step(event, commands, self.core.view())
            if violations:
                out.append((event, None, violations))
                continue
            new_world = world.after(event, commands, self.bounds)
            core_snap2, world_snap2 = self.core.snapshot(), new_world.snapshot()
            # dead ids the monitor remembers matter only while something else can still refer to them
            self.monitor.forget_ids_except(present_ids(core_snap2, world_snap2))
            out.append((event, (core_snap2, world_snap2, self.monitor.snapshot()), []))
        return out

    def view_of(self, state: tuple[Any, ...]) -> dict[str, Any]:
        self.core.restore(state[0], 1 << 30)
        return self.core.view()


def _canonical_event(event: Any, canon: Canonical) -> Any:
    def conv(value: Any, name: str) -> Any:
        if isinstance(value, Id):
            return type(value)(canon.table.get((value.tag, int(value)), canon.max_id + 1))
        if canon.swapped and name == "model" and isinstance(value, str):
            return _SWAP.get(value, value)
        return value

    return type(event)(**{f.name: conv(getattr(event, f.name), f.name) for f in dataclasses.fields(event)})


def check(spec: Spec, bounds: EnvBounds | None = None, max_states: int = 2_000_000,
          time_limit: float | None = None, stop_at_first: bool = False) -> CheckResult:
    """Explore every reachable state; judge every transition; then leads-to."""
    start = time.perf_counter()
    explorer = Explorer(spec, bounds)
    init = explorer.initial()
    init_c = explorer.canonical(init)
    # key -> (parent key, canonical event); the event is expressed in the parent's canonical ids
    parent: dict[bytes, tuple[bytes, Any] | None] = {init_c.key: None}
    edges: dict[bytes, list[bytes]] = {}
    targets: dict[str, set[bytes]] = {}
    leads = [inv for inv in spec.invariants if inv.kind == "leads_to"]
    queue: deque[tuple[tuple[Any, ...], Canonical]] = deque([(init, init_c)])
    transitions = 0
    first: dict[str, tuple[list[Any], str]] = {}
    complete = True
    while queue:
        if len(parent) > max_states or (time_limit and time.perf_counter() - start > time_limit):
            complete = False
            break
        state, canon = queue.popleft()
        for inv in leads:
            for atom in (inv.target, inv.source):
                if atom not in (None, "any") and _is_target(explorer, state, atom, spec):
                    targets.setdefault(atom, set()).add(canon.key)
        succ: list[bytes] = []
        for event, nxt, violations in explorer.successors(state, canon.max_raw):
            transitions += 1
            if nxt is None:
                for v in violations:
                    if v.invariant not in first:
                        first[v.invariant] = (_path(parent, canon.key) + [_canonical_event(event, canon)],
                                              v.detail)
                if stop_at_first:
                    queue.clear()
                    complete = False
                    break
                continue
            nc = explorer.canonical(nxt)
            succ.append(nc.key)
            if nc.key not in parent:
                parent[nc.key] = (canon.key, _canonical_event(event, canon))
                queue.append((nxt, nc))
        edges[canon.key] = succ

    # leads-to: every explored state must reach a target state
    for inv in leads:
        if not complete:
            break
        reverse: dict[bytes, list[bytes]] = {}
        for k, succ in edges.items():
            for n in succ:
                reverse.setdefault(n, []).append(k)
        good = set(targets.get(inv.target, set()))  # type: ignore[arg-type]
        frontier = deque(good)
        while frontier:
            k = frontier.popleft()
            for p in reverse.get(k, ()):
                if p not in good:
                    good.add(p)
                    frontier.append(p)
        sources = parent.keys() if inv.source in (None, "any") else targets.get(inv.source, set())
        bad = [k for k in parent if k in sources and k not in good]  # parent keeps BFS order
        if bad:
            first[inv.id] = (_path(parent, bad[0]), f"state cannot return to {inv.target}")

    invariants = {inv.id: ("violated" if inv.id in first else "holds") for inv in spec.invariants}
    counterexample = None
    per_invariant = {k: [e.to_dict() for e in replay_concrete(spec, explorer.bounds, v[0])]
                     for k, v in first.items()}
    if first:
        shortest = min(first, key=lambda k: len(first[k][0]))
        counterexample = per_invariant[shortest]
    b = explorer.bounds
    return CheckResult(len(parent), transitions, time.perf_counter() - start, invariants, counterexample,
                       {k: v[1] for k, v in first.items()}, per_invariant, complete,
                       {"late_outputs": b.late_outputs, "events_per_tick": b.events_per_tick,
                        "faults": b.faults, "output_choices": len(b.outputs)})


def replay_concrete(spec: Spec, bounds: EnvBounds, path: list[Any]) -> list[Any]:
    """Turn a path of canonical events (ids renumbered per state) into one real event list."""
    explorer = Explorer(spec, bounds)
    core, monitor, world = explorer.core, explorer.monitor, World()
    out: list[Any] = []
    for canonical_event in path:
        canon = explorer.canonical((core.snapshot(), world.snapshot(), monitor.snapshot()))
        back = {(tag, c): v for (tag, v), c in canon.table.items()}
        fresh = max(core._ids, canon.max_raw) + 1

        def unmap(value: Any, name: str, canon: Canonical = canon, back: dict = back,
                  fresh: int = fresh) -> Any:
            if isinstance(value, Id):
                return type(value)(back.get((value.tag, int(value)), fresh))
            if canon.swapped and name == "model" and isinstance(value, str):
                return _SWAP.get(value, value)
            return value

        event = type(canonical_event)(**{f.name: unmap(getattr(canonical_event, f.name), f.name)
                                         for f in dataclasses.fields(canonical_event)})
        commands = core.handle(event)
        monitor.step(event, commands, core.view())
        world = world.after(event, commands, bounds)
        monitor.forget_ids_except(present_ids(core.snapshot(), world.snapshot()))
        out.append(event)
    return out


def _is_target(explorer: Explorer, state: tuple[Any, ...], atom: str | None, spec: Spec) -> bool:
    view = explorer.view_of(state)
    if atom in spec.model_states:
        return atom in view["states"].values()
    return explorer.monitor.judge_state(view, atom)  # type: ignore[arg-type]


def _path(parent: dict[bytes, Any], key: bytes) -> list[Any]:
    out: list[Any] = []
    while parent[key] is not None:
        key, event = parent[key]
        out.append(event)
    out.reverse()
    return out
