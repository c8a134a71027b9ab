"""tools/impl_mutants.py, the implementation-mutant command: fast checks of the tool itself.

The full run (every mutant against the whole suite) takes hours and is `make impl-mutants`;
here: generation is deterministic, ids are unique and survive unrelated edits, every operator
makes code that compiles, a known fault is KILLED by a small named part of the suite, and the
equivalents file names real mutants with reasons.
"""

from __future__ import annotations

import importlib.util
import json
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
_spec = importlib.util.spec_from_file_location("impl_mutants", ROOT / "tools" / "impl_mutants.py")
im = importlib.util.module_from_spec(_spec)
sys.modules["impl_mutants"] = im  # dataclasses look their module up by name
_spec.loader.exec_module(im)

# Small named parts of the suite that catch the two known faults below (seconds, not minutes).
DEADLINE_TESTS = ["tests/fsm/test_reference_traces.py", "-k", "hung_model"]
# a task stopped before the arm moved, then another: it starts at once, on its own instruction
TASK_TESTS = ["tests/fsm/test_new_task_from_where_it_stopped.py", "-k", "never_moved"]
BOTH = ["tests/fsm/test_reference_traces.py", "-k", "hung_model or estop_input_stops"]

# Every construct an operator applies to, in one made-up module.
SAMPLE = b'''
import logging

KINDS = ("a", "b", "c")
CLASSES = (int, str)


def f(x, items, flag=True):
    """A docstring is never mutated."""
    logging.getLogger("x").info("never mutated")
    total = 0
    total = len(items) + 1 - x
    total += 2
    if x == 1 and not flag:
        total = min(total, 3)
    while x < 2 or x is None:
        x = max(x, 5)
        break
    for i in items:
        if i in KINDS:
            continue
        del i
    ok = any(i > 0 for i in items if i >= 1) if x <= 3 else all(items)
    if isinstance(x, (int, str)):
        f(x - 1, items)
    if not ok:
        return
    if x != 4:
        raise ValueError("not mutated: " + str(x))
    return total


def __repr__(self):
    return 1 + 1
'''


def _core_mutants():
    return im.generate(["core"])


def _find(mutants, qualname, operator, predicate):
    found = [m for m in mutants if m.qualname == qualname and m.operator == operator and predicate(m)]
    assert len(found) == 1, (qualname, operator, [m.id for m in found])
    return found[0]


def test_generation_is_deterministic_and_ids_are_unique():
    first, second = im.generate(), im.generate()
    assert first == second
    ids = [m.id for m in first]
    assert len(ids) == len(set(ids))
    assert {m.module for m in first} == set(im.MODULES)
    for m in first:
        assert m.id.startswith(f"{m.module}:{m.qualname}:{m.operator}:")


def test_ids_do_not_change_when_an_unrelated_line_is_inserted_above_a_function():
    source = im.read_module("core")
    before = im.generate_from_source("core", source)
    lines = source.decode().splitlines(keepends=True)
    at = next(i for i, ln in enumerate(lines) if ln.startswith("class "))  # above the first class
    inside = next(i for i, ln in enumerate(lines) if ln.strip().startswith("def _on_tick"))
    edited = "".join(lines[:at] + ["UNRELATED = 12345  # an inserted line\n"] + lines[at:inside]
                     + ["    def _unrelated(self) -> int:\n", "        return self._seq + 1\n"]
                     + lines[inside:]).encode()
    after = {m.id: m for m in im.generate_from_source("core", edited)}
    for m in before:
        assert m.id in after, m.id
        shift = 1 if m.line <= inside else 3
        assert after[m.id].line == m.line + shift, m.id
        assert after[m.id].replacement == m.replacement
    assert len(after) > len(before)  # the new lines have mutants of their own


def test_every_operator_produces_code_that_compiles():
    mutants = im.generate_from_source("sample", SAMPLE)
    assert {m.operator for m in mutants} == set(im.OPERATORS)
    for m in mutants:
        assert im.compiles(m, SAMPLE) is None, (m.id, m.replacement)
        assert m.apply(SAMPLE) != SAMPLE
    # never mutated: docstrings, logging calls, raise statements and their messages, __repr__
    assert not [m for m in mutants if m.qualname == "__repr__"]
    assert not [m for m in mutants if "not mutated" in m.original or "logging" in m.original]
    for short in im.MODULES:  # and every third mutant of the real modules (all of them: seconds)
        source = im.read_module(short)
        for m in im.generate_from_source(short, source)[::3]:
            assert im.compiles(m, source) is None, (m.id, m.replacement)


