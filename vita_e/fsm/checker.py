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

import contextlib
import dataclasses
import functools
import gc
import hashlib
import multiprocessing
import os
import re
import time
import traceback
from array import array
from collections import deque
from dataclasses import dataclass, field
from typing import Any

from vita_e.fsm import events as ev
from vita_e.fsm.core import Core, CoreState, Id, UttId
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
        for k, text in r.violated_detail.items():
            detail.setdefault(k, f"[{name}] {text}")
        for k, path in r.counterexamples.items():
            if k not in counterexamples or len(path) < len(counterexamples[k]):
                counterexamples[k] = path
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

    CORE_STEPS_KEPT = 250_000  # core steps remembered (then forgotten all at once): bounds memory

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
        # (core state's text, next id, event) -> (commands, view after, core state after, its
        # text). The core's step depends on nothing else, and a third of the core states
        # reached recur beside other world or monitor states; their step is taken once.
        self._core_steps: dict[tuple[str, int, Any], tuple[list[ev.Command], ev.View, CoreState, str]] = {}

    def initial(self) -> tuple[Any, ...]:
        return (self.core.snapshot(), World().snapshot(), self.monitor.snapshot())

    def canonical(self, state: tuple[Any, ...], text: str | list[str] | None = None) -> Canonical:
        """Key equal for states equal up to renumbering ids (per kind) and naming the models.

        Works on the state's text: ids print as ``T#3``; no order in a snapshot depends
        on a model's name, so exchanging 'I' and 'II' in the text mirrors the state.
        ``text`` is that text, or the text already split at its ids (``_ID_RE.split``).
        """
        parts = text if isinstance(text, list) else _ID_RE.split(text if text is not None else repr(state))
        swapped = state[0].slots[0].name == "II"  # the Active model is named I in the key
        tags, digits = parts[1::3], parts[2::3]  # every id, in order of appearance
        by_tag: dict[str, set[str]] = {}
        for tag, value in zip(tags, digits, strict=True):
            by_tag.setdefault(tag, set()).add(value)
        table: dict[tuple[str, int], int] = {}
        rank_of: dict[tuple[str, str], int] = {}  # the same, keyed by the digits as they print
        for tag, values in by_tag.items():
            for i, value in enumerate(sorted(values, key=int), 1):
                table[(tag, int(value))] = rank_of[(tag, value)] = i
        ranks = array("H", [rank_of[pair] for pair in zip(tags, digits, strict=True)])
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
        """[(event, next concrete state or None if it violates, its text split at its ids
        (for :meth:`canonical`) or the violations)]."""
        core_snap, world_snap, mon_snap = state
        world = World.from_snapshot(world_snap)
        next_id = max_id + 1
        view = self.core.view_of_snapshot(core_snap)
        out: list[tuple[Any, tuple[Any, ...] | None, Any]] = []
        core_text = repr(core_snap)
        for event in list(world.enabled(view, next_id, self.bounds, self.independence)):
            if isinstance(event, ev.Utterance):
                event = ev.Utterance(UttId(next_id), event.text)
            step = self._core_steps.get((core_text, next_id, event))
            if step is None:
                self.core.restore(core_snap, next_id + 1)
                commands = self.core.handle(event)
                core_snap2 = self.core.snapshot()
                step = (commands, self.core.view(), core_snap2, repr(core_snap2))
                if len(self._core_steps) >= self.CORE_STEPS_KEPT:
                    self._core_steps.clear()
                self._core_steps[(core_text, next_id, event)] = step
            commands, view_after, core_snap2, core_text2 = step
            self.monitor.restore(mon_snap)
            violations = self.monitor.step(event, commands, view_after)
            if violations:
                out.append((event, None, violations))
                continue
            new_world = world.after(event, commands, self.bounds)
            world_snap2 = new_world.snapshot()
            # the state's text, split at its ids: the core's and the world's part first, for
            # the dead ids the monitor remembers matter only while something else can still
            # refer to them
            parts = _ID_RE.split(f"({core_text2}, {world_snap2!r}, ")
            self.monitor.forget_ids_except(set(zip(parts[1::3], map(int, parts[2::3]), strict=True)))
            mon_snap2 = self.monitor.snapshot()
            rest = _ID_RE.split(f"{mon_snap2!r})")
            parts[-1] += rest[0]
            parts += rest[1:]
            out.append((event, (core_snap2, world_snap2, mon_snap2), parts))
        return out

    def view_of(self, state: tuple[Any, ...]) -> ev.View:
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

    cls: type = type(event)
    return cls(**{name: conv(getattr(event, name), name) for name in _field_names(cls)})


