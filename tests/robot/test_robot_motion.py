from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from vita_e.robot.motion import JointCommand, brake, brake_time, track

VMAX = np.array([2.0, 1.0])
AMAX = np.array([10.0, 5.0])
DT = 0.05

floats = st.floats(min_value=-3.0, max_value=3.0, allow_nan=False)


@settings(max_examples=60, deadline=None)
@given(q0=floats, v0=st.floats(-1.0, 1.0), target=floats)
def test_track_respects_limits_and_converges(q0: float, v0: float, target: float) -> None:
    cmd = JointCommand(q=np.array([q0, q0]), v=np.array([v0, v0 / 2]))
    goal = np.array([target, target])
    for _ in range(400):
        new = track(cmd, goal, VMAX, AMAX, DT)
        assert np.all(np.abs(new.v) <= VMAX + 1e-9)
        assert np.all(np.abs(new.v - cmd.v) <= AMAX * DT + 1e-9)
        cmd = new
    assert np.allclose(cmd.q, goal, atol=1e-3)


def test_track_does_not_overshoot_a_still_target() -> None:
    cmd = JointCommand(q=np.zeros(2), v=np.zeros(2))
    goal = np.array([1.0, -0.5])
    peak = np.zeros(2)
    for _ in range(200):
        cmd = track(cmd, goal, VMAX, AMAX, DT)
        peak = np.maximum(peak, np.abs(cmd.q))
    assert np.all(peak <= np.abs(goal) + 0.02)


def test_streamed_target_is_followed_at_its_speed() -> None:
    v = np.array([1.5, 0.8])
    cmd = JointCommand(q=np.zeros(2), v=np.zeros(2))
    for _ in range(40):
        cmd = track(cmd, cmd.q + v * DT, VMAX, AMAX, DT, target_velocity=v)
    assert np.allclose(cmd.v, v)


def test_brake_is_path_preserving_and_within_limits() -> None:
    cmd = JointCommand(q=np.zeros(2), v=np.array([2.0, -1.0]))
    t = brake_time(cmd.v, AMAX)
    decel = np.abs(cmd.v) / t
    assert np.all(decel <= AMAX + 1e-12)
    ticks = 0
    ratios = []
    while np.any(cmd.v):
        cmd = brake(cmd, decel, DT)
        ratios.append(cmd.v[0] / cmd.v[1] if cmd.v[1] else None)
        ticks += 1
    assert ticks == int(np.ceil(t / DT))
    assert all(r is None or abs(r + 2.0) < 1e-9 for r in ratios)  # joints stop together
    # distance = v^2 / (2 a) for each joint
    assert np.allclose(np.abs(cmd.q), np.array([2.0, 1.0]) ** 2 / (2 * decel))
