"""The core needs nothing outside itself: importing every module of ``vita_e.fsm`` (the
core, the checker, the monitors, the trace, its command line) loads no other part of the
project but its error type, and neither torch nor mujoco (a fresh interpreter)."""

from __future__ import annotations

import pkgutil

import vita_e.fsm
from tests.loaded_modules import loaded_by


def test_the_core_imports_nothing_of_the_rest_of_the_project() -> None:
    modules = [f"vita_e.fsm.{m.name}" for m in pkgutil.iter_modules(vita_e.fsm.__path__)]
    assert "vita_e.fsm.control_language" in modules and "vita_e.fsm.core" in modules
    loaded = loaded_by(f"import importlib\nfor name in {modules!r}:\n    importlib.import_module(name)")
    outside = {m for m in loaded if m.startswith("vita_e.") and not m.startswith("vita_e.fsm")}
    assert outside == {"vita_e.errors"}
    assert not {m for m in loaded if m.split(".")[0] in ("torch", "mujoco")}
