"""Pydantic schema of the interaction spec, and its loader.

:func:`load_spec` turns every problem into a :class:`SpecError` whose message
names the file, the field path and the bad value, on one line.
"""

from __future__ import annotations

import ast
from collections.abc import Iterable
from pathlib import Path
from typing import Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, StrictInt, ValidationError, field_validator

from vita_e.errors import InputError
from vita_e.fsm import vocabulary as voc
from vita_e.fsm.shipped_files import spec_file

DEFAULT_SPEC_PATH = spec_file("vita_e.yaml")


class SpecError(InputError):
    """An invalid spec: file, field path and value in one line."""


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


def _listify(value: Any) -> Any:
    if value is None:
        return []
    return [value] if isinstance(value, str) else value


class StopCategories(_Strict):
    estop: Literal[0, 1] = 0
    halt: Literal[0, 1, 2] = 1
    fault: Literal[0, 1, 2] = 1
    task_end: Literal[0, 1, 2] = 2


class StopTicks(_Strict):
    """Ticks the robot takes to come to rest after a stop of each category (the abstract robot)."""

    cat0: StrictInt = Field(default=1, ge=0)
    cat1: StrictInt = Field(default=7, ge=0)
    cat2: StrictInt = Field(default=7, ge=0)

    def of(self, category: int) -> int:
        return int(getattr(self, f"cat{category}"))


class Timing(_Strict):
    control_hz: StrictInt = Field(gt=0)
    chunk_size: StrictInt = Field(gt=0)
    # past the slow bound the core warns (a Slow record); past the deadline it declares the
    # model hung (a fault). The deadlines are a deployment's to set (Deployment).
    decision_slow_ticks: StrictInt = Field(gt=0)
    decision_deadline_ticks: StrictInt = Field(gt=0)
    chunk_slow_ticks: StrictInt = Field(gt=0)
    chunk_deadline_ticks: StrictInt = Field(gt=0)
    speech_words_per_second: float = Field(gt=0)
    stop_category: StopCategories = StopCategories()
    stop_ticks: StopTicks = StopTicks()


class TickRange(_Strict):
    """An inclusive range of ticks."""

    min: StrictInt = Field(gt=0)
    max: StrictInt = Field(gt=0)

    def values(self) -> range:
        return range(self.min, self.max + 1)


DEADLINES: tuple[str, ...] = ("decision_deadline_ticks", "chunk_deadline_ticks")


class Deployment(_Strict):
    """The timing a deployment may set, each deadline within its range: a slower or busier
    computer gives its models longer before they count as hung (``Spec.with_deadlines``).
    ``vita-e verify --deployments`` proves the invariants for every combination."""

    decision_deadline_ticks: TickRange
    chunk_deadline_ticks: TickRange

    def combinations(self) -> list[tuple[int, int]]:
        return [(d, c) for d in self.decision_deadline_ticks.values()
                for c in self.chunk_deadline_ticks.values()]


class TokenDef(_Strict):
    token: str = Field(pattern=r"^\[[A-Z_]{1,12}\]$")
    decision: Literal["respond", "act", "halt", "end", "ignore"] | None


class ControlLanguage(_Strict):
    tokens: list[TokenDef]
    instruction_delimiter: str
    max_speech_chars: StrictInt = Field(gt=0)
    max_instruction_chars: StrictInt = Field(gt=0)

    def token_map(self) -> dict[str, str | None]:
        return {t.token: t.decision for t in self.tokens}


class StateDef(_Strict):
    name: str = Field(pattern=r"^[a-z_][a-z0-9_]*$")
    mode: Literal["hearing", "action"] | None = None
    doc: str = ""


class TransitionDef(_Strict):
    """One transition, written with the `transitions` library's own keys."""

    trigger: str = Field(pattern=r"^[a-z_][a-z0-9_]*$")
    source: list[str]
    dest: str
    conditions: list[str] = []
    unless: list[str] = []
    prepare: list[str] = []
    before: list[str] = []
    after: list[str] = []

    _l = field_validator("source", "conditions", "unless", "prepare", "before", "after",
                         mode="before")(_listify)

    def as_transitions_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"trigger": self.trigger, "source": list(self.source), "dest": self.dest}
        for key in ("conditions", "unless", "prepare", "before", "after"):
            value = getattr(self, key)
            if value:
                out[key] = list(value)
        return out


class ModelMachine(_Strict):
    initial: str
    states: list[StateDef]
    transitions: list[TransitionDef]


class RoleMachine(_Strict):
    initial_active: Literal["I", "II"]
    states: list[StateDef]
    transitions: list[TransitionDef]


