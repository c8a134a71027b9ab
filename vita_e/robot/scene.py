"""The tabletop scene: which objects exist, where they are, and the MjSpec that holds them.

A scene is data (:class:`SceneConfig`, pydantic, so it round-trips through
dataset metadata files) and is turned into a MuJoCo model by composing the
robot's ``MjSpec`` with a table, objects and cameras. Presence and placement
are either sampled from a seed or given explicitly, so scenes where an object
is missing ("cannot execute") are as easy to make as full ones.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import mujoco
import numpy as np
from pydantic import BaseModel, ConfigDict, Field, field_validator

from vita_e.errors import InputError
from vita_e.robot.assets import ROBOT_PREFIX, ROOT_BODY, build_robot_spec
from vita_e.robot.catalogue import (  # noqa: F401 - re-exported: the scene's own names
    BASKET_HEIGHT,
    BASKET_INNER_HALF,
    BASKET_WALL,
    CAN_HALF_HEIGHT,
    CAN_RADIUS,
    CATALOGUE,
    DISTRACTORS,
    FRONT_CAMERA,
    GAP,
    PLATE_HALF_HEIGHT,
    PLATE_RADIUS,
    TABLE_CENTER_X,
    TABLE_HALF,
    TABLE_Z,
    TASK_OBJECTS,
    TOY_HALF,
    TOY_HEAD_RADIUS,
    WORKSPACE_X,
    WORKSPACE_Y,
    ObjectKind,
    check_object_name,
)
from vita_e.robot.embodiment import EmbodimentSpec


class ObjectPlacement(BaseModel):
    """One object on the table: catalogue name, table position (world x, y, m), yaw (rad)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    name: str
    x: float
    y: float
    yaw: float = 0.0

    @field_validator("name")
    @classmethod
    def _known(cls, v: str) -> str:
        if v not in CATALOGUE:
            raise ValueError(f"unknown object {v!r}; known: {', '.join(CATALOGUE)}")
        return v


