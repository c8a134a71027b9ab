"""VITA-E: an interruptible, formally specified dual-model VLA runtime.

``import vita_e`` gives the pieces to embed it (loaded on first use)::

    rt = vita_e.Runtime([vita_e.ModelInstance(ctrl_a, expert_a),
                         vita_e.ModelInstance(ctrl_b, expert_b)], robot)
"""

from __future__ import annotations

from typing import Any

__version__ = "0.1.0"

_EXPORTS = {
    "Runtime": "vita_e.runtime", "RuntimeConfig": "vita_e.runtime",
    "ModelInstance": "vita_e.runtime", "LatencyModel": "vita_e.runtime",
    "Controller": "vita_e.policy.protocols", "ActionExpert": "vita_e.policy.protocols",
    "ControllerInput": "vita_e.policy.protocols", "Robot": "vita_e.robot.protocol",
    "load_scenario": "vita_e.scenario", "ScenarioSession": "vita_e.scenario.runner",
}

__all__ = ["__version__", *_EXPORTS]


def __getattr__(name: str) -> Any:
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'vita_e' has no attribute {name!r}")
    import importlib

    return getattr(importlib.import_module(module), name)