class Reaction(_Strict):
    id: str = Field(pattern=r"^[a-z_][a-z0-9_]*$")
    event: list[str]
    pattern: str
    self_role: Literal["active", "standby"] | None = None
    self_in: list[str] | None = None
    other_in: list[str] | None = None
    conditions: list[str] = []
    unless: list[str] = []
    do: list[str]

    _l = field_validator("event", "conditions", "unless", mode="before")(_listify)


class Invariant(_Strict):
    id: str = Field(pattern=r"^[a-z_][a-z0-9_]*$")
    statement: str
    kind: Literal["always", "bounded_response", "leads_to"]
    holds: str | None = None
    trigger: str | None = None
    response: str | None = None
    within_ticks: StrictInt | None = Field(default=None, gt=0)
    # where the bound follows the timing: the expression it was resolved from at load
    # ("decision_deadline_ticks", "chunk_deadline_ticks - 1"), so that a deployment's own
    # deadlines move the bound with them (see resolve_bounds)
    within: str | None = None
    source: str | None = None
    target: str | None = None
    without: list[str] = []  # leads-to: event kinds the path to the target may not use


class Spec(_Strict):
    spec_version: str
    name: str
    timing: Timing
    deployment: Deployment
    control_language: ControlLanguage
    model_machine: ModelMachine
    role_machine: RoleMachine
    priorities: list[str]
    reactions: list[Reaction]
    invariants: list[Invariant]

    # -- derived views -----------------------------------------------------
    @property
    def model_states(self) -> list[str]:
        return [s.name for s in self.model_machine.states]

    @property
    def model_triggers(self) -> list[str]:
        return list(dict.fromkeys(t.trigger for t in self.model_machine.transitions))

    @property
    def role_triggers(self) -> list[str]:
        return list(dict.fromkeys(t.trigger for t in self.role_machine.transitions))

    def with_deadlines(self, decision: int | None = None, chunk: int | None = None,
                       source: str = "<spec>") -> Spec:
        """This spec with a deployment's deadlines (None: keep the spec's own); the
        invariant bounds written in terms of them follow. A value outside the spec's
        deployment range is a SpecError."""
        data = self.model_dump(mode="python")
        for key, value in zip(DEADLINES, (decision, chunk), strict=True):
            if value is not None:
                data["timing"][key] = value
        return spec_from_data(data, source)


# ---------------------------------------------------------------------------
# Invariant bounds that follow the timing: "NAME", "NAME - k" or "NAME + k", NAME a
# whole-tick field of the timing section.
def _bound_of(expr: str, timing: Any) -> int | None:
    tree = ast.parse(expr.strip(), mode="eval").body
    offset = 0
    if isinstance(tree, ast.BinOp) and isinstance(tree.op, ast.Add | ast.Sub) \
            and isinstance(tree.right, ast.Constant) and type(tree.right.value) is int:
        offset = tree.right.value if isinstance(tree.op, ast.Add) else -tree.right.value
        tree = tree.left
    if not isinstance(tree, ast.Name):
        raise ValueError("expected a timing field, optionally plus or minus a whole number")
    if tree.id not in Timing.model_fields or Timing.model_fields[tree.id].annotation is not int:
        raise ValueError(f"{tree.id!r} is not a whole-tick field of the timing section")
    value = timing.get(tree.id) if isinstance(timing, dict) else None
    if type(value) is not int:
        return None  # the timing section itself is wrong: validation names that field
    return value + offset


def resolve_bounds(data: Any, source: str) -> Any:
    """``data`` with every invariant bound given as an expression of the timing resolved
    to its number (and the expression kept in ``within``); the input is not changed."""
    invariants = data.get("invariants") if isinstance(data, dict) else None
    if not isinstance(invariants, list):
        return data
    out = dict(data)
    out["invariants"] = []
    for i, inv in enumerate(invariants):
        if isinstance(inv, dict) and isinstance(inv.get("within", inv.get("within_ticks")), str):
            field = "within" if isinstance(inv.get("within"), str) else "within_ticks"
            expr = inv[field]
            try:
                bound = _bound_of(expr, data.get("timing"))
            except (SyntaxError, ValueError) as exc:
                raise SpecError(f"{source}: invariants[{i}].{field}: {exc} (value {expr!r})") from None
            if bound is not None:
                inv = {**inv, "within": expr.strip(), "within_ticks": bound}
        out["invariants"].append(inv)
    return out


# ---------------------------------------------------------------------------
# Cross-reference checks: each yields (field path, bad value, what is wrong).
def _names_atoms(expr: str) -> list[str]:
    tree = ast.parse(expr, mode="eval")
    names: list[str] = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Name):
            names.append(node.id)
        elif not isinstance(node, ast.Expression | ast.BoolOp | ast.UnaryOp | ast.And | ast.Or
                            | ast.Not | ast.Load):
            raise ValueError(f"only and/or/not over atom names is allowed, found {type(node).__name__}")
    return names


