"""Implementation mutants: plant AST-level faults in the interaction core's own modules and
run the verification suite against each one.

    python tools/impl_mutants.py list [--module core ...] [--only SUBSTR] [--counts]
    python tools/impl_mutants.py run  [--module core ...] [--only SUBSTR] [--ids-file F]
                                      [--sample N --seed S] [--jobs 1] [--timeout 600]
                                      [--out runs/impl_mutants.jsonl] [--resume] [--deep]
                                      [--no-verify] [--pytest-args "..."] [--deselect NODE]
                                      [--check-equivalents] [--skip-baseline]
    python tools/impl_mutants.py run  --patch FAULT.patch|DIR ...  (faults of your own)

A mutant is one small fault (a flipped comparison, a dropped statement, a negated guard, an
off-by-one constant, ...) in one of ``vita_e/fsm/{core,machines,spec,events,atoms,monitors,
vocabulary,control_language,robot_model}.py``: the core, the language it parses, and the
monitors with their abstract robot. The modules are read when the command runs, so the mutants
follow the code.

Mutant ids carry no line numbers: ``<module>:<qualname>:<operator>:<hash>`` where the hash is
taken over the operator, the text of the enclosing statement (its header for ``if``/``while``/
``for``), the mutated node and the variant; ``.2``, ``.3`` ... tell identical sites of one
function apart. An id therefore survives edits elsewhere in the file and most edits elsewhere
in the same function; it disappears when the mutated code itself changes.

How a mutant runs: a scratch copy of the ``vita_e`` package per job slot (``spec_data`` and the
policy checkpoints are symlinks to this checkout), refreshed from the working tree before every
mutant; the mutated module is written into it and the suite runs from the repository root with
``PYTHONPATH=<slot>`` (``PYTHONSAFEPATH=1``: the checkout itself is not first on ``sys.path``),
``CI=true`` (the derandomized Hypothesis profile) and ``PYTHONDONTWRITEBYTECODE=1`` (no stale
bytecode between two mutants). A guard plugin checks, inside the suite's own process, that the
module under test really is the mutant. Stages, stopping at the first failure (it kills the
mutant): 1. the fast pytest stage, 2. ``vita-e verify``, 3. with ``--deep`` the slow tests.
First stage 1 is collected once on the unmutated code in a slot (seconds); then the suite
runs once on it (the baseline; ``--skip-baseline`` leaves that out): it must pass, its
per-file times put the quickest test files first for the mutants, and the per-mutant timeout
is raised to three times its duration if that is longer.

``--patch`` runs faults written by people instead: each a unified diff (``a/``, ``b/`` paths,
as ``git diff`` writes them) of one of those modules, applied to the module as it is now. Its
id is ``patch:<file name>``; it runs exactly as a generated mutant does, with the span from
its first to its last changed character as the mutated code (for ``--by-coverage``).

Kill rate = killed / (generated - equivalent - compile-skipped); a mutant that runs past the
timeout counts as killed (reported separately as TIMEOUT). Exit 1 if any survivor is not listed
in ``tools/equivalent_impl_mutants.yaml``; 2 for bad input.
"""

from __future__ import annotations

import argparse
import ast
import contextlib
import copy
import dataclasses
import hashlib
import importlib.util
import json
import os
import random
import re
import shlex
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Iterable, Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

ROOT = Path(__file__).resolve().parent.parent


def _load_sibling(name: str) -> Any:
    """A module beside this file (tools/ is not a package; the tests load this file by path)."""
    if name in sys.modules:  # loaded already (this file loaded twice, as the tests may)
        return sys.modules[name]
    spec = importlib.util.spec_from_file_location(name, Path(__file__).with_name(f"{name}.py"))
    assert spec is not None and spec.loader is not None
    module = sys.modules[name] = importlib.util.module_from_spec(spec)  # dataclasses look it up
    spec.loader.exec_module(module)
    return module


impl_coverage = _load_sibling("impl_coverage")
PACKAGE = "vita_e"
MODULES: dict[str, str] = {  # short name -> path relative to ROOT
    name: f"vita_e/fsm/{name}.py"
    for name in ("core", "machines", "spec", "events", "atoms", "monitors", "vocabulary",
                 "control_language", "robot_model")
}
EQUIVALENTS_PATH = ROOT / "tools" / "equivalent_impl_mutants.yaml"
DEFAULT_OUT = "runs/impl_mutants.jsonl"
DEFAULT_COVERAGE_MAP = "runs/impl_coverage.json"
DEFAULT_TIMEOUT_S = 600.0

# ---- the suite ------------------------------------------------------------------------------
# Stage 1 runs every test file under these folders (found when the command runs), cheapest
# known files first; files not named below run just before the last two (the slowest).
FAST_SUITE_DIRS = ("tests/fsm", "tests/property")
CHEAP_FIRST = (
    "tests/fsm/test_reference_traces.py",
    "tests/fsm/test_transitions_pitfalls.py",
    "tests/fsm/test_control_language.py",
    "tests/fsm/test_spec_errors.py",
    "tests/property/test_table_and_conformance.py",
    "tests/property/test_wire_fuzz.py",
    "tests/property/test_interleavings.py",
    "tests/fsm/test_verify_and_trace.py",
)
SLOW_TESTS = (  # deselected from stage 1; stage 3 (--deep) runs them
    "tests/fsm/test_verify_and_trace.py::test_a_sample_of_mutants_is_killed_or_listed_as_equivalent",
    "tests/fsm/test_verify_and_trace.py::test_every_deep_world_also_holds",
    "tests/fsm/test_verify_and_trace.py::test_every_deadline_a_deployment_may_set_holds",
)
EXCLUDED_TEST_FILES = ("tests/fsm/test_impl_mutants.py",)  # this tool's own tests
PYTEST_BASE = ("-x", "-q", "-rfE", "-p", "no:cacheprovider")
TIMEOUT_OVER_BASELINE = 3  # the per-mutant timeout is at least this many times the baseline's time
GUARD_RC = 97  # the guard found the original module imported instead of the mutant

# ---- what is never mutated --------------------------------------------------------------------
SKIP_FUNCTIONS = frozenset({"__repr__", "__str__", "_describe"})
SKIP_ASSIGN_NAMES = frozenset({"__slots__", "__all__", "__repr__", "__str__"})
LOGGING_ROOTS = frozenset({"logging", "logger", "log", "warnings", "print"})

OPERATORS = (
    "cmp_flip",  # == <-> !=, < <-> <=, > <-> >=, < <-> >, <= <-> >=, is <-> is not, in <-> not in
    "negate_cond",  # if/while/ternary/comprehension test x -> not (x)
    "drop_not",  # not x -> x
    "and_or",  # and <-> or
    "drop_stmt",  # an assignment, expression statement, del, break, continue, bare return -> pass
    "return_none",  # return x -> return None
    "off_by_one",  # integer constant n -> n + 1, n - 1
    "bool_flip",  # True <-> False
    "add_sub",  # + <-> - (binary)
    "aug_add_sub",  # += <-> -=
    "swap_func",  # min <-> max, any <-> all
    "break_continue",  # break <-> continue
    "drop_elem",  # remove one element of a tuple/list/set literal of names or strings
)

_CMP_FLIPS: dict[type, tuple[type, ...]] = {
    ast.Eq: (ast.NotEq,), ast.NotEq: (ast.Eq,),
    ast.Lt: (ast.LtE, ast.Gt), ast.LtE: (ast.Lt, ast.GtE),
    ast.Gt: (ast.GtE, ast.Lt), ast.GtE: (ast.Gt, ast.LtE),
    ast.Is: (ast.IsNot,), ast.IsNot: (ast.Is,),
    ast.In: (ast.NotIn,), ast.NotIn: (ast.In,),
}
_CMP_TEXT = {ast.Eq: "==", ast.NotEq: "!=", ast.Lt: "<", ast.LtE: "<=", ast.Gt: ">", ast.GtE: ">=",
             ast.Is: "is", ast.IsNot: "is not", ast.In: "in", ast.NotIn: "not in"}
