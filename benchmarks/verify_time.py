"""Time the exhaustive verification of the shipped spec, world by world, one worker beside two,
and what the partial-order reduction saves (the same world explored with and without it).

    python benchmarks/verify_time.py [--deep]

Without flags: the base world (what `vita-e verify` explores). `--deep` adds every world of
`vita-e verify --deep` (minutes). Reports the machine's load average, which the times depend on.
"""

from __future__ import annotations

import argparse
import dataclasses
import os

from vita_e.fsm.checker import check
from vita_e.fsm.environment import DEEP_WORLDS, DEFAULT_WORLDS, WORLDS
from vita_e.fsm.spec import load_spec


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--deep", action="store_true", help="also time every world of `vita-e verify --deep`")
    args = parser.parse_args()
    spec = load_spec()
    print(f"load average before: {os.getloadavg()[0]:.2f} (2 cores)")
    for name in DEEP_WORLDS if args.deep else DEFAULT_WORLDS:
        bounds = WORLDS[name]
        one = check(spec, bounds, workers=1)
        two = check(spec, bounds, workers=2)
        assert one.states == two.states and one.transitions == two.transitions
        ok = "all invariants hold" if two.ok else f"VIOLATED: {[k for k, v in two.invariants.items() if v != 'holds']}"
        print(f"world {name}: {two.states} states, {two.transitions} transitions; {ok}")
        print(f"  1 worker : {one.seconds:7.2f} s")
        print(f"  2 workers: {two.seconds:7.2f} s   (speed-up {one.seconds / two.seconds:.2f}x)")
        if name == "base":
            full = check(spec, dataclasses.replace(bounds, reduce_order=False), workers=2)
            print(f"  without partial-order reduction: {full.states} states, {full.seconds:.2f} s "
                  f"({full.states / two.states:.2f}x the states)")
    print(f"load average after: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