def test_skipped_constructs_and_descriptions():
    mutants = _core_mutants()
    assert all("\n" not in m.description for m in mutants)
    assert not [m for m in mutants if m.qualname.endswith(("__repr__", "__str__"))]
    # a dropped first binding of a local would only be a NameError: not generated
    assert not [m for m in mutants if m.operator == "drop_stmt" and m.original.startswith("core, ctx =")]


@pytest.fixture(scope="module")
def subsets_pass_unmutated():
    """The small subsets pass on the unmutated code (else a KILLED below would mean nothing)."""
    runner = im.Runner(im.Plan(BOTH, verify=False, timeout=120))
    try:
        source = im.read_module("core")
        fake = im.Mutant("core:<baseline>", "core", "<baseline>", "none", 0, "", 0, 0, "", "", im._sha(source))
        baseline = runner.run_source(fake, source, runner._free[0])
    finally:
        runner.close()
    assert baseline.status == "survived", f"the subset fails on the unmutated code: {baseline}"


def _run_one(mutant, pytest_args):
    runner = im.Runner(im.Plan(pytest_args, verify=False, timeout=120))
    try:
        return runner.run(mutant)
    finally:
        runner.close()


def test_flipping_the_decision_deadline_comparison_is_killed(subsets_pass_unmutated):
    m = _find(_core_mutants(), "Core._on_tick", "cmp_flip",
              lambda m: "decision_deadline_ticks" in m.original and m.replacement.startswith("slot.age > "))
    result = _run_one(m, DEADLINE_TESTS)
    assert result.status == "killed", result
    assert result.stage == "pytest" and result.killed_by.startswith("tests/fsm/test_reference_traces.py::")


def test_dropping_the_task_reset_in_stop_action_is_killed(subsets_pass_unmutated):
    m = _find(_core_mutants(), "_Slot.stop_action", "drop_stmt", lambda m: m.original == "self.instruction = None")
    result = _run_one(m, TASK_TESTS)
    assert result.status == "killed", result


def test_the_equivalents_file_parses_and_names_only_generated_mutants():
    assert im.EQUIVALENTS_PATH.exists()
    equivalents = im.load_equivalents()
    ids = {m.id for m in im.generate()}
    for mid, reason in equivalents.items():
        assert mid in ids, f"{im.EQUIVALENTS_PATH.name} names {mid}, which is no longer generated: remove it"
        assert len(reason) > 20


def test_bad_input_is_one_line_and_exit_code_2(capsys, tmp_path):
    for argv in (["list", "--module", "nosuch"], ["run", "--module", "nosuch"],
                 ["run", "--ids-file", str(tmp_path / "missing.txt"), "--skip-baseline"],
                 ["run", "--only", "no-such-mutant-id", "--skip-baseline"]):
        assert im.main(argv) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and err.startswith("impl_mutants: error: "), (argv, err)
    with pytest.raises(SystemExit) as exc:  # argparse's own errors: one line too
        im.main(["frobnicate"])
    assert exc.value.code == 2 and capsys.readouterr().err.count("\n") == 1
    bad = tmp_path / "equiv.yaml"
    bad.write_text("core:x:drop_stmt:1: short\n")
    assert im.main(["run", "--equivalents", str(bad), "--skip-baseline"]) == 2
    assert "more than 20 characters" in capsys.readouterr().err


def test_list_and_resume(capsys, tmp_path):
    assert im.main(["list", "--module", "machines"]) == 0
    out = capsys.readouterr()
    rows = [ln.split("\t") for ln in out.out.splitlines()]
    assert rows and all(r[0].startswith("machines:") and r[1].startswith("L") for r in rows)
    assert "# machines:" in out.err
    # --resume: a mutant already in the output file is not run again
    m = im.generate(["machines"])[0]
    done = im._result(m, "killed", stage="pytest", killed_by="tests/x.py::t", seconds=1.0)
    out_file = tmp_path / "r.jsonl"
    out_file.write_text(json.dumps(done.to_json()) + "\n")
    assert im.main(["run", "--only", m.id, "--resume", "--skip-baseline", "--out", str(out_file)]) == 0
    text = capsys.readouterr().out
    assert "0 to run" in text and "100.0%" in text
    assert len(out_file.read_text().splitlines()) == 1


