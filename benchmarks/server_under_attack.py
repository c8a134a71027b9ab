"""A well-behaved client's round trip while the server is attacked, beside the same round trip
with no attack, in one run; and the costly-frame attack against the decoder without limits
(the baseline: ``msgpack.unpackb`` as the server called it before), on the same server.

The probe is an observer that says hello again and waits for the server's "hello_again"
answer (always answered, never counted as a bad frame): it goes through the event loop like
every message. Each attack runs on
threads of its own, bounded in count and time, over loopback:

* ``costly``: new connections that each send 4 MiB of nested empty lists;
* ``ints``: the same with four million small integers;
* ``idle``: 80 connections that never say anything;
* ``bad``: four connections sending malformed frames as fast as they can;
* ``oversize``: new connections that each send a frame over the 4 MiB size limit.

    MUJOCO_GL=egl python benchmarks/server_under_attack.py [--probes 200] [--json]
"""

from __future__ import annotations

import argparse
import contextlib
import json
import multiprocessing
import os
import sys
import time
from pathlib import Path
from typing import Any

import msgpack
import numpy as np

os.environ.setdefault("MUJOCO_GL", "egl")
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from websockets.sync.client import connect  # noqa: E402

from vita_e.fsm.spec import load_spec  # noqa: E402
from vita_e.robot.embodiment import PANDA  # noqa: E402
from vita_e.runtime import RuntimeConfig  # noqa: E402
from vita_e.scenario.runner import load_models  # noqa: E402
from vita_e.server import server as server_module  # noqa: E402
from vita_e.server import wire  # noqa: E402
from vita_e.server.server import ServerConfig, ServerThread, VitaServer  # noqa: E402

NESTED = b"\xdc\x04\x00" + (b"\xdc\x04\x00" + b"\x90" * 1024) * 1024 * 3
INTS = b"\xdc\x04\x00" + (b"\xdc\x04\x00" + b"\x01" * 1024) * 1024 * 3
OVERSIZE = b"\xc6" + (5 * 2**20).to_bytes(4, "big") + b"\x00" * (5 * 2**20)


def _unlimited_decode(frame: bytes | str) -> Any:
    """The decoder as it was: openpi's array hook and nothing else (the baseline)."""
    if isinstance(frame, str):
        raise wire.ProtocolError("text_frame", "frames are binary msgpack, not text")
    try:
        return msgpack.unpackb(frame, object_hook=wire._array_hook, raw=False, strict_map_key=False)
    except wire.ProtocolError:
        raise
    except Exception as exc:  # noqa: BLE001 - as before: any failure is a malformed frame
        raise wire.ProtocolError("malformed", f"{type(exc).__name__}") from None


def _open_probe(url: str) -> Any:
    """The well-behaved client, connected before any attack (as a robot is): on loopback an
    attacker shares its address, so a connection made during an attack could be refused."""
    ws = connect(url, open_timeout=10, legacy=True, max_size=2**24)
    ws.recv(timeout=10)
    ws.send(wire.encode({"kind": "hello", "role": "observer"}))
    return ws


def _probe(ws: Any, n: int) -> list[float]:
    out = []
    for _ in range(n):
        t0 = time.perf_counter()
        ws.send(wire.encode({"kind": "hello", "role": "observer"}))
        while True:
            msg = wire.decode(ws.recv(timeout=30))
            if msg.get("kind") == "error" and msg.get("code") == "hello_again":
                break
        out.append(time.perf_counter() - t0)
        time.sleep(0.01)
    return out


def _send_and_go(url: str, frame: bytes, stop: Any, limit: int) -> None:
    for _ in range(limit):
        if stop.is_set():
            return
        with contextlib.suppress(Exception):
            ws = connect(url, open_timeout=5, legacy=True, max_size=2**24)
            ws.send(frame)
            with contextlib.suppress(Exception):
                ws.recv(timeout=2)
            ws.close()


def _idle(url: str, stop: Any, n: int) -> None:
    held = []
    for _ in range(n):
        with contextlib.suppress(Exception):
            held.append(connect(url, open_timeout=5, legacy=True))
    stop.wait(60)
    for ws in held:
        with contextlib.suppress(Exception):
            ws.close()


