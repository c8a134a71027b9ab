"""Joint command generation: the only place that turns targets into servo setpoints.

Every motion the arm makes (policy actions, retraction, homing, controlled
stops) goes through these functions, so every motion respects the same joint
velocity and acceleration limits. Pure numpy, no MuJoCo: easy to test.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class JointCommand:
    """Commanded joint position and velocity at the end of a control tick."""

    q: np.ndarray
    v: np.ndarray


def track(cmd: JointCommand, target: np.ndarray, vmax: np.ndarray, amax: np.ndarray,
          dt: float, target_velocity: np.ndarray | None = None) -> JointCommand:
    """One tick towards ``target`` within |v| <= vmax and |dv/dt| <= amax.

    The desired speed is capped by the speed from which the joint can still
    stop within the remaining distance (sqrt(2 a d)) plus the target's own
    speed (``target_velocity``: how fast a streamed target moves), so a far,
    still target is approached with a trapezoidal profile and not overshot,
    while a target streamed at speed v is followed at v.
    """
    err = target - cmd.q
    dist = np.abs(err)
    moving = np.zeros_like(dist) if target_velocity is None else np.abs(target_velocity)
    # discrete braking bound: this tick's travel (trapezoid) plus a full-deceleration
    # stop from the new speed, v^2 / (2 a), must fit in the remaining distance
    toward = cmd.v * np.sign(err)
    room = np.maximum(dist - 0.5 * toward * dt, 0.0)
    v_brake = amax * (np.sqrt(0.25 * dt * dt + 2.0 * room / amax) - 0.5 * dt)
    speed = np.minimum.reduce([dist / dt, vmax, v_brake + moving])
    v_des = np.sign(err) * speed
    dv = np.clip(v_des - cmd.v, -amax * dt, amax * dt)
    v_new = cmd.v + dv
    q_new = cmd.q + 0.5 * (cmd.v + v_new) * dt
    return JointCommand(q=q_new, v=v_new)


def brake_time(v: np.ndarray, amax: np.ndarray) -> float:
    """Time for a path-preserving stop: the slowest joint at full deceleration."""
    return float(np.max(np.abs(v) / amax)) if v.size else 0.0


def brake(cmd: JointCommand, decel: np.ndarray, dt: float) -> JointCommand:
    """One tick of a controlled stop with per-joint deceleration ``decel`` (>= 0).

    The caller chooses ``decel = |v0| / T`` (all joints stop together, so the
    hand stays on its path; every joint within its own limit).
    """
    speed = np.abs(cmd.v)
    new_speed = np.maximum(speed - decel * dt, 0.0)
    v_new = np.sign(cmd.v) * new_speed
    # exact integral of the linear ramp, including a stop part-way through the tick
    t_stop = np.where(decel > 0, np.minimum(speed / np.where(decel > 0, decel, 1.0), dt), dt)
    travelled = np.where(decel > 0, speed * t_stop - 0.5 * decel * t_stop**2, speed * dt)
    q_new = cmd.q + np.sign(cmd.v) * travelled
    return JointCommand(q=q_new, v=v_new)