_SWAP_FUNCS = {"min": "max", "max": "min", "any": "all", "all": "any"}


class ToolError(Exception):
    """Bad input or an unusable environment: one line on stderr, exit 2."""


# ============================================================================ generation ====
@dataclass(frozen=True, slots=True)
class Mutant:
    id: str
    module: str  # short name (core, spec, ...)
    qualname: str
    operator: str
    line: int  # for people only; never part of the id
    description: str
    start: int  # byte offsets of the replaced text in the module source
    end: int
    replacement: str
    original: str  # the replaced source text
    source_sha: str  # sha256 of the module source the mutant was made from

    def apply(self, source: bytes) -> bytes:
        return source[:self.start] + self.replacement.encode("utf-8") + source[self.end:]


@dataclass(slots=True)
class _Site:
    qualname: str
    operator: str
    key: str  # what the id's hash is taken over
    node: ast.AST  # the replaced node (its source span is replaced)
    replacement: str
    before: str  # short texts for the description
    after: str


def _sha(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def _one_line(text: str, limit: int = 70) -> str:
    text = " ".join(text.split())
    return text if len(text) <= limit else text[:limit - 3] + "..."


def _unparse(node: ast.AST) -> str:
    try:
        return ast.unparse(node)
    except Exception:  # pragma: no cover - ast.unparse handles every node the parser makes
        return type(node).__name__


def _stmt_key(stmt: ast.stmt | None) -> str:
    """The text of a statement, or of its header for a compound statement."""
    if stmt is None:
        return ""
    if isinstance(stmt, ast.If | ast.While):
        return f"{type(stmt).__name__} {_unparse(stmt.test)}"
    if isinstance(stmt, ast.For | ast.AsyncFor):
        return f"for {_unparse(stmt.target)} in {_unparse(stmt.iter)}"
    if isinstance(stmt, ast.With | ast.AsyncWith):
        return "with " + ", ".join(_unparse(i) for i in stmt.items)
    if isinstance(stmt, ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef):
        return f"def {stmt.name}"
    if isinstance(stmt, ast.Try):
        return "try"
    return _unparse(stmt)


def _root_name(node: ast.AST) -> str | None:
    while isinstance(node, ast.Attribute | ast.Call | ast.Subscript):
        node = node.func if isinstance(node, ast.Call) else node.value
    return node.id if isinstance(node, ast.Name) else None


def _is_type_checking(test: ast.expr) -> bool:
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING")


def _is_str(node: ast.AST) -> bool:
    return isinstance(node, ast.JoinedStr) or (isinstance(node, ast.Constant) and isinstance(node.value, str))


def _is_plain_str(node: ast.AST) -> bool:
    return isinstance(node, ast.Constant) and isinstance(node.value, str)


def _is_collection(node: ast.Tuple | ast.List | ast.Set, parent: ast.AST | None) -> bool:
    """A literal used as a collection (classes for isinstance, names to look in), not a record.

    Elements all names/attributes (classes, objects), or all strings (a ``*`` part allowed);
    strings only where a collection is expected: a call argument, the right of ``in``, what a
    loop iterates, an assigned value."""
    if not isinstance(getattr(node, "ctx", ast.Load()), ast.Load) or len(node.elts) < 2:
        return False
    if isinstance(parent, ast.Subscript) and parent.slice is node:
        return False  # a type expression
    if isinstance(parent, ast.Assign) and any(isinstance(t, ast.Tuple | ast.List) for t in parent.targets):
        return False  # unpacking: a, b = x, y
    if isinstance(parent, ast.Return | ast.Yield | ast.YieldFrom):
        return False  # a record
    where_expected = (isinstance(parent, ast.Compare) and any(
        c is node and isinstance(op, ast.In | ast.NotIn) for op, c in zip(parent.ops, parent.comparators, strict=True))) \
        or (isinstance(parent, ast.For | ast.comprehension) and parent.iter is node) \
        or isinstance(parent, ast.ExceptHandler)
    if all(isinstance(e, ast.Name | ast.Attribute) for e in node.elts):
        # classes (isinstance tuples, command kinds) anywhere; other names only where a
        # collection is expected (a tuple of lower-case names is mostly a record: (epoch, index))
        return isinstance(node, ast.Set) or where_expected or all(_class_like(e) for e in node.elts)
    if not (all(_is_plain_str(e) or isinstance(e, ast.Starred) for e in node.elts)
            and any(_is_plain_str(e) for e in node.elts)):
        return False
    return where_expected or isinstance(node, ast.Set) \
        or (isinstance(parent, ast.Call) and node in parent.args) \
        or (isinstance(parent, ast.Assign | ast.AnnAssign) and parent.value is node)


def _class_like(node: ast.AST) -> bool:
    name = node.attr if isinstance(node, ast.Attribute) else getattr(node, "id", "")
    return name[:1].isupper()


def _negation_is_cmp_flip(test: ast.expr) -> bool:
    """``not x`` is drop_not's; ``not (a == b)`` is cmp_flip's ``a != b`` (likewise is, in)."""
    if isinstance(test, ast.UnaryOp) and isinstance(test.op, ast.Not):
        return True
    return isinstance(test, ast.Compare) and len(test.ops) == 1 and isinstance(
        test.ops[0], ast.Eq | ast.NotEq | ast.Is | ast.IsNot | ast.In | ast.NotIn)


def _bindings(func: ast.FunctionDef | ast.AsyncFunctionDef) -> dict[str, list[tuple[int, int]]]:
    """Where each local name of a function is bound (its arguments at (0, 0))."""
    out: dict[str, list[tuple[int, int]]] = {}
    a = func.args
    for arg in [*a.posonlyargs, *a.args, *a.kwonlyargs, *filter(None, [a.vararg, a.kwarg])]:
        out.setdefault(arg.arg, []).append((0, 0))
    todo: list[ast.AST] = list(func.body)
    while todo:
        n = todo.pop()
        if isinstance(n, ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef):
            out.setdefault(n.name, []).append((n.lineno, n.col_offset))
            continue
        if isinstance(n, ast.Lambda | ast.ListComp | ast.SetComp | ast.DictComp | ast.GeneratorExp):
            continue
        if isinstance(n, ast.Name) and isinstance(n.ctx, ast.Store):
            out.setdefault(n.id, []).append((n.lineno, n.col_offset))
        todo.extend(ast.iter_child_nodes(n))
    return out


_source_placeholder = "\x00SOURCE\x00"  # replaced by the node's own source text (keeps its layout)


class _Collector:
    """Walks one module and lists every mutation site, in source order."""

    def __init__(self) -> None:
        self.sites: list[_Site] = []
        self.bindings: list[dict[str, list[tuple[int, int]]] | None] = [{}]  # per enclosing scope

    def add(self, qual: str, op: str, stmt: ast.stmt | None, node: ast.AST, variant: str,
            replacement: str, before: str, after: str) -> None:
        key = f"{op}|{_stmt_key(stmt)}|{_unparse(node)}|{variant}"
        self.sites.append(_Site(qual, op, key, node, replacement, before, after))

    # -- the walk ---------------------------------------------------------------------------
    def walk(self, node: ast.AST, qual: str, stmt: ast.stmt | None, parent: ast.AST | None) -> None:
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
            if node.name in SKIP_FUNCTIONS:
                return
            inner = node.name if qual == "<module>" else f"{qual}.{node.name}"
            for d in [*node.args.defaults, *(d for d in node.args.kw_defaults if d is not None)]:
                self.walk(d, qual, node, node)
            self.bindings.append(_bindings(node))
            for s in node.body:
                self.walk(s, inner, s, node)
            self.bindings.pop()
            return  # decorators, annotations and the return annotation are not mutated
        if isinstance(node, ast.ClassDef):
            inner = node.name if qual == "<module>" else f"{qual}.{node.name}"
            self.bindings.append(None)  # a class body: dropping an attribute is no NameError
            for s in node.body:
                self.walk(s, inner, s, node)
            self.bindings.pop()
            return
        if isinstance(node, ast.If) and _is_type_checking(node.test):
            return
        if isinstance(node, ast.Raise | ast.Assert | ast.JoinedStr | ast.Import | ast.ImportFrom):
            return
        if isinstance(node, ast.Expr) and _is_str(node.value):
            return  # a docstring
        if isinstance(node, ast.Expr) and isinstance(node.value, ast.Call) \
                and _root_name(node.value.func) in LOGGING_ROOTS:
            return
        if isinstance(node, ast.Assign) and any(
                isinstance(t, ast.Name) and t.id in SKIP_ASSIGN_NAMES for t in node.targets):
            return
        if isinstance(node, ast.AnnAssign):
            if node.value is not None:
                self.walk(node.value, qual, stmt, node)
            return
        if isinstance(node, ast.arguments):  # a lambda's: only its defaults
            for d in [*node.defaults, *(d for d in node.kw_defaults if d is not None)]:
                self.walk(d, qual, stmt, node)
            return
        self.mutate(node, qual, stmt, parent)
        for child in ast.iter_child_nodes(node):
            self.walk(child, qual, child if isinstance(child, ast.stmt) else stmt, node)

    def _rebinds(self, node: ast.Assign) -> bool:
        """Dropping the assignment leaves every plain name it binds bound from before
        (dropping a first binding is only a NameError, not a fault worth a run)."""
        where = (node.lineno, node.col_offset)
        names = [n.id for t in node.targets for n in ast.walk(t)
                 if isinstance(n, ast.Name) and isinstance(n.ctx, ast.Store)]
        bound = self.bindings[-1]
        if bound is None:
            return True
        return all(any(pos < where for pos in bound.get(name, ())) for name in names)

    # -- the operators ----------------------------------------------------------------------
    def mutate(self, node: ast.AST, qual: str, stmt: ast.stmt | None, parent: ast.AST | None) -> None:
        add = self.add
        if isinstance(node, ast.Compare):
            for i, op in enumerate(node.ops):
                for new in _CMP_FLIPS.get(type(op), ()):
                    changed = copy.copy(node)
                    changed.ops = [*node.ops[:i], new(), *node.ops[i + 1:]]
                    add(qual, "cmp_flip", stmt, node, f"{i}:{type(op).__name__}->{new.__name__}",
                        _unparse(changed), _CMP_TEXT[type(op)], _CMP_TEXT[new])
        elif isinstance(node, ast.BoolOp):
            new_op = ast.Or() if isinstance(node.op, ast.And) else ast.And()
            changed = copy.copy(node)
            changed.op = new_op
            add(qual, "and_or", stmt, node, "", f"({_unparse(changed)})",
                "and" if isinstance(node.op, ast.And) else "or", "or" if isinstance(node.op, ast.And) else "and")
        elif isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.Not):
            add(qual, "drop_not", stmt, node, "", f"({_unparse(node.operand)})", _unparse(node),
                _unparse(node.operand))
        elif isinstance(node, ast.Constant) and type(node.value) is bool:
            add(qual, "bool_flip", stmt, node, "", str(not node.value), str(node.value), str(not node.value))
        elif isinstance(node, ast.Constant) and type(node.value) is int:
            for delta in (1, -1):
                value = node.value + delta
                add(qual, "off_by_one", stmt, node, f"{delta:+d}", f"({value})" if value < 0 else str(value),
                    str(node.value), str(value))
        elif isinstance(node, ast.BinOp) and isinstance(node.op, ast.Add | ast.Sub):
            if not (_is_str(node.left) or _is_str(node.right)):
                changed = copy.copy(node)
                changed.op = ast.Sub() if isinstance(node.op, ast.Add) else ast.Add()
                add(qual, "add_sub", stmt, node, "", _unparse(changed), _unparse(node), _unparse(changed))
        elif isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in _SWAP_FUNCS:
            other = _SWAP_FUNCS[node.func.id]
            add(qual, "swap_func", stmt, node.func, "", other, node.func.id, other)
        elif isinstance(node, ast.Tuple | ast.List | ast.Set) and _is_collection(node, parent):
            for i, elt in enumerate(node.elts):
                changed = copy.copy(node)
                changed.elts = [*node.elts[:i], *node.elts[i + 1:]]
                add(qual, "drop_elem", stmt, node, f"{i}:{_unparse(elt)}", f"({_unparse(changed)})",
                    f"drop {_unparse(elt)}", _unparse(changed))

        if isinstance(node, ast.If | ast.While | ast.IfExp) and not _negation_is_cmp_flip(node.test):
            add(qual, "negate_cond", stmt, node.test, "", f"not ({_source_placeholder})", _unparse(node.test),
                f"not ({_unparse(node.test)})")
        if isinstance(node, ast.comprehension):
            for cond in node.ifs:
                if not _negation_is_cmp_flip(cond):
                    add(qual, "negate_cond", stmt, cond, "", f"not ({_source_placeholder})", _unparse(cond),
                        f"not ({_unparse(cond)})")
        if isinstance(node, ast.AugAssign) and isinstance(node.op, ast.Add | ast.Sub):
            changed = copy.copy(node)
            changed.op = ast.Sub() if isinstance(node.op, ast.Add) else ast.Add()
            add(qual, "aug_add_sub", stmt, node, "", _unparse(changed), _unparse(node), _unparse(changed))
        if isinstance(node, ast.Break | ast.Continue):
            other = "continue" if isinstance(node, ast.Break) else "break"
            add(qual, "break_continue", stmt, node, "", other, _unparse(node), other)
        if isinstance(node, ast.Return) and node.value is not None and not isinstance(node.value, ast.Constant):
            # (a constant returned is bool_flip's / off_by_one's; return False -> None changes nothing)
            add(qual, "return_none", stmt, node, "", "return None", _unparse(node), "return None")
        if qual != "<module>" and (
                (isinstance(node, ast.Assign) and self._rebinds(node))
                or isinstance(node, ast.AugAssign | ast.Delete | ast.Break | ast.Continue)
                or (isinstance(node, ast.Expr) and not isinstance(node.value, ast.Constant))
                or (isinstance(node, ast.Return) and node.value is None)):
            add(qual, "drop_stmt", stmt, node, "", "pass", _unparse(node), "pass")