def _bad(url: str, stop: Any, limit: int) -> None:
    for _ in range(limit // 50):
        if stop.is_set():
            return
        with contextlib.suppress(Exception):
            ws = connect(url, open_timeout=5, legacy=True)
            for _ in range(50):
                ws.send(b"\xc1 garbage")
            ws.close()


# each attacker is a process of its own (a thread here would take the server's GIL, which no
# remote attacker can); on this 2-core machine it still takes CPU from the server
_CTX = multiprocessing.get_context("fork")
ATTACKS = {
    "costly": lambda url, stop: [_CTX.Process(target=_send_and_go, args=(url, NESTED, stop, 40))],
    "ints": lambda url, stop: [_CTX.Process(target=_send_and_go, args=(url, INTS, stop, 40))],
    "idle": lambda url, stop: [_CTX.Process(target=_idle, args=(url, stop, 80))],
    "bad": lambda url, stop: [_CTX.Process(target=_bad, args=(url, stop, 4000)) for _ in range(4)],
    "oversize": lambda url, stop: [_CTX.Process(target=_send_and_go, args=(url, OVERSIZE, stop, 40))],
}


def _stats(xs: list[float]) -> dict[str, float]:
    a = np.asarray(xs) * 1000.0
    return {"n": len(xs), "median_ms": round(float(np.median(a)), 2),
            "p95_ms": round(float(np.percentile(a, 95)), 2), "max_ms": round(float(a.max()), 1)}


def _under(url: str, probe: Any, attack: str | None, probes: int) -> dict[str, float]:
    stop = _CTX.Event()
    threads = ATTACKS[attack](url, stop) if attack else []
    for t in threads:
        t.start()
    time.sleep(0.3 if threads else 0.0)  # let it start
    try:
        return _stats(_probe(probe, probes))
    finally:
        stop.set()
        for t in threads:
            t.join(60)
            if t.is_alive():
                t.kill()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--probes", type=int, default=200)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    load = os.getloadavg()[0]
    server = VitaServer(load_models(None, None), load_spec(), PANDA,
                        config=ServerConfig(port=0, out_dir=None, max_per_peer=128),
                        runtime_config=RuntimeConfig(clock="real", workers="thread"))
    rows: dict[str, Any] = {"load_average_before": round(load, 2)}
    with ServerThread(server) as st:
        probe = _open_probe(st.url)
        base = _under(st.url, probe, None, args.probes)
        rows["none"] = base
        for attack in ATTACKS:
            r = _under(st.url, probe, attack, args.probes)
            r["ratio_median"] = round(r["median_ms"] / base["median_ms"], 2)
            r["ratio_p95"] = round(r["p95_ms"] / base["p95_ms"], 2)
            rows[attack] = r
        server_module.decode = _unlimited_decode  # the baseline: no limits while decoding
        try:
            r = _under(st.url, probe, "costly", args.probes)
        finally:
            server_module.decode = wire.decode
        r["ratio_median"] = round(r["median_ms"] / base["median_ms"], 2)
        r["ratio_p95"] = round(r["p95_ms"] / base["p95_ms"], 2)
        rows["costly, decoder without limits (before)"] = r
        probe.close()
    rows["load_average_after"] = round(os.getloadavg()[0], 2)
    if args.json:
        print(json.dumps(rows))
        return
    print(f"load average before: {rows['load_average_before']} (2 cores); after: "
          f"{rows['load_average_after']}")
    print(f"{'attack':44s} {'median':>9s} {'p95':>9s} {'max':>8s}  ratio (median, p95) to no attack")
    for name, r in rows.items():
        if isinstance(r, dict):
            ratio = f"{r['ratio_median']:.2f}x, {r['ratio_p95']:.2f}x" if "ratio_median" in r else ""
            print(f"{name:44s} {r['median_ms']:7.2f}ms {r['p95_ms']:7.2f}ms {r['max_ms']:6.1f}ms  {ratio}")


if __name__ == "__main__":
    main()
