"""Offscreen rendering. ``MUJOCO_GL`` defaults to ``egl`` (set before mujoco loads).

EGL works on a CPU-only machine through Mesa. If it cannot create a context,
set ``MUJOCO_GL=osmesa`` (Debian: ``apt-get install libosmesa6``); the
backend is fixed when mujoco is first imported, so it cannot be switched
inside a running process.
"""

from __future__ import annotations

import os

os.environ.setdefault("MUJOCO_GL", "egl")

import mujoco  # noqa: E402
import numpy as np  # noqa: E402


class RenderError(RuntimeError):
    """No OpenGL context could be created for offscreen rendering."""


class CameraRenderer:
    """Renders named cameras of one model; one GL context per image size."""

    def __init__(self, model: mujoco.MjModel) -> None:
        self._model = model
        self._renderers: dict[tuple[int, int], mujoco.Renderer] = {}

    def render(self, data: mujoco.MjData, camera: str, size: tuple[int, int]) -> np.ndarray:
        """(H, W, 3) uint8 image of ``camera``."""
        r = self._renderers.get(size)
        if r is None:
            try:
                r = mujoco.Renderer(self._model, height=size[0], width=size[1])
            except Exception as exc:  # the GL backends raise assorted error types
                backend = os.environ.get("MUJOCO_GL")
                raise RenderError(
                    f"offscreen rendering with MUJOCO_GL={backend} failed ({exc}); "
                    "try MUJOCO_GL=osmesa (apt-get install libosmesa6)") from exc
            self._renderers[size] = r
        r.update_scene(data, camera=camera)
        return r.render()

    def close(self) -> None:
        for r in self._renderers.values():
            r.close()
        self._renderers.clear()
