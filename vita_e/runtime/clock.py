"""The two clocks the same runtime loop runs under.

:class:`SimClock` is virtual time: it moves only when the loop advances it, so a
run is deterministic (model latency is what the latency model declares).
:class:`RealClock` is wall time: the loop sleeps to each tick's deadline and
workers run for as long as they really take.
"""

from __future__ import annotations

import gc
import threading
import time
from typing import Protocol


class Clock(Protocol):
    realtime: bool

    def now(self) -> float:
        """Seconds since the run started."""
        ...

    def wait_until(self, t: float) -> float:
        """Return once ``now() >= t`` (virtual time jumps there); returns ``now()``."""
        ...


class SimClock:
    """Deterministic virtual time, advanced by the runtime loop only."""

    realtime = False

    def __init__(self) -> None:
        self._t = 0.0

    def now(self) -> float:
        return self._t

    def wait_until(self, t: float) -> float:
        if t > self._t:
            self._t = t
        return self._t


class RealClock:
    """Wall time from ``time.perf_counter``; sleeps coarsely, then spins the last 2 ms."""

    realtime = True

    def __init__(self) -> None:
        self._t0 = time.perf_counter()

    @property
    def origin(self) -> float:
        """``time.perf_counter()`` at clock time 0 (to line the run up with other timings)."""
        return self._t0

    def now(self) -> float:
        return time.perf_counter() - self._t0

    def wait_until(self, t: float) -> float:
        while True:
            left = t - self.now()
            if left <= 0:
                return self.now()
            time.sleep(left - 0.002 if left > 0.003 else 0.0002)


_FREEZES = 0  # loops that currently hold the heap frozen (freeze_heap / thaw_heap)
_FREEZE_LOCK = threading.Lock()


def freeze_heap() -> None:
    """Before a real-time loop: collect, then move every live object out of the collector.

    A full (generation-2) collection walks every tracked object with the GIL held; with
    torch, MuJoCo and two models loaded that is ~400k objects and a stall of every thread
    of 100-250 ms (``benchmarks/realtime_runtime.py`` measures it), several 20 Hz ticks.
    What exists when the loop starts lives for the run, so only newer objects are scanned.
    Pair it with :func:`thaw_heap` when the loop ends: frozen cycles are never freed, so a
    process that runs many loops (a server, a test suite) would keep every one alive.
    """
    global _FREEZES
    with _FREEZE_LOCK:
        gc.collect()
        gc.freeze()
        _FREEZES += 1


def thaw_heap() -> None:
    """The loop that called :func:`freeze_heap` ended; the last one out unfreezes."""
    global _FREEZES
    with _FREEZE_LOCK:
        if _FREEZES == 0:
            return
        _FREEZES -= 1
        if _FREEZES == 0:
            gc.unfreeze()


__all__ = ["Clock", "SimClock", "RealClock", "freeze_heap", "thaw_heap"]
