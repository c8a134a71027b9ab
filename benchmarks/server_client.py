"""The server-client split against the in-process runtime, side by side in one run.

With the shipped models, on this machine:

1. plain policy round trip (observation -> chunk): ``PlainPolicy.infer`` called in this
   process vs. the same request over loopback websocket + msgpack (openpi's protocol);
2. in the dual-model runtime, the age of each chunk when it reaches the robot's buffer
   (observation captured -> chunk there), in-process vs. ``vita-e serve`` in its own
   process with a ``RobotClient`` here;
3. stop latency: the user's "stop" -> the robot told to stop, and -> the robot at rest,
   in-process vs. the client's side of the network;
4. load: the client's 20 Hz stream plus a burst of utterances while acting: frames and
   bytes per second held, and utterance -> decision latency, with no utterance lost.

    MUJOCO_GL=egl python benchmarks/server_client.py [--trials 5] [--json]
"""

from __future__ import annotations

import argparse
import json
import os
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

os.environ.setdefault("MUJOCO_GL", "egl")
ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from vita_e.robot.scene import make_scene  # noqa: E402
from vita_e.robot.sim import MujocoRobot  # noqa: E402
from vita_e.runtime import Runtime, RuntimeConfig  # noqa: E402
from vita_e.scenario.runner import load_models  # noqa: E402
from vita_e.server.client import ClientConfig, RobotClient  # noqa: E402
from vita_e.server.wire import decode, encode  # noqa: E402

OBJECTS = ["can", "toy", "basket"]
ACT_S = 3.0  # act this long before the stop


def _stats(xs: list[float]) -> dict[str, float]:
    if not xs:
        return {"n": 0}
    a = np.asarray(xs) * 1000.0
    return {"n": len(xs), "median_ms": round(float(np.median(a)), 1),
            "p95_ms": round(float(np.percentile(a, 95)), 1)}


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def plain_round_trip(port: int, robot: MujocoRobot, n: int) -> dict:
    from websockets.sync.client import connect

    from vita_e.server.plain_policy import PlainPolicy, PolicyShape

    obs = robot.observe(render=True)
    image, state = obs.images["front"], obs.state.astype(np.float32)
    policy = PlainPolicy(load_models()[0], PolicyShape((224, 224, 3), 8, 8, 16))
    local: list[float] = []
    for _ in range(n + 2):
        t0 = time.perf_counter()
        policy.infer(image, state, "pick up the can")
        local.append(time.perf_counter() - t0)
    remote: list[float] = []
    req = encode({"observation/image": image, "observation/state": state,
                  "prompt": "pick up the can"})
    with connect(f"ws://127.0.0.1:{port}", legacy=True, max_size=None) as ws:
        ws.recv(timeout=10)  # metadata
        for _ in range(n + 2):
            t0 = time.perf_counter()
            ws.send(req)
            out = decode(ws.recv(timeout=30))
            remote.append(time.perf_counter() - t0)
            assert out["actions"].shape == (16, 8)
    return {"in_process": _stats(local[2:]), "websocket": _stats(remote[2:])}


def in_process_trial(models, seed: int) -> dict:
    robot = MujocoRobot(make_scene(OBJECTS, seed))
    try:
        with Runtime(models, robot, config=RuntimeConfig(clock="real")) as rt:
            rt.say("pick up the can")
            acting_at = said = None
            while rt.now < 20.0:
                rt.step()
                acting = "acting" in rt.core.view()["states"].values() and \
                    rt.driver.buffer is not None
                if acting_at is None and acting:
                    acting_at = rt.now
                    ages_from = len(rt.driver.chunk_ages)
                if acting_at is not None and said is None and rt.now >= acting_at + ACT_S:
                    said = (time.perf_counter(), rt.now)
                    rt.say("stop")
                if said is not None and rt.now > said[1] + 2.0:
                    break
        assert said is not None, "the task never started"
        stop_wall = next(w for w, _ in rt.driver.stop_walls if w >= said[0])
        stop_t = rt.record.robot_stop_after(said[1])  # at rest counts from the stop on
        rest = None if stop_t is None else rt.record.first_stopped_after(stop_t)
        return {"ages": list(rt.driver.chunk_ages)[ages_from:],
                "stop_commanded": stop_wall - said[0],
                "at_rest": None if rest is None else rest - said[1],
                "missed": sum(1 for s in rt.record.ticks if s.lateness > rt.period)}
    finally:
        robot.close()


