"""An invalid spec: one line naming file, field path and value; exit 2; no traceback."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from vita_e.cli import main
from vita_e.fsm.spec import DEFAULT_SPEC_PATH

BASE = yaml.safe_load(DEFAULT_SPEC_PATH.read_text())


def _write(tmp_path: Path, mutate) -> Path:
    data = yaml.safe_load(DEFAULT_SPEC_PATH.read_text())
    mutate(data)
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def _run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


CASES = {
    "unknown destination": (
        lambda d: d["model_machine"]["transitions"][0].__setitem__("dest", "flying"),
        ["model_machine.transitions[0].dest", "flying", "unknown destination state"]),
    "duplicate state": (
        lambda d: d["model_machine"]["states"].append({"name": "idle", "mode": "hearing"}),
        ["model_machine.states[5].name", "idle", "duplicate state"]),
    "invariant names an unknown state": (
        lambda d: d["invariants"][-1].__setitem__("target", "dancing"),
        ["invariants[", "].target", "dancing"]),
    "non-integer bound": (
        lambda d: d["invariants"][2].__setitem__("within_ticks", "soon"),
        ["invariants[2].within_ticks", "soon"]),
    "float deadline": (
        lambda d: d["timing"].__setitem__("decision_deadline_ticks", 2.5),
        ["timing.decision_deadline_ticks", "2.5"]),
    "unknown effect": (
        lambda d: d["reactions"][0]["do"].append("robot.fly"),
        ["reactions[0].do[1]", "robot.fly", "unknown effect"]),
    "unknown atom": (
        lambda d: d["invariants"][0].__setitem__("holds", "pigs_fly"),
        ["invariants[0].holds", "pigs_fly", "unknown atom"]),
    "formula that does not parse": (
        lambda d: d["invariants"][0].__setitem__("holds", "one_active and ("),
        ["invariants[0].holds", "one_active and (", "bad formula"]),
    "formula beyond and/or/not": (
        lambda d: d["invariants"][0].__setitem__("holds", "len(one_active) > 1"),
        ["invariants[0].holds", "len(one_active) > 1", "only and/or/not"]),
    "unknown field": (
        lambda d: d["timing"].__setitem__("warp", 9),
        ["timing.warp", "Extra inputs are not permitted"]),
    "e-stop not first": (
        lambda d: d["priorities"].reverse(),
        ["priorities[0]", "e-stop"]),
}


@pytest.mark.parametrize("name", CASES)
def test_bad_spec_gets_one_line_naming_file_field_and_value(tmp_path, capsys, name):
    mutate, needles = CASES[name]
    path = _write(tmp_path, mutate)
    code, out, err = _run(capsys, "verify", str(path))
    assert code == 2
    assert out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert "Traceback" not in err
    assert str(path) in lines[0]
    for needle in needles:
        assert needle in lines[0], (needle, lines[0])


def test_yaml_syntax_error_names_the_line(tmp_path, capsys):
    path = tmp_path / "broken.yaml"
    path.write_text("spec_version: '1'\ntiming: {control_hz: 20\nname: x\n")
    code, _, err = _run(capsys, "verify", str(path))
    assert code == 2
    assert f"{path}:3:" in err and "YAML syntax error" in err
    assert len(err.strip().splitlines()) == 1


def test_missing_file(capsys, tmp_path):
    code, _, err = _run(capsys, "verify", str(tmp_path / "nope.yaml"))
    assert code == 2 and "no such file" in err


def test_usage_error_exits_2(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["verify", "--events-per-tick", "many"])
    assert exc.value.code == 2
    assert "invalid int value" in capsys.readouterr().err


def test_diagram_and_trace_reject_bad_paths(capsys, tmp_path):
    trace = tmp_path / "t.jsonl"
    trace.write_text('{"step": 1, "event": {"kind": "teleport"}, "commands": []}\n')
    code, _, err = _run(capsys, "trace", "check", str(trace))
    assert code == 2 and f"{trace}:1:" in err and "teleport" in err
    trace.write_text("not json\n")
    code, _, err = _run(capsys, "trace", "check", str(trace))
    assert code == 2 and "not JSON" in err


WHOLE_TICK_FIELDS = ("control_hz", "chunk_size", "decision_slow_ticks", "decision_deadline_ticks",
                     "chunk_slow_ticks", "chunk_deadline_ticks")


@pytest.mark.parametrize("field", WHOLE_TICK_FIELDS)
def test_a_timing_of_zero_is_refused(tmp_path, capsys, field):
    path = _write(tmp_path, lambda d: d["timing"].__setitem__(field, 0))
    code, out, err = _run(capsys, "verify", str(path))
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and f"timing.{field}" in err and "0" in err, err


def test_the_shortest_timing_the_checks_allow_loads():
    """One tick to warn and two to declare a model hung (the bounds written as
    ``chunk_deadline_ticks - 1`` must stay positive): the field limits are no tighter."""
    from vita_e.fsm.spec import spec_from_data

    data = yaml.safe_load(DEFAULT_SPEC_PATH.read_text())
    for what in ("decision", "chunk"):
        data["timing"][f"{what}_slow_ticks"] = 1
        data["timing"][f"{what}_deadline_ticks"] = 2
        data["deployment"][f"{what}_deadline_ticks"] = {"min": 2, "max": 2}
    spec = spec_from_data(data, "<shortest>")
    assert (spec.timing.decision_slow_ticks, spec.timing.chunk_deadline_ticks) == (1, 2)
    data["timing"]["decision_deadline_ticks"] = 1
    data["deployment"]["decision_deadline_ticks"] = {"min": 1, "max": 1}
    assert spec_from_data(data, "<shortest>").timing.decision_deadline_ticks == 1


def test_any_positive_speech_rate_loads_and_zero_does_not(tmp_path, capsys):
    from vita_e.fsm.spec import spec_from_data

    data = yaml.safe_load(DEFAULT_SPEC_PATH.read_text())
    data["timing"]["speech_words_per_second"] = 0.8  # a slow, careful voice
    assert spec_from_data(data, "<slow voice>").timing.speech_words_per_second == 0.8
    path = _write(tmp_path, lambda d: d["timing"].__setitem__("speech_words_per_second", 0))
    code, _, err = _run(capsys, "verify", str(path))
    assert code == 2 and "timing.speech_words_per_second" in err


@pytest.mark.parametrize(("content", "needle"), [
    (b"timing: {}\n\x00more: 1\n", "YAML syntax error: unacceptable character #x0000"),  # a reader error
    (b"timing: \xff\xfe\n", "cannot read (UnicodeDecodeError)"),
])
def test_an_unreadable_spec_file_is_one_line(tmp_path, capsys, content, needle):
    path = tmp_path / "bad.yaml"
    path.write_bytes(content)
    code, out, err = _run(capsys, "verify", str(path))
    assert code == 2 and out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in err, err
    assert f"{path}: {needle}" in lines[0], lines[0]


def test_a_spec_file_that_may_not_be_read_is_one_line(tmp_path, capsys, monkeypatch):
    path = tmp_path / "locked.yaml"
    path.write_text("timing: {}\n")
    real_read_text = Path.read_text

    def refuse(self, *args, **kwargs):  # a fake of a file this user may not read (tests run as root)
        if self == path:
            raise PermissionError(13, "Permission denied", str(self))
        return real_read_text(self, *args, **kwargs)

    monkeypatch.setattr(Path, "read_text", refuse)
    code, out, err = _run(capsys, "verify", str(path))
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and err.strip().endswith(f"{path}: cannot read (PermissionError)"), err


@pytest.mark.parametrize(("mutate", "path"), [
    (lambda d: d["control_language"]["tokens"][0].__setitem__("decision", 5), "control_language.tokens[0].decision:"),
    (lambda d: d["reactions"][0].__setitem__("self_in", 5), "reactions[0].self_in:"),
    (lambda d: d["model_machine"]["transitions"][0].__setitem__("source", [5]),
     "model_machine.transitions[0].source[0]:"),
])
def test_a_wrong_type_names_the_field_path_as_the_file_writes_it(tmp_path, capsys, mutate, path):
    code, _, err = _run(capsys, "verify", str(_write(tmp_path, mutate)))
    assert code == 2 and f"bad.yaml: {path} " in err, err
