"""``vita-e serve``, ``vita-e client`` and ``vita-e protocol schema``."""

from __future__ import annotations

import argparse
import json
import logging
import os
import signal
import sys
import threading
import time
import traceback
from pathlib import Path
from typing import TYPE_CHECKING

from vita_e.errors import InputError, positive

if TYPE_CHECKING:
    from vita_e.server.client import RobotClient


def _port(v: int) -> int:
    if not 0 <= v <= 65535:
        raise InputError(f"--port {v}: must be 0..65535")
    return v


def _loopback(host: str) -> bool:
    import ipaddress

    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:  # a host name: it may resolve to anything
        return False


def _key(path: str | None, flag: str, *fallbacks: str | None) -> str | None:
    """A key: the first line of the file at ``path`` (given as ``flag``), else the first of
    ``fallbacks`` that is set. A key on the command line is visible to every user in ``ps``:
    a file or an environment variable keeps it out."""
    if not path:
        return next((k for k in fallbacks if k), None)
    try:
        lines = Path(path).read_text(encoding="utf-8").strip().splitlines()
    except OSError as exc:
        raise InputError(f"{flag} {path}: cannot read ({exc.strerror or exc})") from None
    if not lines or not lines[0].strip():
        raise InputError(f"{flag} {path}: the file is empty")
    return lines[0].strip()


def _api_key(args: argparse.Namespace) -> str | None:
    """--api-key-file, else --api-key, else VITA_E_API_KEY."""
    return _key(getattr(args, "api_key_file", None), "--api-key-file", args.api_key,
                os.environ.get("VITA_E_API_KEY"))


def _robot_key(args: argparse.Namespace) -> str | None:
    """The robot slot's key: --robot-key-file, else VITA_E_ROBOT_KEY."""
    return _key(getattr(args, "robot_key_file", None), "--robot-key-file",
                os.environ.get("VITA_E_ROBOT_KEY"))


def _progress(line: str) -> None:
    """What ``vita-e serve`` is doing before it listens (loading takes tens of seconds)."""
    print(f"vita-e serve: {line}", flush=True)


def cmd_serve(args: argparse.Namespace) -> int:
    import asyncio

    from vita_e.fsm.spec import load_spec
    from vita_e.robot.embodiment import PANDA
    from vita_e.runtime import RuntimeConfig
    from vita_e.scenario.cli import deadline_spec, stop_options
    from vita_e.scenario.runner import load_models
    from vita_e.server.plain_policy import PlainPolicy, PolicyShape
    from vita_e.server.server import ServerConfig, VitaServer, tls_context

    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s %(message)s")
    logging.getLogger("websockets").setLevel(logging.WARNING)
    api_key = _api_key(args)
    if not _loopback(args.host) and not api_key:
        if not args.insecure:
            raise InputError(f"--host {args.host}: a non-loopback address needs an API key "
                             "(--api-key-file FILE or VITA_E_API_KEY); --insecure to serve "
                             "without one")
        print(f"vita-e serve: warning: listening on {args.host} without an API key (--insecure)",
              file=sys.stderr)
    spec = deadline_spec(args, "real", load_spec(args.spec) if args.spec else load_spec())
    emb = PANDA
    config = ServerConfig(
        host=args.host, port=_port(args.port), api_key=api_key, robot_key=_robot_key(args),
        max_message_bytes=positive(args.max_message_bytes, "--max-message-bytes", 2**30),
        rate_limit_per_s=float(positive(args.rate_limit, "--rate-limit", 100000)),
        rate_burst=2 * int(args.rate_limit),
        observation_hz=float(positive(args.observation_hz, "--observation-hz", 1000)),
        watchdog_ticks=positive(args.watchdog_ticks, "--watchdog-ticks", 1000),
        out_dir=Path(args.out), audio=args.audio,
        tls_cert=Path(args.tls_cert) if args.tls_cert else None,
        tls_key=Path(args.tls_key) if args.tls_key else None)
    try:  # the files are checked before the models load, not half a minute later
        tls_context(config.tls_cert, config.tls_key)
    except ValueError as exc:
        raise InputError(str(exc)) from None
    t0 = time.perf_counter()
    _progress("loading the controller and the action expert (two instances, and one for the "
              "plain openpi policy)")
    models = load_models(args.controller, args.expert)
    policy_instance = load_models(args.controller, args.expert)[0]
    _progress(f"models loaded in {time.perf_counter() - t0:.1f} s"
              + ("; starting and warming up a process per model" if args.workers == "process"
                 else "; warming up"))
    dim = len(emb.joint_names) + 1
    policy = PlainPolicy(policy_instance, PolicyShape(config.image_shape, dim, dim,
                                                      policy_instance.expert.chunk_size))
    server = VitaServer(models, spec, emb, policy=policy, config=config,
                        runtime_config=RuntimeConfig(clock="real", workers=args.workers,
                                                     **stop_options(args)))

    async def main() -> None:
        loop = asyncio.get_running_loop()
        for sig in (signal.SIGINT, signal.SIGTERM):
            loop.add_signal_handler(sig, server.shutdown)
        ready = threading.Event()
        task = asyncio.create_task(server.serve(ready))
        while not ready.is_set() and not task.done():
            await asyncio.sleep(0.05)
        if ready.is_set():
            _progress(f"ready {time.perf_counter() - t0:.1f} s after start")
            http_scheme = "https" if server.scheme == "wss" else "http"
            print(f"vita-e serve: {server.scheme}://{config.host}:{server.port} (healthz: "
                  f"{http_scheme}://{config.host}:{server.port}/healthz); sessions in "
                  f"{config.out_dir}/", flush=True)
        await task

    try:
        asyncio.run(main())
    except OSError as exc:
        print(f"vita-e serve: error: cannot listen on {args.host}:{args.port}: {exc.strerror}",
              file=sys.stderr)
        return 1
    return 0