def parse_module(short: str, source: bytes) -> ast.Module:
    try:
        return ast.parse(source, filename=MODULES.get(short, short))
    except SyntaxError as exc:
        raise ToolError(f"{MODULES.get(short, short)}: cannot parse ({exc.msg}, line {exc.lineno})") from None


def generate_from_source(short: str, source: bytes) -> list[Mutant]:
    """Every mutant of one module's source, in source order (deterministic)."""
    tree = parse_module(short, source)
    collector = _Collector()
    for stmt in tree.body:
        collector.walk(stmt, "<module>", stmt, tree)
    starts = [0]
    for line in source.splitlines(keepends=True):
        starts.append(starts[-1] + len(line))
    sha = _sha(source)
    seen: dict[str, int] = {}
    out: list[Mutant] = []
    for site in collector.sites:
        node = site.node
        start = starts[node.lineno - 1] + node.col_offset  # type: ignore[attr-defined]
        end = starts[node.end_lineno - 1] + node.end_col_offset  # type: ignore[attr-defined]
        original = source[start:end].decode("utf-8")
        replacement = site.replacement.replace(_source_placeholder, original)
        digest = hashlib.sha1(site.key.encode("utf-8")).hexdigest()[:8]
        base = f"{short}:{site.qualname}:{site.operator}:{digest}"
        seen[base] = seen.get(base, 0) + 1
        mid = base if seen[base] == 1 else f"{base}.{seen[base]}"
        line = node.lineno  # type: ignore[attr-defined]
        if site.operator in ("drop_elem",):
            desc = f"{site.before} from {_one_line(original, 50)}"
        else:
            desc = f"{_one_line(site.before, 50)}  ->  {_one_line(site.after, 50)}"
        mutant = Mutant(mid, short, site.qualname, site.operator, line, desc, start, end, replacement,
                        original, sha)
        out.append(mutant)
    return out


