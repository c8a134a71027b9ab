"""Write the recovery scenarios: every ordered pair of tasks, crossed with every way a task can
be left off (issue 19), as ``spec/scenarios/recovery_<stop>_<first>_to_<second>.yaml``.

Each file starts the first task, leaves it off at a point that differs from pair to pair (early
in the approach, mid-grasp, carrying the object), and then asks for the second task, which must
complete with its [END] said. The ways to leave a task off:

* ``halt``: "Stop." (the model-free stop path and the controller's [HALT]);
* ``estop``: the e-stop input, its reset, then the new instruction;
* ``retraction``: a switch to a third task, and during its retraction a switch to the second;
* ``fault``: the robot faults (a scenario ``fault`` step), then the new instruction;
* ``done``: the first task completes ([END]) - a pick-up leaves the object in the gripper.

``python tools/recovery_scenarios.py`` writes them; ``--check`` exits 1 when a shipped file
differs from what it would write (a test runs it), so the files are never edited by hand.
"""

from __future__ import annotations

import argparse
import itertools
import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "spec" / "scenarios"

TASKS = ("pick up the can", "put the toy in the basket", "pick up the toy", "put the can on the plate")
SHORT = {"pick up the can": "can", "put the toy in the basket": "toy_basket",
         "pick up the toy": "toy", "put the can on the plate": "can_plate"}
STOPS = ("halt", "estop", "retraction", "fault", "done")
# seconds after the first loop starts at which it is left off: the arm is approaching, closing
# the gripper, or carrying the object (the scripted grasp closes near 3 s)
LEAVE_AT = (1.0, 2.2, 3.4, 4.6)
# how the user asks, varied so that no file leans on one phrasing
ASK = ("{Task}.", "Please {task}.", "Could you {task}?", "Now {task}, please.")
FAULTS = ("gripper force sensor glitch", "joint encoder read error", "camera frame lost",
          "controller link timeout")


def _say(template: str, task: str) -> str:
    return template.format(task=task, Task=task[0].upper() + task[1:])


def scenario(stop: str, first: str, second: str, k: int) -> dict[str, object]:
    """The scenario for one (way to leave off, first task, second task); ``k`` its index."""
    leave = LEAVE_AT[k % len(LEAVE_AT)]
    ask = ASK[(k // len(LEAVE_AT)) % len(ASK)]  # (not in step with the leaving time)
    name = f"recovery_{stop}_{SHORT[first]}_to_{SHORT[second]}"
    timeline: list[dict[str, object]] = [{"at": 0.5, "say": _say(ASK[(k // len(LEAVE_AT) + 1) % len(ASK)], first),
                                          "label": "first"}]
    expect: list[dict[str, object]] = []
    if stop == "halt":
        timeline.append({"when": "acting", "delay": leave, "say": "Stop.", "label": "stop"})
        timeline.append({"delay": 1.2, "say": _say(ask, second), "label": "second"})
        expect.append({"type": "halted", "after": "stop", "within_ticks": 2, "stopped_within_s": 1.0})
        how = f"stopped by voice {leave} s into it"
    elif stop == "estop":
        timeline.append({"when": "acting", "delay": leave, "estop": True, "label": "estop"})
        timeline.append({"delay": 1.0, "estop_reset": True, "label": "reset"})
        timeline.append({"delay": 0.8, "say": _say(ask, second), "label": "second"})
        expect.append({"type": "estop_stopped", "after": "estop", "within_ticks": 1})
        how = f"e-stopped {leave} s into it, then reset"
    elif stop == "retraction":
        third = next(t for t in TASKS if t not in (first, second))
        timeline.append({"when": "acting", "delay": leave, "say": f"Actually, {third} instead.",
                         "label": "switch"})
        timeline.append({"when": "retracting", "delay": 0.3, "say": f"No, wait: {second}.",
                         "label": "second"})
        # (the second switch rides on the first one's retraction: no expectation of its own
        # beyond the second task completing; the monitors check that it started only once back)
        how = (f"switched to '{third}' {leave} s into it, and during that retraction switched "
               "again")
    elif stop == "fault":
        timeline.append({"when": "acting", "delay": leave, "fault": FAULTS[k % len(FAULTS)],
                         "label": "fault"})
        timeline.append({"delay": 1.0, "say": _say(ask, second), "label": "second"})
        how = f"ended by a robot fault {leave} s into it"
    else:  # done
        timeline.append({"when": "idle", "delay": 1.0, "say": _say(ask, second), "label": "second"})
        expect.append({"type": "task_completed", "after": "first", "task": first, "end_spoken": True,
                       "within_s": 30})
        how = "completed" + (" (the object stays in the gripper)" if first.startswith("pick") else "")
    expect.append({"type": "task_completed", "after": "second", "task": second, "end_spoken": True,
                   "within_s": 45})
    return {
        "name": name,
        "kind": "recovery",
        "description": (f"'{first}' is {how}; then '{second}' must complete from wherever the arm "
                        "was left, retracting first and putting down anything it holds. Written "
                        "by tools/recovery_scenarios.py."),
        "scene": {"seed": 200 + k, "objects": ["can", "toy", "basket", "plate"]},
        "max_seconds": 90,
        "timeline": timeline,
        "expect": expect,
    }


def every_scenario() -> dict[str, str]:
    """File name -> YAML text, for every file this tool writes."""
    out = {}
    pairs = [(a, b) for a, b in itertools.product(TASKS, TASKS) if a != b]
    for k, (stop, (first, second)) in enumerate(itertools.product(STOPS, pairs)):
        data = scenario(stop, first, second, k)
        out[f"{data['name']}.yaml"] = ("# written by tools/recovery_scenarios.py: edit the tool, not this file\n"
                                       + yaml.safe_dump(data, sort_keys=False, width=100))
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--check", action="store_true",
                   help="exit 1 if a shipped file differs from what would be written, or is missing "
                        "or left over")
    p.add_argument("--out", type=Path, default=OUT, help=f"folder (default {OUT.relative_to(ROOT)})")
    args = p.parse_args(argv)
    files = every_scenario()
    shipped = {f.name for f in args.out.glob("recovery_*.yaml")} - {"recovery_long_session.yaml"}
    if args.check:
        wrong = sorted(n for n, text in files.items() if not (args.out / n).is_file()
                       or (args.out / n).read_text() != text)
        extra = sorted(shipped - set(files))
        for n in wrong:
            print(f"{args.out / n}: differs from what tools/recovery_scenarios.py writes", file=sys.stderr)
        for n in extra:
            print(f"{args.out / n}: not written by tools/recovery_scenarios.py", file=sys.stderr)
        return 1 if wrong or extra else 0
    for n in shipped - set(files):
        (args.out / n).unlink()
    for n, text in files.items():
        (args.out / n).write_text(text)
    print(f"wrote {len(files)} scenario files to {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