def _cross_checks(spec: Spec) -> Iterable[tuple[str, Any, str]]:
    from vita_e.fsm.atoms import ATOMS, STATE_ATOMS, key_atoms

    mm, rm = spec.model_machine, spec.role_machine
    for section, machine in (("model_machine", mm), ("role_machine", rm)):
        seen: set[str] = set()
        for i, st in enumerate(machine.states):
            if st.name in seen:
                yield f"{section}.states[{i}].name", st.name, "duplicate state"
            seen.add(st.name)
        for i, tr in enumerate(machine.transitions):
            for j, src in enumerate(tr.source):
                if src != "*" and src not in seen:
                    yield f"{section}.transitions[{i}].source[{j}]", src, "unknown source state"
            if tr.dest not in seen:
                yield f"{section}.transitions[{i}].dest", tr.dest, "unknown destination state"
            guards = voc.MODEL_GUARDS if section == "model_machine" else ()
            for key in ("conditions", "unless"):
                for j, g in enumerate(getattr(tr, key)):
                    if g not in guards:
                        yield f"{section}.transitions[{i}].{key}[{j}]", g, "unknown guard"
            for key in ("prepare", "before", "after"):
                for j, cb in enumerate(getattr(tr, key)):
                    if section == "role_machine" or cb not in voc.MODEL_CALLBACKS:
                        yield f"{section}.transitions[{i}].{key}[{j}]", cb, "unknown callback"
    if mm.initial not in spec.model_states:
        yield "model_machine.initial", mm.initial, "unknown state"
    for i, st in enumerate(mm.states):
        if st.mode is None:
            yield f"model_machine.states[{i}].mode", None, "every model state needs a mode (hearing|action)"
    role_names = [s.name for s in rm.states]
    if sorted(role_names) != ["active", "standby"]:
        yield "role_machine.states", role_names, "the role machine has exactly the states active and standby"

    timing, deployment = spec.timing, spec.deployment
    for what in ("decision", "chunk"):
        slow, deadline = getattr(timing, f"{what}_slow_ticks"), getattr(timing, f"{what}_deadline_ticks")
        if slow > deadline:
            yield f"timing.{what}_slow_ticks", slow, f"past {what}_deadline_ticks ({deadline}): " \
                "a model must be warned about before it is declared hung"
        span = getattr(deployment, f"{what}_deadline_ticks")
        if span.min > span.max:
            yield f"deployment.{what}_deadline_ticks", f"{span.min}..{span.max}", "min above max"
        elif not span.min <= deadline <= span.max:
            yield f"timing.{what}_deadline_ticks", deadline, \
                f"outside the deployment range {span.min}..{span.max} (deployment.{what}_deadline_ticks)"
        if span.min < slow:
            yield f"deployment.{what}_deadline_ticks", f"{span.min}..{span.max}", \
                f"starts below {what}_slow_ticks ({slow})"
    if deployment.chunk_deadline_ticks.max >= timing.chunk_size:
        yield "deployment.chunk_deadline_ticks", deployment.chunk_deadline_ticks.max, \
            f"not under chunk_size ({timing.chunk_size}): the robot could run out of a chunk while it waits"

    decisions = {t.decision for t in spec.control_language.tokens}
    for needed in ("respond", "act", "halt", "end", "ignore"):
        if needed not in decisions:
            yield "control_language.tokens", needed, "no token declares this decision"
    if spec.control_language.instruction_delimiter not in spec.control_language.token_map():
        yield "control_language.instruction_delimiter", spec.control_language.instruction_delimiter, \
            "not one of the declared tokens"
    tokens_seen: set[str] = set()
    for i, tok in enumerate(spec.control_language.tokens):
        if tok.token in tokens_seen:
            yield f"control_language.tokens[{i}].token", tok.token, "duplicate token"
        tokens_seen.add(tok.token)

    for i, p in enumerate(spec.priorities):
        if p not in voc.PATTERN_NAMES:
            yield f"priorities[{i}]", p, "unknown pattern"
    if len(set(spec.priorities)) != len(spec.priorities):
        yield "priorities", spec.priorities, "duplicate pattern"
    if spec.priorities and spec.priorities[0] != "estop":
        yield "priorities[0]", spec.priorities[0], "the e-stop input must have the highest priority"

    model_effects = set(spec.model_triggers) | set(spec.role_triggers)
    ids: set[str] = set()
    for i, r in enumerate(spec.reactions):
        where = f"reactions[{i}]"
        if r.id in ids:
            yield f"{where}.id", r.id, "duplicate reaction id"
        ids.add(r.id)
        for j, ev in enumerate(r.event):
            if ev not in voc.EVENT_KINDS:
                yield f"{where}.event[{j}]", ev, "unknown event kind"
        if r.pattern not in spec.priorities:
            yield f"{where}.pattern", r.pattern, "pattern has no priority"
        for key in ("self_in", "other_in"):
            for j, s in enumerate(getattr(r, key) or []):
                if s not in spec.model_states:
                    yield f"{where}.{key}[{j}]", s, "unknown state"
        for key in ("conditions", "unless"):
            for j, g in enumerate(getattr(r, key)):
                if g not in voc.REACTION_GUARDS:
                    yield f"{where}.{key}[{j}]", g, "unknown guard"
        for j, eff in enumerate(r.do):
            target, _, name = eff.partition(".")
            ok = (target in ("self", "other") and name in model_effects) or eff in voc.GLOBAL_EFFECTS
            if not ok:
                yield f"{where}.do[{j}]", eff, "unknown effect"

    inv_ids: set[str] = set()
    for i, inv in enumerate(spec.invariants):
        where = f"invariants[{i}]"
        if inv.id in inv_ids:
            yield f"{where}.id", inv.id, "duplicate invariant id"
        inv_ids.add(inv.id)
        required = {"always": ("holds",), "bounded_response": ("trigger", "response", "within_ticks"),
                    "leads_to": ("source", "target")}[inv.kind]
        for key in required:
            if getattr(inv, key) is None:
                yield f"{where}.{key}", None, f"required for kind {inv.kind}"
        if inv.holds is not None:
            try:
                names = _names_atoms(inv.holds)
            except (SyntaxError, ValueError) as exc:
                yield f"{where}.holds", inv.holds, f"bad formula ({exc})"
                names = []
            for name in names:
                if name not in ATOMS:
                    yield f"{where}.holds", name, "unknown atom"
        for key in ("trigger", "response"):
            value = getattr(inv, key)
            if value is not None and value not in key_atoms():
                yield f"{where}.{key}", value, "unknown response atom"
        for j, kind in enumerate(inv.without):
            if kind not in ("estop", "estop_reset", "fault"):
                yield f"{where}.without[{j}]", kind, "not an environment event kind (estop, estop_reset, fault)"
        for key in ("source", "target"):
            value = getattr(inv, key)
            if value is not None and value != "any" and value not in STATE_ATOMS \
                    and value not in spec.model_states:
                yield f"{where}.{key}", value, "unknown state or state atom"


