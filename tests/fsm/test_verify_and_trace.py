"""`vita-e verify` (exhaustive), `--mutants`, `diagram` and `trace check`, end to end."""

from __future__ import annotations

import copy
import json

from helpers import ScriptedRun

from vita_e.cli import main
from vita_e.fsm import events as ev
from vita_e.fsm.checker import check, check_worlds
from vita_e.fsm.environment import DEEP_WORLDS, DEFAULT_WORLDS, WORLDS
from vita_e.fsm.mutants import generate, load_equivalent, run_mutants
from vita_e.fsm.spec import load_spec, load_spec_data, spec_from_data
from vita_e.fsm.trace import TraceWriter

SPEC = load_spec()
DATA, _ = load_spec_data()


def test_default_spec_holds_exhaustively_with_json_contract(capsys):
    # a cap several times the base world's size: a state that grows without bound fails in a minute,
    # not after hours at the default cap
    assert main(["verify", "--json", "--max-states", "100000"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert set(result) == {"states", "transitions", "seconds", "invariants", "counterexample", "worlds"}
    assert set(result["worlds"]) == {"base"} and result["worlds"]["base"]["complete"]
    assert result["states"] > 10_000 and result["transitions"] > result["states"]
    assert result["invariants"] == {inv.id: "holds" for inv in SPEC.invariants}
    assert result["counterexample"] is None


def test_an_exploration_cut_off_at_the_state_cap_is_no_proof(capsys):
    assert main(["verify", "--max-states", "300"]) == 1
    out = capsys.readouterr().out
    assert "world base:" in out and "(INCOMPLETE)" in out
    assert out.strip().splitlines()[-1].startswith("INCOMPLETE: base not explored whole")
    assert main(["verify", "--max-states", "0"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--max-states" in err and "Traceback" not in err


def _mutated(fn) -> dict:
    data = copy.deepcopy(DATA)
    fn(data)
    return data


def test_a_broken_spec_fails_with_the_shortest_counterexample(tmp_path, capsys):
    import yaml

    # HALT no longer stops the robot
    def drop_stop(d):
        for r in d["reactions"]:
            if r["id"] == "halt_by_standby":
                r["do"].remove("robot.stop_halt")

    path = tmp_path / "mutant.yaml"
    path.write_text(yaml.safe_dump(_mutated(drop_stop), sort_keys=False))
    assert main(["verify", str(path), "--json"]) == 1
    result = json.loads(capsys.readouterr().out)
    assert result["invariants"]["halt_stops_motion"] == "violated"
    assert result["counterexample"]
    mutant = spec_from_data(yaml.safe_load(path.read_text()))
    # judged by that invariant alone, the breadth-first search stops at its shortest counterexample
    alone = mutant.model_copy(update={"invariants": [i for i in mutant.invariants if i.id == "halt_stops_motion"]})
    events = [ev.event_from_dict(e) for e in check(alone, stop_at_first=True).counterexamples["halt_stops_motion"]]
    # the counterexample replays: the same events really violate the invariant
    run = ScriptedRun(spec=mutant, check=False)
    for e in events:
        run.send(e)
    assert any(v.invariant == "halt_stops_motion" for v in run.violations)
    # and it is short: act, switch to the standby, stop
    assert len(events) <= 14
    assert main(["verify", str(path)]) == 1
    text = capsys.readouterr().out
    assert "FAIL halt_stops_motion" in text and "shortest counterexample" in text


def test_remove_the_epoch_check_is_caught():
    def drop_epoch(d):
        for r in d["reactions"]:
            if r["id"] == "execute_chunk":
                r["conditions"].remove("epoch_current")

    result = check(spec_from_data(_mutated(drop_epoch)), stop_at_first=True)
    assert result.invariants["no_stale_output"] == "violated" or result.invariants["one_driver"] == "violated"


def test_widening_the_decision_deadline_past_a_pinned_bound_breaks_the_input_bound():
    # the bound written as a number (4) where it should follow the deadline: a hand edit that
    # widens only the deadline leaves an utterance undecided past its bound
    def widen(d: dict) -> None:
        d["timing"]["decision_deadline_ticks"] = 5
        inv = next(i for i in d["invariants"] if i["id"] == "input_decided")
        inv["within_ticks"] = 4

    result = check(spec_from_data(_mutated(widen)), stop_at_first=True)
    assert result.invariants["input_decided"] == "violated"


def test_swapping_estop_priority_is_rejected_or_caught():
    # the schema rejects the swap: the e-stop input must have the highest priority
    results = list(run_mutants(DATA, only="swap_priorities:estop<->emergency_stop"))
    assert [r.killed_by for r in results] == [["schema"]]
    assert "e-stop" in results[0].invalid
    # and the rule is not all that stands in the way: the checker finds what the swap breaks.
    # The schema would refuse this spec, so it is built past it on purpose (model_copy does not
    # validate); workers=1 because the checker's worker processes rebuild the spec through the schema.
    priorities = list(SPEC.priorities)
    i, j = priorities.index("estop"), priorities.index("emergency_stop")
    priorities[i], priorities[j] = priorities[j], priorities[i]
    swapped = SPEC.model_copy(update={"priorities": priorities})
    assert swapped.priorities[0] == "emergency_stop"
    result = check(swapped, stop_at_first=True, workers=1)
    assert result.invariants["estop_within_one_tick"] == "violated", result.violated_detail
    # the counterexample replays on the swapped spec: an e-stop and a [HALT] in one tick
    events = [ev.event_from_dict(e) for e in result.counterexamples["estop_within_one_tick"]]
    assert any(isinstance(e, ev.EStop) for e in events)
    run = ScriptedRun(spec=swapped, check=False)
    for e in events:
        run.send(e)
    assert any(v.invariant == "estop_within_one_tick" for v in run.violations)


def test_every_mutant_is_generated_once_and_equivalents_have_reasons():
    ids = [m.id for m in generate(DATA)]
    assert len(ids) == len(set(ids)) > 100
    for mid, reason in load_equivalent().items():
        assert mid in ids, f"equivalent_mutants.yaml names an unknown mutant {mid}"
        assert len(reason) > 20


def test_every_deep_world_also_holds():
    """`vita-e verify --deep`: every focused world (any model faulting and stale reports; late,
    second and wrong-turn output; split output; same-tick utterances; three arrivals a tick),
    each exhaustively. Takes minutes."""
    worlds = {name: WORLDS[name] for name in DEEP_WORLDS if name not in DEFAULT_WORLDS}
    result = check_worlds(SPEC, worlds, max_states=400_000)  # about 4x the largest: a leak fails fast
    assert result.complete, result.worlds
    assert result.ok, result.violated_detail
    base = check(SPEC).states
    assert all(w["states"] > base for w in result.worlds.values()), result.worlds  # each adds to the base


def test_every_deadline_a_deployment_may_set_holds(capsys):
    """`vita-e verify --deployments`: the base world explored whole for each combination of
    the deadlines in the spec's deployment range (a loaded machine's, up to the widest).
    Takes minutes. The state count grows with each deadline: the wider ones are not the
    same proof run again."""
    assert main(["verify", "--deployments", "--json", "--max-states", "1500000"]) == 0
    report = json.loads(capsys.readouterr().out)
    rows = report["deployments"]
    assert report["ok"]
    assert [(r["decision_deadline_ticks"], r["chunk_deadline_ticks"]) for r in rows] \
        == SPEC.deployment.combinations()
    assert all(r["complete"] and not r["violated"] for r in rows), rows
    states = {(r["decision_deadline_ticks"], r["chunk_deadline_ticks"]): r["states"] for r in rows}
    low, high = SPEC.deployment.combinations()[0], SPEC.deployment.combinations()[-1]
    assert states[high] > 2 * states[low]


def test_the_cli_refuses_a_deadline_outside_the_verified_range(capsys):
    span = SPEC.deployment.decision_deadline_ticks
    code = main(["scenario", "run", "concurrency", "--decision-deadline-ticks", str(span.max + 1)])
    err = capsys.readouterr().err
    assert code == 2
    assert f"--decision-deadline-ticks {span.max + 1}" in err and f"{span.min}..{span.max}" in err
    assert len(err.strip().splitlines()) == 1


def test_diagram_is_drawn_from_the_spec(tmp_path, capsys):
    assert main(["diagram", "--out", str(tmp_path)]) == 0
    mermaid = (tmp_path / "vita_e.mmd").read_text()
    dot = (tmp_path / "vita_e.dot").read_text()
    for state in SPEC.model_states:
        assert state in mermaid and f'"{state}"' in dot
    for tr in SPEC.model_machine.transitions:
        if tr.trigger not in ("preempt", "abort", "fail") or tr.dest not in tr.source:
            assert tr.trigger in mermaid


def _trace(tmp_path, tamper=None):
    run = ScriptedRun()
    loop = run.moving()
    run.say("stop!")
    run.tick()
    run.reply(run.last(ev.StartInference), "[HALT] Stopping.")
    run.tick(2)
    path = tmp_path / "run.jsonl"
    with path.open("w") as f:
        w = TraceWriter(f, SPEC)
        for i, (event, commands) in enumerate(run.log):
            if tamper is not None and i == len(run.log) - 1:
                commands = commands + [tamper(loop)]
            w.write(event, commands)
    return path


def test_trace_check_accepts_a_real_run(tmp_path, capsys):
    path = _trace(tmp_path)
    assert main(["trace", "check", str(path)]) == 0
    assert "every invariant holds" in capsys.readouterr().out
    assert main(["trace", "check", str(path), "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["ok"] and report["first_violation"] is None


def test_trace_check_judges_by_the_deadlines_the_trace_was_deployed_with(tmp_path, capsys):
    """A turn decided 6 ticks after its utterance: warned about as slow at 4, within a
    deployment's 8-tick deadline. The header says 8; without the header the spec's own
    4-tick bound judges it, and it is late."""
    wide = SPEC.with_deadlines(8, 6)
    run = ScriptedRun(wide)
    turn = run.ask("what do you see?")
    run.tick(5)
    run.reply(turn, "[RES] I see a can.")
    run.tick()
    assert any(isinstance(c, ev.Slow) for _, cmds in run.log for c in cmds)
    path = tmp_path / "wide.jsonl"
    with path.open("w") as f:
        w = TraceWriter(f, wide)
        for event, commands in run.log:
            w.write(event, commands)
    assert json.loads(path.read_text().splitlines()[0])["deadlines"] == {
        "decision_deadline_ticks": 8, "chunk_deadline_ticks": 6}
    assert main(["trace", "check", str(path)]) == 0
    assert "every invariant holds" in capsys.readouterr().out
    headless = tmp_path / "headless.jsonl"
    headless.write_text("\n".join(path.read_text().splitlines()[1:]) + "\n")
    assert main(["trace", "check", str(headless), "--json"]) == 1  # the 4-tick spec: it was hung
    report = json.loads(capsys.readouterr().out)
    assert report["first_violation"]["invariant"] == "input_decided" and report["conformance"]
    bad = tmp_path / "bad.jsonl"
    lines = path.read_text().splitlines()
    bad.write_text("\n".join([lines[0].replace('"decision_deadline_ticks": 8', '"decision_deadline_ticks": 12'),
                              *lines[1:]]) + "\n")
    capsys.readouterr()
    assert main(["trace", "check", str(bad)]) == 2
    assert "12" in capsys.readouterr().err


def test_trace_check_names_the_first_violated_invariant(tmp_path, capsys):
    path = _trace(tmp_path, tamper=lambda loop: ev.ExecuteChunk(loop.model, loop.epoch, 999))
    assert main(["trace", "check", str(path), "--json"]) == 1
    report = json.loads(capsys.readouterr().out)
    assert report["first_violation"]["invariant"] in {"stop_holds", "no_stale_output", "one_driver"}
    assert report["conformance"]  # the spec would not have produced that command
    assert main(["trace", "check", str(path)]) == 1
    assert "violated" in capsys.readouterr().out




def test_a_sample_of_mutants_is_killed_or_listed_as_equivalent():
    """Every 6th mutant (the full run is `vita-e verify --mutants`, recorded in docs/verification.md)."""
    sample = {m.id for m in list(generate(DATA))[::6]}
    results = list(run_mutants(DATA, ids=sample))
    assert {r.mutant.id for r in results} == sample
    survivors = [r.mutant.id for r in results if not r.killed_by and r.equivalent is None]
    assert not survivors, survivors
    invariant_ids = {inv.id for inv in SPEC.invariants} | {"schema"}
    assert all(set(r.killed_by) <= invariant_ids for r in results)
