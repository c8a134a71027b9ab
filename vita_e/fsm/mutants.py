"""Spec mutants: small changes to the spec that the invariants must catch.

Each mutant is the spec data with one change (drop a transition, a reaction,
an effect or a guard; swap two priorities; widen a deadline; tighten an
invariant's bound; weaken a stop category). :func:`run_mutants` checks every
mutant exhaustively and reports which invariant kills it. A mutant that no
invariant kills must be listed in ``spec/equivalent_mutants.yaml`` with the
reason it is equivalent; otherwise it is a survivor and ``verify --mutants``
fails.
"""

from __future__ import annotations

import copy
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from vita_e.errors import InputError
from vita_e.fsm.checker import check
from vita_e.fsm.environment import EnvBounds
from vita_e.fsm.shipped_files import spec_file
from vita_e.fsm.spec import DEADLINES, SpecError, resolve_bounds, spec_from_data

EQUIVALENT_PATH = spec_file("equivalent_mutants.yaml")

# effects whose removal must be caught (bookkeeping-only effects are not mutated)
_MUTATED_EFFECT_PREFIXES = ("robot.", "latch.", "speech.cut", "inputs.", "other.", "self.", "record.")


@dataclass(frozen=True, slots=True)
class Mutant:
    id: str
    description: str
    data: dict[str, Any]


@dataclass
class MutantResult:
    mutant: Mutant
    killed_by: list[str]
    invalid: str | None = None
    equivalent: str | None = None
    states: int = 0


def generate(data: dict[str, Any]) -> Iterator[Mutant]:
    """Every mutant of the spec data, in a fixed order."""

    def mutate(mid: str, desc: str, fn: Any) -> Mutant:
        d = copy.deepcopy(data)
        fn(d)
        return Mutant(mid, desc, d)

    for i, tr in enumerate(data["model_machine"]["transitions"]):
        src = tr["source"] if isinstance(tr["source"], str) else ",".join(tr["source"])
        yield mutate(f"drop_transition:{tr['trigger']}:{src}->{tr['dest']}",
                     f"drop model transition {tr['trigger']} {src} -> {tr['dest']}",
                     lambda d, i=i: d["model_machine"]["transitions"].pop(i))
    for i, tr in enumerate(data["role_machine"]["transitions"]):
        yield mutate(f"drop_role_transition:{tr['trigger']}", f"drop role transition {tr['trigger']}",
                     lambda d, i=i: d["role_machine"]["transitions"].pop(i))
    for i, r in enumerate(data["reactions"]):
        yield mutate(f"drop_reaction:{r['id']}", f"drop reaction {r['id']}",
                     lambda d, i=i: d["reactions"].pop(i))
        for j, eff in enumerate(r["do"]):
            if eff.startswith(_MUTATED_EFFECT_PREFIXES):
                yield mutate(f"drop_effect:{r['id']}:{eff}", f"drop effect {eff} from {r['id']}",
                             lambda d, i=i, j=j: d["reactions"][i]["do"].pop(j))
        for key in ("conditions", "unless"):
            guards = r.get(key) or []
            for j, g in enumerate(guards):
                yield mutate(f"drop_guard:{r['id']}:{key}:{g}", f"drop {key} guard {g} from {r['id']}",
                             lambda d, i=i, j=j, key=key: d["reactions"][i][key].pop(j))
        for key in ("self_in", "other_in", "self_role"):
            if r.get(key) is not None:
                yield mutate(f"drop_filter:{r['id']}:{key}", f"drop the {key} filter of {r['id']}",
                             lambda d, i=i, key=key: d["reactions"][i].pop(key))
    pr = data["priorities"]
    for i in range(len(pr) - 1):
        def swap(d: dict[str, Any], i: int = i) -> None:
            d["priorities"][i], d["priorities"][i + 1] = d["priorities"][i + 1], d["priorities"][i]
        yield mutate(f"swap_priorities:{pr[i]}<->{pr[i + 1]}", f"swap priorities {pr[i]} and {pr[i + 1]}", swap)
    resolved = resolve_bounds(data, "<mutant>")["invariants"]
    for key in DEADLINES:
        # a bound that follows the deadline moves with it (a deployment's choice, proven by
        # `verify --deployments`); what breaks is a deadline widened past a bound left behind
        def widen(d: dict[str, Any], key: str = key) -> None:
            d["timing"][key] += 1
            for inv, fixed in zip(d["invariants"], resolved, strict=True):
                if isinstance(inv.get("within_ticks"), str) and key in inv["within_ticks"]:
                    inv["within_ticks"] = fixed["within_ticks"]
        yield mutate(f"widen:{key}", f"widen timing.{key} by one tick, the bounds that follow it left behind",
                     widen)
    for i, inv in enumerate(resolved):
        bound = inv.get("within_ticks", 0)
        if isinstance(bound, int) and bound > 1:
            yield mutate(f"tighten:{inv['id']}", f"tighten {inv['id']} to {bound - 1} ticks",
                         lambda d, i=i, bound=bound: d["invariants"][i].update(within_ticks=bound - 1,
                                                                                within=None))
    for cause in ("estop", "halt"):
        yield mutate(f"weaken_stop:{cause}", f"stop category of {cause} raised to 2",
                     lambda d, cause=cause: d["timing"]["stop_category"].__setitem__(cause, 2))