def _loc(loc: tuple[Any, ...]) -> str:
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += ("." if out else "") + str(part)
    return out or "(top level)"


def _lookup(data: Any, loc: tuple[Any, ...]) -> Any:
    for part in loc:
        try:
            data = data[part]
        except (KeyError, IndexError, TypeError):
            return None
    return data


def spec_from_data(data: Any, source: str = "<spec>") -> Spec:
    """Validate already-parsed spec data (used by the loader and the mutant generator)."""
    if not isinstance(data, dict):
        raise SpecError(f"{source}: (top level): expected a mapping, got {type(data).__name__}")
    data = resolve_bounds(data, source)
    try:
        spec = Spec.model_validate(data)
    except ValidationError as exc:
        err = exc.errors()[0]
        loc = tuple(err["loc"])  # the schema has no union of types, so no type tag is in the path
        value = _lookup(data, loc)
        value_txt = f" (value {value!r})" if not isinstance(value, dict | list) else ""
        raise SpecError(f"{source}: {_loc(loc)}: {err['msg']}{value_txt}") from None
    problems = list(_cross_checks(spec))
    if problems:
        path, value, what = problems[0]
        more = f" (+{len(problems) - 1} more)" if len(problems) > 1 else ""
        raise SpecError(f"{source}: {path}: {what}: {value!r}{more}")
    return spec


def load_spec_data(path: str | Path | None = None) -> tuple[Any, str]:
    p = Path(path) if path is not None else DEFAULT_SPEC_PATH
    try:
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise SpecError(f"{p}: no such file") from None
    except (IsADirectoryError, PermissionError, UnicodeDecodeError) as exc:
        raise SpecError(f"{p}: cannot read ({type(exc).__name__})") from None
    try:
        return yaml.safe_load(text), str(p)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f":{mark.line + 1}:{mark.column + 1}" if mark else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise SpecError(f"{p}{where}: YAML syntax error: {problem}") from None


def load_spec(path: str | Path | None = None) -> Spec:
    """Load and validate a spec file (default: the shipped ``spec/vita_e.yaml``)."""
    data, source = load_spec_data(path)
    return spec_from_data(data, source)