def _expand_batch(batch: list[tuple[tuple[Any, ...], Canonical]], explorer: Explorer,
                  atoms: tuple[str, ...] = ()) -> list[tuple[tuple[str, ...], list[Any]]]:
    """Expand states: for each, the leads-to atoms it satisfies and its successors, as
    (canonical event, next state or None, its Canonical or None, violations or None)."""
    out: list[tuple[tuple[str, ...], list[Any]]] = []
    for state, canon in batch:
        hits = tuple(a for a in atoms if _is_target(explorer, state, a, explorer.spec))
        succ: list[tuple[Any, tuple[Any, ...] | None, Canonical | None, list[tuple[str, str]] | None]] = []
        for event, nxt, info in explorer.successors(state, canon.max_raw):
            cev = _canonical_event(event, canon)
            if nxt is None:
                succ.append((cev, None, None, [(v.invariant, v.detail) for v in info]))
            else:
                succ.append((cev, nxt, explorer.canonical(nxt, info), None))
        out.append((hits, succ))
    return out


def _worker_loop(conn: Any, spec: Spec, bounds: EnvBounds, atoms: tuple[str, ...]) -> None:
    """A child of :func:`check`: expands the states it is sent, level after level.

    The states a level produces stay here (``store``): the main process answers with the keys
    of those it wants expanded next, and only a state handed over from elsewhere travels whole.
    Pickling every state there and back cost more than a third of the exploration."""
    gc.disable()  # short-lived batches of small tuples: collection only costs time here
    explorer = Explorer(spec, bounds)
    store: dict[bytes, tuple[tuple[Any, ...], Canonical]] = {}
    while (message := conn.recv()) is not None:
        what, batch = message
        try:
            if what == "give":  # hand these over whole, to be expanded elsewhere
                conn.send(("ok", [store[key] for key in batch]))
                continue
            items = [store[key] if whole is None else whole for key, whole in batch]
            store = {}
            out = []
            for hits, succ in _expand_batch(items, explorer, atoms):
                light = []
                for cev, nxt, nc, violations in succ:
                    if nxt is not None:
                        store.setdefault(nc.key, (nxt, nc))
                    light.append((cev, nc.key if nc is not None else None, violations))
                out.append((hits, light))
            conn.send(("ok", out))
        except Exception:  # the core or a monitor raised: the main process raises it, with this trace
            conn.send(("error", traceback.format_exc()))
            return


def _answer(conn: Any) -> Any:
    status, value = conn.recv()
    if status == "error":
        raise RuntimeError(f"a checker worker failed:\n{value}")
    return value


