"""Model latency on this CPU: the shipped controller and action expert, each beside a baseline.

* Controller, time to the first control token. Ours: stream, stop at the first piece
  (the decision is known). Baseline: the authors' way - generate the whole reply, then
  look at its first token. A new utterance each call (the text encoder runs every time),
  the same frame (the vision encoder's cache answers); beside it ours with a fresh frame
  each call (the image encoded: what a new utterance meets in the runtime), and the ratio.
  Also ours while acting with a new frame and a new reference image each call (both
  encoded; the worst case of the scene memory).
* Controller, a switch turn's whole reply (the ``[INST]`` text must be complete within
  the spec's decision deadline). Ours: the key/value-cached decoder. Baseline: the
  decoder over the whole prefix at every piece.
* Action expert, one 16-step chunk (4 Euler steps), from the rendered image and state.
  Ours: the controller's hidden states and their keys/values computed once per chunk.
  Baseline: the same DiT re-encoding the hidden states at every Euler step.

    MUJOCO_GL=egl python benchmarks/policy_latency.py [--calls 50] [--threads 1]

Prints median / p95 in ms and the ratio baseline / ours.
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np
import torch


def _stats(xs: list[float]) -> tuple[float, float]:
    xs = sorted(xs)
    return statistics.median(xs) * 1e3, xs[min(len(xs) - 1, int(0.95 * len(xs)))] * 1e3


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--calls", type=int, default=50)
    ap.add_argument("--threads", type=int, default=1, help="torch threads (one per model worker)")
    args = ap.parse_args()
    torch.set_num_threads(args.threads)

    from vita_e.policy.action_expert import EULER_STEPS, FlowMatchingExpert
    from vita_e.policy.controller import TorchController
    from vita_e.policy.protocols import ControllerInput
    from vita_e.robot.scene import make_scene
    from vita_e.robot.sim import MujocoRobot

    ctrl = TorchController.load()
    expert = FlowMatchingExpert.load()
    with MujocoRobot(make_scene(["can", "toy", "basket"], 3)) as robot:
        obs = robot.observe(render=True)
        # a fresh camera frame per call: the same objects, another layout (rendered beforehand)
        fresh = []
        for k in range(args.calls * 2):
            robot.reset(make_scene(["can", "toy", "basket"], 1000 + k))
            fresh.append(robot.observe(render=True).images["front"].copy())
    image, state = obs.images["front"], obs.state
    texts = [f"could you pick up the can please {i}" for i in range(args.calls * 4 + 10)]
    for t in texts[:5]:  # warm-up
        ctrl.generate(ControllerInput(image, t))

    ours, base, new_frame = [], [], []
    for i in range(args.calls):
        t0 = time.perf_counter()
        first = next(iter(ctrl.stream(ControllerInput(image, texts[10 + 2 * i]))))
        ours.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        whole = ctrl.generate(ControllerInput(image, texts[11 + 2 * i]))
        _ = whole.split(" ", 1)[0]
        base.append(time.perf_counter() - t0)
        t0 = time.perf_counter()  # what a new utterance meets in the runtime: a new frame too
        next(iter(ctrl.stream(ControllerInput(fresh[i], texts[10 + 2 * args.calls + i]))))
        new_frame.append(time.perf_counter() - t0)
    assert first.startswith("[")
    # the worst case while acting: a new frame and a new reference image, both encoded
    # (the runtime's reference stays the same object for a task, so it is encoded once)
    acting = []
    for i in range(args.calls):
        inp = ControllerInput(image.copy(), f"forget that, pick up the can instead {i}",
                              "put the toy in the basket", reference=image.copy())
        t0 = time.perf_counter()
        next(iter(ctrl.stream(inp)))
        acting.append(time.perf_counter() - t0)
    (om, op), (bm, bp), (am, ap_) = _stats(ours), _stats(base), _stats(acting)
    print(f"controller time to first control token (threads={args.threads}, {args.calls} calls)")
    print(f"  {'streamed (ours)':<34} median {om:6.1f} ms  p95 {op:6.1f} ms")
    print(f"  {'whole reply, then first token':<34} median {bm:6.1f} ms  p95 {bp:6.1f} ms")
    print(f"  ratio baseline / ours: {bm / om:.2f}x")
    fm, fp = _stats(new_frame)
    print(f"  {'streamed, a fresh frame each call':<34} median {fm:6.1f} ms  p95 {fp:6.1f} ms "
          f"(the image encoded; target <= 30 ms)")
    print(f"  ratio fresh frame / same frame (vision cache hit): {fm / om:.2f}x")
    print(f"  {'streamed, acting, new frame + ref':<34} median {am:6.1f} ms  p95 {ap_:6.1f} ms "
          "(both images encoded)")

    # A switch turn's whole reply ([INST] text and the spoken confirmation), a new utterance
    # and frame each call, the reference the same object (as in the runtime). Baseline:
    # the same greedy decoding without the key/value cache - the decoder over the whole
    # prefix at every piece (what TorchController did before; a VLM's generate without cache).
    reference = image.copy()
    ours, base, pieces = [], [], 0
    for i in range(args.calls + 3):
        inp = ControllerInput(image.copy(), f"actually, put the toy in the basket {i}",
                              "pick up the can", reference=reference)
        t0 = time.perf_counter()
        reply = ctrl.generate(inp)
        t1 = time.perf_counter()
        slow = "".join(ctrl.stream_full_prefix(ControllerInput(
            image.copy(), inp.text + " now", inp.task, reference=reference)))
        t2 = time.perf_counter()
        if i >= 3:
            ours.append(t1 - t0)
            base.append(t2 - t1)
            pieces = max(pieces, len(reply.split()))  # the reply: "[ACT] okay, ... [INST] ..."
    assert "[INST]" in reply and "[INST]" in slow, (reply, slow)
    (om, op), (bm, bp) = _stats(ours), _stats(base)
    print(f"controller, a whole switch reply ({pieces} words, new utterance + frame each call)")
    print(f"  {'key/value cache (ours)':<34} median {om:6.1f} ms  p95 {op:6.1f} ms")
    print(f"  {'whole prefix at every piece':<34} median {bm:6.1f} ms  p95 {bp:6.1f} ms")
    print(f"  ratio baseline / ours: {bm / om:.2f}x")

    net = expert.net
    ours, base = [], []
    for i in range(args.calls + 3):
        t0 = time.perf_counter()
        cond = ctrl.condition(image, "pick up the can")
        expert.act(cond, state)
        t1 = time.perf_counter()
        cond = ctrl.condition(image, "pick up the can")
        with torch.no_grad():  # baseline: the hidden states re-encoded at every step
            mem, pad = cond.memory.unsqueeze(0).float(), cond.pad.unsqueeze(0)
            objs = cond.objects.unsqueeze(0)
            s = torch.from_numpy(expert.norm.state(state.astype(np.float32))).unsqueeze(0)
            x = torch.randn(1, net.cfg.horizon, net.cfg.action_dim)
            for k in range(EULER_STEPS):
                x = x + net(x, torch.full((1,), k / EULER_STEPS), s, mem, pad, objs) / EULER_STEPS
        t2 = time.perf_counter()
        if i >= 3:
            ours.append(t1 - t0)
            base.append(t2 - t1)
    (om, op), (bm, bp) = _stats(ours), _stats(base)
    print(f"action expert, one 16-step chunk incl. image encoding ({EULER_STEPS} Euler steps)")
    print(f"  {'hidden states encoded once (ours)':<34} median {om:6.1f} ms  p95 {op:6.1f} ms")
    print(f"  {'re-encoded every step':<34} median {bm:6.1f} ms  p95 {bp:6.1f} ms")
    print(f"  ratio baseline / ours: {bm / om:.2f}x")


if __name__ == "__main__":
    main()
