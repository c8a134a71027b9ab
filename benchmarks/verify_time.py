"""Time the exhaustive verification of the default spec, one worker beside two.

    python benchmarks/verify_time.py [--deep]

`--deep` adds the two-events-per-tick bound (a few minutes).
"""

from __future__ import annotations

import argparse

from vita_e.fsm.checker import check
from vita_e.fsm.environment import EnvBounds
from vita_e.fsm.spec import load_spec


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--deep", action="store_true", help="also time events_per_tick=2")
    args = parser.parse_args()
    spec = load_spec()
    bounds = [EnvBounds(events_per_tick=1)] + ([EnvBounds(events_per_tick=2)] if args.deep else [])
    for b in bounds:
        one = check(spec, b, workers=1)
        two = check(spec, b, workers=2)
        assert one.states == two.states and one.transitions == two.transitions
        ok = "all invariants hold" if two.ok else f"VIOLATED: {[k for k, v in two.invariants.items() if v != 'holds']}"
        print(f"events_per_tick={b.events_per_tick}: {two.states} states, {two.transitions} transitions; {ok}")
        print(f"  1 worker : {one.seconds:7.2f} s")
        print(f"  2 workers: {two.seconds:7.2f} s   (speed-up {one.seconds / two.seconds:.2f}x)")


if __name__ == "__main__":
    main()
