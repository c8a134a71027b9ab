"""Success predicates, judged on a fake sim state and on the real simulator."""

from __future__ import annotations

import numpy as np
import pytest

from vita_e.errors import InputError
from vita_e.robot.scene import BASKET_WALL, TABLE_Z, make_scene
from vita_e.robot.tasks import TASKS, get_task


class FakeSim:
    """Minimal SimState: bodies at given positions, fingers touching or not."""

    def __init__(self) -> None:
        self.time = 0.0
        self.pos = {"can": np.array([0.5, 0.0, TABLE_Z + 0.06]),
                    "toy": np.array([0.5, 0.1, TABLE_Z + 0.02]),
                    "basket": np.array([0.45, -0.2, TABLE_Z]),
                    "plate": np.array([0.6, 0.2, TABLE_Z + 0.006])}
        self.vel = {k: np.zeros(3) for k in self.pos}
        self.touch = (False, False)
        self.opening = 0.08

    def body_position(self, name: str) -> np.ndarray:
        return self.pos[name]

    def body_rotation(self, name: str) -> np.ndarray:
        return np.eye(3)

    def body_velocity(self, name: str) -> np.ndarray:
        return self.vel[name]

    def fingers_touching(self, name: str) -> tuple[bool, bool]:
        return self.touch

    def gripper_opening(self) -> float:
        return self.opening


def _run(monitor, sim: FakeSim, seconds: float, dt: float = 0.05) -> list[bool]:
    out = []
    for _ in range(round(seconds / dt)):
        sim.time += dt
        out.append(monitor.update(sim))
    return out


def test_pick_needs_lift_grip_and_half_a_second() -> None:
    sim = FakeSim()
    mon = get_task("pick up the can").monitor()
    sim.pos["can"] = sim.pos["can"] + [0, 0, 0.12]
    assert not any(_run(mon, sim, 1.0))  # lifted but not held: thrown, not picked
    sim.touch = (True, True)
    res = _run(mon, sim, 0.6)
    assert not any(res[:10]) and res[10]  # true once held for 0.5 s (11th tick)
    sim.pos["can"] = sim.pos["can"] - [0, 0, 0.05]  # 7 cm: too low
    mon2 = get_task("pick up the can").monitor()
    assert not any(_run(mon2, sim, 1.0))


def test_toy_in_basket_needs_inside_released_and_resting() -> None:
    sim = FakeSim()
    mon = get_task("put the toy in the basket").monitor()
    assert not any(_run(mon, sim, 1.0))  # toy on the table
    sim.pos["toy"] = sim.pos["basket"] + [0.02, -0.03, BASKET_WALL + 0.02]
    sim.touch = (True, False)
    assert not any(_run(mon, sim, 1.0))  # still touched by a finger
    sim.touch = (False, False)
    sim.vel["toy"] = np.array([0, 0, -0.3])
    assert not any(_run(mon, sim, 0.5))  # still falling
    sim.vel["toy"] = np.zeros(3)
    assert _run(mon, sim, 0.5)[-1]
    sim.pos["toy"] = sim.pos["basket"] + [0.12, 0.0, 0.03]  # outside the walls
    assert not any(_run(get_task("put the toy in the basket").monitor(), sim, 1.0))


def test_can_on_plate() -> None:
    sim = FakeSim()
    mon = get_task("put the can on the plate").monitor()
    sim.pos["can"] = sim.pos["plate"] + [0.01, 0.0, 0.006 + 0.06]
    assert _run(mon, sim, 0.5)[-1]
    sim.pos["can"] = sim.pos["plate"] + [0.09, 0.0, 0.006 + 0.06]  # off the edge
    assert not any(_run(get_task("put the can on the plate").monitor(), sim, 1.0))


def test_untouched_scene_is_not_a_success() -> None:
    from vita_e.robot.scene import CameraConfig
    from vita_e.robot.sim import MujocoRobot, RobotConfig

    r = MujocoRobot(make_scene(["can", "toy", "basket", "plate"], 2),
                    config=RobotConfig(cameras=CameraConfig((16, 16))))
    monitors = [t.monitor() for t in TASKS.values()]
    for _ in range(30):
        r.step(None)
        assert not any(m.update(r) for m in monitors)
    r.close()


def test_required_objects_and_unknown_task() -> None:
    t = get_task("  Put the toy in the BASKET ")
    assert t.required_objects == ("toy", "basket")
    scene = make_scene(["toy", "can"], 0)
    assert t.missing_objects(scene) == ("basket",) and not t.can_execute(scene)
    assert get_task("pick up the toy").can_execute(scene)
    assert len(TASKS) >= 4
    with pytest.raises(InputError, match="unknown task 'fly'"):
        get_task("fly")
