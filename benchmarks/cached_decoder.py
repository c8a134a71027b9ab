"""The key/value-cached decoder beside the full-prefix one, on every utterance file item.

Each item is rendered in MuJoCo as `vita-e eval controller` renders it (the scene, and
for ``acting`` items the arm part-way through, or after, the task) and decoded by the
shipped controller twice: ``stream`` (ours: the cache) and ``stream_full_prefix``
(the decoder over the whole prefix at every piece, the training path). Prints how many
replies differ - the cache must change the cost, not the model - the median time per
whole reply of each and the median time from one piece to the next (the declared
``LatencyModel.piece_s`` of the simulated clock), with the ratios.

    MUJOCO_GL=egl PYTHONPATH=. python benchmarks/cached_decoder.py [FILE ...]  # default: spec/utterances/*.yaml
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import torch


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("files", nargs="*", type=Path)
    ap.add_argument("--threads", type=int, default=1, help="torch threads (one per model worker)")
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    files = args.files or sorted(Path("spec/utterances").glob("*.yaml"))

    from vita_e.policy.controller import TorchController
    from vita_e.policy.evaluate import item_seed, load_items, render_item
    from vita_e.policy.protocols import ControllerInput
    from vita_e.robot.scene import make_scene
    from vita_e.robot.sim import MujocoRobot

    ctrl = TorchController.load()
    robot = MujocoRobot(make_scene([], 0))
    replies: dict[str, list[float]] = {"cached": [], "full": []}
    gaps: dict[str, list[float]] = {"cached": [], "full": []}
    n = differ = 0
    try:
        for path in files:
            for i, item in enumerate(load_items(path)):
                image, reference = render_item(robot, item, item_seed(item, i))
                inp = ControllerInput(image=image, text=item.text, task=item.acting,
                                      reference=reference)
                ctrl.generate(inp)  # encode the image and the text once, outside the timing
                out = {}
                for name, stream in (("cached", ctrl.stream), ("full", ctrl.stream_full_prefix)):
                    pieces, stamps = [], [time.perf_counter()]
                    for piece in stream(inp):
                        pieces.append(piece)
                        stamps.append(time.perf_counter())
                    replies[name].append(stamps[-1] - stamps[0])
                    gaps[name].extend(b - a for a, b in zip(stamps[1:-1], stamps[2:], strict=True))
                    out[name] = "".join(pieces)
                n += 1
                if out["cached"] != out["full"]:
                    differ += 1
                    print(f"{path} item {i}: cached {out['cached']!r}, "
                          f"full prefix {out['full']!r}", file=sys.stderr)
    finally:
        robot.close()
    med = {k: {"reply": statistics.median(replies[k]) * 1e3,
               "piece": statistics.median(gaps[k]) * 1e3} for k in replies}
    print(f"{n} items from {len(files)} files: {differ} replies differ")
    print(f"one whole reply, inputs encoded (threads={args.threads}): cached median "
          f"{med['cached']['reply']:.1f} ms, full prefix {med['full']['reply']:.1f} ms, "
          f"ratio {med['full']['reply'] / med['cached']['reply']:.2f}x")
    print(f"from one piece to the next ({len(gaps['cached'])} gaps): cached median "
          f"{med['cached']['piece']:.2f} ms, full prefix {med['full']['piece']:.2f} ms, "
          f"ratio {med['full']['piece'] / med['cached']['piece']:.2f}x")
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
