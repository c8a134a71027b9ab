"""The runtime that drives the verified core with real workers, a robot and clocks."""

from vita_e.runtime.clock import RealClock, SimClock
from vita_e.runtime.latency import LatencyModel
from vita_e.runtime.process_worker import ModelProcess, start_processes
from vita_e.runtime.record import RunRecord
from vita_e.runtime.runtime import MODES, Runtime, RuntimeConfig
from vita_e.runtime.speech import SpeechChannel, SpeechSegment
from vita_e.runtime.workers import ModelInstance

__all__ = ["Runtime", "RuntimeConfig", "ModelInstance", "LatencyModel", "RunRecord", "SimClock",
           "RealClock", "SpeechChannel", "SpeechSegment", "MODES", "ModelProcess", "start_processes"]
