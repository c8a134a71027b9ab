"""Exhaustive exploration of the abstract system: the real core (built from the spec),
the abstract world of :mod:`vita_e.fsm.environment`, and the spec's monitors.

Breadth-first, so the first violation found for an invariant has a shortest
event sequence. States are canonical: identifiers are renumbered by order (the
core only compares them), and the two models are named so that the Active one
is ``I`` (the per-model machine does not know its name, so this is a symmetry).
Task instructions are renamed in the order they first appear: the core and the
monitors only pass them on and compare them, and the world asks for them alike.
Leads-to invariants are checked on the explored graph by backward reachability.
"""

from __future__ import annotations

import dataclasses
import functools
import gc
import hashlib
import multiprocessing
import os
import re
import time
from array import array
from collections import deque
from dataclasses import dataclass, field
from typing import Any

from vita_e.fsm import events as ev
from vita_e.fsm.core import Core, Id, UttId
from vita_e.fsm.environment import (
    EnvBounds,
    Independence,
    World,
    instruction_of,
    representative_outputs,
)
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
    worlds: dict[str, dict[str, Any]] = field(default_factory=dict)  # per world explored: its numbers

    @property
    def ok(self) -> bool:
        return all(v == "holds" for v in self.invariants.values())

    def to_json(self) -> dict[str, Any]:
        return {"states": self.states, "transitions": self.transitions, "seconds": round(self.seconds, 3),
                "invariants": self.invariants, "counterexample": self.counterexample, "worlds": self.worlds}


def check_worlds(spec: Spec, worlds: dict[str, EnvBounds], **kwargs: Any) -> CheckResult:
    """:func:`check` in each world; an invariant holds if it holds in every one. The
    counterexample shown is the shortest of any world; ``worlds`` has each world's numbers."""
    results = {name: check(spec, bounds, **kwargs) for name, bounds in worlds.items()}
    invariants = {inv.id: ("violated" if any(r.invariants[inv.id] != "holds" for r in results.values())
                           else "holds") for inv in spec.invariants}
    detail: dict[str, str] = {}
    counterexamples: dict[str, list[dict[str, Any]]] = {}
    for name, r in results.items():
        for k, v in r.violated_detail.items():
            detail.setdefault(k, f"[{name}] {v}")
        for k, v in r.counterexamples.items():
            if k not in counterexamples or len(v) < len(counterexamples[k]):
                counterexamples[k] = v
    shortest = min(counterexamples.values(), key=len) if counterexamples else None
    return CheckResult(sum(r.states for r in results.values()), sum(r.transitions for r in results.values()),
                       sum(r.seconds for r in results.values()), invariants, shortest, detail, counterexamples,
                       all(r.complete for r in results.values()),
                       worlds={name: {"states": r.states, "transitions": r.transitions,
                                      "seconds": round(r.seconds, 3), "complete": r.complete,
                                      "violated": sorted(k for k, v in r.invariants.items() if v != "holds"),
                                      "bounds": r.bounds} for name, r in results.items()})


_SWAP = {"I": "II", "II": "I"}
_ID_RE = re.compile(r"([A-Z])#(\d+)")


def present_ids(*parts: Any) -> set[tuple[str, int]]:
    """Every (id kind tag, value) in some snapshots, read off their text."""
    return {(t, int(v)) for t, v in _ID_RE.findall(repr(parts))}


@dataclass(frozen=True, slots=True)
class Canonical:
    """A state's canonical key and how the concrete state's ids map onto it."""

    key: bytes
    table: dict[tuple[str, int], int]  # (kind tag, concrete value) -> canonical value
    swapped: bool
    max_id: int  # largest canonical id
    max_raw: int  # largest id in the concrete state
    tasks: dict[str, str] | None = None  # concrete task -> canonical task, where they differ