def compiles(mutant: Mutant, source: bytes) -> str | None:
    """None when the mutated module compiles, else the error in one line."""
    try:
        compile(mutant.apply(source), MODULES.get(mutant.module, mutant.module), "exec", dont_inherit=True)
    except (SyntaxError, ValueError) as exc:
        return f"{type(exc).__name__}: {getattr(exc, 'msg', exc)}"
    return None


def read_module(short: str, root: Path = ROOT) -> bytes:
    if short not in MODULES:
        raise ToolError(f"unknown module {short!r} (choose from {', '.join(MODULES)})")
    path = root / MODULES[short]
    try:
        return path.read_bytes()
    except OSError as exc:
        raise ToolError(f"{path}: cannot read ({exc.strerror or type(exc).__name__})") from None


def patch_mutant(path: Path, root: Path = ROOT) -> Mutant:
    """A fault written as a unified diff of one core module, as a mutant of the module as it is
    now: the span between the longest unchanged head and tail is replaced."""
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise ToolError(f"--patch {path}: cannot read ({getattr(exc, 'strerror', None) or type(exc).__name__})") from None
    targets = sorted(set(re.findall(r"^\+\+\+ b/(\S+)", text, re.MULTILINE)))
    if len(targets) != 1:
        raise ToolError(f"--patch {path}: a fault changes exactly one file; this patch changes {len(targets)}")
    short = next((s for s, rel in MODULES.items() if rel == targets[0]), None)
    if short is None:
        raise ToolError(f"--patch {path}: changes {targets[0]}, not one of {', '.join(MODULES.values())}")
    source = read_module(short, root)
    with tempfile.TemporaryDirectory() as tmp:
        copy_ = Path(tmp) / MODULES[short]
        copy_.parent.mkdir(parents=True)
        copy_.write_bytes(source)
        r = subprocess.run(["git", "apply", "--whitespace=nowarn", str(path.resolve())], cwd=tmp,
                           capture_output=True, text=True)
        if r.returncode != 0:
            reason = (r.stderr.strip().splitlines() or ["git apply failed"])[-1]
            raise ToolError(f"--patch {path}: does not apply to {MODULES[short]} as it is now ({reason})")
        patched = copy_.read_bytes()
    if patched == source:
        raise ToolError(f"--patch {path}: changes nothing")
    old, new = source.decode("utf-8"), patched.decode("utf-8")
    head = len(os.path.commonprefix([old, new]))
    tail = len(os.path.commonprefix([old[head:][::-1], new[head:][::-1]]))
    original, replacement = old[head:len(old) - tail], new[head:len(new) - tail]
    start = len(old[:head].encode())
    end = start + len(original.encode())
    removed = [ln[1:].strip() for ln in text.splitlines() if ln.startswith("-") and not ln.startswith("---")]
    added = [ln[1:].strip() for ln in text.splitlines() if ln.startswith("+") and not ln.startswith("+++")]
    change = f"{(removed or [''])[0]}  ->  {(added or [''])[0]}" + (" ..." if len(removed) + len(added) > 2 else "")
    return Mutant(f"patch:{path.name}", short, "(patch)", "patch", old.count("\n", 0, head) + 1,
                  _one_line(change, 120), start, end, replacement, original, _sha(source))


def patch_mutants(paths: Sequence[str], root: Path = ROOT) -> list[Mutant]:
    """The faults in these patch files and folders (a folder: its ``*.patch`` files, by name)."""
    files: list[Path] = []
    for name in paths:
        p = Path(name)
        if p.is_dir():
            found = sorted(p.glob("*.patch"))
            if not found:
                raise ToolError(f"--patch {name}: no *.patch file in this folder")
            files.extend(found)
        else:
            files.append(p)
    return [patch_mutant(p, root) for p in files]


def generate(modules: Iterable[str] | None = None, root: Path = ROOT) -> list[Mutant]:
    """Every mutant of the named modules (default: all), reading them now."""
    out: list[Mutant] = []
    for short in modules or MODULES:
        out.extend(generate_from_source(short, read_module(short, root)))
    return out


# ============================================================================ equivalents ===
def load_equivalents(path: Path = EQUIVALENTS_PATH) -> dict[str, str]:
    """Mutant id -> reason it is equivalent (no behaviour change)."""
    if not path.exists():
        return {}
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except yaml.YAMLError as exc:
        raise ToolError(f"{path}: YAML syntax error: {' '.join(str(exc).split())}") from None
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise ToolError(f"{path}: expected a mapping of mutant id -> reason, got {type(data).__name__}")
    bad = [k for k, v in data.items() if not isinstance(v, str) or len(v.strip()) <= 20]
    if bad:
        raise ToolError(f"{path}: {bad[0]}: the reason must be a string of more than 20 characters")
    return {str(k): v.strip() for k, v in data.items()}


# ================================================================================ running ===
@dataclass
class Result:
    id: str
    module: str
    qualname: str
    operator: str
    line: int
    description: str
    status: str  # killed | timeout | survived | equivalent | compile_error | stale | error
    stage: str | None = None  # pytest | verify | deep | timeout
    killed_by: str | None = None
    detail: str | None = None
    seconds: float = 0.0
    source_sha: str = ""
    test_files: int | None = None  # test files stage 1 ran (--by-coverage); None: the whole stage

    def to_json(self) -> dict[str, Any]:
        return dataclasses.asdict(self)


def _result(m: Mutant, status: str, **kw: Any) -> Result:
    return Result(m.id, m.module, m.qualname, m.operator, m.line, m.description, status,
                  source_sha=m.source_sha, **kw)


_GUARD = '''\
"""impl-mutants guard: the module under test must be the mutant in this slot."""
import hashlib, importlib, os, sys


def check():
    name, sha, slot = (os.environ[k] for k in ("IMPL_MUTANT_MODULE", "IMPL_MUTANT_SHA", "IMPL_MUTANT_SLOT"))
    try:
        module = importlib.import_module(name)
    except BaseException:
        return None  # a mutant that does not import: the suite reports it
    path = os.path.realpath(module.__file__)
    with open(path, "rb") as f:
        ok = path.startswith(slot + os.sep) and hashlib.sha256(f.read()).hexdigest() == sha
    return None if ok else f"impl-mutants guard: {name} was imported from {path}, not the mutant"


def pytest_configure(config):
    problem = check()
    if problem:
        import pytest
        pytest.exit(problem, returncode=%RC%)


if __name__ == "__main__":  # the verify stage
    problem = check()
    if problem:
        print(problem, file=sys.stderr)
        sys.exit(%RC%)
    from vita_e.cli import main
    sys.exit(main(sys.argv[1:]))
'''.replace("%RC%", str(GUARD_RC))


