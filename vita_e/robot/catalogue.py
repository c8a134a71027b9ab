"""The table, the objects and their geometry: what the scene builds and what the tasks'
success predicates measure. No simulator here, so that looking a task or an object up
(the controller's data, the robot client) does not load MuJoCo."""

from __future__ import annotations

from dataclasses import dataclass

from vita_e.errors import InputError

TABLE_Z = 0.75  # height of the table top (world z); the arm is mounted on it
TABLE_HALF = (0.55, 0.6, 0.375)  # half extents of the table box
TABLE_CENTER_X = 0.35
FRONT_CAMERA = "front"
GAP = 0.05  # m of free table between neighbouring objects (room for the fingers)
# Region where objects are placed (world x/y; the arm base is at the origin).
WORKSPACE_X = (0.33, 0.70)
WORKSPACE_Y = (-0.32, 0.32)


@dataclass(frozen=True)
class ObjectKind:
    """Geometry and role of one catalogue object."""

    name: str
    footprint: float  # radius of the disc the object occupies on the table (m)
    movable: bool  # free joint (can be grasped) or fixed to the table
    height: float  # total height above the table (m)
    distractor: bool = False


CATALOGUE: dict[str, ObjectKind] = {
    k.name: k
    for k in (
        ObjectKind("can", footprint=0.033, movable=True, height=0.12),
        ObjectKind("toy", footprint=0.032, movable=True, height=0.075),
        ObjectKind("basket", footprint=0.115, movable=False, height=0.07),
        ObjectKind("plate", footprint=0.085, movable=False, height=0.012),
        ObjectKind("block", footprint=0.028, movable=True, height=0.04, distractor=True),
        ObjectKind("cup", footprint=0.032, movable=True, height=0.08, distractor=True),
    )
}
TASK_OBJECTS: tuple[str, ...] = ("can", "toy", "basket", "plate")
DISTRACTORS: tuple[str, ...] = tuple(k for k, v in CATALOGUE.items() if v.distractor)

# geometry constants shared with tasks/expert
CAN_RADIUS, CAN_HALF_HEIGHT = 0.033, 0.06
TOY_HALF = (0.021, 0.021, 0.02)
TOY_HEAD_RADIUS = 0.017
BASKET_INNER_HALF, BASKET_WALL, BASKET_HEIGHT = 0.08, 0.008, 0.07
PLATE_RADIUS, PLATE_HALF_HEIGHT = 0.085, 0.006


def check_object_name(name: str, where: str = "object list") -> str:
    if name not in CATALOGUE:
        raise InputError(f"{where}: unknown object {name!r}; known: {', '.join(CATALOGUE)}")
    return name
