"""Build the `transitions` machines from the spec. No table is written here.

Each model instance gets two machines on one model object: the per-model
Hearing/Action machine (attribute ``state``) and its role machine (attribute
``role``). Both are plain :class:`transitions.Machine` with ``queued=True`` and
an ``on_exception`` handler: without it, an exception raised in a callback
would clear the queue and silently lose a queued trigger (e.g. a HALT).
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from typing import Any

from transitions import EventData, Machine

from vita_e.fsm.spec import Spec

# Both machines bind the helper methods `trigger`/`may_trigger` on the same model object;
# `transitions` warns that the second binding is skipped, which is what we want.
logging.getLogger("transitions.core").setLevel(logging.ERROR)


def model_machine_config(spec: Spec) -> dict[str, Any]:
    """The per-model machine as a `transitions` config dict, straight from the spec."""
    mm = spec.model_machine
    return {
        "states": [s.name for s in mm.states],
        "transitions": [t.as_transitions_dict() for t in mm.transitions],
        "initial": mm.initial,
    }


def role_machine_config(spec: Spec, initial: str) -> dict[str, Any]:
    rm = spec.role_machine
    return {
        "states": [s.name for s in rm.states],
        "transitions": [t.as_transitions_dict() for t in rm.transitions],
        "initial": initial,
    }


def attach_machines(model: object, spec: Spec, *, active: bool,
                    on_exception: Callable[[EventData], None]) -> tuple[Machine, Machine]:
    """Attach the model machine and the role machine to ``model``."""
    def build(attribute: str, config: dict[str, Any]) -> Machine:
        return Machine(model=model, model_attribute=attribute, name="model" if attribute == "state" else "role",
                       states=config["states"], transitions=config["transitions"], initial=config["initial"],
                       auto_transitions=False, queued=True, on_exception=on_exception,
                       ignore_invalid_triggers=False)

    return build("state", model_machine_config(spec)), \
        build("role", role_machine_config(spec, "active" if active else "standby"))


def transition_table(spec: Spec) -> dict[tuple[str, str], list[tuple[str, tuple[str, ...], tuple[str, ...]]]]:
    """(state, trigger) -> [(dest, conditions, unless)], read from a built machine.

    Used by the exhaustive table test and the diagram writer; it reads what
    `transitions` built, so it shows what the runtime will actually do.
    """

    machine = Machine(model=None, **model_machine_config(spec), auto_transitions=False)
    table: dict[tuple[str, str], list[tuple[str, tuple[str, ...], tuple[str, ...]]]] = {}
    for trigger, event in machine.events.items():
        for source, transitions in event.transitions.items():
            for tr in transitions:
                # the spec names guards, so every condition's func is a name, and every dest one
                conds = tuple(str(c.func) for c in tr.conditions if c.target)
                unless = tuple(str(c.func) for c in tr.conditions if not c.target)
                table.setdefault((source, trigger), []).append((str(tr.dest), conds, unless))
    return table
