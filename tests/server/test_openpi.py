"""The server as an openpi policy, driven by the real ``openpi-client`` from PyPI (a client
this project did not write). It pins numpy<2, so it runs from its own virtual
environment (``.venv-openpi``, made here if missing), as a separate client process."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
VENV = ROOT / ".venv-openpi"
PY = VENV / "bin" / "python"


@pytest.fixture(scope="module")
def openpi_python() -> Path:
    probe = [str(PY), "-c", "import openpi_client.websocket_client_policy"]
    if not (PY.exists() and subprocess.run(probe, capture_output=True).returncode == 0):
        subprocess.run([sys.executable, "-m", "venv", "--clear", str(VENV)], check=True,
                       timeout=300)
        # openpi-client 0.1.2 imports typing_extensions without declaring it
        subprocess.run([str(PY), "-m", "pip", "install", "--quiet", "openpi-client==0.1.2",
                        "typing_extensions"], check=True, timeout=600)
    return PY


def test_openpi_websocket_client_policy_gets_a_chunk(openpi_python, tmp_path):
    from vita_e.fsm.spec import load_spec
    from vita_e.robot.embodiment import PANDA
    from vita_e.robot.scene import make_scene
    from vita_e.robot.sim import MujocoRobot
    from vita_e.scenario.runner import load_models
    from vita_e.server.plain_policy import PlainPolicy, PolicyShape
    from vita_e.server.server import ServerConfig, ServerThread, VitaServer

    robot = MujocoRobot(make_scene(["can", "toy", "basket"], seed=3))
    obs = robot.observe(render=True)
    robot.close()
    np.save(tmp_path / "image.npy", obs.images["front"])
    np.save(tmp_path / "state.npy", obs.state.astype(np.float32))
    models = load_models()
    policy = PlainPolicy(load_models()[0], PolicyShape((224, 224, 3), 8, 8, 16))
    server = VitaServer(models, load_spec(), PANDA, policy=policy,
                        config=ServerConfig(port=0, out_dir=tmp_path / "serve"))
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    with ServerThread(server):
        r = subprocess.run([str(openpi_python), str(Path(__file__).with_name("openpi_probe.py")),
                            str(server.port), str(tmp_path / "image.npy"),
                            str(tmp_path / "state.npy")],
                           capture_output=True, text=True, timeout=120, env=env)
    assert r.returncode == 0, r.stderr[-2000:]
    out = json.loads(r.stdout.strip().splitlines()[-1])
    assert out["numpy"].startswith("1.")  # really the client's own numpy<2 environment
    meta = out["metadata"]
    assert {"action_dim", "state_dim", "chunk_size", "control_hz", "spec_version"} <= meta.keys()
    assert out["shape"] == [16, 8] and out["dtype"] == "float32" and out["finite"]
    assert out["paraphrase_shape"] == [16, 8]  # the controller turned it into the task
    # a chunk continues from where the arm is (joint targets, not garbage)
    assert out["first_step_from_state"] < 0.3
    assert "not a task the robot can do" in out["refused"]