def test_the_fast_stage_leaves_out_the_slow_tests_and_this_file():
    args = im.fast_stage_args()
    files = [a for a in args if a.endswith(".py")]
    assert "tests/fsm/test_impl_mutants.py" not in files
    assert files[0] == "tests/fsm/test_reference_traces.py"
    for node in im.SLOW_TESTS:
        assert ["--deselect", node] == args[args.index(node) - 1:args.index(node) + 1]


def test_the_whole_fast_stage_collects_in_a_mutant_slot():
    """Test files import helpers from the ``tests`` package: in a slot (the checkout not first
    on sys.path) they must still collect, or every mutant would be 'killed' by a collection
    error. The preflight the run command makes raises on exactly that."""
    args = im.build_parser().parse_args(["run", "--skip-baseline", "--module", "core"])
    im.check_collects(args)  # raises ToolError if any stage-1 file fails to collect
    broken = im.build_parser().parse_args(["run", "--skip-baseline", "--module", "core",
                                          "--pytest-args", "tests/fsm/no_such_test_file.py"])
    with pytest.raises(im.ToolError, match="does not collect"):
        im.check_collects(broken)


def test_the_guard_notices_when_the_original_module_is_imported():
    m = _find(_core_mutants(), "_Slot.stop_action", "drop_stmt", lambda m: m.original == "self.instruction = None")
    runner = im.Runner(im.Plan(TASK_TESTS, verify=False, timeout=120))
    env_of = runner._env

    def unsafe(*args):  # the checkout first on sys.path: the real core wins over the mutant
        env = env_of(*args)
        env.pop("PYTHONSAFEPATH")
        return env

    runner._env = unsafe
    try:
        result = runner.run(m)
    finally:
        runner.close()
    assert result.status == "error" and "guard" in result.detail


def test_the_baseline_durations_put_the_quickest_files_first():
    report = """
============================= slowest durations ==============================
40.10s call     tests/fsm/test_verify_and_trace.py::test_default_spec_holds_exhaustively_with_json_contract
2.00s call     tests/fsm/test_verify_and_trace.py::test_diagram_is_drawn_from_the_spec
0.50s setup    tests/fsm/test_reference_traces.py::test_a_concurrency_answer_while_acting_motion_undisturbed
0.20s call     tests/fsm/test_reference_traces.py::test_b_voice_interruption_cuts_speech_and_swaps_roles
0.01s call     tests/fsm/test_control_language.py::test_x
"""
    seconds = im.file_seconds(report)
    assert seconds == pytest.approx({"tests/fsm/test_verify_and_trace.py": 42.1,
                                     "tests/fsm/test_reference_traces.py": 0.7,
                                     "tests/fsm/test_control_language.py": 0.01})
    files = [a for a in im.fast_stage_args(seconds=seconds) if a.endswith(".py")]
    assert files[:2] == ["tests/fsm/test_control_language.py", "tests/fsm/test_reference_traces.py"]
    assert files[-1] == "tests/fsm/test_verify_and_trace.py"  # unmeasured files run before the slowest


def test_the_killing_test_is_named_even_with_spaces_in_its_id():
    out = ("F\n=== short test summary info ===\n"
           "FAILED tests/fsm/test_spec_errors.py::test_message[unknown destination] - AssertionError: x - y\n"
           "!!!!!!!!!! stopping after 1 failures !!!!!!!!!!\n")
    assert im._pytest_kill(out, 1) == ("tests/fsm/test_spec_errors.py::test_message[unknown destination]",
                                      "AssertionError: x - y")
    assert im._pytest_kill("ERROR tests/fsm/test_a.py - NameError: y\n", 2)[0] == \
        "collection error in tests/fsm/test_a.py"


# ---- --by-coverage: which test files a mutant runs ------------------------------------------
_TOY = '''\
import multiprocessing

LIMIT = 3


def direct(x):
    return x + 1


def in_subprocess(x):
    return x * 2


def in_fork(x):
    return x - 1


def never_called(x):
    return (x +
            LIMIT)
'''

