"""The simulated robot: a Panda on a table in MuJoCo, driven one control tick at a time.

:class:`MujocoRobot` implements :class:`vita_e.robot.protocol.Robot`. Per tick
it validates the action, turns it into a joint command within velocity and
acceleration limits (:mod:`vita_e.robot.motion`), runs the physics substeps
with the servo setpoint interpolated across the tick, checks the physics for
instability, and records the executed motion on the action stack.

Action rule (stated once, enforced here):

* wrong shape, non-numeric, NaN or inf -> **rejected**, logged, and the robot
  performs ``config.bad_action_stop`` (category 2 by default);
* a joint target more than ``config.reject_margin`` rad beyond its position
  limit -> **rejected** the same way (a policy that far off is broken);
* a joint target within that margin beyond the limit, or a gripper command
  outside [0, 1] -> **clipped** to the limit, logged, executed;
* a target farther than one tick at the velocity limit -> executed at the
  velocity/acceleration limit (logged as clipped), reached over later ticks.
"""

from __future__ import annotations

import dataclasses
import logging
import math
import threading
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field

import mujoco
import numpy as np

from vita_e.errors import InputError
from vita_e.robot.action_stack import (
    ActionStack,
    RetractionPlanner,
    RetractionState,
    StackEntry,
)
from vita_e.robot.assets import (
    FINGER_ACTUATORS,
    FINGER_JOINTS,
    GRASP_SITE,
    ROBOT_PREFIX,
    WRIST_CAMERA,
)
from vita_e.robot.embodiment import PANDA, EmbodimentSpec
from vita_e.robot.motion import JointCommand, brake, brake_time, track
from vita_e.robot.protocol import (
    ActionStatus,
    Observation,
    RobotEvent,
    RobotMode,
    StopCategory,
    TickReport,
)
from vita_e.robot.render import CameraRenderer
from vita_e.robot.scene import (
    CATALOGUE,
    FRONT_CAMERA,
    CameraConfig,
    SceneConfig,
    build_scene_spec,
)

log = logging.getLogger(__name__)


def _mujoco_warning(message: str) -> None:
    log.warning("mujoco: %s", message.strip())


# MuJoCo's default handler appends to ./MUJOCO_LOG.TXT; send warnings to logging
# instead (instability is also detected from the warning counters, see _instability)
if mujoco.get_mju_user_warning() is None:
    mujoco.set_mju_user_warning(_mujoco_warning)

FINGER_OPEN = 0.04  # m per finger (the model's finger range)
_INSTABILITY_WARNINGS = (
    mujoco.mjtWarning.mjWARN_BADQACC,
    mujoco.mjtWarning.mjWARN_BADQVEL,
    mujoco.mjtWarning.mjWARN_BADQPOS,
    mujoco.mjtWarning.mjWARN_CONTACTFULL,
    mujoco.mjtWarning.mjWARN_CNSTRFULL,
)


@dataclass(frozen=True)
class RobotConfig:
    """Tunables of the simulated robot; defaults are the documented behaviour."""

    control_hz: float = 20.0
    physics_dt: float = 0.002
    cameras: CameraConfig = field(default_factory=CameraConfig)
    bad_action_stop: StopCategory = StopCategory.CONTROLLED
    reject_margin: float = 0.2  # rad beyond a position limit: reject instead of clip
    retraction_speed: float = 0.5  # fraction of the velocity limits
    retraction_tolerance: float = 0.02  # rad, max joint error at the end of retraction
    retraction_timeout_s: float = 60.0
    gripper_settle_ticks: int = 10  # arm waits while the fingers open/close in retraction
    home_speed: float = 0.5  # fraction of the velocity limits
    unstable_joint_speed_factor: float = 4.0  # |qdot| > factor * vmax => instability
    unstable_object_speed: float = 5.0  # m/s for any free object => instability
    event_log_size: int = 10_000

    def __post_init__(self) -> None:
        if not 1.0 <= self.control_hz <= 1000.0:
            raise InputError(f"robot config: control_hz={self.control_hz} must be in [1, 1000]")
        if not 1e-4 <= self.physics_dt <= 0.01:
            raise InputError(f"robot config: physics_dt={self.physics_dt} must be in [1e-4, 0.01]")
        n = 1.0 / (self.control_hz * self.physics_dt)
        if abs(n - round(n)) > 1e-6 or round(n) < 1:
            raise InputError(f"robot config: control period 1/{self.control_hz} s is not a whole "
                             f"number of physics steps of {self.physics_dt} s")
        for name in ("retraction_speed", "home_speed"):
            if not 0.0 < getattr(self, name) <= 1.0:
                raise InputError(f"robot config: {name}={getattr(self, name)} must be in (0, 1]")

    @property
    def substeps(self) -> int:
        return round(1.0 / (self.control_hz * self.physics_dt))

    @property
    def dt(self) -> float:
        return 1.0 / self.control_hz


