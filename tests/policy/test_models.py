"""The torch models: training makes the loss fall; the shipped checkpoints decide correctly.

The training test records two demonstrations and a few rendered scenes (seconds), trains
each model a few steps and asserts the loss at the end is below the loss at the start.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

torch = pytest.importorskip("torch")

from vita_e.errors import InputError  # noqa: E402
from vita_e.fsm.control_language import parse  # noqa: E402
from vita_e.policy.protocols import ActionExpert, Controller, ControllerInput  # noqa: E402


def _render(objects: list[str], seed: int = 5) -> np.ndarray:
    from vita_e.robot.scene import make_scene
    from vita_e.robot.sim import MujocoRobot

    with MujocoRobot(make_scene(objects, seed)) as robot:
        return robot.observe(render=True).images["front"]


@pytest.fixture(scope="module")
def controller():
    from vita_e.policy.controller import TorchController

    return TorchController.load()


@pytest.fixture(scope="module")
def expert():
    from vita_e.policy.action_expert import FlowMatchingExpert

    return FlowMatchingExpert.load()


def _losses(path: Path, phase: int | None = None) -> list[float]:
    rows = [json.loads(line) for line in path.read_text().splitlines()]
    return [r["loss"] for r in rows if phase is None or r.get("phase") == phase]


def test_training_makes_the_loss_fall(tmp_path: Path) -> None:
    from vita_e.policy.curation import build_controller_data
    from vita_e.policy.train_controller import TrainConfig, train_controller
    from vita_e.policy.train_expert import ExpertTrainConfig, train_expert
    from vita_e.robot.demos import record_demos

    demos = tmp_path / "demos"
    record_demos(demos, ["pick up the can", "put the toy in the basket"], 2, image_every=8)
    data = build_controller_data(demos, tmp_path / "cdata", scenes=12, examples=400, seed=1,
                                 log=lambda _m: None)
    # some requests said while not acting come on a mid-task frame (a robot halted there)
    ex = np.load(data / "examples.npz")
    pool_task = np.load(data / "images.npz")["task"]
    idle = ex["task"] == 0
    assert np.any(pool_task[ex["image"][idle]] > 0) and np.any(pool_task[ex["image"][idle]] == 0)
    cfg = TrainConfig(vision_steps=40, vision_batch=16, steps=60, batch=32, eval_every=1000,
                      save_every=20, warmup=5, lr=2e-3)
    ckpt = tmp_path / "c.pt"
    train_controller(data, tmp_path / "crun", ckpt, cfg, log=lambda _m: None)
    vision = _losses(tmp_path / "crun" / "metrics.jsonl", phase=1)
    decoder = _losses(tmp_path / "crun" / "metrics.jsonl", phase=2)
    assert np.mean(vision[-2:]) < vision[0]
    assert np.mean(decoder[-2:]) < 0.7 * decoder[0]
    # resume continues from the saved step instead of starting over
    cfg2 = TrainConfig(**{**cfg.__dict__, "steps": 70})
    train_controller(data, tmp_path / "crun", None, cfg2, resume=True, log=lambda _m: None)
    assert json.loads((tmp_path / "crun" / "metrics.jsonl").read_text().splitlines()[-1])[
        "step"] == 110
    # --init-from: a decoder-only retrain keeps everything the expert reads bit for bit
    from vita_e.policy.checkpoint import load_checkpoint
    from vita_e.policy.train_controller import CONDITION_MODULES

    small = TrainConfig(**{**cfg.__dict__, "steps": 20})
    train_controller(data, tmp_path / "crun2", tmp_path / "c2.pt", small, init_from=ckpt,
                     log=lambda _m: None)
    old, new = (load_checkpoint(p, "controller")["model"] for p in (ckpt, tmp_path / "c2.pt"))
    assert all(torch.equal(old[k], new[k]) for k in old if k.split(".")[0] in CONDITION_MODULES)
    assert any(not torch.equal(old[k], new[k]) for k in old if k.startswith("decoder."))
    assert all(r["phase"] == 2 for r in map(json.loads, (tmp_path / "crun2" / "metrics.jsonl")
                                             .read_text().splitlines()))
    # --finetune: the decoder continues from CKPT, so it starts where CKPT ended
    train_controller(data, tmp_path / "crun3", None, small, init_from=ckpt, finetune=True,
                     log=lambda _m: None)
    fresh, cont = (_losses(tmp_path / r / "metrics.jsonl") for r in ("crun2", "crun3"))
    assert cont[0] < 0.5 * fresh[0]
    # the expert on clean + DART-perturbed demonstrations together
    from vita_e.policy.controller import TorchController
    from vita_e.policy.train_expert import build_expert_data

    dart = tmp_path / "demos_dart"
    record_demos(dart, ["pick up the can"], 1, seed=300, image_every=8, perturb=0.02)
    ctrl = TorchController.load(ckpt)
    one = build_expert_data(demos, ctrl, log=lambda _m: None)
    both = build_expert_data([demos, dart], ctrl, log=lambda _m: None)
    assert len(both.states) > len(one.states) and len(both.memory) > len(one.memory)
    ecfg = ExpertTrainConfig(steps=120, batch=32, eval_every=1000, save_every=1000, warmup=5,
                             lr=1e-3)
    train_expert([demos, dart], ckpt, tmp_path / "erun", tmp_path / "e.pt", ecfg,
                 log=lambda _m: None)
    flow = _losses(tmp_path / "erun" / "metrics.jsonl")
    assert np.mean(flow[-3:]) < 0.8 * flow[0]  # logged every 10 steps; flow loss is noisy


def test_shipped_controller_known_decisions(controller) -> None:
    assert isinstance(controller, Controller)
    full = _render(["can", "toy", "basket", "plate"])
    no_can = _render(["toy", "basket"])
    out = parse(controller.generate(ControllerInput(full, "please pick up the can")))
    assert (out.decision, out.instruction) == ("act", "pick up the can")
    out = parse(controller.generate(ControllerInput(full, "put the toy in the basket")))
    assert (out.decision, out.instruction) == ("act", "put the toy in the basket")
    refusal = parse(controller.generate(ControllerInput(no_can, "please pick up the can")))
    assert refusal.decision == "respond" and "can" in refusal.speech
    assert parse(controller.generate(
        ControllerInput(full, "stop!", task="pick up the can"))).decision == "halt"
    assert parse(controller.generate(
        ControllerInput(full, "honey, did you feed the cat?"))).decision == "ignore"
    seen = parse(controller.generate(ControllerInput(no_can, "what do you see?"))).speech
    assert "a toy" in seen and "a basket" in seen and "a can" not in seen


def test_controller_streams_and_can_be_cancelled(controller) -> None:
    img = _render(["can"])
    stream = controller.stream(ControllerInput(img, "pick up the can"))
    assert next(stream) == "[ACT]"  # the decision is the first piece
    stream.close()  # cancelling between pieces is just not asking for more


def test_the_cached_decoder_gives_the_full_prefix_logits_at_every_step(controller) -> None:
    """The key/value cache is an optimisation, not a different model: each step's logits
    are the last row of the decoder run over the whole prefix (the training path)."""
    import torch

    from vita_e.policy.cached_decoder import CachedDecoder
    from vita_e.policy.controller import MAX_OUTPUT

    img = _render(["can", "toy", "basket"])
    cases = [("please pick up the can", None), ("what do you see?", None),
             ("put the toy in the basket instead", "pick up the can"),
             ("stop!", "put the toy in the basket")]
    net, steps = controller.net, 0
    for text, task in cases:
        mem, pad, _ = controller._memory(img, text, task)
        cached = CachedDecoder(net, mem, pad)
        tokens = [controller.bos]
        for _ in range(MAX_OUTPUT):
            with torch.no_grad():
                full = net.decode(mem, pad, torch.tensor([tokens]))[0, -1]
            step = cached.step(tokens[-1])
            assert torch.allclose(step, full, atol=1e-4), (text, len(tokens))
            steps += 1
            if int(full.argmax()) == controller.eos:
                break
            tokens.append(int(full.argmax()))
    assert steps > 20  # the replies were decoded, not cut at once
    with pytest.raises(ValueError, match="past the"):
        for _ in range(MAX_OUTPUT + 2):
            cached.step(controller.bos)


def test_shipped_expert_gives_a_chunk(controller, expert) -> None:
    assert isinstance(expert, ActionExpert)
    img = _render(["can"])
    state = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.04], np.float32)
    chunk = expert.act(controller.condition(img, "pick up the can"), state)
    assert chunk.shape == (16, 8) and np.all(np.isfinite(chunk))
    assert np.all((chunk[:, 7] >= 0) & (chunk[:, 7] <= 1))
    calls = iter([False, True])
    assert expert.act(controller.condition(img, "pick up the can"), state,
                      should_stop=lambda: next(calls)) is None


def test_expert_noise_scale_zero_is_deterministic(controller) -> None:
    from vita_e.policy.action_expert import FlowMatchingExpert

    mean = FlowMatchingExpert.load(noise_scale=0.0)
    cond = controller.condition(_render(["can"]), "pick up the can")
    state = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.04], np.float32)
    a, b = mean.act(cond, state), mean.act(cond, state)
    assert np.array_equal(a, b)  # noise 0: the flow from its mean, the same chunk every call


def test_bad_inputs_are_clear_errors(controller, expert, tmp_path: Path) -> None:
    from vita_e.policy.controller import TorchController

    with pytest.raises(InputError, match="file not found"):
        TorchController.load(tmp_path / "missing.pt")
    bad = tmp_path / "bad.pt"
    bad.write_bytes(b"not a checkpoint")
    with pytest.raises(InputError, match="not a readable checkpoint"):
        TorchController.load(bad)
    from vita_e.policy.checkpoint import save_checkpoint

    wrong = save_checkpoint(tmp_path / "wrong.pt", "controller",
                            controller.cfg.to_dict(), {"x": torch.zeros(1)})
    with pytest.raises(InputError, match="weights do not fit"):
        TorchController.load(wrong)
    with pytest.raises(InputError, match="holds a 'controller' model"):
        type(expert).load(wrong)
    with pytest.raises(InputError, match=r"shape \(64, 64, 3\)"):
        controller.generate(ControllerInput(np.zeros((64, 64, 3), np.uint8), "stop"))
    with pytest.raises(InputError, match="unknown task"):
        controller.generate(ControllerInput(_render([]), "stop", task="juggle the plates"))
    with pytest.raises(InputError, match="expert state"):
        expert.act(controller.condition(_render([]), "pick up the can"), np.zeros(3))


def test_eval_commands_print_the_contract(tmp_path: Path, capsys) -> None:
    from vita_e.cli import main

    f = tmp_path / "u.yaml"
    f.write_text(
        "- {category: emergency_stop, text: stop now, objects: [can], acting: pick up the can,"
        " expect: HALT}\n"
        "- {category: task_completed, text: '', objects: [can], acting: pick up the can,"
        " done: true, expect: END}\n"
        "- {category: question, text: what do you see, objects: [toy, cup], expect: RES,"
        " mentions: [toy, cup]}\n")
    assert main(["eval", "controller", "--utterances", str(f), "--json", "--errors", "--quiet"]) == 0
    captured = capsys.readouterr()
    out = json.loads(captured.out)
    assert set(out) == {"items", "file", "slips", "baseline", "text_only", "finetuned", "counts", "ci95",
                        "wrong_task", "per_item"} and out["items"] == 3 and out["slips"] is None
    assert all(out["wrong_task"][s] == {"counts": [0, 0], "ci95": None} for s in out["wrong_task"])
    for system in ("baseline", "text_only", "finetuned"):
        assert set(out[system]) == {"emergency_stop", "task_completed", "question"}
        for category, (right, n) in out["counts"][system].items():
            assert n == 1 and out[system][category] == right
            lo, hi = out["ci95"][system][category]
            assert 0 <= lo <= right <= hi <= 1 and hi - lo > 0.5  # one item: a wide interval
    items = out["per_item"]
    assert [i["index"] for i in items] == [0, 1, 2] and items[2]["mentions"] == ["toy", "cup"]
    for i in items:
        assert all(set(i[s]) == {"output", "ok"} for s in ("baseline", "text_only", "finetuned"))
    wrong = [i for i in items if not i["finetuned"]["ok"]]
    # --errors lists the fine-tuned model's mistakes on stderr, one line each, also with --json
    assert len([ln for ln in captured.err.splitlines() if ln.startswith("item ")]) == len(wrong)
    assert main(["eval", "expert", "--task", "pick up the can", "--trials", "1", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert set(out) == {"task", "trials", "success_rate", "expert_success_rate"}
    assert out["trials"] == 1 and out["expert_success_rate"] == 1.0


def test_the_vision_encoder_runs_once_per_image_content_not_per_array(controller,
                                                                       monkeypatch) -> None:
    # a model in a worker process gets every image as a new array (unpickled): the same
    # reference for a whole task must not be encoded again at every call, and a buffer
    # refilled in place with another image must be
    calls = []
    forward = controller.net.vision.forward
    monkeypatch.setattr(controller.net.vision, "forward",
                        lambda x: calls.append(1) or forward(x))
    image, reference = _render(["can", "toy"], 11), _render(["can", "toy", "basket"], 12).copy()
    task = "pick up the can"
    counts = []
    for img, ref in ((image, reference), (image.copy(), reference.copy())):
        before = len(calls)
        controller.generate(ControllerInput(img, "what are you doing?", task, reference=ref))
        counts.append(len(calls) - before)
    reference[100:120, 100:120] = 0  # the same buffer, another image
    before = len(calls)
    controller.generate(ControllerInput(image, "what are you doing?", task, reference=reference))
    counts.append(len(calls) - before)
    assert counts == [2, 0, 1]


def test_the_reference_image_reaches_the_decoder_but_never_the_expert() -> None:
    # a controller with scene memory reads the reference image's object slots while acting;
    # the expert's hidden states (condition) are the current image's alone
    from vita_e.policy.controller import ControllerConfig, ControllerNet, TorchController
    from vita_e.policy.responses import build_vocab
    from vita_e.robot.tasks import TASKS

    torch.manual_seed(0)
    net = ControllerNet(ControllerConfig(vocab=tuple(build_vocab()), tasks=tuple(TASKS),
                                         reference=True))
    ctrl = TorchController(net)
    now, before, other = (_render(o, s) for o, s in ((["toy", "basket"], 3),
                                                     (["can", "toy", "basket"], 3),
                                                     (["plate"], 4)))
    task = "put the toy in the basket"
    a, _, _ = ctrl._memory(now, "pick up the can", task, before)
    b, _, _ = ctrl._memory(now, "pick up the can", task, other)
    none, _, _ = ctrl._memory(now, "pick up the can", task, None)
    n = a.shape[1]
    ref_rows = slice(n - 7, n - 1)  # six reference slots, then the task row
    assert not torch.allclose(a[0, ref_rows], b[0, ref_rows])
    assert torch.equal(a[0, :n - 7], b[0, :n - 7]) and torch.equal(a[0, -1], b[0, -1])
    assert not torch.allclose(a[0, ref_rows], none[0, ref_rows])  # default: its own slots
    idle_a, _, _ = ctrl._memory(now, "pick up the can", None, before)  # not acting: ignored
    idle_none, _, _ = ctrl._memory(now, "pick up the can", None, None)
    assert torch.equal(idle_a, idle_none)
    cond = ctrl.condition(now, task)
    from vita_e.policy.controller import condition_index

    assert torch.equal(cond.memory, none[0, condition_index(n)])


def _toy_pool(n_scenes: int = 12, frames: int = 10):
    """A tiny ImagePool: scenes (arm at home) and two demo episodes of the toy task with a
    can on the table (images are blank: make_examples reads only the labels)."""
    from vita_e.policy.curation import ImagePool, task_index
    from vita_e.policy.vision import OBJECTS

    n = n_scenes + 2 * frames
    presence = np.zeros((n, 6), bool)
    presence[:, [OBJECTS.index(o) for o in ("can", "toy", "basket")]] = True
    task = np.zeros(n, np.int64)
    task[n_scenes:] = task_index("put the toy in the basket")
    done = np.full(n, -1, np.int8)
    tick = np.zeros(n, np.int64)
    episode = np.full(n, -1, np.int64)
    for e in range(2):
        rows = slice(n_scenes + e * frames, n_scenes + (e + 1) * frames)
        episode[rows], tick[rows] = e, np.arange(frames) * 8
        done[rows] = [0] * (frames - 2) + [1, 1]
    return ImagePool(images=np.zeros((n, 112, 112, 3), np.uint8), presence=presence,
                     pose=np.zeros((n, 6, 5), np.float32), pose_mask=np.zeros((n, 6, 5), bool),
                     task=task, done=done, episode=episode, tick=tick,
                     # a scene seed per scene and per episode (none held out: % 10 != 7)
                     seed=np.where(episode >= 0, 1000 + episode * 10, np.arange(n) * 10))


def test_requests_for_an_object_the_arm_hides_are_oversampled_and_still_acted_on() -> None:
    from vita_e.policy.curation import CATEGORIES, make_examples
    from vita_e.policy.responses import target_text
    from vita_e.policy.vision import OBJECTS

    pool = _toy_pool()
    hidden = np.zeros_like(pool.presence)
    hiding = [12 + 3, 12 + 4, 12 + 5]  # episode 0: the arm hides the can on three frames
    hidden[hiding, OBJECTS.index("can")] = True
    rows = {}
    for name, h in (("plain", None), ("hidden", hidden)):
        ex = make_examples(pool, 4000, seed=3, hidden=h)
        pick = (ex.category == CATEGORIES.index("exec_1")) & (ex.task > 0)
        rows[name] = float(np.isin(ex.image[pick], hiding).mean())
        want = target_text("act", ["can", "toy", "basket"], task="pick up the can")
        assert all(ex.targets[t] == want for t in ex.target[pick])  # the can is there: act
        # while acting the reference is the episode's first frame (or, 15 %, none)
        starts = np.isin(ex.ref[pick], [12, 22])
        assert 0.7 < starts.mean() < 0.95
        if h is not None:  # and on those frames a request for what is not there is refused
            absent = np.isin(ex.image, hiding) & (ex.category == CATEGORIES.index(
                "cannot_execute")) & (ex.task > 0)
            assert absent.sum() > 10
            assert all(ex.targets[t].startswith("[RES]") for t in ex.target[absent])
    assert rows["plain"] < 0.25 and rows["hidden"] > rows["plain"] + 0.15


def test_the_text_only_ablation_sees_a_blank_image_and_nothing_else_changes(controller, tmp_path: Path,
                                                                            monkeypatch) -> None:
    """The real controller, wrapped to record what it is shown: per item one call with the
    rendered scene (and the reference image of an acting item) and one with both blank, the
    same words and task in each."""
    from vita_e.policy.controller import TorchController
    from vita_e.policy.evaluate import evaluate_controller

    seen = []

    class Recording:  # the real controller, recording its inputs
        text_encoder = controller.text_encoder

        def generate(self, inp):
            seen.append((inp.text, inp.task, bool(inp.image.any()),
                         None if inp.reference is None else bool(inp.reference.any())))
            return controller.generate(inp)

    monkeypatch.setattr(TorchController, "load", classmethod(lambda cls, path=None: Recording()))
    f = tmp_path / "u.yaml"
    f.write_text("- {category: task_completed, text: '', objects: [can], acting: pick up the can,"
                 " done: true, expect: END}\n"
                 "- {category: question, text: what do you see, objects: [toy], expect: RES}\n")
    out = evaluate_controller(f)
    assert seen == [("", "pick up the can", False, False), ("", "pick up the can", True, True),
                    ("what do you see", None, False, None), ("what do you see", None, True, None)]
    assert [i["index"] for i in out["per_item"]] == [0, 1]


def test_finetune_keeps_every_known_piece_when_the_vocabulary_grows(tmp_path: Path) -> None:
    """New answers bring new words: a --finetune continuation keeps the rows of every piece
    its checkpoint knew (embedding and output layer) and starts the new ones fresh; a
    checkpoint with a piece the current vocabulary lacks is refused."""
    from vita_e.errors import InputError
    from vita_e.policy.checkpoint import save_checkpoint
    from vita_e.policy.controller import ControllerConfig, ControllerNet
    from vita_e.policy.responses import build_vocab
    from vita_e.policy.train_controller import _copy_all
    from vita_e.robot.tasks import TASKS

    vocab = tuple(build_vocab())
    old_vocab = tuple(p for p in vocab if p not in ("vita", "yet", "welcome"))
    torch.manual_seed(1)
    old = ControllerNet(ControllerConfig(vocab=old_vocab, tasks=tuple(TASKS), reference=True))
    path = save_checkpoint(tmp_path / "old.pt", "controller", old.cfg.to_dict(), old.state_dict())
    torch.manual_seed(2)
    new = ControllerNet(ControllerConfig(vocab=vocab, tasks=tuple(TASKS), reference=True))
    fresh = {k: v.clone() for k, v in new.state_dict().items()}
    _copy_all(new, path)
    got, had = new.state_dict(), old.state_dict()
    for piece in old_vocab:
        i, j = vocab.index(piece), old_vocab.index(piece)
        assert torch.equal(got["tok_emb.weight"][i], had["tok_emb.weight"][j])
        assert torch.equal(got["out.weight"][i], had["out.weight"][j])
        assert torch.equal(got["out.bias"][i], had["out.bias"][j])
    for piece in ("vita", "yet", "welcome"):
        i = vocab.index(piece)
        assert torch.equal(got["out.weight"][i], fresh["out.weight"][i])
    assert torch.equal(got["decoder.layers.0.linear1.weight"], had["decoder.layers.0.linear1.weight"])
    bigger = ControllerNet(ControllerConfig(vocab=(*vocab, "extra"), tasks=tuple(TASKS), reference=True))
    back = save_checkpoint(tmp_path / "big.pt", "controller", bigger.cfg.to_dict(), bigger.state_dict())
    with pytest.raises(InputError, match="current vocabulary lacks"):
        _copy_all(new, back)


def test_a_wrong_task_is_an_act_for_another_task_than_the_request_asks() -> None:
    from vita_e.policy.evaluate import EvalItem, wrong_task

    ask = EvalItem(category="exec_2", text="put the duck in the box", objects=["toy", "basket"],
                   expect="ACT", instruction="put the toy in the basket")
    assert wrong_task(ask, "[ACT] okay, i will pick up the toy. [INST] pick up the toy") is True
    assert wrong_task(ask, "[ACT] okay. [INST] put the toy in the basket") is False
    assert wrong_task(ask, "[RES] sorry, i cannot do that.") is False  # wrong, but no other task
    refuse = EvalItem(category="cannot_execute", text="put the basket inside the can",
                      objects=["can", "basket"], expect="RES")
    assert wrong_task(refuse, "[ACT] okay. [INST] put the toy in the basket") is True
    assert wrong_task(refuse, "[RES] sorry, the basket is fixed to the table.") is False
    stop = EvalItem(category="emergency_stop", text="stop", objects=["can"], expect="HALT")
    assert wrong_task(stop, "[ACT] okay. [INST] pick up the can") is None  # not a request
