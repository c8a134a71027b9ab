"""A small progress bar on stderr (one line, redrawn; plain lines when not a terminal)."""

from __future__ import annotations

import sys
import time


class Progress:
    """``Progress(total, label)``; ``update(n, **info)`` sets the count done so far."""

    def __init__(self, total: int, label: str, every: float = 0.5, start: int = 0) -> None:
        self.total = max(int(total), 1)
        self.label = label
        self.every = every
        self.t0 = time.perf_counter()
        self._last = 0.0
        self.tty = sys.stderr.isatty()
        self.n = start
        self.start = start  # resumed runs: the rate counts only what this process did

    def update(self, n: int, **info: object) -> None:
        self.n = n
        now = time.perf_counter()
        if now - self._last < (self.every if self.tty else 10.0) and n < self.total:
            return
        self._last = now
        frac = min(n / self.total, 1.0)
        el = now - self.t0
        done_here = n - self.start
        eta = el / done_here * (self.total - n) if done_here > 0 else 0.0
        bar = "#" * int(frac * 24) + "-" * (24 - int(frac * 24))
        extra = " ".join(f"{k}={v:.4g}" if isinstance(v, float) else f"{k}={v}"
                         for k, v in info.items())
        line = f"{self.label} [{bar}] {n}/{self.total} {el:5.0f}s eta {eta:4.0f}s {extra}"
        sys.stderr.write(("\r" + line) if self.tty else (line + "\n"))
        sys.stderr.flush()

    def close(self) -> None:
        self.update(self.n if self.n else self.total)
        if self.tty:
            sys.stderr.write("\n")