_TOY_TESTS = {
    "test_direct.py": "from vita_e.fsm import toy\n\ndef test_it():\n    assert toy.direct(1) == 2\n",
    "test_subprocess.py": (
        "import subprocess, sys\n\n"
        "def test_it():\n"
        "    code = 'from vita_e.fsm import toy; assert toy.in_subprocess(2) == 4'\n"
        "    subprocess.run([sys.executable, '-c', code], check=True)\n"),
    "test_fork.py": (
        "import multiprocessing\nfrom vita_e.fsm import toy\n\n"
        "def _child(q):\n    q.put(toy.in_fork(5))\n\n"
        "def test_it():\n"
        "    ctx = multiprocessing.get_context('fork')\n"
        "    q = ctx.Queue()\n    p = ctx.Process(target=_child, args=(q,))\n"
        "    p.start()\n    assert q.get(timeout=60) == 4\n    p.join(timeout=60)\n"
        "    assert p.exitcode == 0\n"),
}


@pytest.fixture(scope="module")
def toy_map(tmp_path_factory):
    """A coverage map of three toy test files over a toy module: one calls it directly, one in
    a subprocess, one in a forked child (as the checker's workers are)."""
    import os
    import subprocess as sp

    root = tmp_path_factory.mktemp("toy")
    (root / "vita_e" / "fsm").mkdir(parents=True)
    (root / "vita_e" / "__init__.py").write_text("")
    (root / "vita_e" / "fsm" / "__init__.py").write_text("")
    (root / "vita_e" / "fsm" / "toy.py").write_text(_TOY)
    for name, text in _TOY_TESTS.items():
        (root / name).write_text(text)
    env = dict(os.environ, PYTHONPATH=str(root), PYTHONSAFEPATH="1", PYTHONDONTWRITEBYTECODE="1")

    def cmd(test_file):
        return [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", test_file]

    cmap = im.impl_coverage.build(root, {"toy": "vita_e/fsm/toy.py"}, sorted(_TOY_TESTS), cmd, env, root,
                                  root / "work", timeout=300)
    assert not (root / "sitecustomize.py").exists()  # the map leaves no measuring behind
    assert sp.run([sys.executable, "-c", "import sitecustomize"], env=env, capture_output=True).returncode != 0
    return root, cmap


def _span(source: bytes, text: bytes) -> tuple[int, int]:
    start = source.index(text)
    return start, start + len(text)


def test_a_mutant_runs_only_the_test_files_that_execute_its_code(toy_map):
    root, cmap = toy_map
    source = (root / "vita_e/fsm/toy.py").read_bytes()
    files = sorted(_TOY_TESTS)

    def files_for(text: bytes):
        return cmap.files_for("toy", source, *_span(source, text), files, root)

    assert files_for(b"x + 1") == ["test_direct.py"]
    assert files_for(b"x * 2") == ["test_subprocess.py"]  # measured in the subprocess
    assert files_for(b"x - 1") == ["test_fork.py"]  # measured in the forked child
    assert files_for(b"LIMIT = 3") == files  # import time: every file that imports the module
    assert files_for(b"return (x +\n            LIMIT)") == []  # nothing executes it: stage 1 is left out
    # a piece of a multi-line expression holds no statement of its own: the map cannot tell
    assert files_for(b"LIMIT)") is None
    # the module changed since it was mapped: every file runs
    assert cmap.files_for("toy", source + b"\n", *_span(source, b"x + 1"), files, root) is None
    assert cmap.stale_modules({"toy": source}) == [] and cmap.stale_modules({"toy": source + b"#"}) == ["toy"]


def test_a_test_file_changed_since_the_map_runs_for_every_mutant(toy_map, tmp_path):
    root, cmap = toy_map
    source = (root / "vita_e/fsm/toy.py").read_bytes()
    edited = tmp_path / "test_fork.py"
    for name, text in _TOY_TESTS.items():
        (tmp_path / name).write_text(text)
    edited.write_text(_TOY_TESTS["test_fork.py"] + "\n# edited\n")
    (tmp_path / "test_new.py").write_text("def test_new():\n    pass\n")
    files = [*sorted(_TOY_TESTS), "test_new.py"]
    got = cmap.files_for("toy", source, *_span(source, b"x + 1"), files, tmp_path)
    assert got == ["test_direct.py", "test_fork.py", "test_new.py"]


def test_the_coverage_map_round_trips_and_a_bad_one_is_rebuilt(toy_map, tmp_path):
    _, cmap = toy_map
    path = tmp_path / "map.json"
    im.impl_coverage.save(cmap, path)
    assert im.impl_coverage.load(path) == cmap
    path.write_text("{not json")
    assert im.impl_coverage.load(path) is None
    path.write_text(json.dumps({**cmap.to_json(), "version": 0}))
    assert im.impl_coverage.load(path) is None


def test_by_coverage_stage_one_runs_the_selected_files_or_none(tmp_path):
    plan = im.Plan(["tests/fsm"], verify=True, deselect=["tests/fsm/test_x.py::test_y"])
    runner = im.Runner(plan)
    try:
        assert [s for s, _ in runner._stages([])] == ["verify"]
        (stage, cmd), _ = runner._stages(["tests/fsm/test_verify_and_trace.py", "tests/fsm/test_x.py"])
        first = cmd.index("tests/fsm/test_verify_and_trace.py")
        assert stage == "pytest" and cmd[first:] == [
            "tests/fsm/test_verify_and_trace.py", "tests/fsm/test_x.py",
            *[a for node in im.SLOW_TESTS for a in ("--deselect", node)],
            "--deselect", "tests/fsm/test_x.py::test_y"]
        assert runner._stages(None)[0][1][-1] == "tests/fsm"
    finally:
        runner.close()


def _toy_root(tmp_path, text="a = 1\nb = 'é'\nc = 3\n"):
    root = tmp_path / "root"
    (root / "vita_e" / "fsm").mkdir(parents=True)
    (root / "vita_e" / "fsm" / "core.py").write_text(text, encoding="utf-8")
    return root


def _patch(tmp_path, body, name="fault.patch"):
    path = tmp_path / name
    path.write_text(body, encoding="utf-8")
    return path


PATCH = """--- a/vita_e/fsm/core.py
+++ b/vita_e/fsm/core.py
@@ -1,3 +1,3 @@
 a = 1
-b = 'é'
+b = 'ë'
 c = 3
"""


def test_a_fault_written_as_a_patch_is_a_mutant_of_the_module_as_it_is(tmp_path):
    root = _toy_root(tmp_path)
    m = im.patch_mutant(_patch(tmp_path, PATCH), root)
    source = (root / "vita_e" / "fsm" / "core.py").read_bytes()
    assert (m.id, m.module, m.operator, m.line) == ("patch:fault.patch", "core", "patch", 2)
    assert m.apply(source) == "a = 1\nb = 'ë'\nc = 3\n".encode()  # a non-ASCII change, by bytes
    assert (m.original, m.replacement) == ("é", "ë")
    folder = tmp_path / "faults"
    folder.mkdir()
    _patch(folder, PATCH, "02.patch")
    _patch(folder, PATCH, "01.patch")
    assert [p.id for p in im.patch_mutants([str(folder)], root)] == ["patch:01.patch", "patch:02.patch"]


@pytest.mark.parametrize("body, message", [
    (PATCH.replace("'é'\n+", "'x'\n+"), "does not apply to vita_e/fsm/core.py as it is now"),
    (PATCH.replace("core.py", "checker.py"), "changes vita_e/fsm/checker.py, not one of"),
    (PATCH + PATCH.replace("core.py", "spec.py"), "changes exactly one file; this patch changes 2"),
    (PATCH.replace("+b = 'ë'", "+b = 'é'"), "changes nothing"),
])
def test_a_patch_that_cannot_be_a_fault_of_the_core_is_one_clear_error(tmp_path, body, message):
    with pytest.raises(im.ToolError, match=message):
        im.patch_mutant(_patch(tmp_path, body), _toy_root(tmp_path))


def test_a_planted_patch_is_killed_like_a_generated_mutant(tmp_path, subsets_pass_unmutated):
    """The decision deadline one tick late, written as a patch of the real core."""
    import difflib

    source = (ROOT / "vita_e" / "fsm" / "core.py").read_text(encoding="utf-8")
    old = "if slot.age >= timing.decision_deadline_ticks:"
    assert source.count(old) == 1
    faulty = source.replace(old, old.replace(">=", ">"))
    body = "".join(difflib.unified_diff(source.splitlines(True), faulty.splitlines(True),
                                        "a/vita_e/fsm/core.py", "b/vita_e/fsm/core.py"))
    m = im.patch_mutant(_patch(tmp_path, body))
    r = _run_one(m, DEADLINE_TESTS)
    assert r.status == "killed" and "hung_model" in (r.killed_by or ""), r
