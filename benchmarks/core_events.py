"""Events per second through the sans-IO core, beside the bare `transitions` trigger rate.

The workload is a realistic session replayed many times: utterances, streamed
controller output (token by token), chunks, speech ends, ticks. The baseline is
the cheapest thing the core could be built on: one `transitions.Machine`
trigger per event with no logic at all. The ratio shows what the interaction
logic costs on top of the library.

    python benchmarks/core_events.py [--seconds 3]
"""

from __future__ import annotations

import argparse
import time

from transitions import Machine

from vita_e.fsm import events as ev
from vita_e.fsm.core import Core
from vita_e.fsm.spec import load_spec


def session(core: Core) -> int:
    """One scripted session; returns the number of events fed."""
    n = 0

    def send(e: ev.Event) -> list[ev.Command]:
        nonlocal n
        n += 1
        return core.handle(e)

    def tokens(cmd: ev.StartInference, text: str) -> None:
        words = text.split(" ")
        for i, w in enumerate(words):
            send(ev.ModelOutput(cmd.model, cmd.turn, w + (" " if i < len(words) - 1 else ""), i == len(words) - 1))

    uid = 0
    for _ in range(3):
        uid += 1
        send(ev.Utterance(uid, "put the toy in the basket"))
        start = next(c for c in send(ev.Tick()) if isinstance(c, ev.StartInference))
        tokens(start, "[ACT] Okay, I'll put the toy in the basket. [INST] put the toy in the basket")
        loop = next(c for c in send(ev.Tick()) if isinstance(c, ev.StartActionLoop))
        req = ev.RequestChunk(loop.model, loop.epoch, 0)
        for k in range(6):
            req = next((c for c in core.handle(ev.ChunkReady(req.model, req.epoch, req.index))
                        if isinstance(c, ev.RequestChunk)), req)
            n += 1
            out = send(ev.Tick())
            req = next((c for c in out if isinstance(c, ev.RequestChunk)), req)
            for _ in range(3):
                send(ev.Tick())
            if k == 2:
                uid += 1
                send(ev.Utterance(uid, "what do you see?"))
                q = next(c for c in send(ev.Tick()) if isinstance(c, ev.StartInference))
                tokens(q, "[RES] I see a can, a toy and a basket on the table.")
                for c in send(ev.Tick()):
                    if isinstance(c, ev.Speak):
                        send(ev.SpeechFinished(c.stream))
        send(ev.TaskComplete(loop.model, loop.epoch, "Done."))
        for c in send(ev.Tick()):
            if isinstance(c, ev.Speak):
                send(ev.SpeechFinished(c.stream))
        send(ev.Tick())
    return n


def bench_core(seconds: float) -> float:
    spec = load_spec()
    events = 0
    start = time.perf_counter()
    while time.perf_counter() - start < seconds:
        events += session(Core(spec))
    return events / (time.perf_counter() - start)


def bench_bare_transitions(seconds: float) -> float:
    class M:
        pass

    m = M()
    Machine(model=m, states=["a", "b"], transitions=[{"trigger": "go", "source": "a", "dest": "b"},
                                                     {"trigger": "back", "source": "b", "dest": "a"}],
            initial="a", auto_transitions=False, queued=True)
    n = 0
    start = time.perf_counter()
    while time.perf_counter() - start < seconds:
        for _ in range(1000):
            m.go()
            m.back()
        n += 2000
    return n / (time.perf_counter() - start)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=3.0)
    args = parser.parse_args()
    ours = bench_core(args.seconds)
    base = bench_bare_transitions(args.seconds)
    print(f"core (spec-driven, monitors off):  {ours:10.0f} events/s")
    print(f"bare transitions trigger:          {base:10.0f} triggers/s")
    print(f"ratio core/bare:                   {ours / base:10.3f}")
    print(f"target >= 20000 events/s:          {'met' if ours >= 20000 else 'NOT met'}")


if __name__ == "__main__":
    main()
