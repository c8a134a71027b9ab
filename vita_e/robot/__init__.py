"""The robot side of VITA-E: protocol, MuJoCo Panda scene, tasks, expert, stops, retraction.

Importing this package only sets ``MUJOCO_GL=egl`` as the default offscreen
backend (it must be set before mujoco is first imported); the submodules load
mujoco when they are used. The runtime should depend on
:mod:`vita_e.robot.protocol` and :mod:`vita_e.robot.embodiment` only.
"""

from __future__ import annotations

import os

os.environ.setdefault("MUJOCO_GL", "egl")

__all__ = ["protocol", "embodiment", "scene", "sim", "tasks", "expert", "action_stack"]