class SceneConfig(BaseModel):
    """Everything needed to rebuild a scene exactly (stored in dataset metadata)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    seed: int | None = None
    objects: tuple[ObjectPlacement, ...] = Field(default_factory=tuple)

    @field_validator("objects")
    @classmethod
    def _unique(cls, v: tuple[ObjectPlacement, ...]) -> tuple[ObjectPlacement, ...]:
        names = [o.name for o in v]
        dupes = sorted({n for n in names if names.count(n) > 1})
        if dupes:
            raise ValueError(f"object(s) listed twice: {', '.join(dupes)}")
        return v

    @property
    def object_names(self) -> tuple[str, ...]:
        return tuple(o.name for o in self.objects)

    def has(self, name: str) -> bool:
        return name in self.object_names

    def placement(self, name: str) -> ObjectPlacement:
        for o in self.objects:
            if o.name == name:
                return o
        raise InputError(f"scene: object {name!r} is not in this scene "
                         f"(present: {', '.join(self.object_names) or 'none'})")


def place_objects(names: Sequence[str], rng: np.random.Generator, *, attempts: int = 200
                  ) -> tuple[ObjectPlacement, ...]:
    """Rejection-sample non-overlapping placements for ``names`` in the workspace.

    Larger objects are placed first; gaps leave room for the open gripper.
    """
    for n in names:
        check_object_name(n)
    order = sorted(names, key=lambda n: -CATALOGUE[n].footprint)
    for _ in range(attempts):
        placed: list[ObjectPlacement] = []
        ok = True
        for n in order:
            r = CATALOGUE[n].footprint
            for _try in range(100):
                x = rng.uniform(WORKSPACE_X[0] + r * 0.5, WORKSPACE_X[1] - r * 0.3)
                y = rng.uniform(WORKSPACE_Y[0] + r, WORKSPACE_Y[1] - r)
                if all(math.hypot(x - p.x, y - p.y) >= r + CATALOGUE[p.name].footprint + GAP
                       for p in placed):
                    yaw = float(rng.uniform(-math.pi / 2, math.pi / 2))
                    placed.append(ObjectPlacement(name=n, x=float(x), y=float(y), yaw=yaw))
                    break
            else:
                ok = False
                break
        if ok:
            by_name = {p.name: p for p in placed}
            return tuple(by_name[n] for n in names)
    raise InputError(f"scene: cannot place objects {', '.join(names)} without overlap")


def make_scene(objects: Iterable[str], seed: int) -> SceneConfig:
    """A scene with exactly ``objects`` (in this order), placed from ``seed``."""
    names = [check_object_name(n) for n in objects]
    rng = np.random.default_rng(seed)
    return SceneConfig(seed=seed, objects=place_objects(names, rng))


def sample_scene(seed: int, *, required: Sequence[str] = (), p_present: float = 0.75,
                 max_distractors: int = 2) -> SceneConfig:
    """Seeded random scene: ``required`` objects always present, the other task
    objects each with probability ``p_present``, plus 0..max_distractors distractors."""
    for n in required:
        check_object_name(n, "required objects")
    rng = np.random.default_rng(seed)
    names = list(dict.fromkeys(required))
    for n in TASK_OBJECTS:
        if n not in names and rng.random() < p_present:
            names.append(n)
    k = int(rng.integers(0, max_distractors + 1)) if max_distractors > 0 else 0
    names.extend(str(d) for d in rng.permutation(DISTRACTORS)[: min(k, len(DISTRACTORS))])
    while True:
        try:
            return SceneConfig(seed=seed, objects=place_objects(names, rng))
        except InputError:
            # a crowded draw: drop the last optional object (distractors go first)
            if len(names) <= len(set(required)):
                raise
            names.pop()


def _yaw_quat(yaw: float) -> list[float]:
    return [math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)]


def look_at_quat(pos: Sequence[float], target: Sequence[float]) -> list[float]:
    """Quaternion of a MuJoCo camera (looks along -z, y up) at ``pos`` facing ``target``."""
    f = np.asarray(target, float) - np.asarray(pos, float)
    f /= np.linalg.norm(f)
    right = np.cross(f, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, f)
    mat = np.stack([right, up, -f], axis=1)
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, mat.reshape(-1))
    return quat.tolist()


def _add_object(world: mujoco.MjsBody, p: ObjectPlacement) -> None:
    z0 = TABLE_Z
    rgba_table = {
        "can": [0.8, 0.1, 0.1, 1], "toy": [1.0, 0.85, 0.1, 1], "basket": [0.55, 0.35, 0.15, 1],
        "plate": [0.95, 0.95, 0.95, 1], "block": [0.15, 0.3, 0.9, 1], "cup": [0.15, 0.7, 0.25, 1],
    }
    rgba = rgba_table[p.name]
    G = mujoco.mjtGeom
    if p.name == "can":
        b = world.add_body(name="can", pos=[p.x, p.y, z0 + CAN_HALF_HEIGHT], quat=_yaw_quat(p.yaw))
        b.add_freejoint(name="can")
        b.add_geom(name="can", type=G.mjGEOM_CYLINDER, size=[CAN_RADIUS, CAN_HALF_HEIGHT, 0],
                   rgba=rgba, mass=0.15, friction=[1.0, 0.01, 0.001])
        b.add_geom(name="can_band", type=G.mjGEOM_CYLINDER, size=[CAN_RADIUS + 0.0005, 0.015, 0],
                   pos=[0, 0, 0.02], rgba=[0.95, 0.95, 0.95, 1], contype=0, conaffinity=0, mass=0)
    elif p.name == "toy":
        b = world.add_body(name="toy", pos=[p.x, p.y, z0 + TOY_HALF[2]], quat=_yaw_quat(p.yaw))
        b.add_freejoint(name="toy")
        b.add_geom(name="toy", type=G.mjGEOM_BOX, size=list(TOY_HALF), rgba=rgba, mass=0.06,
                   friction=[1.0, 0.01, 0.001])
        b.add_geom(name="toy_head", type=G.mjGEOM_SPHERE, size=[TOY_HEAD_RADIUS, 0, 0],
                   pos=[0.004, 0, TOY_HALF[2] + TOY_HEAD_RADIUS - 0.004], rgba=rgba, mass=0.01)
        b.add_geom(name="toy_beak", type=G.mjGEOM_BOX, size=[0.008, 0.006, 0.004],
                   pos=[0.022, 0, TOY_HALF[2] + TOY_HEAD_RADIUS - 0.006],
                   rgba=[1.0, 0.45, 0.0, 1], contype=0, conaffinity=0, mass=0)
    elif p.name == "basket":
        b = world.add_body(name="basket", pos=[p.x, p.y, z0], quat=_yaw_quat(p.yaw))
        h, w, t = BASKET_HEIGHT / 2, BASKET_INNER_HALF, BASKET_WALL / 2
        b.add_geom(name="basket_floor", type=G.mjGEOM_BOX, size=[w + 2 * t, w + 2 * t, t],
                   pos=[0, 0, t], rgba=rgba)
        for i, (dx, dy) in enumerate(((1, 0), (-1, 0), (0, 1), (0, -1))):
            size = [t, w + 2 * t, h] if dx else [w + 2 * t, t, h]
            b.add_geom(name=f"basket_wall{i}", type=G.mjGEOM_BOX, size=size,
                       pos=[dx * (w + t), dy * (w + t), h], rgba=rgba)
    elif p.name == "plate":
        b = world.add_body(name="plate", pos=[p.x, p.y, z0 + PLATE_HALF_HEIGHT])
        b.add_geom(name="plate", type=G.mjGEOM_CYLINDER, size=[PLATE_RADIUS, PLATE_HALF_HEIGHT, 0],
                   rgba=rgba)
        b.add_geom(name="plate_rim", type=G.mjGEOM_CYLINDER,
                   size=[PLATE_RADIUS * 0.7, PLATE_HALF_HEIGHT + 0.0005, 0],
                   rgba=[0.8, 0.85, 0.95, 1], contype=0, conaffinity=0)
    elif p.name == "block":
        b = world.add_body(name="block", pos=[p.x, p.y, z0 + 0.02], quat=_yaw_quat(p.yaw))
        b.add_freejoint(name="block")
        b.add_geom(name="block", type=G.mjGEOM_BOX, size=[0.02, 0.02, 0.02], rgba=rgba, mass=0.05)
    elif p.name == "cup":
        b = world.add_body(name="cup", pos=[p.x, p.y, z0 + 0.04], quat=_yaw_quat(p.yaw))
        b.add_freejoint(name="cup")
        b.add_geom(name="cup", type=G.mjGEOM_CYLINDER, size=[0.03, 0.04, 0], rgba=rgba, mass=0.08)
    else:  # pragma: no cover - guarded by the catalogue
        raise AssertionError(p.name)


@dataclass(frozen=True)
class CameraConfig:
    """Image sizes; the wrist camera is optional (``wrist_size=None`` disables it)."""

    front_size: tuple[int, int] = (224, 224)  # (height, width)
    wrist_size: tuple[int, int] | None = None
    front_pos: tuple[float, float, float] = (1.35, 0.0, TABLE_Z + 0.80)
    front_target: tuple[float, float, float] = (0.40, 0.0, TABLE_Z + 0.22)
    front_fovy: float = 52.0

    def __post_init__(self) -> None:
        for label, size in (("front", self.front_size), ("wrist", self.wrist_size)):
            if size is not None and (len(size) != 2 or min(size) < 8 or max(size) > 2048):
                raise InputError(f"camera {label}: image size {size} must be two ints in 8..2048")


def build_scene_spec(scene: SceneConfig, embodiment: EmbodimentSpec,
                     cameras: CameraConfig = CameraConfig(), *, physics_dt: float = 0.002
                     ) -> mujoco.MjSpec:
    """Compose robot + table + objects + cameras into one spec (not yet compiled)."""
    spec = mujoco.MjSpec()
    spec.modelname = "vita_e_tabletop"
    spec.option.timestep = physics_dt
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    spec.option.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
    spec.option.impratio = 10.0
    sizes = [cameras.front_size] + ([cameras.wrist_size] if cameras.wrist_size else [])
    # offscreen buffer just large enough, and no multisampling: on a CPU (llvmpipe)
    # the MSAA resolve in mjr_readPixels costs more than the render itself
    spec.visual.global_.offwidth = max(s[1] for s in sizes)
    spec.visual.global_.offheight = max(s[0] for s in sizes)
    spec.visual.quality.offsamples = 0
    spec.visual.headlight.ambient = [0.35, 0.35, 0.35]
    spec.stat.center = [0.4, 0.0, TABLE_Z]
    spec.stat.extent = 1.2
    world = spec.worldbody
    G = mujoco.mjtGeom
    world.add_light(name="key", pos=[0.6, -0.8, TABLE_Z + 1.6], dir=[-0.2, 0.5, -1.0],
                    diffuse=[0.7, 0.7, 0.7], castshadow=False)
    world.add_light(name="fill", pos=[-0.4, 0.6, TABLE_Z + 1.8], dir=[0.5, -0.3, -1.0],
                    diffuse=[0.4, 0.4, 0.4], castshadow=False)
    world.add_geom(name="floor", type=G.mjGEOM_PLANE, size=[3, 3, 0.1], rgba=[0.3, 0.32, 0.35, 1])
    world.add_geom(name="table", type=G.mjGEOM_BOX, size=list(TABLE_HALF),
                   pos=[TABLE_CENTER_X, 0, TABLE_Z - TABLE_HALF[2]], rgba=[0.62, 0.5, 0.38, 1],
                   friction=[0.8, 0.01, 0.001])
    world.add_camera(name=FRONT_CAMERA, pos=list(cameras.front_pos),
                     quat=look_at_quat(cameras.front_pos, cameras.front_target),
                     fovy=cameras.front_fovy)
    for p in scene.objects:
        _add_object(world, p)
    robot = build_robot_spec(embodiment)
    mount = world.add_frame(pos=[0.0, 0.0, TABLE_Z])
    mount.attach_body(robot.body(ROOT_BODY), ROBOT_PREFIX, "")
    return spec