class _Workers:
    """Child processes that expand a level between them, each keeping what it produced."""

    def __init__(self, n: int, spec: Spec, bounds: EnvBounds, atoms: tuple[str, ...]) -> None:
        gc.freeze()  # keep the parent's objects out of the children's collections
        ctx = multiprocessing.get_context("fork")  # the children inherit the spec as it is: nothing is pickled
        self.conns, self.procs = [], []
        for _ in range(n):
            mine, theirs = ctx.Pipe()
            proc = ctx.Process(target=_worker_loop, args=(theirs, spec, bounds, atoms),
                               daemon=True)
            proc.start()
            theirs.close()
            self.conns.append(mine)
            self.procs.append(proc)

    def expand(self, frontier: list[tuple[bytes, int, Any]]) -> list[tuple[tuple[str, ...], list[Any], int]]:
        """``frontier``: (key, owner, whole state or None) in BFS order; owner -1 is this process
        (the state is given whole). Returns each one's expansion, in the same order, as
        (hits, [(canonical event, successor key or None, violations or None)], the worker that
        now holds the successors)."""
        n = len(self.conns)
        share: list[list[int]] = [[] for _ in range(n)]
        spare: list[int] = []
        for i, (_, owner, _) in enumerate(frontier):
            (share[owner] if owner >= 0 else spare).append(i)
        for i in spare:  # whole states go where the load is lightest
            min(share, key=len).append(i)
        for conn, mine in zip(self.conns, share, strict=True):
            conn.send(("expand", [(frontier[i][0], frontier[i][2]) for i in mine]))
        out: list[Any] = [None] * len(frontier)
        for owner, (conn, mine) in enumerate(zip(self.conns, share, strict=True)):
            for i, (hits, succ) in zip(mine, _answer(conn), strict=True):
                out[i] = (hits, succ, owner)
        return out

    def balance(self, frontier: list[tuple[bytes, int, Any]]) -> list[tuple[bytes, int, Any]]:
        """Move states from the busiest worker until no worker holds much more than its share.

        Who holds a state is who produced it, and a lopsided start stays lopsided: the level
        takes as long as its busiest worker. Moving a state costs pickling it twice."""
        held: dict[int, list[int]] = {w: [] for w in range(len(self.conns))}
        for i, (_, owner, _) in enumerate(frontier):
            if owner >= 0:
                held[owner].append(i)
        fair = len(frontier) / len(self.conns)
        frontier = list(frontier)
        for owner, mine in held.items():
            excess = int(len(mine) - fair)
            if excess <= max(8, fair // 20):
                continue
            moved = mine[-excess:]
            self.conns[owner].send(("give", [frontier[i][0] for i in moved]))
            for i, whole in zip(moved, _answer(self.conns[owner]), strict=True):
                frontier[i] = (frontier[i][0], -1, whole)
        return frontier

    def close(self) -> None:
        for conn in self.conns:
            with contextlib.suppress(BrokenPipeError, OSError):  # a worker that died is gone already
                conn.send(None)
        for proc in self.procs:
            proc.join(timeout=5)
            if proc.is_alive():
                proc.terminate()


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
    # (key, the worker holding the state or -1, the whole (state, Canonical) if this process has it)
    frontier: list[tuple[bytes, int, tuple[tuple[Any, ...], Canonical] | None]] = [(init_c.key, -1, (init, init_c))]
    transitions = 0
    first: dict[str, tuple[list[Any], str]] = {}
    complete = True
    workers = workers if workers is not None else min(2, os.cpu_count() or 1)
    pool: _Workers | None = None
    collecting = gc.isenabled()
    gc.disable()  # the graph is acyclic tuples and bytes: the collector would only rescan it, level after level
    try:
        try:
            while frontier:
                if len(parent) > max_states or (time_limit and time.perf_counter() - start > time_limit):
                    complete = False
                    break
                if pool is None and workers > 1 and len(frontier) >= 64:
                    pool = _Workers(workers, spec, bounds, atoms)
                if pool is not None:
                    expanded = pool.expand(pool.balance(frontier))
                else:  # this process holds every state of the level
                    wholes = [whole for _, _, whole in frontier]
                    expanded = [(hits, [(cev, nc.key if nc else None, violations, (nxt, nc) if nc else None)
                                        for cev, nxt, nc, violations in succ], -1)
                                # (without workers every state of the frontier is held whole)
                                for hits, succ in _expand_batch(wholes, explorer, atoms)]  # type: ignore[arg-type]
                nxt_frontier: list[tuple[bytes, int, tuple[tuple[Any, ...], Canonical] | None]] = []
                stop = False
                for (key, _, _), (hits, succ, owner) in zip(frontier, expanded, strict=True):
                    for atom in hits:
                        targets.setdefault(atom, set()).add(key)
                    keys: list[tuple[bytes, str]] = []
                    for cev, nkey, violations, *whole in succ:
                        transitions += 1
                        if nkey is None:
                            for inv_id, detail in violations:
                                if inv_id not in first:
                                    first[inv_id] = (_path(parent, key) + [cev], detail)
                            stop = stop or stop_at_first
                            continue
                        keys.append((nkey, cev.kind))
                        if nkey not in parent:
                            parent[nkey] = (key, cev)
                            nxt_frontier.append((nkey, owner, whole[0] if whole else None))
                    edges[key] = keys
                if stop:
                    complete = False
                    break
                frontier = nxt_frontier
        finally:
            if pool is not None:
                pool.close()
        if complete:
            _check_leads_to(leads, parent, edges, targets, first)
    finally:
        if collecting:
            gc.enable()  # only now: a collection in the leads-to pass would rescan the whole graph, often

    invariants = {inv.id: ("violated" if inv.id in first else "holds") for inv in spec.invariants}
    counterexample = None
    per_invariant = {k: [e.to_dict() for e in replay_concrete(spec, explorer.bounds, v[0])]
                     for k, v in first.items()}
    if first:
        shortest = min(first, key=lambda k: len(first[k][0]))
        counterexample = per_invariant[shortest]
    return CheckResult(len(parent), transitions, time.perf_counter() - start, invariants, counterexample,
                       {k: v[1] for k, v in first.items()}, per_invariant, complete, bounds.to_dict())


def _check_leads_to(leads: list[Any], parent: dict[bytes, Any], edges: dict[bytes, list[tuple[bytes, str]]],
                    targets: dict[str, set[bytes]], first: dict[str, tuple[list[Any], str]]) -> None:
    """Every explored state (of the invariant's source) can reach one of its target states, by
    backward reachability over the explored graph; a state that cannot goes into ``first``."""
    for inv in leads:
        excluded = set(inv.without)
        reverse: dict[bytes, list[bytes]] = {}
        for k, succ in edges.items():
            for n, kind in succ:
                if kind not in excluded:  # e.g. no e-stop or fault may be what rescues the system
                    reverse.setdefault(n, []).append(k)
        good = set(targets.get(inv.target, set()))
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


def replay_concrete(spec: Spec, bounds: EnvBounds, path: list[Any]) -> list[Any]:
    """Turn a path of canonical events (ids renumbered per state) into one real event list."""
    explorer = Explorer(spec, bounds)
    core, monitor, world = explorer.core, explorer.monitor, World()
    out: list[Any] = []
    for canonical_event in path:
        canon = explorer.canonical((core.snapshot(), world.snapshot(), monitor.snapshot()))
        back = {(tag, c): v for (tag, v), c in canon.table.items()}
        fresh = max(core._ids, canon.max_raw) + 1

        def unmap(value: Any, name: str, canon: Canonical = canon, back: dict[tuple[str, int], int] = back,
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


def _is_target(explorer: Explorer, state: tuple[Any, ...], atom: str, spec: Spec) -> bool:
    view = explorer.view_of(state)
    if atom in spec.model_states:
        return atom in view["states"].values()
    return explorer.monitor.judge_state(view, atom)


def _path(parent: dict[bytes, Any], key: bytes) -> list[Any]:
    out: list[Any] = []
    while parent[key] is not None:
        key, event = parent[key]
        out.append(event)
    out.reverse()
    return out