def load_equivalent(path: Path = EQUIVALENT_PATH) -> dict[str, str]:
    if not path.exists():
        return {}
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8")) or {}
    except yaml.YAMLError as exc:
        raise InputError(f"{path}: YAML syntax error: {exc}") from None
    if not isinstance(data, dict) or not all(isinstance(v, str) and v.strip() for v in data.values()):
        raise InputError(f"{path}: expected a mapping of mutant id -> non-empty reason")
    return {str(k): v for k, v in data.items()}


def run_mutants(data: dict[str, Any], bounds: EnvBounds | None = None,
                equivalent: dict[str, str] | None = None, only: str | None = None,
                ids: set[str] | None = None) -> Iterator[MutantResult]:
    """Check each mutant (stopping at its first violation); yield results as they come.

    ``only`` keeps mutants whose id contains it; ``ids`` keeps exactly these ids."""
    equivalent = equivalent if equivalent is not None else load_equivalent()
    for m in generate(data):
        if (only and only not in m.id) or (ids is not None and m.id not in ids):
            continue
        try:
            spec = spec_from_data(m.data, f"mutant {m.id}")
        except SpecError as exc:  # the schema itself rejects it: killed statically
            yield MutantResult(m, ["schema"], invalid=str(exc))
            continue
        quick = random_walks(spec)  # through the product of every world's misbehaviour
        if quick:
            yield MutantResult(m, quick)
            continue
        r = check(spec, bounds, stop_at_first=True)
        killed = sorted(k for k, v in r.invariants.items() if v == "violated")
        yield MutantResult(m, killed, equivalent=None if killed else equivalent.get(m.id), states=r.states)


def random_walks(spec: Any, bounds: EnvBounds | None = None, walks: int = 200, depth: int = 80,
                 seed: int = 0) -> list[str]:
    """Seeded random walks through the same explorer: a cheap first try at killing a mutant.
    By default they walk the product world (every way the world misbehaves at once, every
    order of arrivals), which no exhaustive search covers whole.

    Returns the invariants violated on some walk (empty: nothing found; the exhaustive
    search decides)."""
    import dataclasses
    import random

    from vita_e.fsm.checker import Explorer
    from vita_e.fsm.environment import WORLDS

    explorer = Explorer(spec, bounds or dataclasses.replace(WORLDS["product"], reduce_order=False))
    rng = random.Random(seed)
    init = explorer.initial()
    init_c = explorer.canonical(init)
    for _ in range(walks):
        state, canon = init, init_c
        for _ in range(depth):
            successors = explorer.successors(state, canon.max_raw)
            bad = sorted({v.invariant for _, nxt, info in successors if nxt is None for v in info})
            if bad:
                return bad
            _, nxt, text = rng.choice(successors)
            assert nxt is not None  # a violating successor returned above
            state = nxt
            canon = explorer.canonical(state, text)
    return []