class Slot:
    """A scratch copy of the package that shadows the editable install."""

    def __init__(self, base: Path, index: int) -> None:
        self.dir = Path(os.path.realpath(base)) / f"slot{index}"
        self.dir.mkdir(parents=True, exist_ok=True)
        (self.dir / "_impl_mutant_guard.py").write_text(_GUARD, encoding="utf-8")

    def sync(self) -> None:
        """Refresh the copy from the working tree (other people may be editing it)."""
        target = self.dir / PACKAGE
        if target.exists():
            shutil.rmtree(target)
        _copy_package(ROOT / PACKAGE, target)

    def write(self, short: str, data: bytes) -> Path:
        path = self.dir / MODULES[short]
        path.write_bytes(data)
        return path


def _copy_package(src: Path, dst: Path) -> None:
    """Copy the sources; link what is big or is itself a link (spec_data, checkpoints)."""
    dst.mkdir(parents=True)
    for entry in os.scandir(src):
        s, d = Path(entry.path), dst / entry.name
        if entry.name == "__pycache__" or entry.name.endswith(".egg-info"):
            continue
        if entry.is_symlink():
            d.symlink_to(s.resolve())
        elif entry.is_dir():
            if entry.name == "checkpoints":
                d.symlink_to(s.resolve())
            else:
                _copy_package(s, d)
        elif entry.is_file():
            if entry.stat().st_size > 512 * 1024:
                d.symlink_to(s.resolve())
            else:
                shutil.copy2(s, d)


def discover_fast_suite(root: Path = ROOT) -> list[str]:
    """Stage 1's test files, cheapest known first."""
    files: list[str] = []
    for folder in FAST_SUITE_DIRS:
        files += sorted(p.relative_to(root).as_posix() for p in (root / folder).glob("test_*.py"))
    files = [f for f in files if f not in EXCLUDED_TEST_FILES]
    unknown_rank = len(CHEAP_FIRST) - 2.5  # new files run before the two slowest known ones

    def rank(f: str) -> float:
        return CHEAP_FIRST.index(f) if f in CHEAP_FIRST else unknown_rank

    return sorted(files, key=lambda f: (rank(f), f))


def fast_stage_files(root: Path = ROOT, seconds: dict[str, float] | None = None) -> list[str]:
    """Stage 1's test files; with ``seconds`` (file -> measured time), the quickest first."""
    files = discover_fast_suite(root)
    if seconds:
        known = max(seconds.values(), default=0.0)
        files = sorted(files, key=lambda f: seconds.get(f, known))  # stable: ties keep their order
    return files


def with_deselects(files: Sequence[str], extra: Sequence[str] = ()) -> list[str]:
    """Test files as pytest arguments, the slow tests among them (and ``extra``) deselected."""
    args = list(files)
    for node in [*SLOW_TESTS, *extra]:
        if node.split("::")[0] in files:
            args += ["--deselect", node]
    return args


def fast_stage_args(root: Path = ROOT, seconds: dict[str, float] | None = None) -> list[str]:
    """Stage 1's arguments; with ``seconds`` (file -> measured time), the quickest files first."""
    return with_deselects(fast_stage_files(root, seconds))


@dataclass
class Plan:
    """What to run against each mutant."""

    pytest_args: list[str]
    verify: bool = True
    deep: bool = False
    timeout: float = DEFAULT_TIMEOUT_S
    # --by-coverage: stage 1 runs only the files (of ``files``, in that order) that execute the
    # mutant's code, with ``deselect`` applied; None: ``pytest_args`` for every mutant
    coverage: Any = None  # impl_coverage.CoverageMap
    files: list[str] = dataclasses.field(default_factory=list)
    deselect: list[str] = dataclasses.field(default_factory=list)


class _Timeout(Exception):
    pass


def _run(cmd: list[str], env: dict[str, str], deadline: float, procs: set[subprocess.Popen[str]],
         lock: threading.Lock) -> tuple[int, str]:
    remaining = deadline - time.monotonic()
    if remaining <= 0:
        raise _Timeout
    proc = subprocess.Popen(cmd, cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, start_new_session=True)
    with lock:
        procs.add(proc)
    try:
        out, _ = proc.communicate(timeout=remaining)
    except subprocess.TimeoutExpired:
        _kill(proc)
        proc.communicate()
        raise _Timeout from None
    except BaseException:  # interrupted: take the stage's process group down with us
        _kill(proc)
        raise
    finally:
        with lock:
            procs.discard(proc)
    return proc.returncode, out


def _kill(proc: subprocess.Popen[str]) -> None:
    with contextlib.suppress(ProcessLookupError, PermissionError):
        os.killpg(proc.pid, signal.SIGKILL)  # the group this tool started for that stage


_FAILED = re.compile(r"^(FAILED|ERROR) (.+?)(?: - (.*))?$", re.MULTILINE)  # ids may hold spaces: [a b]
_VERIFY_FAIL = re.compile(r"^\s+FAIL (\S+):", re.MULTILINE)


def _pytest_kill(out: str, rc: int) -> tuple[str, str]:
    m = _FAILED.search(out)
    if m:
        what = m.group(2) if m.group(1) == "FAILED" else f"collection error in {m.group(2)}"
        return what, _one_line(m.group(3) or "", 160)
    lines = [ln for ln in out.strip().splitlines() if ln.strip()]
    return f"pytest exit {rc}", _one_line(lines[-1] if lines else "", 160)


def _verify_kill(out: str, rc: int) -> tuple[str, str]:
    names = _VERIFY_FAIL.findall(out)
    if names:
        return "verify: " + ", ".join(names), ""
    lines = [ln for ln in out.strip().splitlines() if ln.strip()]
    return f"verify exit {rc}", _one_line(lines[-1] if lines else "", 160)


