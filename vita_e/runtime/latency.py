"""How long model calls take on the simulated clock.

Under :class:`~vita_e.runtime.clock.SimClock` a call's result is delivered at its
start time plus its latency. ``declared`` latencies make a run deterministic;
``measured`` ones use the wall time the call really took (reproducible timing is
then lost, the decisions are not). The defaults are the medians measured by
``benchmarks/policy_latency.py`` on the 2-core CPU (docs/models.md); the time per
further piece by ``benchmarks/cached_decoder.py`` (the key/value-cached decoder: 1.4 ms;
it was 3 ms when every piece ran the decoder over the whole prefix).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

LatencyMode = Literal["declared", "measured"]


@dataclass(frozen=True)
class LatencyModel:
    mode: LatencyMode = "declared"
    observe_s: float = 0.005  # render the camera + read the state
    first_piece_s: float = 0.024  # controller: encode + first control token
    piece_s: float = 0.0014  # controller: each further piece (benchmarks/cached_decoder.py)
    condition_s: float = 0.006  # controller hidden states for the action expert
    chunk_s: float = 0.017  # action expert: one 16-action chunk (4 Euler steps)

    def __post_init__(self) -> None:
        for name in ("observe_s", "first_piece_s", "piece_s", "condition_s", "chunk_s"):
            v = getattr(self, name)
            if not (0.0 <= v <= 10.0):
                raise ValueError(f"latency {name}: {v} must be between 0 and 10 s")

    def piece_time(self, index: int, measured: float) -> float:
        """Seconds from the call's start to piece ``index`` (0-based)."""
        if self.mode == "measured":
            return measured
        return self.observe_s + self.first_piece_s + index * self.piece_s


__all__ = ["LatencyModel", "LatencyMode"]
