from __future__ import annotations

import numpy as np

from vita_e.robot.action_stack import ActionStack, RetractionPlanner, StackEntry


def _entry(a: float, b: float, g0: float = 0.0, g1: float = 0.0, tick: int = 0) -> StackEntry:
    return StackEntry(np.array([a]), np.array([b]), g0, g1, tick)


def test_noop_ticks_are_not_recorded() -> None:
    s = ActionStack()
    s.push(_entry(0.0, 0.0))
    assert len(s) == 0
    s.push(_entry(0.0, 0.1))
    s.push(_entry(0.1, 0.1, 0.0, 1.0))
    assert len(s) == 2
    assert s.origin is not None and s.origin[0][0] == 0.0


def _run(planner: RetractionPlanner, q: float, g: float, n: int = 200) -> list[tuple[float, float]]:
    out = []
    for _ in range(n):
        target, g = planner.next_target(np.array([q]), g)
        q = float(target[0])  # ideal tracking
        out.append((q, g))
        if planner.exhausted and q == planner.origin[0]:
            break
    return out


def test_planner_walks_the_reversed_path_within_budget() -> None:
    s = ActionStack()
    path = [0.0, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4]
    for a, b in zip(path, path[1:], strict=False):
        s.push(_entry(a, b))
    p = RetractionPlanner(s, np.array([0.1]), 3, np.array([0.0]), 0.0)
    trace = _run(p, 0.4, 0.0)
    qs = [q for q, _ in trace]
    assert qs[-1] == 0.0
    assert all(b <= a for a, b in zip([0.4, *qs], qs, strict=False))  # monotone back
    assert all(abs(b - a) <= 0.1 + 1e-12 for a, b in zip([0.4, *qs], qs, strict=False))


def test_held_object_is_released_where_it_was_picked() -> None:
    s = ActionStack()
    s.push(_entry(0.0, 0.2))  # approach
    s.push(_entry(0.2, 0.2, 0.0, 1.0))  # close at q=0.2
    s.push(_entry(0.2, 0.5, 1.0, 1.0))  # carry
    p = RetractionPlanner(s, np.array([1.0]), 4, np.array([0.0]), 0.0)
    trace = _run(p, 0.5, 1.0)
    opened = next(i for i, (_, g) in enumerate(trace) if g == 0.0)
    assert trace[opened][0] == 0.2  # opens at the pick pose
    # the arm waits there while the fingers open
    assert [q for q, _ in trace[opened:opened + 4]] == [0.2] * 4
    assert trace[-1] == (0.0, 0.0)


def test_retraction_never_recloses_the_gripper() -> None:
    s = ActionStack()
    s.push(_entry(0.0, 0.2, 0.0, 1.0))  # grasp
    s.push(_entry(0.2, 0.4, 1.0, 1.0))
    s.push(_entry(0.4, 0.4, 1.0, 0.0))  # released at 0.4
    s.push(_entry(0.4, 0.6, 0.0, 0.0))
    p = RetractionPlanner(s, np.array([1.0]), 2, np.array([0.0]), 0.0)
    assert all(g == 0.0 for _, g in _run(p, 0.6, 0.0))