class Runner:
    def __init__(self, plan: Plan, jobs: int = 1) -> None:
        self.plan = plan
        self._base = Path(tempfile.mkdtemp(prefix="impl_mutants-"))
        self._free: list[Slot] = [Slot(self._base, i) for i in range(jobs)]
        self._lock = threading.Lock()
        self._procs: set[subprocess.Popen[str]] = set()
        self.last_output: dict[str, str] = {}  # stage -> output of the latest run (one slot: the baseline)

    def close(self) -> None:
        with self._lock:
            procs = list(self._procs)
        for p in procs:
            _kill(p)
        shutil.rmtree(self._base, ignore_errors=True)

    def _env(self, slot: Slot, short: str, data: bytes) -> dict[str, str]:
        env = dict(os.environ)
        env.update({
            # the slot's package first; the checkout after it only for the ``tests`` package the
            # test files import their helpers from (the guard checks which vita_e is loaded)
            "PYTHONPATH": os.pathsep.join([str(slot.dir), str(ROOT), *filter(None, [env.get("PYTHONPATH")])]),
            "PYTHONSAFEPATH": "1", "PYTHONDONTWRITEBYTECODE": "1", "CI": "true",
            "IMPL_MUTANT_MODULE": f"{PACKAGE}.fsm.{short}", "IMPL_MUTANT_SHA": _sha(data),
            "IMPL_MUTANT_SLOT": str(slot.dir), "MUJOCO_GL": env.get("MUJOCO_GL", "egl"),
        })
        env.pop("HYPOTHESIS_PROFILE", None)
        return env

    def _stages(self, files: list[str] | None = None) -> list[tuple[str, list[str]]]:
        """The stages; ``files``: stage 1's test files for this mutant (None: the plan's
        arguments; an empty list: no test file reaches the mutant, stage 1 is left out)."""
        py = sys.executable
        stages = []
        if files is None or files:
            args = self.plan.pytest_args if files is None else with_deselects(files, self.plan.deselect)
            stages.append(("pytest", [py, "-m", "pytest", *PYTEST_BASE, "-p", "_impl_mutant_guard", *args]))
        if self.plan.verify:
            stages.append(("verify", [py, "-m", "_impl_mutant_guard", "verify"]))
        if self.plan.deep:
            stages.append(("deep", [py, "-m", "pytest", *PYTEST_BASE, "-p", "_impl_mutant_guard",
                                    *SLOW_TESTS]))
        return stages

    def files_for(self, mutant: Mutant, source: bytes) -> list[str] | None:
        """Stage 1's files for this mutant of ``source`` (the unmutated module): with
        --by-coverage the ones that execute its code; None: the whole stage."""
        if self.plan.coverage is None:
            return None
        return self.plan.coverage.files_for(mutant.module, source, mutant.start, mutant.end,
                                            self.plan.files, ROOT)

    def run_source(self, mutant: Mutant, data: bytes, slot: Slot, files: list[str] | None = None) -> Result:
        """Run the suite with ``data`` as the mutant's module in ``slot`` (``files``: see
        :meth:`_stages`)."""
        t0 = time.monotonic()
        deadline = t0 + self.plan.timeout
        slot.sync()
        slot.write(mutant.module, data)
        env = self._env(slot, mutant.module, data)
        n_files = None if files is None else len(files)
        try:
            for stage, cmd in self._stages(files):
                rc, out = _run(cmd, env, deadline, self._procs, self._lock)
                self.last_output[stage] = out
                if rc == GUARD_RC and "impl-mutants guard" in out:
                    return _result(mutant, "error", stage=stage, detail=_one_line(out, 200),
                                   seconds=time.monotonic() - t0)
                if rc == 0:
                    continue
                if stage != "verify" and rc in (4, 5):  # usage error / nothing collected
                    return _result(mutant, "error", stage=stage,
                                   detail=f"pytest exit {rc}: " + _one_line(out[-300:], 200),
                                   seconds=time.monotonic() - t0)
                by, detail = _verify_kill(out, rc) if stage == "verify" else _pytest_kill(out, rc)
                return _result(mutant, "killed", stage=stage, killed_by=by, detail=detail or None,
                               seconds=time.monotonic() - t0, test_files=n_files)
        except _Timeout:
            return _result(mutant, "timeout", stage="timeout", killed_by="timeout",
                           detail=f"ran past {self.plan.timeout:.0f} s", seconds=time.monotonic() - t0,
                           test_files=n_files)
        return _result(mutant, "survived", seconds=time.monotonic() - t0, test_files=n_files)

    def run(self, mutant: Mutant) -> Result:
        """Regenerate the mutant from the module as it is now, then run it."""
        source = read_module(mutant.module)
        current = mutant
        if _sha(source) != mutant.source_sha:
            current = next((m for m in generate_from_source(mutant.module, source) if m.id == mutant.id), None)
            if current is None:
                return _result(mutant, "stale", detail="the mutated code changed since the mutants were listed")
        problem = compiles(current, source)
        if problem:
            return _result(current, "compile_error", detail=problem)
        files = self.files_for(current, source)
        with self._lock:
            slot = self._free.pop()
        try:
            return self.run_source(current, current.apply(source), slot, files)
        finally:
            with self._lock:
                self._free.append(slot)


# ================================================================================ reports ===
def format_line(r: Result) -> str:
    where = f"{r.id}  (L{r.line}: {r.description})"
    files = "" if r.test_files is None else f", {r.test_files} test file(s) reach it"
    if r.status == "killed":
        return f"KILLED     {where}  by {r.killed_by} [{r.stage}] in {r.seconds:.1f}s{files}"
    if r.status == "timeout":
        return f"TIMEOUT    {where}  after {r.seconds:.1f}s{files}"
    if r.status == "survived":
        return f"SURVIVED   {where}  in {r.seconds:.1f}s{files}"
    if r.status == "equivalent":
        return f"EQUIVALENT {where}  ({r.detail})"
    if r.status == "compile_error":
        return f"SKIPPED    {where}  does not compile ({r.detail})"
    if r.status == "stale":
        return f"STALE      {where}  ({r.detail})"
    return f"ERROR      {where}  [{r.stage}] {r.detail}"


def summarize(results: Sequence[Result], equivalents: dict[str, str]) -> tuple[list[str], list[Result]]:
    """Summary lines, and the survivors not listed as equivalent."""
    lines: list[str] = []
    header = (f"{'module':<11}{'generated':>10}{'killed':>8}{'timeout':>8}{'equiv':>7}{'survived':>9}"
              f"{'skipped':>9}{'stale/err':>10}{'kill rate':>11}")
    lines.append(header)
    total: dict[str, int] = {}
    for short in [*MODULES, None]:
        rs = [r for r in results if short is None or r.module == short]
        if short is not None and not rs:
            continue
        c = {k: sum(1 for r in rs if r.status == k) for k in
             ("killed", "timeout", "equivalent", "survived", "compile_error", "stale", "error")}
        if short is None:
            total = c
        denom = len(rs) - c["equivalent"] - c["compile_error"] - c["stale"] - c["error"]
        rate = f"{100.0 * (c['killed'] + c['timeout']) / denom:.1f}%" if denom else "-"
        lines.append(f"{short or 'total':<11}{len(rs):>10}{c['killed'] + c['timeout']:>8}{c['timeout']:>8}"
                     f"{c['equivalent']:>7}{c['survived']:>9}{c['compile_error']:>9}"
                     f"{c['stale'] + c['error']:>10}{rate:>11}")
    times = [r.seconds for r in results if r.status in ("killed", "timeout", "survived")]
    if times:
        lines.append(f"wall time per mutant: median {statistics.median(times):.1f}s, max {max(times):.1f}s, "
                     f"total {sum(times) / 60:.1f} min ({len(times)} run)")
    stages: dict[str, int] = {}
    for r in results:
        if r.status == "killed":
            stages[r.stage or "?"] = stages.get(r.stage or "?", 0) + 1
    if stages:
        lines.append("killed at stage: " + ", ".join(f"{k} {v}" for k, v in sorted(stages.items())))
    survivors = [r for r in results if r.status == "survived" and r.id not in equivalents]
    if survivors:
        lines.append(f"{len(survivors)} survivor(s) not listed in {_rel(EQUIVALENTS_PATH)}:")
        lines += [f"  {r.id}  L{r.line}: {r.description}" for r in survivors]
    if total.get("error"):
        lines.append(f"{total['error']} mutant(s) could not be run (ERROR): see above")
    return lines, survivors


def _rel(path: Path) -> str:
    try:
        return str(path.resolve().relative_to(ROOT))
    except ValueError:
        return str(path)


# ==================================================================================== CLI ===
class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # usage errors: one line, exit 2
        self.exit(2, f"{self.prog}: error: {message}\n")


def _modules(values: list[str] | None) -> list[str]:
    if not values:
        return list(MODULES)
    out: list[str] = []
    for v in values:
        for name in filter(None, (x.strip() for x in v.split(","))):
            if name not in MODULES:
                raise ToolError(f"--module: unknown module {name!r} (choose from {', '.join(MODULES)})")
            if name not in out:
                out.append(name)
    return out


def _read_ids(path: str) -> set[str]:
    try:
        text = Path(path).read_text(encoding="utf-8")
    except OSError as exc:
        raise ToolError(f"--ids-file {path}: cannot read ({exc.strerror or type(exc).__name__})") from None
    return {ln.split("#", 1)[0].strip() for ln in text.splitlines()} - {""}