def _stopped_with(client: RobotClient, out_dir: Path, crash: dict[str, str]) -> Path:
    """The client ended before its run did: the robot is stopped, and the record, with what
    ended it, is written all the same."""
    client.close()
    client.record.crash = crash
    return client.record.write(out_dir / "client_record.json")


def cmd_client(args: argparse.Namespace) -> int:
    from vita_e.robot.scene import make_scene
    from vita_e.robot.sim import MujocoRobot
    from vita_e.server.client import ClientConfig, ClientError, RobotClient

    if args.robot != "mujoco":
        raise InputError(f"--robot {args.robot!r}: only 'mujoco' is built in")
    timeline = ()
    objects, seed = ["can", "toy", "basket"], args.seed
    if args.timeline:
        from vita_e.scenario.schema import load_scenario

        scn = load_scenario(args.timeline)
        timeline, objects, seed = scn.timeline, list(scn.scene.objects), scn.scene.seed + seed
        if args.seconds is None:  # a timeline whose trigger never holds still ends
            args.seconds = scn.max_seconds
    robot = MujocoRobot(make_scene(objects, seed))
    client = RobotClient(robot, ClientConfig(url=args.server, api_key=_api_key(args), echo=True,
                                             ca_file=args.ca_file))
    try:
        client.connect()
        print(f"vita-e client: connected to {args.server}; robot {robot.embodiment.name}, "
              f"scene {', '.join(objects)}", flush=True)
        quit_ = threading.Event()
        if not timeline:
            print("type what the user says; 'estop', 'reset', 'quit'", flush=True)
            threading.Thread(target=_stdin, args=(client, quit_), daemon=True).start()
        record = client.run(seconds=args.seconds, timeline=timeline,
                            stop_when=lambda c: quit_.is_set())
    except ClientError as exc:
        out = _stopped_with(client, Path(args.out), {"error": f"ClientError: {exc}"})
        print(f"vita-e client: error: {exc} (record: {out})", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        client.close()
        record = client.record
    except Exception as exc:  # a bug: the robot is stopped and the record kept all the same
        out = _stopped_with(client, Path(args.out), {"error": f"{type(exc).__name__}: {exc}",
                                                     "traceback": traceback.format_exc()})
        print(f"vita-e client: failed: {type(exc).__name__}: {exc}; robot stopped; record: {out}",
              file=sys.stderr)
        return 1
    finally:
        robot.close()
    failed: list[str] = []
    if args.timeline:  # the scenario's expectations, judged on what reached the robot
        verdicts = client.view.judge(scn)
        record.verdicts = [{"type": v.type, "after": v.after, "passed": v.passed, "why": v.why}
                           for v in verdicts]
        failed = [v.why for v in verdicts if not v.passed]
    out = record.write(Path(args.out) / "client_record.json")
    print(f"vita-e client: {record.ticks} ticks, {record.chunks} chunks, {len(record.halts)} "
          f"stops, {len(record.watchdog)} watchdog trips; record: {out}")
    if args.timeline:
        for why in failed:
            print(f"vita-e client: expectation not met: {why}")
        n = len(record.verdicts)
        print(f"vita-e client: timeline {Path(args.timeline).name}: {n - len(failed)} of {n} "
              f"expectations met" + ("" if not failed else " (exit 1)"))
    return 1 if failed else 0


def _stdin(client, quit_: threading.Event) -> None:  # noqa: ANN001 - RobotClient
    """Lines from stdin; ``quit`` ends the run (end of input does not: --seconds or ^C)."""
    for line in sys.stdin:
        text = line.strip()
        if text == "quit":
            quit_.set()
            return
        if text == "estop":
            client.press_estop()
        elif text == "reset":
            client.reset_estop()
        elif text:
            client.say(text)


def cmd_protocol_schema(args: argparse.Namespace) -> int:
    from vita_e.server.messages import json_schema

    print(json.dumps(json_schema(), indent=1, sort_keys=True))
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    from vita_e.scenario.cli import add_deadline_options, add_stop_options

    p = sub.add_parser("serve", help="host the dual-model runtime for a robot client "
                       "(websocket + msgpack; also an openpi policy endpoint)")
    p.add_argument("--host", default="127.0.0.1", help="bind address (default: loopback only)")
    p.add_argument("--port", type=int, default=8000, help="TCP port to listen on")
    p.add_argument("--api-key", default=None,
                   help="require 'Authorization: Api-Key KEY' (visible in ps: prefer "
                        "--api-key-file or VITA_E_API_KEY)")
    p.add_argument("--api-key-file", default=None, metavar="FILE",
                   help="read the API key from the first line of FILE")
    p.add_argument("--robot-key-file", default=None, metavar="FILE",
                   help="only a client presenting this key (first line of FILE, or "
                        "VITA_E_ROBOT_KEY) may attach as the robot; it is accepted as the API "
                        "key too")
    p.add_argument("--tls-cert", default=None, metavar="PEM",
                   help="serve wss:// with this certificate chain (with --tls-key)")
    p.add_argument("--tls-key", default=None, metavar="PEM", help="the certificate's private key")
    p.add_argument("--insecure", action="store_true",
                   help="allow a non-loopback --host without an API key (default: refused)")
    p.add_argument("--controller", default=None, help="controller checkpoint (default: shipped)")
    p.add_argument("--expert", default=None, help="expert checkpoint (default: shipped)")
    p.add_argument("--spec", default=None, help="interaction spec YAML (default: shipped)")
    p.add_argument("--max-message-bytes", type=int, default=4 * 2**20,
                   help="largest websocket message accepted, in bytes")
    p.add_argument("--rate-limit", type=int, default=200, help="frames/s per connection")
    p.add_argument("--observation-hz", type=int, default=20,
                   help="rate the robot client streams observations at")
    p.add_argument("--watchdog-ticks", type=int, default=5,
                   help="ticks without a robot observation before the robot is stopped")
    p.add_argument("--audio", action="store_true", help="render speech with espeak-ng")
    p.add_argument("--out", default="runs/serve", help="session traces and records")
    add_deadline_options(p)
    add_stop_options(p)
    p.add_argument("--workers", choices=("process", "thread"), default="process",
                   help="each model instance in a process of its own, started once and "
                        "shared by the sessions (default), or on a thread of this process "
                        "(docs/runtime.md)")
    p.set_defaults(func=cmd_serve)

    c = sub.add_parser("client", help="a 20 Hz robot client for a VITA-E server")
    c.add_argument("--robot", default="mujoco", help="the robot driver (mujoco: the simulated Franka arm)")
    c.add_argument("--server", default="ws://127.0.0.1:8000", help="websocket address of `vita-e serve`")
    c.add_argument("--api-key", default=None,
                   help="the server's API key (visible in ps: prefer --api-key-file or "
                        "VITA_E_API_KEY)")
    c.add_argument("--api-key-file", default=None, metavar="FILE",
                   help="read the API key from the first line of FILE")
    c.add_argument("--ca-file", default=None, metavar="PEM",
                   help="wss://: trust this CA or self-signed certificate (default: the system's)")
    c.add_argument("--timeline", default=None,
                   help="a scenario file (spec/scenarios/*.yaml): its scene and timeline "
                        "(default: the three-object scene, utterances from stdin)")
    c.add_argument("--seed", type=int, default=0, help="scene seed (added to a scenario's)")
    c.add_argument("--seconds", type=float, default=None, help="stop after this long")
    c.add_argument("--out", default="runs/client", help="folder for client_record.json")
    c.set_defaults(func=cmd_client)

    pr = sub.add_parser("protocol", help="the wire protocol")
    prs = pr.add_subparsers(dest="protocol_command", required=True)
    s = prs.add_parser("schema", help="print the JSON Schema of every message")
    s.set_defaults(func=cmd_protocol_schema)
