"""The spec a run deploys: its deadlines chosen for the clock it runs on.

A deadline is how long the core waits for a model before it declares it hung (a fault,
a safe stop). Past the spec's slow bound the core only warns. The spec's own deadlines
are the tightest of its deployment range, and what the simulated clock runs with: there
latency is modelled in ticks and never comes near them. On the real clock, the same
machine that runs the loop also runs the models, and a loaded or slower computer takes
longer; there the default is the range's widest, so that such a computer gets warnings
rather than a stopped robot. Every combination in the range is proven
(``vita-e verify --deployments``); a value outside it is refused.
"""

from __future__ import annotations

from typing import Literal

from vita_e.errors import InputError
from vita_e.fsm.spec import Spec, SpecError, load_spec

Clock = Literal["sim", "real"]


def deployed_spec(clock: Clock, decision: int | None = None, chunk: int | None = None,
                  spec: Spec | None = None) -> Spec:
    """``spec`` (default: the shipped one) with the deadlines a run on ``clock`` uses:
    the ones given, else the spec's own (simulated clock) or its deployment range's
    widest (real clock). A value outside the range is an InputError naming its flag."""
    spec = spec or load_spec()
    span = spec.deployment
    if clock == "real":
        decision = span.decision_deadline_ticks.max if decision is None else decision
        chunk = span.chunk_deadline_ticks.max if chunk is None else chunk
    for flag, value, allowed in (("--decision-deadline-ticks", decision, span.decision_deadline_ticks),
                                 ("--chunk-deadline-ticks", chunk, span.chunk_deadline_ticks)):
        if value is not None and not allowed.min <= value <= allowed.max:
            raise InputError(f"{flag} {value}: outside the verified range {allowed.min}..{allowed.max} "
                             f"(the spec's deployment section)")
    if decision is None and chunk is None:
        return spec
    try:
        return spec.with_deadlines(decision, chunk)
    except SpecError as exc:  # e.g. a deadline under its slow bound
        raise InputError(str(exc)) from None


__all__ = ["deployed_spec"]