def select(args: argparse.Namespace) -> tuple[list[Mutant], int]:
    """The mutants the arguments name (in generation order), and how many were generated."""
    patches = getattr(args, "patch", None)
    mutants = patch_mutants(patches) if patches else generate(_modules(args.module))
    generated = len(mutants)
    if args.only:
        mutants = [m for m in mutants if args.only in m.id]
    if getattr(args, "ids_file", None):
        wanted = _read_ids(args.ids_file)
        unknown = sorted(wanted - {m.id for m in mutants})
        if unknown:
            more = f" (+{len(unknown) - 1} more)" if len(unknown) > 1 else ""
            print(f"impl_mutants: note: --ids-file names {unknown[0]}{more}, not among the selected mutants",
                  file=sys.stderr)
        mutants = [m for m in mutants if m.id in wanted]
    sample = getattr(args, "sample", None)
    if sample is not None:
        if sample < 1:
            raise ToolError(f"--sample {sample}: must be at least 1")
        if sample < len(mutants):
            chosen = set(random.Random(args.seed).sample(sorted(m.id for m in mutants), sample))
            mutants = [m for m in mutants if m.id in chosen]
    return mutants, generated


def cmd_list(args: argparse.Namespace) -> int:
    modules = _modules(args.module)
    mutants, _ = select(args)
    if not args.counts:
        sources = {s: read_module(s) for s in modules}
        for m in mutants:
            flag = "" if compiles(m, sources[m.module]) is None else "  [does not compile]"
            print(f"{m.id}\tL{m.line}\t{m.description}{flag}")
    counts: dict[str, dict[str, int]] = {}
    for m in mutants:
        counts.setdefault(m.module, {}).setdefault(m.operator, 0)
        counts[m.module][m.operator] += 1
    out = sys.stderr if not args.counts else sys.stdout
    for short in modules:
        ops = counts.get(short, {})
        detail = ", ".join(f"{k} {v}" for k, v in sorted(ops.items()))
        print(f"# {short}: {sum(ops.values())} mutants ({detail})", file=out)
    print(f"# total: {len(mutants)} mutants", file=out)
    return 0


def _load_previous(path: Path) -> dict[str, Result]:
    done: dict[str, Result] = {}
    if not path.exists():
        return done
    fields = {f.name for f in dataclasses.fields(Result)}
    for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        if not line.strip():
            continue
        try:
            data = json.loads(line)
            r = Result(**{k: v for k, v in data.items() if k in fields})
        except (ValueError, TypeError):
            raise ToolError(f"--resume: {path}:{n}: not a result line") from None
        if r.status != "error":
            done[r.id] = r
    return done


def cmd_run(args: argparse.Namespace) -> int:
    if args.jobs < 1 or args.jobs > 16:
        raise ToolError(f"--jobs {args.jobs}: must be between 1 and 16")
    if args.timeout <= 0:
        raise ToolError(f"--timeout {args.timeout}: must be positive")
    equivalents = load_equivalents(Path(args.equivalents))
    mutants = args.selected if getattr(args, "selected", None) is not None else select(args)[0]
    if not mutants:
        raise ToolError("no mutant matches the selection")
    pytest_args = stage_one_args(args)
    plan = Plan(pytest_args, verify=not args.no_verify, deep=args.deep, timeout=args.timeout)
    if getattr(args, "coverage", None) is not None:
        plan.coverage = args.coverage
        plan.files = fast_stage_files(seconds=getattr(args, "file_seconds", None) or args.coverage.seconds)
        plan.deselect = list(args.deselect)
    out_path = Path(args.out) if Path(args.out).is_absolute() else ROOT / args.out
    previous = _load_previous(out_path) if args.resume else {}
    results: list[Result] = [previous[m.id] for m in mutants if m.id in previous]
    todo = [m for m in mutants if m.id not in previous]
    try:
        out_path.parent.mkdir(parents=True, exist_ok=True)
        out_file = out_path.open("a" if args.resume else "w", encoding="utf-8")
    except OSError as exc:
        raise ToolError(f"--out {args.out}: cannot write ({exc.strerror or type(exc).__name__})") from None
    stage_one = ("the test files that execute the mutated code (--by-coverage), of: " + " ".join(plan.files)
                 if plan.coverage is not None else " ".join(pytest_args))
    print(f"# {len(mutants)} mutants selected ({len(results)} already in {_rel(out_path)}, {len(todo)} to run); "
          f"stage 1: pytest {stage_one}" + ("; stage 2: vita-e verify" if plan.verify else "")
          + ("; stage 3: slow tests" if plan.deep else ""), flush=True)
    runner = Runner(plan, args.jobs)
    lock = threading.Lock()

    def one(m: Mutant) -> Result:
        if m.id in equivalents and not args.check_equivalents:
            r = _result(m, "equivalent", detail=equivalents[m.id])
        else:
            r = runner.run(m)
            if r.status == "survived" and m.id in equivalents:
                r.status, r.detail = "equivalent", equivalents[m.id]
        with lock:
            results.append(r)
            out_file.write(json.dumps(r.to_json()) + "\n")
            out_file.flush()
            print(format_line(r), flush=True)
        return r

    interrupted = False
    try:
        if args.jobs == 1:
            for m in todo:
                one(m)
        else:
            with ThreadPoolExecutor(args.jobs) as pool:
                list(pool.map(one, todo))
    except KeyboardInterrupt:
        interrupted = True
        print("# interrupted: the summary covers the mutants that finished", flush=True)
    finally:
        runner.close()
        out_file.close()
    lines, survivors = summarize(results, equivalents)
    for line in lines:
        print(line)
    if interrupted:
        return 130
    errors = any(r.status == "error" for r in results)
    return 1 if survivors or errors else 0


_DURATION = re.compile(r"^\s*([\d.]+)s (?:setup|call|teardown)\s+([^\s:]+\.py)::", re.MULTILINE)


def file_seconds(pytest_output: str) -> dict[str, float]:
    """Seconds per test file from pytest's ``--durations=0`` report."""
    out: dict[str, float] = {}
    for secs, path in _DURATION.findall(pytest_output):
        out[path] = out.get(path, 0.0) + float(secs)
    return out


def stage_one_args(args: argparse.Namespace) -> list[str]:
    try:
        out = shlex.split(args.pytest_args) if args.pytest_args is not None \
            else fast_stage_args(seconds=getattr(args, "file_seconds", None))
    except ValueError as exc:
        raise ToolError(f"--pytest-args: {exc}") from None
    for node in args.deselect:
        out += ["--deselect", node]
    return out


def _run_unmutated(args: argparse.Namespace, plan: Plan, what: str) -> tuple[Result, dict[str, str]]:
    """Run ``plan`` in a mutant's slot on the unmutated code of the first selected module: the
    result ("survived" when every stage passed) and each stage's output."""
    runner = Runner(plan)
    try:
        short = _modules(args.module)[0]
        source = read_module(short)
        fake = Mutant(f"{short}:<{what}>", short, f"<{what}>", "none", 0, "the unmutated code",
                      0, 0, "", "", _sha(source))
        return runner.run_source(fake, source, runner._free[0]), runner.last_output
    finally:
        runner.close()


def check_collects(args: argparse.Namespace) -> None:
    """Stage 1 must collect on the unmutated code in a mutant's slot (seconds, also with
    --skip-baseline): a suite that cannot even be collected there would count every mutant
    as killed by its collection error."""
    plan = Plan([*stage_one_args(args), "--collect-only", "-q"], verify=False, timeout=args.timeout)
    r, _ = _run_unmutated(args, plan, "collect")
    if r.status != "survived":
        raise ToolError(f"the suite does not collect in a mutant's slot on the unmutated code "
                        f"({r.status}: {r.killed_by or ''} {r.detail or ''})")


