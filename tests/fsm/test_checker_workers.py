"""The checker's worker processes explore exactly what one process explores.

The states of a level stay in the worker that produced them and are moved only to balance
the load, so a lost, duplicated or misattributed state would change the numbers, the verdicts
or the counterexamples found; these tests compare them with the one-process exploration."""

from __future__ import annotations

from helpers import SMALL_WORLD

from vita_e.fsm.checker import Explorer, _expand_batch, _Workers, check
from vita_e.fsm.mutants import generate
from vita_e.fsm.spec import load_spec, load_spec_data, spec_from_data

SPEC = load_spec()
SMALL = SMALL_WORLD


def test_two_workers_explore_the_same_graph_as_one():
    one = check(SPEC, SMALL, workers=1)
    two = check(SPEC, SMALL, workers=2)
    assert one.complete and two.complete
    assert one.states == two.states > 1000  # big enough that the levels are expanded in parallel
    assert one.transitions == two.transitions
    assert one.invariants == two.invariants


def test_two_workers_find_the_same_counterexamples_as_one():
    # the e-stop never releases: can_act_again is violated (a leads-to, judged on the whole
    # graph) and so are invariants judged on single transitions
    mutant = next(m for m in generate(load_spec_data()[0]) if m.id == "drop_reaction:estop_release")
    spec = spec_from_data(mutant.data)
    one = check(spec, SMALL, workers=1)
    two = check(spec, SMALL, workers=2)
    assert one.invariants["can_act_again"] == "violated"
    assert one.invariants == two.invariants
    assert one.counterexamples == two.counterexamples


def _levels(explorer: Explorer, n: int) -> list[list]:
    """The first ``n`` breadth-first levels, explored in this process."""
    init = explorer.initial()
    levels = [[(init, explorer.canonical(init))]]
    seen = {levels[0][0][1].key}
    for _ in range(n - 1):
        nxt = []
        for _, succ in _expand_batch(levels[-1], explorer):
            for _, state, canon, _ in succ:
                if state is not None and canon.key not in seen:
                    seen.add(canon.key)
                    nxt.append((state, canon))
        levels.append(nxt)
    return levels


def _here(expanded: list) -> list:
    """Expansions in this process, in the form the workers report them: successors by key."""
    return [(hits, [(cev, canon.key if canon is not None else None, violations)
                    for cev, _, canon, violations in succ]) for hits, succ in expanded]


def test_a_lopsided_level_is_rebalanced_and_expands_as_in_one_process():
    explorer = Explorer(SPEC, SMALL)
    *_, level, following = _levels(explorer, 8)
    here = {canon.key: (state, canon) for state, canon in following}
    assert len(level) >= 40
    pool = _Workers(2, SPEC, explorer.bounds, ())
    try:
        # hand every state to the pool whole, then keep only the new states worker 0 produced:
        # a level held by one worker alone
        first = pool.expand([(canon.key, -1, (state, canon)) for state, canon in level])
        held = dict.fromkeys(key for _, succ, owner in first if owner == 0
                             for _, key, _ in succ if key in here)
        frontier = [(key, 0, None) for key in held]
        assert len(frontier) >= 40
        balanced = pool.balance(frontier)
        moved = [i for i, (_, owner, _) in enumerate(balanced) if owner == -1]
        assert all(balanced[i][2][1].key == balanced[i][0] for i in moved)  # each moved whole, itself
        assert len(frontier) // 3 <= len(moved) <= len(frontier) // 2 + 1  # about half moved, not all
        in_pool = pool.expand(balanced)
        assert {owner for _, _, owner in in_pool} == {0, 1}  # both workers did some of the level
    finally:
        pool.close()
    # the same states expanded here, in the same order, give the same successors
    assert [(hits, succ) for hits, succ, _ in in_pool] == _here(_expand_batch([here[key] for key in held], explorer))


def test_a_worker_that_raises_fails_the_check_with_its_trace(monkeypatch):
    import os

    import pytest

    from vita_e.fsm.core import Core

    parent, handle = os.getpid(), Core.handle

    def planted(self, event):  # a fault planted in the workers only (they are forked from here)
        if os.getpid() != parent:
            raise ValueError("planted fault in the core")
        return handle(self, event)

    monkeypatch.setattr(Core, "handle", planted)
    with pytest.raises(RuntimeError, match="(?s)a checker worker failed.*planted fault in the core"):
        check(SPEC, SMALL, workers=2)


def test_remembered_core_steps_change_nothing_explored(monkeypatch):
    """A core step is taken once per (core state, next id, event) and reused beside other world
    and monitor states; with nothing remembered the same graph, verdicts and counterexamples
    come out (a key that left out something the step depends on would show here)."""
    mutant = next(m for m in generate(load_spec_data()[0]) if m.id == "drop_reaction:estop_release")
    spec = spec_from_data(mutant.data)
    remembered = check(spec, SMALL, workers=1)
    reused = []
    original = Explorer.successors

    def counting(self, state, max_id):
        out = original(self, state, max_id)
        reused.append(len(self._core_steps))
        return out

    monkeypatch.setattr(Explorer, "successors", counting)
    once = check(spec, SMALL, workers=1)
    assert max(reused) < once.transitions  # steps were reused: the comparison below means something
    monkeypatch.setattr(Explorer, "CORE_STEPS_KEPT", 1)  # forgets each step before the next one
    forgetting = check(spec, SMALL, workers=1)
    assert remembered.states == forgetting.states > 1000
    assert remembered.transitions == forgetting.transitions
    assert remembered.invariants == forgetting.invariants
    assert remembered.counterexamples == forgetting.counterexamples
