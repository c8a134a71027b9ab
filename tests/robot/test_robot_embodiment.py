from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from vita_e.errors import InputError
from vita_e.robot.embodiment import PANDA, PANDA_DATA, get_embodiment, load_embodiment


def test_panda_spec_is_consistent() -> None:
    assert PANDA.dof == 7 and PANDA.action_dim == 8 and PANDA.state_dim == 8
    a = PANDA.arrays()
    assert np.all(a["lower"] < a["upper"])
    assert np.all((a["lower"] <= a["home"]) & (a["home"] <= a["upper"]))
    assert PANDA.action_names[-1] == "gripper"
    assert get_embodiment("franka_panda") is PANDA


def test_second_embodiment_from_file(tmp_path: Path) -> None:
    data = dict(PANDA_DATA, name="panda_slow",
                velocity_limit=[v / 2 for v in PANDA_DATA["velocity_limit"]])
    path = tmp_path / "slow.json"
    path.write_text(json.dumps(data))
    spec = load_embodiment(path)
    assert spec.name == "panda_slow" and spec.velocity_limit[0] == pytest.approx(1.0875)


def test_second_embodiment_drives_the_same_simulator(tmp_path: Path) -> None:
    """A slower embodiment is only data: the same robot class enforces its limits."""
    from vita_e.robot.scene import CameraConfig, make_scene
    from vita_e.robot.sim import MujocoRobot, RobotConfig

    data = dict(PANDA_DATA, name="panda_slow",
                velocity_limit=[v / 4 for v in PANDA_DATA["velocity_limit"]])
    (tmp_path / "slow.yaml").write_text(json.dumps(data))  # JSON is valid YAML
    spec = load_embodiment(tmp_path / "slow.yaml")
    robot = MujocoRobot(make_scene([], 0), spec, RobotConfig(cameras=CameraConfig((16, 16))))
    target = np.array(spec.home) + 1.0
    for _ in range(10):
        robot.step(np.append(target, 0.0))
        assert np.all(np.abs(robot.command.v) <= np.array(spec.velocity_limit) + 1e-12)
    robot.close()


@pytest.mark.parametrize(("patch", "field"), [
    ({"home": [0.0] * 6}, "home"),
    ({"velocity_limit": [0.0] * 7}, "velocity"),
    ({"unknown_key": 1}, "unknown_key"),
])
def test_bad_embodiment_file_names_the_field(tmp_path: Path, patch: dict, field: str) -> None:
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(dict(PANDA_DATA, **patch)))
    with pytest.raises(InputError, match=field) as info:
        load_embodiment(path)
    assert str(path) in str(info.value)


def test_missing_and_unknown_embodiment(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="cannot read"):
        load_embodiment(tmp_path / "nope.yaml")
    with pytest.raises(InputError, match="unknown embodiment"):
        get_embodiment("gr2")
