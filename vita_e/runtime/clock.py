"""The two clocks the same runtime loop runs under.

:class:`SimClock` is virtual time: it moves only when the loop advances it, so a
run is deterministic (model latency is what the latency model declares).
:class:`RealClock` is wall time: the loop sleeps to each tick's deadline and
workers run for as long as they really take.
"""

from __future__ import annotations

import gc
import sys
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


_SWITCH: list[float] = []  # the interval before each loop that set one (set/restore_switch_interval)


def set_switch_interval(seconds: float) -> None:
    """Before a real-time loop: how long a thread that wants the GIL waits before the
    holder is made to let go (CPython's default is 5 ms).

    MuJoCo releases the GIL in every ``mj_step`` (25 per tick) and the loop sleeps
    between ticks, so the loop takes the GIL back dozens of times a tick. While a model
    thread runs Python between its torch kernels, each of those can wait the whole
    interval: a tick of 25 physics steps took 124 ms beside a busy Python thread at 5 ms,
    and 4-10 ms at 0.5 ms. Restore it with :func:`restore_switch_interval`; nested loops
    keep the tightest and the last one out puts the first one's back.
    """
    with _FREEZE_LOCK:
        current = sys.getswitchinterval()
        _SWITCH.append(current)
        sys.setswitchinterval(min(seconds, current))


def restore_switch_interval() -> None:
    """The loop that called :func:`set_switch_interval` ended."""
    with _FREEZE_LOCK:
        if _SWITCH:
            previous = _SWITCH.pop()
            if not _SWITCH:
                sys.setswitchinterval(previous)


__all__ = ["Clock", "SimClock", "RealClock", "freeze_heap", "thaw_heap",
           "set_switch_interval", "restore_switch_interval"]
