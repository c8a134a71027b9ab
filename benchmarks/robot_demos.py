"""Time to record expert demonstrations, extrapolated to 300 episodes per task.

    PYTHONPATH=. python benchmarks/robot_demos.py [--episodes 5] [--image-size 224] [--image-every 1]

Records ``--episodes`` per task for all four tasks into a temporary
directory (deleted afterwards) and prints seconds per episode, MB per
episode, and the linear extrapolation to 300 episodes per task.
"""

from __future__ import annotations

import argparse
import json
import tempfile
from pathlib import Path

from vita_e.robot.demos import record_demos
from vita_e.robot.scene import CameraConfig
from vita_e.robot.tasks import task_names


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--episodes", type=int, default=5)
    ap.add_argument("--image-size", type=int, default=224)
    ap.add_argument("--image-every", type=int, default=1)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    tasks = list(task_names())
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "ds"
        secs = record_demos(out, tasks, args.episodes, seed=1000,
                            cameras=CameraConfig((args.image_size, args.image_size)),
                            image_every=args.image_every)
        size = sum(f.stat().st_size for f in out.rglob("*") if f.is_file())
    n = len(tasks) * args.episodes
    per = secs / n
    res = {"episodes": n, "seconds": round(secs, 1), "seconds_per_episode": round(per, 3),
           "mb_per_episode": round(size / n / 1e6, 2),
           "extrapolated_300_per_task_min": round(per * 300 / 60, 1),
           "extrapolated_300_x4_tasks_min": round(per * 1200 / 60, 1),
           "extrapolated_300_x4_tasks_gb": round(size / n * 1200 / 1e9, 2)}
    if args.json:
        print(json.dumps(res))
    else:
        for k, v in res.items():
            print(f"{k}: {v}")


if __name__ == "__main__":
    main()