class Explorer:
    """One core, one monitor and one world, restored and stepped for every transition."""

    def __init__(self, spec: Spec, bounds: EnvBounds | None = None) -> None:
        self.spec = spec
        bounds = bounds or EnvBounds()
        if bounds.result_lifetime is None:
            bounds = dataclasses.replace(bounds, result_lifetime=spec.timing.chunk_deadline_ticks)
        if bounds.outputs is None:
            bounds = dataclasses.replace(bounds, outputs=representative_outputs(spec))
        self.bounds = bounds
        self.independence = Independence(spec) if bounds.reduce_order else None
        self.tasks = tuple(dict.fromkeys(t for t in map(instruction_of, bounds.outputs or ()) if t))
        self._task_re = re.compile("|".join(map(re.escape, self.tasks))) if len(self.tasks) > 1 else None
        self.core = Core(spec)
        self.monitor = Monitor(spec)

    def initial(self) -> tuple[Any, ...]:
        return (self.core.snapshot(), World().snapshot(), self.monitor.snapshot())

    def canonical(self, state: tuple[Any, ...], text: str | None = None) -> Canonical:
        """Key equal for states equal up to renumbering ids (per kind) and naming the models.

        Works on the state's text: ids print as ``T#3``; no order in a snapshot depends
        on a model's name, so exchanging 'I' and 'II' in the text mirrors the state.
        """
        text = text if text is not None else repr(state)
        swapped = state[0].slots[0].name == "II"  # the Active model is named I in the key
        parts = _ID_RE.split(text)  # literal, tag, value, literal, tag, value, ..., literal
        tags, values = parts[1::3], parts[2::3]
        by_tag: dict[str, set[int]] = {}
        for tag, value in zip(tags, values, strict=True):
            by_tag.setdefault(tag, set()).add(int(value))
        table = {(tag, v): i for tag, vs in by_tag.items() for i, v in enumerate(sorted(vs), 1)}
        ranks = array("H", [table[(t, int(v))] for t, v in zip(tags, values, strict=True)])
        literal = "#".join(parts[0::3])
        if swapped:
            literal = literal.replace("'II'", "\x01").replace("'I'", "'II'").replace("\x01", "'I'")
        tasks = None
        if self._task_re is not None:
            order = list(dict.fromkeys(m.group(0) for m in self._task_re.finditer(literal)))
            if order != list(self.tasks[:len(order)]):
                tasks = dict(zip(order, self.tasks, strict=False))
                literal = self._task_re.sub(lambda m: tasks.get(m.group(0), m.group(0)), literal)
        digest = hashlib.blake2b(literal.encode(), digest_size=16)
        digest.update("".join(tags).encode())
        digest.update(ranks.tobytes())
        max_id = max(table.values(), default=0)
        max_raw = max((v for _, v in table), default=0)
        return Canonical(digest.digest(), table, swapped, max_id, max_raw, tasks)

    def successors(self, state: tuple[Any, ...], max_id: int
                   ) -> list[tuple[Any, tuple[Any, ...] | None, Any]]:
        """[(event, next concrete state or None if it violates, its text or the violations)]."""
        core_snap, world_snap, mon_snap = state
        world = World.from_snapshot(world_snap)
        next_id = max_id + 1
        view = self.core.view_of_snapshot(core_snap)
        out = []
        for event in list(world.enabled(view, next_id, self.bounds, self.independence)):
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
            core_text, world_text = repr(core_snap2), repr(world_snap2)
            # dead ids the monitor remembers matter only while something else can still refer to them
            self.monitor.forget_ids_except({(t, int(v)) for t, v in _ID_RE.findall(core_text + world_text)})
            mon_snap2 = self.monitor.snapshot()
            out.append((event, (core_snap2, world_snap2, mon_snap2),
                        f"({core_text}, {world_text}, {mon_snap2!r})"))
        return out

    def view_of(self, state: tuple[Any, ...]) -> dict[str, Any]:
        return self.core.view_of_snapshot(state[0])


@functools.cache
def _field_names(cls: type) -> tuple[str, ...]:
    return tuple(f.name for f in dataclasses.fields(cls))


def _rename_tasks(text: str, tasks: dict[str, str]) -> str:
    for i, (concrete, _) in enumerate(tasks.items()):
        text = text.replace(concrete, f"\x00{i}\x00")
    for i, (_, canonical) in enumerate(tasks.items()):
        text = text.replace(f"\x00{i}\x00", canonical)
    return text


def _canonical_event(event: Any, canon: Canonical) -> Any:
    def conv(value: Any, name: str) -> Any:
        if isinstance(value, Id):
            return type(value)(canon.table.get((value.tag, int(value)), canon.max_id + 1))
        if canon.swapped and name == "model" and isinstance(value, str):
            return _SWAP.get(value, value)
        if canon.tasks and isinstance(value, str):
            return _rename_tasks(value, canon.tasks)
        return value

    cls = type(event)
    return cls(**{name: conv(getattr(event, name), name) for name in _field_names(cls)})


_WORKER: dict[str, Any] = {}


def _init_worker(spec_data: dict[str, Any], bounds: EnvBounds) -> None:
    import gc

    from vita_e.fsm.spec import spec_from_data

    gc.disable()  # short-lived batches of small tuples: collection only costs time here
    _WORKER["explorer"] = Explorer(spec_from_data(spec_data), bounds)
    _WORKER["shipped"] = set()  # keys whose state this worker has already sent to the main process


