"""The robot side stays thin, like openpi-client: importing the robot client loads neither
torch, mujoco nor ``transitions``, nor the interaction core and the runtime (a fresh
interpreter, so that nothing another test imported counts)."""

from __future__ import annotations

from tests.loaded_modules import loaded_by

HEAVY = ("torch", "mujoco", "transitions")
CORE = ("vita_e.fsm.core", "vita_e.fsm.machines", "vita_e.fsm.monitors", "vita_e.fsm.spec",
        "vita_e.runtime.runtime", "vita_e.runtime.workers", "vita_e.scenario.runner",
        "vita_e.policy", "vita_e.hearing")


def test_importing_the_robot_client_loads_no_model_no_simulator_and_no_core() -> None:
    loaded = loaded_by("import vita_e.server.client")
    assert not {m for m in loaded if m.split(".")[0] in HEAVY}
    assert not loaded & set(CORE)
    ours = {m for m in loaded if m.startswith("vita_e")}
    assert len(ours) <= 20, sorted(ours)  # the client, the wire, the driver, clock and camera


def test_the_runtime_package_still_gives_its_names_when_asked() -> None:
    loaded = loaded_by("from vita_e.runtime import Runtime, RuntimeConfig, ModelInstance\n"
                        "assert Runtime.__module__ == 'vita_e.runtime.runtime'")
    assert "vita_e.runtime.runtime" in loaded and "transitions" in loaded


def test_looking_a_task_or_an_object_up_needs_no_simulator() -> None:
    loaded = loaded_by("from vita_e.robot.tasks import get_task\nget_task('pick up the can')\n"
                        "from vita_e.robot.catalogue import CATALOGUE")
    assert "mujoco" not in loaded and "vita_e.robot.scene" not in loaded