def remote_trial(url: str, seed: int, burst: int = 0) -> dict:
    robot = MujocoRobot(make_scene(OBJECTS, seed))
    c = RobotClient(robot, ClientConfig(url=url))
    c.connect()
    c.say("pick up the can")
    marks: dict[str, float] = {}

    def script(cl: RobotClient) -> bool:
        acting = cl.task is not None and cl.driver.buffer is not None
        if "acting" not in marks and acting:
            marks["acting"] = cl.t
            marks["ages_from"] = len(cl.driver.chunk_ages)
        if "acting" in marks and burst and "burst" not in marks and cl.t >= marks["acting"] + 1:
            marks["burst"] = cl.t
            for i in range(burst):
                cl.say(("what do you see", "noise")[i % 2])
        if "acting" in marks and "stop" not in marks and cl.t >= marks["acting"] + ACT_S:
            marks["stop"] = cl.t
            cl.say("stop")
        return ("stop" in marks and cl.t > marks["stop"] + 2.0) or cl.t > 25.0

    t_run = time.perf_counter()
    rec = c.run(stop_when=script)
    run_s = time.perf_counter() - t_run
    robot.close()
    assert "stop" in marks, "the task never started"
    stop_sent = next(s for s in rec.sent if s.get("text") == "stop")
    halt = next(h for h in rec.halts if h["cause"].startswith("server") and
                h["wall"] >= stop_sent["wall"])
    rest = next((r for r in rec.at_rest if r["wall"] >= halt["wall"]), None)
    out = {"ages": list(c.driver.chunk_ages)[int(marks["ages_from"]):],
           "stop_commanded": halt["wall"] - stop_sent["wall"],
           "at_rest": None if rest is None else rest["t"] - stop_sent["t"],
           "missed": rec.late_ticks, "ticks": rec.ticks, "run_s": run_s,
           "watchdog": len(rec.watchdog)}
    if burst:
        sent = [s for s in rec.sent if "id" in s]
        lost = [s["id"] for s in sent if s["id"] not in rec.decisions]
        out["burst"] = {"utterances": len(sent), "lost": lost,
                        "decision_latency": [rec.decided_wall[s["id"]] - s["wall"]
                                             for s in sent if s["id"] in rec.decided_wall]}
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--trials", type=int, default=5)
    ap.add_argument("--calls", type=int, default=30, help="plain policy calls per side")
    ap.add_argument("--burst", type=int, default=20, help="utterances in the load burst")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    port = _free_port()
    (ROOT / "runs").mkdir(exist_ok=True)
    log = open(ROOT / "runs" / "bench_serve.log", "w")  # noqa: SIM115 - closed below
    server = subprocess.Popen([sys.executable, "-m", "vita_e", "serve", "--port", str(port),
                               "--out", str(ROOT / "runs" / "bench_serve")],
                              stdout=log, stderr=subprocess.STDOUT, cwd=ROOT)
    try:
        models = load_models()
        url = f"ws://127.0.0.1:{port}"
        for _ in range(300):  # wait for the server's models to load
            try:
                with socket.create_connection(("127.0.0.1", port), timeout=0.2):
                    break
            except OSError:
                time.sleep(0.1)
        probe = MujocoRobot(make_scene(OBJECTS, 0))
        plain = plain_round_trip(port, probe, args.calls)
        probe.close()
        local = [in_process_trial(models, 100 + k) for k in range(args.trials)]
        remote = [remote_trial(url, 100 + k) for k in range(args.trials)]
        load = remote_trial(url, 200, burst=args.burst)
    finally:
        server.terminate()
        server.wait(10)
        log.close()

    def side(trials: list[dict]) -> dict:
        return {"chunk_age": _stats([a for t in trials for a in t["ages"]]),
                "stop_commanded": _stats([t["stop_commanded"] for t in trials]),
                "at_rest": _stats([t["at_rest"] for t in trials if t["at_rest"] is not None]),
                "missed_ticks": sum(t["missed"] for t in trials)}

    result = {"plain_policy": plain, "in_process": side(local), "server_client": side(remote),
              "watchdog_trips": sum(t["watchdog"] for t in remote)}
    b = load["burst"]
    frames = load["ticks"] * 2  # a report and an observation every tick (20 Hz)
    result["load"] = {"utterances": b["utterances"], "lost": len(b["lost"]),
                      "decision_latency": _stats(b["decision_latency"]),
                      "frames_per_s": round(frames / load["run_s"], 1),
                      "image_bytes_per_s": round(224 * 224 * 3 * load["ticks"] / load["run_s"]),
                      "missed_ticks": load["missed"], "watchdog_trips": load["watchdog"]}
    ratios = {
        "plain_round_trip": result["plain_policy"]["websocket"]["median_ms"]
        / result["plain_policy"]["in_process"]["median_ms"],
        "chunk_age": result["server_client"]["chunk_age"]["median_ms"]
        / result["in_process"]["chunk_age"]["median_ms"],
        "stop_commanded": result["server_client"]["stop_commanded"]["median_ms"]
        / result["in_process"]["stop_commanded"]["median_ms"],
    }
    if result["in_process"]["at_rest"].get("n") and result["server_client"]["at_rest"].get("n"):
        ratios["at_rest"] = (result["server_client"]["at_rest"]["median_ms"]
                             / result["in_process"]["at_rest"]["median_ms"])
    result["ratio_server_client_over_in_process"] = {k: round(v, 2) for k, v in ratios.items()}
    if args.json:
        print(json.dumps(result))
        return 0
    print("server-client vs in-process (median / p95 ms; ratio = server-client / in-process)")
    rows = [("plain policy round trip (obs -> chunk)", plain["in_process"], plain["websocket"],
             "plain_round_trip"),
            ("runtime chunk age at the robot (obs -> chunk)", result["in_process"]["chunk_age"],
             result["server_client"]["chunk_age"], "chunk_age"),
            ("stop: utterance end -> robot told to stop", result["in_process"]["stop_commanded"],
             result["server_client"]["stop_commanded"], "stop_commanded"),
            ("stop: utterance end -> robot at rest", result["in_process"]["at_rest"],
             result["server_client"]["at_rest"], "at_rest")]
    print(f"{'':48s} {'in-process':>16s} {'server-client':>16s} {'ratio':>6s}")
    for name, a, b_, key in rows:
        r = result["ratio_server_client_over_in_process"].get(key)
        fa = f"{a.get('median_ms', '-')} / {a.get('p95_ms', '-')}"
        fb = f"{b_.get('median_ms', '-')} / {b_.get('p95_ms', '-')}"
        print(f"{name:48s} {fa:>16s} {fb:>16s} {r if r is not None else '-':>6}")
    print(f"missed 20 Hz ticks: in-process {result['in_process']['missed_ticks']}, "
          f"client {result['server_client']['missed_ticks']}; watchdog trips "
          f"{result['watchdog_trips']}")
    ld = result["load"]
    print(f"load: {ld['utterances']} utterances in a burst while acting, {ld['lost']} lost; "
          f"utterance -> decision {ld['decision_latency'].get('median_ms')} / "
          f"{ld['decision_latency'].get('p95_ms')} ms; {ld['frames_per_s']} frames/s and "
          f"{ld['image_bytes_per_s'] / 1e6:.1f} MB/s of images from the client; "
          f"missed ticks {ld['missed_ticks']}, watchdog trips {ld['watchdog_trips']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
