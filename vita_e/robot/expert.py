"""Scripted expert: grasp / lift / place waypoints, DLS IK, one action per 20 Hz tick.

The expert reads privileged sim state (object poses) to plan a top-down
grasp, moves the grasp site along minimum-jerk Cartesian segments, and turns
each tick's desired pose into joint targets with :class:`vita_e.robot.ik.DLSIK`.
Its output is an ordinary action, so it goes through the same validation and
velocity/acceleration limiting as any policy's.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from vita_e.errors import InputError
from vita_e.robot.ik import DLSIK
from vita_e.robot.scene import BASKET_WALL, PLATE_HALF_HEIGHT, TABLE_Z, TOY_HALF
from vita_e.robot.sim import MujocoRobot
from vita_e.robot.tasks import Task

R_DOWN = np.diag([1.0, -1.0, -1.0])  # grasp-site frame pointing down, fingers close along y

# grasp-site height above the table per object (fingertips stay clear of the table)
GRASP_HEIGHT = {"can": 0.075, "toy": 0.043}
BOTTOM_OFFSET = {"can": 0.06, "toy": TOY_HALF[2]}  # body origin above the object's bottom
APPROACH = 0.14  # m above the grasp pose
LIFT = 0.20  # m lift after grasp
SPEED = 0.30  # m/s along segments


def rot_z(yaw: float) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def min_jerk(tau: float) -> float:
    tau = min(max(tau, 0.0), 1.0)
    return tau**3 * (10 - 15 * tau + 6 * tau**2)


@dataclass
class Segment:
    """Move to ``goal()`` (position, yaw), evaluated when the segment starts."""

    name: str
    goal: Callable[[], tuple[np.ndarray, float]]
    gripper: float
    min_duration: float
    duration: float = 0.0
    start: tuple[np.ndarray, float] | None = None
    end: tuple[np.ndarray, float] | None = None


class ScriptedExpert:
    """Produces the next action for ``task`` from the robot's current sim state."""

    def __init__(self, robot: MujocoRobot, task: Task) -> None:
        missing = task.missing_objects(robot.scene)
        if missing:
            raise InputError(f"expert: task {task.name!r} cannot execute in this scene; "
                             f"missing object(s): {', '.join(missing)}")
        self.robot, self.task = robot, task
        emb = robot.embodiment.arrays()
        self.ik = DLSIK(robot.model, robot.grasp_site, robot.qpos_indices, robot.dof_indices,
                        emb["lower"], emb["upper"], emb["home"])
        self._offset = 0.0  # grasp site height above the held object's bottom
        self.segments = self._plan()
        self._index = 0
        self._t0 = 0
        self._q = robot.command.q.copy()
        self.last_phase = "approach"  # the segment and its progress (0..1) of the last act()
        self.last_progress = 0.0

    # -------------------------------------------------------------- planning
    def _object_xy_yaw(self, name: str) -> tuple[np.ndarray, float]:
        p = self.robot.body_position(name)
        rot = self.robot.body_rotation(name)
        yaw = math.atan2(rot[1, 0], rot[0, 0])
        if name == "can":
            yaw = 0.0
        # the box is symmetric every 90 degrees: pick the grasp yaw nearest zero
        yaw = (yaw + math.pi / 4) % (math.pi / 2) - math.pi / 4
        return p[:2].copy(), yaw

    def _plan(self) -> list[Segment]:
        obj = self.task.obj
        xy, yaw = self._object_xy_yaw(obj)
        zg = TABLE_Z + GRASP_HEIGHT[obj]
        grasp = np.array([xy[0], xy[1], zg])
        above = grasp + [0, 0, APPROACH]
        lifted = grasp + [0, 0, LIFT]
        segs = [
            Segment("approach", lambda: (above, yaw), 0.0, 1.2),
            Segment("descend", lambda: (grasp, yaw), 0.0, 0.9),
            Segment("close", lambda: (grasp, yaw), 1.0, 0.7),
            Segment("lift", lambda: (lifted, yaw), 1.0, 1.0),
        ]
        if self.task.kind == "pick":
            segs.append(Segment("hold", lambda: (lifted, yaw), 1.0, 1.5))
            return segs
        target = self.task.target
        assert target is not None
        if target == "basket":
            bottom_z = TABLE_Z + BASKET_WALL + 0.015  # release just above the basket floor
        else:
            bottom_z = TABLE_Z + 2 * PLATE_HALF_HEIGHT + 0.006
        txy = self.robot.body_position(target)[:2].copy()

        def carry() -> tuple[np.ndarray, float]:
            site, _ = self.robot.grasp_pose()
            bottom = self.robot.body_position(obj)[2] - BOTTOM_OFFSET[obj]
            self._offset = float(site[2] - bottom)
            return np.array([txy[0], txy[1], lifted[2]]), yaw

        def lower() -> tuple[np.ndarray, float]:
            return np.array([txy[0], txy[1], bottom_z + self._offset]), yaw

        def up() -> tuple[np.ndarray, float]:
            return np.array([txy[0], txy[1], bottom_z + self._offset + 0.12]), yaw

        segs += [
            Segment("carry", carry, 1.0, 1.0),
            Segment("lower", lower, 1.0, 0.9),
            Segment("release", lower, 0.0, 0.6),
            Segment("retreat", up, 0.0, 0.8),
            Segment("wait", up, 0.0, 1.0),
        ]
        return segs

    # ---------------------------------------------------------------- acting
    @property
    def done(self) -> bool:
        return self._index >= len(self.segments)

    @property
    def phase(self) -> str:
        return self.segments[self._index].name if not self.done else "done"

    def _begin(self, seg: Segment) -> None:
        q = self._q
        p, r = self.ik.forward(q)
        start_yaw = math.atan2(r[1, 0], r[0, 0])
        goal_p, goal_yaw = seg.goal()
        seg.start, seg.end = (p, start_yaw), (goal_p, goal_yaw)
        dist = float(np.linalg.norm(goal_p - p))
        seg.duration = max(seg.min_duration, dist / SPEED, abs(goal_yaw - start_yaw) / 1.5)
        self._t0 = self.robot.tick

    def act(self) -> np.ndarray:
        """Action for the coming tick: ``[7 joint targets, gripper]``."""
        dt = self.robot.control_period
        if self.done:
            self.last_phase, self.last_progress = "done", 1.0
            return np.append(self._q, self.segments[-1].gripper)
        seg = self.segments[self._index]
        if seg.start is None:
            self._begin(seg)
        assert seg.start is not None and seg.end is not None
        t = (self.robot.tick - self._t0 + 1) * dt
        s = min_jerk(t / seg.duration)
        p = seg.start[0] + s * (seg.end[0] - seg.start[0])
        yaw = seg.start[1] + s * (seg.end[1] - seg.start[1])
        self._q, _ = self.ik.solve(self._q, p, rot_z(yaw) @ R_DOWN)
        action = np.append(self._q, seg.gripper)
        self.last_phase, self.last_progress = seg.name, min(t / seg.duration, 1.0)
        if t >= seg.duration - 1e-9:
            self._index += 1
        return action
