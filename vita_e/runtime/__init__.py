"""The runtime that drives the verified core with real workers, a robot and clocks.

Names are imported when first used: the robot side (the client, its driver, clock and
camera) imports ``vita_e.runtime.<module>`` without loading the runtime, the core and
``transitions``."""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

_WHERE = {
    "RealClock": "clock", "SimClock": "clock", "LatencyModel": "latency",
    "ModelProcess": "process_worker", "start_processes": "process_worker",
    "RunRecord": "record", "MODES": "runtime", "Runtime": "runtime",
    "RuntimeConfig": "runtime", "SpeechChannel": "speech", "SpeechSegment": "speech",
    "ModelInstance": "workers",
}

if TYPE_CHECKING:
    from vita_e.runtime.clock import RealClock, SimClock
    from vita_e.runtime.latency import LatencyModel
    from vita_e.runtime.process_worker import ModelProcess, start_processes
    from vita_e.runtime.record import RunRecord
    from vita_e.runtime.runtime import MODES, Runtime, RuntimeConfig
    from vita_e.runtime.speech import SpeechChannel, SpeechSegment
    from vita_e.runtime.workers import ModelInstance


def __getattr__(name: str) -> Any:
    module = _WHERE.get(name)
    if module is None:
        raise AttributeError(f"module 'vita_e.runtime' has no attribute {name!r}")
    value = getattr(importlib.import_module(f"vita_e.runtime.{module}"), name)
    globals()[name] = value
    return value


__all__ = ["Runtime", "RuntimeConfig", "ModelInstance", "LatencyModel", "RunRecord", "SimClock",
           "RealClock", "SpeechChannel", "SpeechSegment", "MODES", "ModelProcess", "start_processes"]
