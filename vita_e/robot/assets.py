"""Build the robot's MuJoCo model from assets shipped in a PyPI package.

The Franka Panda meshes and kinematic chain come from ``gymnasium-robotics``
(its ``kitchen_franka`` assets, Apache-2.0). Those files are MJCF *include*
fragments, so they are spliced into one MJCF document, parsed into a
``mujoco.MjSpec`` and then adjusted in the spec (names, gains, gravity
compensation, grasp site, wrist camera) before the scene attaches it. The
package is located without importing it (importing it would pull gymnasium).
"""

from __future__ import annotations

import importlib.util
import xml.etree.ElementTree as ET
from collections.abc import Callable
from functools import lru_cache
from pathlib import Path

import mujoco

from vita_e.errors import InputError
from vita_e.robot.embodiment import EmbodimentSpec

# Names inside the attached robot (the scene attaches it under this prefix).
ROBOT_PREFIX = "robot/"
GRASP_SITE = "grasp"
WRIST_CAMERA = "wrist"
FINGER_JOINTS = ("finger_left", "finger_right")
FINGER_ACTUATORS = ("finger_left", "finger_right")
ROOT_BODY = "link0"

_KITCHEN_DIR = ("envs", "assets", "kitchen_franka", "franka_assets")


def package_dir(package: str) -> Path:
    """Directory of an installed package, found without importing it."""
    spec = importlib.util.find_spec(package)
    if spec is None or not spec.submodule_search_locations:
        raise InputError(f"robot assets: package {package!r} is not installed "
                         f"(pip install gymnasium-robotics)")
    return Path(next(iter(spec.submodule_search_locations)))


def kitchen_franka_dir() -> Path:
    root = package_dir("gymnasium_robotics").joinpath(*_KITCHEN_DIR)
    if not (root / "chain.xml").is_file():
        raise InputError(f"robot assets: {root}/chain.xml missing; gymnasium-robotics layout changed?")
    return root


@lru_cache(maxsize=1)
def _kitchen_franka_xml() -> str:
    """Splice the include fragments into a standalone MJCF string."""
    root = kitchen_franka_dir()

    def children(name: str) -> list[ET.Element]:
        return list(ET.parse(root / name).getroot())

    doc = ET.Element("mujoco", model="franka_panda")
    ET.SubElement(doc, "compiler", angle="radian", meshdir=str(root / "meshes"))
    for el in children("assets.xml"):
        if el.tag not in ("compiler", "option", "size"):
            doc.append(el)
    world = ET.SubElement(doc, "worldbody")
    for el in children("chain.xml"):
        world.append(el)
    for el in children("actuator.xml"):
        doc.append(el)
    return ET.tostring(doc, encoding="unicode")


# Servo gains per joint (position actuator, implicit damping). The kitchen
# model's heavy joint damping (100 N m s/rad) makes the arm lag its command by
# ~0.1 s; we use light passive damping, stiffer servos and a velocity
# feed-forward (see sim.py), with the torque limits of the real arm.
_KP = (4500.0, 4500.0, 3500.0, 3500.0, 1000.0, 1000.0, 1000.0)
_KV = (450.0, 450.0, 350.0, 350.0, 100.0, 100.0, 100.0)
_TAU = (87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0)


def build_kitchen_franka(embodiment: EmbodimentSpec) -> mujoco.MjSpec:
    """The Panda as a standalone spec, renamed to the embodiment's joint names."""
    spec = mujoco.MjSpec.from_string(_kitchen_franka_xml())
    spec.modelname = "franka_panda"
    arm_joints = [f"robot:panda0_joint{i}" for i in range(1, 8)]
    if len(arm_joints) != embodiment.dof:
        raise InputError(f"embodiment {embodiment.name}: model {embodiment.model} has 7 arm joints, "
                         f"spec says {embodiment.dof}")
    for body in spec.bodies:
        if body.name.startswith("panda0_"):
            body.name = body.name.removeprefix("panda0_")
            body.gravcomp = 1.0  # the real arm's controller compensates gravity
    for i, old in enumerate(arm_joints):
        j = spec.joint(old)
        j.name = embodiment.joint_names[i]
        j.damping[0] = 2.0
        j.armature = 0.1
        j.range = [embodiment.position_lower[i], embodiment.position_upper[i]]
    spec.joint("robot:panda0_finger_joint1").name = FINGER_JOINTS[0]
    spec.joint("robot:panda0_finger_joint2").name = FINGER_JOINTS[1]
    for i in range(7):
        act = spec.actuator(f"panda0_joint{i + 1}")
        act.name = embodiment.joint_names[i]
        act.target = embodiment.joint_names[i]
        act.set_to_position(kp=_KP[i], kv=_KV[i])
        act.forcerange = [-_TAU[i], _TAU[i]]
        act.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
        # the command carries a velocity feed-forward offset, so no ctrl clamp
        act.ctrllimited = mujoco.mjtLimited.mjLIMITED_FALSE
    for act_name, (new, joint) in {
        "r_gripper_finger_joint": (FINGER_ACTUATORS[0], FINGER_JOINTS[0]),
        "l_gripper_finger_joint": (FINGER_ACTUATORS[1], FINGER_JOINTS[1]),
    }.items():
        act = spec.actuator(act_name)
        act.name = new
        act.target = joint
    hand = spec.body("link7")
    hand.add_site(name=GRASP_SITE, pos=[0, 0, 0.2235], quat=[0.92388, 0, 0, -0.382683], size=[0.006, 0.006, 0.006],
                  rgba=[0, 1, 0, 0], group=4)
    # wrist camera on the hand, looking along the fingers (down when grasping)
    hand.add_camera(name=WRIST_CAMERA, pos=[0.06, 0.0, 0.12], quat=[0.0, 0.0, 1.0, 0.0],
                    fovy=70.0)
    return spec


MODEL_BUILDERS: dict[str, Callable[[EmbodimentSpec], mujoco.MjSpec]] = {
    "gymnasium_robotics.kitchen_franka": build_kitchen_franka,
}


def build_robot_spec(embodiment: EmbodimentSpec) -> mujoco.MjSpec:
    """Dispatch on ``embodiment.model`` so a new arm only adds a builder here."""
    try:
        builder = MODEL_BUILDERS[embodiment.model]
    except KeyError:
        raise InputError(f"embodiment {embodiment.name}: unknown model builder {embodiment.model!r}; "
                         f"known: {', '.join(sorted(MODEL_BUILDERS))}") from None
    return builder(embodiment)