@dataclass(frozen=True, eq=False)
class MujocoSnapshot:
    """What :meth:`MujocoRobot.render_snapshot` renders: a private copy of the physics
    state and the image-less observation taken with it."""

    model: mujoco.MjModel
    data: mujoco.MjData
    observation: Observation


class MujocoRobot:
    """Simulated arm + tabletop scene. Not thread-safe: drive it from one loop (only
    :meth:`render_snapshot` may run on another thread, the camera thread)."""

    def __init__(self, scene: SceneConfig, embodiment: EmbodimentSpec = PANDA,
                 config: RobotConfig | None = None) -> None:
        self._emb = embodiment
        self.config = config or RobotConfig()
        lim = embodiment.arrays()
        self._lower, self._upper = lim["lower"], lim["upper"]
        self._vmax, self._amax, self._home = lim["vmax"], lim["amax"], lim["home"]
        self._renderer: CameraRenderer | None = None
        # snapshots (SnapshotCamera): spare MjData to copy into, and one renderer per
        # rendering thread (a GL context is used by one thread at a time)
        self._snapshot_data: list[mujoco.MjData] = []
        self._snapshot_renderers = threading.local()
        # called after every physics step (measurements at physics resolution)
        self.substep_hook: Callable[[], None] | None = None
        self.scene = scene
        self._build(scene)
        self.events: deque[RobotEvent] = deque(maxlen=self.config.event_log_size)
        self.reset()

    # ----------------------------------------------------------------- setup
    def _build(self, scene: SceneConfig) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
        self._snapshot_data = []
        spec = build_scene_spec(scene, self._emb, self.config.cameras,
                                physics_dt=self.config.physics_dt)
        self.model = spec.compile()
        self.data = mujoco.MjData(self.model)
        m = self.model
        joints = [m.joint(ROBOT_PREFIX + n) for n in self._emb.joint_names]
        self._qadr = np.array([j.qposadr[0] for j in joints])
        self._vadr = np.array([j.dofadr[0] for j in joints])
        self._act = np.array([m.actuator(ROBOT_PREFIX + n).id for n in self._emb.joint_names])
        # velocity feed-forward: a position servo with kp, kv tracks (q_ref, v_ref)
        # exactly when its setpoint is q_ref + (kv / kp) * v_ref
        kp = m.actuator_gainprm[self._act, 0]
        kv = -m.actuator_biasprm[self._act, 2]
        self._ff = kv / kp
        # holding brakes (category 0 and 1 stops): dry friction at each joint's torque
        # limit, solved as a constraint. The servo alone cannot hold every pose: once its
        # damping saturates at the torque limit it acts explicitly, and where two joints
        # are nearly coaxial (shoulder near 0) their anti-phase motion has so little
        # inertia that it chatters at +-0.8 rad/s for good instead of coming to rest.
        self._free_friction = m.dof_frictionloss[self._vadr].copy()
        self._brake_torque = m.actuator_forcerange[self._act, 1].copy()
        # a stiff brake: the joints' friction constraint reaches its force within two
        # physics steps (the shipped arm has no joint friction of its own to soften)
        m.dof_solref[self._vadr, 0] = 2 * m.opt.timestep
        self._finger_q = np.array([m.joint(ROBOT_PREFIX + n).qposadr[0] for n in FINGER_JOINTS])
        self._finger_act = np.array([m.actuator(ROBOT_PREFIX + n).id for n in FINGER_ACTUATORS])
        self.grasp_site = m.site(ROBOT_PREFIX + GRASP_SITE).id
        self.finger_bodies = (m.body(ROBOT_PREFIX + "leftfinger").id,
                              m.body(ROBOT_PREFIX + "rightfinger").id)
        self._free_objects = [
            (p.name, m.body(p.name).id) for p in scene.objects if CATALOGUE[p.name].movable
        ]
        self.cameras: dict[str, tuple[str, tuple[int, int]]] = {
            FRONT_CAMERA: (FRONT_CAMERA, self.config.cameras.front_size)}
        if self.config.cameras.wrist_size is not None:
            self.cameras[WRIST_CAMERA] = (ROBOT_PREFIX + WRIST_CAMERA,
                                          self.config.cameras.wrist_size)

    def reset(self, scene: SceneConfig | None = None) -> None:
        """Back to the home pose in ``scene`` (or the current scene), time zero."""
        if scene is not None and scene != self.scene:
            self.scene = scene
            self._build(scene)
        m, d = self.model, self.data
        mujoco.mj_resetData(m, d)
        d.qpos[self._qadr] = self._home
        d.qpos[self._finger_q] = FINGER_OPEN
        self._cmd = JointCommand(q=self._home.copy(), v=np.zeros(self._emb.dof))
        self._target = self._home.copy()
        self._last_target: np.ndarray | None = None
        self._gripper = 0.0
        self._write_ctrl(self._cmd.q, self._cmd.v)
        self._set_brakes(False)
        mujoco.mj_forward(m, d)
        self._save_good_state()
        self._tick = 0
        self._mode = RobotMode.READY
        self._stop_category: StopCategory | None = None
        self._decel = np.zeros(self._emb.dof)
        self.powered = True
        self.stack = ActionStack()
        self._retraction = RetractionState.IDLE
        self._planner: RetractionPlanner | None = None
        self._retraction_deadline = 0
        self._homing_done = True
        self._warnings = np.array([d.warning[w].number for w in _INSTABILITY_WARNINGS])
        self._tick_events: list[RobotEvent] = []
        self.faults: list[str] = []
        self.events.clear()
        self.task: str | None = None

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
        self._snapshot_data.clear()

    def __enter__(self) -> MujocoRobot:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # ------------------------------------------------------------ properties
    @property
    def embodiment(self) -> EmbodimentSpec:
        return self._emb

    @property
    def control_period(self) -> float:
        return self.config.dt

    @property
    def mode(self) -> RobotMode:
        return self._mode

    @property
    def tick(self) -> int:
        return self._tick

    @property
    def time(self) -> float:
        return float(self.data.time)

    @property
    def stop_category(self) -> StopCategory | None:
        return self._stop_category

    @property
    def retraction(self) -> RetractionState:
        return self._retraction

    @property
    def retraction_done(self) -> bool:
        return self._retraction is RetractionState.DONE

    @property
    def homing_done(self) -> bool:
        return self._homing_done

    @property
    def command(self) -> JointCommand:
        """The joint command of the last tick (position and velocity setpoints)."""
        return JointCommand(q=self._cmd.q.copy(), v=self._cmd.v.copy())

    @property
    def gripper_command(self) -> float:
        return self._gripper

    @property
    def qpos_indices(self) -> np.ndarray:
        """Indices of the arm joints in ``data.qpos`` (for IK on a scratch MjData)."""
        return self._qadr.copy()

    @property
    def dof_indices(self) -> np.ndarray:
        """Indices of the arm joints in ``data.qvel`` / Jacobian columns."""
        return self._vadr.copy()

    def joint_positions(self) -> np.ndarray:
        return self.data.qpos[self._qadr].copy()

    def joint_velocities(self) -> np.ndarray:
        return self.data.qvel[self._vadr].copy()

    def gripper_opening(self) -> float:
        return float(self.data.qpos[self._finger_q].sum())

    def is_stopped(self) -> bool:
        return bool(np.max(np.abs(self.data.qvel[self._vadr]))
                    < self._emb.stopped_velocity_threshold)

    # ------------------------------------------------------------ sim state
    def body_position(self, name: str) -> np.ndarray:
        return self.data.xpos[self._body_id(name)].copy()

    def body_rotation(self, name: str) -> np.ndarray:
        return self.data.xmat[self._body_id(name)].reshape(3, 3).copy()

    def body_velocity(self, name: str) -> np.ndarray:
        """Linear velocity (world frame) of a body's origin."""
        vel = np.zeros(6)
        mujoco.mj_objectVelocity(self.model, self.data, mujoco.mjtObj.mjOBJ_BODY,
                                 self._body_id(name), vel, 0)
        return vel[3:].copy()

    def grasp_pose(self) -> tuple[np.ndarray, np.ndarray]:
        return (self.data.site_xpos[self.grasp_site].copy(),
                self.data.site_xmat[self.grasp_site].reshape(3, 3).copy())

    def touching(self, body_a: int, body_b: int) -> bool:
        """Any active contact between the two bodies' geoms."""
        d, m = self.data, self.model
        for i in range(d.ncon):
            c = d.contact[i]
            ba, bb = m.geom_bodyid[c.geom1], m.geom_bodyid[c.geom2]
            if (ba == body_a and bb == body_b) or (ba == body_b and bb == body_a):
                return True
        return False

    def fingers_touching(self, name: str) -> tuple[bool, bool]:
        bid = self._body_id(name)
        return (self.touching(self.finger_bodies[0], bid),
                self.touching(self.finger_bodies[1], bid))

    def _body_id(self, name: str) -> int:
        try:
            return self.model.body(name).id
        except KeyError:
            raise InputError(f"scene: no body named {name!r} (objects here: "
                             f"{', '.join(self.scene.object_names) or 'none'})") from None

    # ----------------------------------------------------------- observation
    def observe(self, *, render: bool = True) -> Observation:
        images: dict[str, np.ndarray] = {}
        if render:
            if self._renderer is None:
                self._renderer = CameraRenderer(self.model)
            for key, (cam, size) in self.cameras.items():
                img = self._renderer.render(self.data, cam, size)
                img.setflags(write=False)
                images[key] = img
        state = np.append(self.data.qpos[self._qadr], self.gripper_opening())
        vel = self.data.qvel[self._vadr].copy()
        state.setflags(write=False)
        vel.setflags(write=False)
        return Observation(images=images, state=state, velocity=vel, time=self.time,
                           tick=self._tick, mode=self._mode, stopped=self.is_stopped())

    # ---------------------------------------------------------------- events

    def snapshot(self) -> MujocoSnapshot:
        """The physics state copied now, for :meth:`render_snapshot` on another thread
        (:class:`~vita_e.robot.protocol.SnapshotCamera`): one ``mj_copyData``, ~15 us."""
        data = self._snapshot_data.pop() if self._snapshot_data else mujoco.MjData(self.model)
        mujoco.mj_copyData(data, self.model, self.data)
        return MujocoSnapshot(self.model, data, self.observe(render=False))

    def render_snapshot(self, snapshot: object) -> Observation:
        """The images of ``snapshot`` (pixel for pixel what ``observe`` gave at that tick);
        each calling thread renders with its own GL context."""
        if not isinstance(snapshot, MujocoSnapshot):
            raise TypeError(f"not a snapshot of a MujocoRobot: {type(snapshot).__name__}")
        local = self._snapshot_renderers
        renderer: CameraRenderer | None = getattr(local, "renderer", None)
        if renderer is None or getattr(local, "model", None) is not snapshot.model:
            if renderer is not None:
                renderer.close()
            renderer = local.renderer = CameraRenderer(snapshot.model)
            local.model = snapshot.model
        images: dict[str, np.ndarray] = {}
        for key, (cam, size) in self.cameras.items():
            img = renderer.render(snapshot.data, cam, size)
            img.setflags(write=False)
            images[key] = img
        if snapshot.model is self.model:  # the scene was not rebuilt meanwhile: reuse it
            self._snapshot_data.append(snapshot.data)
        return dataclasses.replace(snapshot.observation, images=images)

    def _event(self, kind: str, detail: str = "", level: int = logging.INFO) -> None:
        ev = RobotEvent(tick=self._tick, time=self.time, kind=kind, detail=detail)
        self.events.append(ev)
        self._tick_events.append(ev)
        log.log(level, "robot %s tick=%d %s", kind, self._tick, detail)

    # ------------------------------------------------------------- commands
    def stop(self, category: int | StopCategory) -> None:
        try:
            cat = StopCategory(int(category))
        except (ValueError, TypeError):
            raise InputError(f"robot stop: category {category!r} must be 0, 1 or 2") from None
        if self._mode is RobotMode.STOPPED and self._stop_category is not None \
                and self._stop_category <= cat:
            return  # already stopped at least this hard
        if self._mode is RobotMode.STOPPING and self._stop_category is not None \
                and self._stop_category <= cat:
            return  # a controlled stop is already under way
        if self._mode in (RobotMode.RETRACTING, RobotMode.HOMING):
            if self._mode is RobotMode.RETRACTING:
                self._retraction = RetractionState.ABORTED
                self._planner = None
                self._event("retraction_aborted", f"by category {int(cat)} stop")
            else:
                self._homing_done = False
        self._stop_category = cat
        self._event("stop_commanded", f"category {int(cat)}")
        if cat is StopCategory.IMMEDIATE:
            # zero commanded velocity now: hold the measured position
            self._cmd = JointCommand(q=self.data.qpos[self._qadr].copy(),
                                     v=np.zeros(self._emb.dof))
            self._target = self._cmd.q.copy()
            self._write_ctrl(self._cmd.q, self._cmd.v)
            self._set_brakes(True)
            self._mode = RobotMode.STOPPED
            self._event("stop_velocity_zero", "category 0")
            return
        t = brake_time(self._cmd.v, self._amax)
        if t <= 0.0:
            self._mode = RobotMode.STOPPED
            self._target = self._cmd.q.copy()
            self._event("stop_velocity_zero", f"category {int(cat)}")
            self._stopped_hook()
            return
        self._decel = np.abs(self._cmd.v) / t
        self._mode = RobotMode.STOPPING

    def _stopped_hook(self) -> None:
        if self._stop_category is StopCategory.CONTROLLED_POWER_OFF:
            self.powered = False  # the servo holds the position and the brakes engage
            self._set_brakes(True)

    def _set_brakes(self, engaged: bool) -> None:
        self.model.dof_frictionloss[self._vadr] = (self._brake_torque if engaged
                                                   else self._free_friction)
        self.brakes_engaged = engaged

    def resume(self) -> bool:
        if self._mode is not RobotMode.STOPPED:
            return self._mode is RobotMode.READY
        self._mode = RobotMode.READY
        self._stop_category = None
        self.powered = True
        self._set_brakes(False)
        self._target = self._cmd.q.copy()
        self._event("resumed")
        return True

    def begin_task(self, instruction: str) -> None:
        self.task = instruction
        self._clear_stack("task began")

    def end_task(self) -> None:
        self.task = None
        self._clear_stack("task ended")

    def _clear_stack(self, why: str) -> None:
        self.stack.clear()
        self._event("stack_cleared", why)

    def start_retraction(self) -> bool:
        if not self._may_start_motion("retraction"):
            return False
        origin = self.stack.origin
        if origin is None:
            origin = (self._cmd.q.copy(), self._gripper)
        budget = self._vmax * self.config.retraction_speed * self.config.dt
        self._planner = RetractionPlanner(self.stack, budget, self.config.gripper_settle_ticks,
                                          origin[0], origin[1])
        self._retraction = RetractionState.BRAKING
        t = brake_time(self._cmd.v, self._amax)
        self._decel = np.abs(self._cmd.v) / t if t > 0 else np.zeros(self._emb.dof)
        self._mode = RobotMode.RETRACTING
        self._retraction_deadline = self._tick + math.ceil(
            self.config.retraction_timeout_s * self.config.control_hz)
        self._event("retraction_started", f"{len(self.stack)} stack entries")
        return True

    def home(self) -> bool:
        if not self._may_start_motion("homing"):
            return False
        self._mode = RobotMode.HOMING
        self._homing_done = False
        self._clear_stack("homing")
        self._event("homing_started")
        return True

    def _may_start_motion(self, what: str) -> bool:
        if self._mode is RobotMode.READY:
            return True
        if self._mode is RobotMode.STOPPED and self._stop_category is StopCategory.CONTROLLED:
            self.resume()
            return True
        self._event(f"{what}_refused", f"mode {self._mode.value}"
                    + (f" category {int(self._stop_category)}" if self._stop_category is not None
                       else ""), logging.WARNING)
        return False

    # ------------------------------------------------------------ one tick
    def _validate(self, action: object) -> tuple[ActionStatus, np.ndarray | None, float, str]:
        n = self._emb.action_dim
        try:
            a = np.asarray(action, dtype=np.float64)
        except (TypeError, ValueError):
            return ActionStatus.REJECTED, None, 0.0, "not numeric"
        if a.shape != (n,):
            return ActionStatus.REJECTED, None, 0.0, f"shape {a.shape}, expected ({n},)"
        if not np.all(np.isfinite(a)):
            bad = [self._emb.action_names[i] for i in np.flatnonzero(~np.isfinite(a))]
            return ActionStatus.REJECTED, None, 0.0, f"non-finite entries {bad}"
        q = a[: self._emb.dof]
        beyond = np.maximum(self._lower - q, q - self._upper)
        worst = int(np.argmax(beyond))
        if beyond[worst] > self.config.reject_margin:
            return (ActionStatus.REJECTED, None, 0.0,
                    f"{self._emb.joint_names[worst]} target {q[worst]:.3f} rad is "
                    f"{beyond[worst]:.3f} rad beyond its limit (margin {self.config.reject_margin})")
        status, notes = ActionStatus.EXECUTED, []
        qc = np.clip(q, self._lower, self._upper)
        if np.any(qc != q):
            status = ActionStatus.CLIPPED
            notes.append("position limit: " + ", ".join(
                self._emb.joint_names[i] for i in np.flatnonzero(qc != q)))
        g = float(a[-1])
        gc = min(max(g, 0.0), 1.0)
        if gc != g:
            status = ActionStatus.CLIPPED
            notes.append(f"gripper {g:.3f} -> {gc:.0f}")
        step = np.abs(qc - self._cmd.q)
        over = step > self._vmax * self.config.dt + 1e-9
        if np.any(over):
            status = ActionStatus.CLIPPED
            notes.append("velocity limit: " + ", ".join(
                self._emb.joint_names[i] for i in np.flatnonzero(over)))
        return status, qc, gc, "; ".join(notes)

    def step(self, action: np.ndarray | None = None) -> TickReport:
        self._tick_events = []
        status = ActionStatus.NONE
        if action is not None:
            if self._mode is RobotMode.READY:
                status, q, g, why = self._validate(action)
                if status is ActionStatus.REJECTED:
                    self.faults.append(f"bad action: {why}")
                    self._event("action_rejected", why, logging.WARNING)
                    self.stop(self.config.bad_action_stop)
                else:
                    assert q is not None
                    self._target, self._gripper = q, g
                    if status is ActionStatus.CLIPPED:
                        self._event("action_clipped", why, logging.DEBUG)
            else:
                status = ActionStatus.REFUSED
                self._event("action_refused", f"mode {self._mode.value}", logging.DEBUG)

        old, g_old = self._cmd, self._gripper
        new = self._next_command()
        record = self._mode in (RobotMode.READY, RobotMode.STOPPING)
        self._simulate(old, new)
        if record:
            self.stack.push(StackEntry(q_before=old.q, q_after=new.q, gripper_before=g_old,
                                       gripper_after=self._gripper, tick=self._tick))
        self._tick += 1
        self._post_tick()
        return TickReport(tick=self._tick, time=self.time, mode=self._mode,
                          action_status=status, retraction=self._retraction,
                          events=tuple(self._tick_events))

    def _next_command(self) -> JointCommand:
        dt = self.config.dt
        mode = self._mode
        if mode not in (RobotMode.READY, RobotMode.HOMING, RobotMode.RETRACTING):
            self._last_target = None
        if mode is RobotMode.READY:
            return self._track(self._target, self._vmax)
        if mode is RobotMode.STOPPING:
            new = brake(self._cmd, self._decel, dt)
            if not np.any(new.v):
                self._mode = RobotMode.STOPPED
                self._target = new.q.copy()
                self._event("stop_velocity_zero", f"category {int(self._stop_category or 0)}")
                self._stopped_hook()
            return new
        if mode is RobotMode.STOPPED:
            return JointCommand(q=self._cmd.q, v=np.zeros(self._emb.dof))
        if mode is RobotMode.HOMING:
            return self._track(self._home, self._vmax * self.config.home_speed)
        # RETRACTING
        assert self._planner is not None
        if self._retraction is RetractionState.BRAKING:
            new = brake(self._cmd, self._decel, dt)
            # braking is real executed motion: it is undone by the retraction too
            self.stack.push(StackEntry(q_before=self._cmd.q, q_after=new.q,
                                       gripper_before=self._gripper,
                                       gripper_after=self._gripper, tick=self._tick))
            if not np.any(new.v):
                self._retraction = RetractionState.ACTIVE
            return new
        target, self._gripper = self._planner.next_target(self._cmd.q, self._gripper)
        return self._track(target, self._vmax * self.config.retraction_speed)

    def _track(self, target: np.ndarray, vmax: np.ndarray) -> JointCommand:
        """Follow ``target``; its speed is estimated from the previous tick's target."""
        prev = self._last_target if self._last_target is not None else target
        self._last_target = target.copy()
        v_target = (target - prev) / self.config.dt
        return track(self._cmd, target, vmax, self._amax, self.config.dt, v_target)

    def _write_ctrl(self, q_ref: np.ndarray, v_ref: np.ndarray) -> None:
        self.data.ctrl[self._act] = q_ref + self._ff * v_ref
        self.data.ctrl[self._finger_act] = (1.0 - self._gripper) * FINGER_OPEN

    def _simulate(self, old: JointCommand, new: JointCommand) -> None:
        m, d = self.model, self.data
        n = self.config.substeps
        v_ref = (new.q - old.q) / self.config.dt
        for k in range(1, n + 1):
            self._write_ctrl(old.q + (new.q - old.q) * (k / n), v_ref)
            mujoco.mj_step(m, d)
            if self.substep_hook is not None:
                self.substep_hook()
        self._cmd = new
        self._write_ctrl(new.q, new.v)
        why = self._instability()
        if not why:
            self._save_good_state()
        else:
            # roll back to the last state that passed the checks, then hold there
            d.time, d.qpos[:], d.qvel[:], d.act[:], d.qacc_warmstart[:] = self._good
            mujoco.mj_forward(m, d)
            self.faults.append(f"physics unstable: {why}")
            self._event("physics_unstable", why, logging.ERROR)
            if self._mode is RobotMode.STOPPED:  # already stopped: re-hold where we are
                self._stop_category = None
            self.stop(StopCategory.IMMEDIATE)

    def _save_good_state(self) -> None:
        d = self.data
        self._good = (d.time, d.qpos.copy(), d.qvel.copy(), d.act.copy(),
                      d.qacc_warmstart.copy())

    def _instability(self) -> str:
        d = self.data
        counts = np.array([d.warning[w].number for w in _INSTABILITY_WARNINGS])
        if np.any(counts > self._warnings):
            names = [w.name for w, c, o in zip(_INSTABILITY_WARNINGS, counts, self._warnings,
                                               strict=True) if c > o]
            self._warnings = counts
            return "MuJoCo warning " + ", ".join(names)
        if not (np.all(np.isfinite(d.qpos)) and np.all(np.isfinite(d.qvel))):
            return "non-finite state"
        qd = np.abs(d.qvel[self._vadr])
        lim = self._vmax * self.config.unstable_joint_speed_factor
        if np.any(qd > lim):
            j = int(np.argmax(qd / lim))
            return f"{self._emb.joint_names[j]} speed {qd[j]:.1f} rad/s > {lim[j]:.1f}"
        for name, bid in self._free_objects:
            speed = float(np.linalg.norm(d.cvel[bid, 3:]))
            if speed > self.config.unstable_object_speed:
                return f"object {name} speed {speed:.1f} m/s"
        return ""

    def _command_still(self) -> bool:
        return bool(np.max(np.abs(self._cmd.v)) < 1e-3)

    def _post_tick(self) -> None:
        if self._mode is RobotMode.RETRACTING and self._retraction is RetractionState.ACTIVE:
            assert self._planner is not None
            err = float(np.max(np.abs(self.data.qpos[self._qadr] - self._planner.origin)))
            if (self._planner.exhausted and err < self.config.retraction_tolerance
                    and self.is_stopped() and self._command_still()):
                self._retraction = RetractionState.DONE
                self._mode = RobotMode.READY
                self._target = self._cmd.q.copy()
                self._planner = None
                self._clear_stack("retraction done")
                self._event("retraction_done", f"max joint error {err:.4f} rad")
            elif self._tick >= self._retraction_deadline:
                self._retraction = RetractionState.FAILED
                self._planner = None
                self._event("retraction_failed", f"max joint error {err:.4f} rad",
                            logging.ERROR)
                self.stop(StopCategory.CONTROLLED)
        elif self._mode is RobotMode.HOMING:
            err = float(np.max(np.abs(self.data.qpos[self._qadr] - self._home)))
            if err < self.config.retraction_tolerance and self.is_stopped() \
                    and self._command_still():
                self._mode = RobotMode.READY
                self._homing_done = True
                self._target = self._cmd.q.copy()
                self._event("homing_done", f"max joint error {err:.4f} rad")