def _expand_batch(batch: list[tuple[tuple[Any, ...], Canonical]], explorer: Explorer | None = None,
                  atoms: tuple[str, ...] = (), ship_light: bool = False) -> list[Any]:
    """Expand states: for each, the leads-to atoms it satisfies and its successors."""
    explorer = explorer or _WORKER["explorer"]
    out = []
    for state, canon in batch:
        if not canon.table and canon.max_raw:  # shipped without its table: recompute it here
            canon = explorer.canonical(state)
        hits = tuple(a for a in atoms if _is_target(explorer, state, a, explorer.spec))
        succ = []
        for event, nxt, info in explorer.successors(state, canon.max_raw):
            cev = _canonical_event(event, canon)
            if nxt is None:
                succ.append((cev, None, None, [(v.invariant, v.detail) for v in info]))
            else:
                nc = explorer.canonical(nxt, info)
                if ship_light:
                    nc = Canonical(nc.key, {}, nc.swapped, nc.max_id, nc.max_raw, nc.tasks)
                    shipped = _WORKER["shipped"]
                    if nc.key in shipped:
                        nxt = ()  # the main process has this state already
                    else:
                        shipped.add(nc.key)
                succ.append((cev, nxt, nc, None))
        out.append((hits, succ))
    return out


def check(spec: Spec, bounds: EnvBounds | None = None, max_states: int = 2_000_000,
          time_limit: float | None = None, stop_at_first: bool = False,
          workers: int | None = None) -> CheckResult:
    """Explore every reachable state (breadth first, level by level); judge every transition;
    then check leads-to on the explored graph. ``workers`` > 1 expands each level in parallel."""
    start = time.perf_counter()
    explorer = Explorer(spec, bounds)
    bounds = explorer.bounds
    init = explorer.initial()
    init_c = explorer.canonical(init)
    # key -> (parent key, canonical event); the event is expressed in the parent's canonical ids
    parent: dict[bytes, tuple[bytes, Any] | None] = {init_c.key: None}
    edges: dict[bytes, list[tuple[bytes, str]]] = {}  # key -> [(successor key, event kind)]
    targets: dict[str, set[bytes]] = {}
    leads = [inv for inv in spec.invariants if inv.kind == "leads_to"]
    atoms = tuple(dict.fromkeys(a for inv in leads for a in (inv.target, inv.source)
                                if a not in (None, "any")))
    frontier: list[tuple[tuple[Any, ...], Canonical]] = [(init, init_c)]
    transitions = 0
    first: dict[str, tuple[list[Any], str]] = {}
    complete = True
    workers = workers if workers is not None else min(2, os.cpu_count() or 1)
    pool = None
    try:
        while frontier:
            if len(parent) > max_states or (time_limit and time.perf_counter() - start > time_limit):
                complete = False
                break
            if workers > 1 and len(frontier) >= 64:
                if pool is None:
                    gc.freeze()  # keep the parent's objects out of the children's collections
                    ctx = multiprocessing.get_context("fork")
                    pool = ctx.Pool(workers, _init_worker, (spec.model_dump(mode="python"), bounds))
                size = max(1, -(-len(frontier) // (workers * 2)))
                chunks = [frontier[i:i + size] for i in range(0, len(frontier), size)]
                expanded = [r for part in pool.imap(functools.partial(_expand_batch, atoms=atoms,
                                                                       ship_light=True), chunks)
                            for r in part]
            else:
                expanded = _expand_batch(frontier, explorer, atoms)
            nxt_frontier: list[tuple[tuple[Any, ...], Canonical]] = []
            stop = False
            for (_, canon), (hits, succ) in zip(frontier, expanded, strict=True):
                for atom in hits:
                    targets.setdefault(atom, set()).add(canon.key)
                keys: list[tuple[bytes, str]] = []
                for cev, nxt, nc, violations in succ:
                    transitions += 1
                    if nxt is None:
                        for inv_id, detail in violations:
                            if inv_id not in first:
                                first[inv_id] = (_path(parent, canon.key) + [cev], detail)
                        stop = stop or stop_at_first
                        continue
                    keys.append((nc.key, cev.kind))
                    if nc.key not in parent:
                        assert nxt, "a worker withheld a state the main process never saw"
                        parent[nc.key] = (canon.key, cev)
                        nxt_frontier.append((nxt, nc))
                edges[canon.key] = keys
            if stop:
                complete = False
                break
            frontier = nxt_frontier
    finally:
        if pool is not None:
            pool.terminate()

    # leads-to: every explored state must reach a target state
    for inv in leads:
        if not complete:
            break
        excluded = set(inv.without)
        reverse: dict[bytes, list[bytes]] = {}
        for k, succ in edges.items():
            for n, kind in succ:
                if kind not in excluded:  # e.g. no e-stop or fault may be what rescues the system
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
    return CheckResult(len(parent), transitions, time.perf_counter() - start, invariants, counterexample,
                       {k: v[1] for k, v in first.items()}, per_invariant, complete, bounds.to_dict())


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
            if canon.tasks and isinstance(value, str):
                return _rename_tasks(value, {c: t for t, c in canon.tasks.items()})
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