def check_baseline(args: argparse.Namespace) -> None:
    """The suite must pass on the unmutated code, or every mutant would look killed."""
    pytest_args = [*stage_one_args(args), "--durations=0", "--durations-min=0"]
    print("# baseline: running the suite on the unmutated code ...", flush=True)
    r, output = _run_unmutated(args, Plan(pytest_args, verify=not args.no_verify, deep=args.deep,
                                          timeout=args.timeout), "baseline")
    if r.status != "survived":
        raise ToolError(f"the suite fails on the unmutated code ({r.status}: {r.killed_by or ''} "
                        f"{r.detail or ''}); fix that first or pass --skip-baseline")
    print(f"# baseline: the suite passes on the unmutated code in {r.seconds:.1f}s", flush=True)
    if args.pytest_args is None:  # the quickest files first: a killed mutant dies sooner
        args.file_seconds = file_seconds(output.get("pytest", ""))
    if r.seconds * TIMEOUT_OVER_BASELINE > args.timeout:
        args.timeout = round(r.seconds * TIMEOUT_OVER_BASELINE)
        print(f"# per-mutant timeout raised to {args.timeout:.0f}s ({TIMEOUT_OVER_BASELINE}x the baseline): "
              "a mutant only counts as hanging when it runs far past the unmutated suite", flush=True)


def coverage_map(args: argparse.Namespace, rebuild: bool = False) -> Any:
    """The coverage map of stage 1 at --coverage-map, built (and saved) when it is missing, does
    not match the modules to mutate, or ``rebuild``. A test file new or changed since it was
    made runs for every mutant (``CoverageMap.files_for``): a rebuild is not needed for it."""
    path = Path(args.coverage_map) if Path(args.coverage_map).is_absolute() else ROOT / args.coverage_map
    files = discover_fast_suite()
    modules = {short: read_module(short) for short in MODULES}
    cmap = None if rebuild else impl_coverage.load(path)
    if cmap is not None:
        stale = cmap.stale_modules({m: modules[m] for m in _modules(args.module)})
        changed = [f for f in files if cmap.changed(f, ROOT)]
        if not stale:
            note = (f"; test files new or changed since, run for every mutant: {', '.join(changed)}"
                    if changed else " (matches the modules and test files)")
            print(f"# coverage map: {_rel(path)}{note}", flush=True)
            return cmap
        print(f"# coverage map: {_rel(path)}: changed since it was made: {', '.join(stale)}; rebuilding",
              flush=True)
    runner = Runner(Plan([]), jobs=1)
    try:
        slot = runner._free[0]
        slot.sync()
        short = next(iter(MODULES))
        env = runner._env(slot, short, modules[short])
        py = sys.executable

        def pytest_cmd(test_file: str) -> list[str]:
            return [py, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-p", "_impl_mutant_guard",
                    *with_deselects([test_file], args.deselect)]

        t0 = time.monotonic()
        print(f"# coverage map: running {len(files)} test files under coverage, each on its own "
              f"({args.jobs} at a time) ...", flush=True)
        try:
            cmap = impl_coverage.build(slot.dir, MODULES, files, pytest_cmd, env, ROOT,
                                       runner._base / "coverage", jobs=args.jobs,
                                       progress=lambda line: print(line, flush=True))
        except (RuntimeError, subprocess.TimeoutExpired) as exc:
            raise ToolError(f"coverage map: {exc}") from None
    finally:
        runner.close()
    impl_coverage.save(cmap, path)
    print(f"# coverage map: {_rel(path)} written in {time.monotonic() - t0:.0f}s", flush=True)
    return cmap


def cmd_coverage_map(args: argparse.Namespace) -> int:
    cmap = coverage_map(args, rebuild=True)
    for short, lines in cmap.modules.items():
        reached = sum(1 for n in lines.statements if lines.runs.get(n))
        print(f"{short:<17}{len(lines.statements):>6} statements, {reached:>5} executed by a test file, "
              f"{len(lines.statements) - reached:>4} by none")
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="impl_mutants", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    def selection(p: argparse.ArgumentParser) -> None:
        p.add_argument("--module", action="append", default=None,
                       help=f"module(s) to mutate, repeatable or comma-separated ({', '.join(MODULES)}; default all)")
        p.add_argument("--only", default=None, help="only mutants whose id contains this")
        p.add_argument("--ids-file", default=None, help="only the ids in this file (one a line, # comments)")
        p.add_argument("--sample", type=int, default=None, help="a random sample of N of the selected mutants")
        p.add_argument("--seed", type=int, default=0, help="seed of --sample (default 0)")
        p.add_argument("--patch", action="append", default=None, metavar="FILE|DIR",
                       help="instead of the generated mutants: faults written as unified diffs of a core "
                            "module (repeatable; a folder: its *.patch files)")

    p = sub.add_parser("list", help="print every mutant: id, line, description")
    selection(p)
    p.add_argument("--counts", action="store_true", help="only the number of mutants per module and operator")
    p.set_defaults(func=cmd_list)

    p = sub.add_parser("run", help="run the verification suite against each mutant")
    selection(p)
    p.add_argument("--jobs", type=int, default=1, help="mutants run at the same time (default 1)")
    p.add_argument("--timeout", type=float, default=DEFAULT_TIMEOUT_S,
                   help=f"seconds per mutant, all stages together (default {DEFAULT_TIMEOUT_S:.0f})")
    p.add_argument("--out", default=DEFAULT_OUT, help=f"JSON-lines results (default {DEFAULT_OUT})")
    p.add_argument("--resume", action="store_true", help="skip the ids already in --out and append to it")
    p.add_argument("--deep", action="store_true", help="stage 3: also the slow tests")
    p.add_argument("--no-verify", action="store_true", help="skip stage 2 (vita-e verify)")
    p.add_argument("--pytest-args", default=None,
                   help="stage 1's test selection instead of the default (e.g. 'tests/fsm/test_reference_traces.py')")
    p.add_argument("--deselect", action="append", default=[], metavar="NODE",
                   help="also leave this test out of stage 1 (repeatable; e.g. one that fails on the unmutated code)")
    p.add_argument("--equivalents", default=str(EQUIVALENTS_PATH), help="the equivalents file")
    p.add_argument("--check-equivalents", action="store_true",
                   help="also run the mutants listed as equivalent (killed ones are reported KILLED)")
    p.add_argument("--skip-baseline", action="store_true",
                   help="do not first check that the suite passes on the unmutated code")
    p.add_argument("--by-coverage", action="store_true",
                   help="stage 1 runs only the test files that execute the mutated code, from the "
                        "coverage map (built first when missing or out of date); not with --pytest-args")
    p.add_argument("--coverage-map", default=DEFAULT_COVERAGE_MAP,
                   help=f"where the coverage map is kept (default {DEFAULT_COVERAGE_MAP})")
    p.set_defaults(func=cmd_run)

    p = sub.add_parser("coverage-map", help="(re)build the map of which test files execute each line")
    p.add_argument("--coverage-map", default=DEFAULT_COVERAGE_MAP,
                   help=f"where to write it (default {DEFAULT_COVERAGE_MAP})")
    p.add_argument("--jobs", type=int, default=1, help="test files mapped at the same time (default 1)")
    p.add_argument("--deselect", action="append", default=[], metavar="NODE",
                   help="leave this test out (repeatable), as for run")
    p.set_defaults(func=cmd_coverage_map, module=None)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        if args.command == "run":
            _modules(args.module)  # bad input before the long baseline run
            load_equivalents(Path(args.equivalents))
            args.selected = select(args)[0]
            if not args.selected:
                raise ToolError("no mutant matches the selection")
            if args.by_coverage and args.pytest_args is not None:
                raise ToolError("--by-coverage selects from the default stage 1: leave out --pytest-args")
            check_collects(args)
            if not args.skip_baseline:
                check_baseline(args)
            args.coverage = coverage_map(args) if args.by_coverage else None
        return int(args.func(args) or 0)
    except ToolError as exc:
        print(f"impl_mutants: error: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        return 0
    except KeyboardInterrupt:
        print("impl_mutants: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
