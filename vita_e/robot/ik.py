"""Damped-least-squares inverse kinematics on ``mj_jacSite``.

Solved on a scratch ``MjData`` so the live simulation is never disturbed.
A null-space pull towards the home posture keeps the elbow where the
planner expects it (the Panda has one redundant joint).
"""

from __future__ import annotations

import mujoco
import numpy as np


def orientation_error(target: np.ndarray, current: np.ndarray) -> np.ndarray:
    """Rotation vector (axis * angle, world frame) taking ``current`` to ``target``."""
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, (target @ current.T).reshape(-1))
    vel = np.zeros(3)
    mujoco.mju_quat2Vel(vel, quat, 1.0)
    return vel


class DLSIK:
    """Position + orientation IK for one site over a set of joints."""

    def __init__(self, model: mujoco.MjModel, site: int, qadr: np.ndarray, vadr: np.ndarray,
                 lower: np.ndarray, upper: np.ndarray, posture: np.ndarray, *,
                 damping: float = 0.03, posture_gain: float = 0.1) -> None:
        self.model = model
        self.data = mujoco.MjData(model)
        self.site, self.qadr, self.vadr = site, qadr, vadr
        self.lower, self.upper, self.posture = lower, upper, posture
        self.damping, self.posture_gain = damping, posture_gain
        self._jacp = np.zeros((3, model.nv))
        self._jacr = np.zeros((3, model.nv))

    def forward(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        d = self.data
        d.qpos[self.qadr] = q
        mujoco.mj_kinematics(self.model, d)
        mujoco.mj_comPos(self.model, d)
        return d.site_xpos[self.site].copy(), d.site_xmat[self.site].reshape(3, 3).copy()

    def solve(self, q0: np.ndarray, pos: np.ndarray, rot: np.ndarray, *, iterations: int = 8,
              tol: float = 1e-4) -> tuple[np.ndarray, float]:
        """Joint vector near ``q0`` reaching (pos, rot); also the final position error (m)."""
        q = q0.astype(np.float64).copy()
        lam2 = self.damping**2
        err_norm = np.inf
        for _ in range(iterations):
            p, r = self.forward(q)
            e = np.concatenate([pos - p, orientation_error(rot, r)])
            err_norm = float(np.linalg.norm(e[:3]))
            if err_norm < tol and np.linalg.norm(e[3:]) < 10 * tol:
                break
            mujoco.mj_jacSite(self.model, self.data, self._jacp, self._jacr, self.site)
            jac = np.vstack([self._jacp[:, self.vadr], self._jacr[:, self.vadr]])
            jjt = jac @ jac.T + lam2 * np.eye(6)
            pinv = jac.T @ np.linalg.solve(jjt, np.eye(6))
            dq = pinv @ e
            null = np.eye(len(q)) - pinv @ jac
            dq += null @ (self.posture_gain * (self.posture - q))
            q = np.clip(q + dq, self.lower, self.upper)
        return q, err_norm
