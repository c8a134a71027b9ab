"""The robot client against the server over loopback: chunks run from the client's buffer
at 20 Hz, a halt lands at the next tick, the watchdog stops the robot on its own when
the server goes silent or the connection drops, and nothing from the dead turn runs."""

from __future__ import annotations

import json
import threading

import pytest

from tests.server.conftest import SMALL, Proxy, make_server
from vita_e.robot.protocol import RobotMode
from vita_e.robot.scene import make_scene
from vita_e.robot.sim import MujocoRobot
from vita_e.server.client import ClientConfig, ClientError, RobotClient
from vita_e.server.server import ServerThread

# A test about another path than the watchdog's: a server that a loaded machine keeps silent for
# a quarter of a second (the default 5 ticks) would have the robot stop on its own first, and
# then no task starts (a task in flight is refused, rightly). Two seconds of silence are allowed.
LOADED_WATCHDOG = 40


def _acting(c: RobotClient) -> bool:
    return c.task is not None and c.driver.buffer is not None


def test_a_task_runs_from_the_clients_buffer_and_stop_lands_at_the_next_tick(server, robot):
    c = RobotClient(robot, ClientConfig(url=server.url, watchdog_ticks=LOADED_WATCHDOG))
    c.connect()
    c.say("pick up the can")
    marks: dict[str, int] = {}

    def script(cl: RobotClient) -> bool:
        if "stop" not in marks and _acting(cl) and cl.record.chunks >= 8:
            marks["stop"] = cl.tick
            cl.say("stop")
        return cl.tick > marks.get("stop", 10**9) + 30 or cl.tick > 400

    rec = c.run(stop_when=script)
    assert "stop" in marks, "the task never started"
    assert rec.decisions == {"1": "acted", "2": "halted"}
    moved_before = [t for t in rec.moved_ticks if t < marks["stop"]]
    assert len(moved_before) >= 10  # the arm moved from the server's chunks
    halt = next(h for h in rec.halts if h["cause"].startswith("server"))
    # the standby's [HALT] decision + one round trip, then the next tick
    assert halt["tick"] - marks["stop"] <= 4, halt
    assert not [t for t in rec.moved_ticks if t > halt["tick"]]  # nothing after the halt
    assert any(s.get("cut") for s in rec.speech)  # the confirmation was cut by the stop
    assert not rec.watchdog and not rec.errors


def test_estop_stops_the_robot_on_the_client_in_the_same_tick(server, robot):
    c = RobotClient(robot, ClientConfig(url=server.url, watchdog_ticks=LOADED_WATCHDOG))
    c.connect()
    c.say("pick up the can")
    marks: dict[str, int] = {}

    def script(cl: RobotClient) -> bool:
        if "estop" not in marks and _acting(cl) and cl.record.chunks >= 3:
            marks["estop"] = cl.tick
            cl.press_estop()
        return cl.tick > marks.get("estop", 10**9) + 20 or cl.tick > 400

    rec = c.run(stop_when=script)
    first = rec.halts[0]
    assert first["category"] == 0 and first["cause"] == "e-stop input"
    assert first["tick"] == marks["estop"]  # no network in the e-stop path
    assert not [t for t in rec.moved_ticks if t >= first["tick"]]


def test_the_watchdog_stops_a_robot_whose_server_goes_silent(server, robot):
    proxy = Proxy(server.server.port)
    try:
        c = RobotClient(robot, ClientConfig(url=proxy.url))
        c.connect()
        c.say("pick up the can")
        marks: dict[str, int] = {}

        def script(cl: RobotClient) -> bool:
            if "freeze" not in marks and _acting(cl) and cl.record.chunks >= 4:
                marks["freeze"] = cl.tick
                proxy.freeze()
            return cl.tick > marks.get("freeze", 10**9) + 25 or cl.tick > 400

        rec = c.run(stop_when=script)
    finally:
        proxy.close()
    assert rec.watchdog, "the watchdog never tripped"
    trip = rec.watchdog[0]
    assert trip["category"] == 2 and "silent" in trip["cause"]
    # 5 ticks of silence (250 ms) + the tick that notices it
    assert trip["tick"] - marks["freeze"] <= c.watchdog_ticks + 2, (trip, marks)
    assert not [t for t in rec.moved_ticks if t > trip["tick"]]


def test_a_dropped_connection_stops_the_robot_and_nothing_from_the_dead_turn_runs(tmp_path, robot):
    with ServerThread(make_server(tmp_path)) as st:
        proxy = Proxy(st.server.port)
        try:
            c = RobotClient(robot, ClientConfig(url=proxy.url, reconnect_every_s=0.2))
            c.connect()
            c.say("pick up the can")
            marks: dict[str, int] = {}

            def script(cl: RobotClient) -> bool:
                if "cut" not in marks and _acting(cl) and cl.record.chunks >= 4:
                    marks["cut"] = cl.tick  # mid-chunk: the buffer is not empty
                    proxy.cut()
                if "cut" in marks and "again" not in marks and len(cl.record.connects) >= 2 \
                        and cl.tick > marks["cut"] + 20:
                    marks["again"] = cl.tick
                    cl.say("pick up the can")  # a new instruction after the reconnect
                return cl.tick > marks.get("again", 10**9) + 40 or cl.tick > 600

            rec = c.run(stop_when=script)
        finally:
            proxy.close()
    assert "cut" in marks and "again" in marks, marks
    trip = rec.watchdog[0]
    assert trip["category"] == 1 and "connection lost" in trip["cause"]
    assert trip["tick"] - marks["cut"] <= c.watchdog_ticks + 1
    dead = [t for t in rec.moved_ticks if trip["tick"] < t < marks["again"]]
    assert not dead, f"moved at ticks {dead} between the drop and the new instruction"
    # the new instruction started a new task (a new session on the server) that ran
    assert rec.tasks[-1]["t"] > marks["again"] * c.period - 1e-6
    assert [t for t in rec.moved_ticks if t > marks["again"]]
    # the server recorded why the first session ended
    first = json.loads((tmp_path / "session-1" / "record.json").read_text())
    assert any("connection lost" in f["reason"] for f in first["faults"])


def test_after_an_estop_no_task_chunk_or_retraction_moves_the_robot_until_reset(robot):
    """The client alone (no server: messages applied by hand, as they would arrive)."""
    import numpy as np

    from vita_e.server import messages as m

    c = RobotClient(robot, ClientConfig(url="ws://127.0.0.1:9"))
    c._apply(m.TaskMsg(model="I", epoch=1, instruction="pick up the can"))
    c.press_estop()
    c._apply_inputs()
    assert c.estopped and robot.mode.value == "stopped"
    late = [m.TaskMsg(model="I", epoch=1, instruction="pick up the can"),  # in flight
            m.ChunkMsg(model="I", epoch=1, index=1, obs_tick=0,
                       actions=np.zeros((16, 8), np.float32)),
            m.RetractMsg(retraction=1)]
    for msg in late:
        c._apply(msg)
    assert c.task is None and c.driver.buffer is None
    assert [r["why"] for r in c.record.refused_chunks] == [
        "task refused: e-stop latched", "e-stop latched", "retraction refused: robot stopped"]
    c.reset_estop()
    c._apply_inputs()
    c._apply(m.TaskMsg(model="II", epoch=2, instruction="pick up the can"))  # a new task
    assert c.task == ("II", 2) and not c.estopped


def test_after_a_stop_of_its_own_only_a_retraction_sent_after_the_server_heard_of_it_moves(robot):
    """The client alone: its watchdog stopped the robot. A retraction the server sent before it
    heard of that stop is refused and reported as a fault (the server's core waits for it); one
    sent after moves the arm back (the start of a new task) and re-arms the watchdog."""
    from vita_e.server import messages as m

    c = RobotClient(robot, ClientConfig(url="ws://127.0.0.1:9"))
    c._apply(m.TaskMsg(model="I", epoch=1, instruction="pick up the can"))
    c._stop_on_its_own(1, "watchdog: server silent")
    assert c.tripped and c.own_stops == 1
    c._report_items.clear()
    c._apply(m.RetractMsg(retraction=4))  # in flight: stops_heard 0
    assert c.tripped and robot.mode.value != "retracting"
    assert [(i.type, i.detail) for i in c._report_items] == [("fault", "retraction refused: robot stopped")]
    for _ in range(40):  # the category-1 stop comes to rest
        robot.step(None)
    c._apply(m.TaskMsg(model="I", epoch=2, instruction="pick up the toy"))  # in flight too
    assert c.tripped and c.task is None
    c._apply(m.RetractMsg(retraction=5, stops_heard=1))
    assert not c.tripped
    from vita_e.fsm import events as ev

    assert any(ev.RetractionDone(5) in c.driver.step().events for _ in range(100))


class _CameraFailsAfter(MujocoRobot):
    """The real robot whose camera dies after ``n`` images (fault injection)."""

    def __init__(self, n: int) -> None:
        super().__init__(make_scene(["can", "toy", "basket"], seed=1), config=SMALL)
        self.n = n
        self.rendered_on: set[str] = set()

    def render_snapshot(self, snapshot):
        self.rendered_on.add(threading.current_thread().name)
        if self.n <= 0:
            raise OSError("camera unplugged")
        self.n -= 1
        return super().render_snapshot(snapshot)


def test_images_are_rendered_off_the_loop_and_a_dead_camera_stops_the_robot(server):
    robot = _CameraFailsAfter(40)
    c = RobotClient(robot, ClientConfig(url=server.url))
    c.connect()
    c.say("pick up the can")
    with pytest.raises(ClientError, match="camera: OSError: camera unplugged"):
        c.run(stop_when=lambda cl: cl.tick > 600)
    assert robot.rendered_on == {"camera"}
    assert [e["code"] for e in c.record.errors] == ["camera"]  # the record says why
    assert c.record.moved_ticks  # it was acting on the images it got
    last = c.record.halts[-1]
    assert last["cause"] == "client exiting" and last["tick"] <= c.record.ticks
    assert robot.mode is not RobotMode.READY  # stopping or stopped, not left running
    robot.close()


def test_process_workers_are_started_once_shared_by_sessions_and_replaced_if_one_died(
        tmp_path, robot):
    from tests.runtime.conftest import WIDE_DEADLINES, WIDE_PACE_TICKS
    from tests.server.conftest import scripted_models
    from vita_e.robot.embodiment import PANDA
    from vita_e.runtime import RuntimeConfig
    from vita_e.server.server import ServerConfig, VitaServer

    # wide deadlines: a decision a loaded machine made in more than 4 ticks was a "failed"
    # turn, and this test failed once under load (it is about the children, not the deadline)
    server = VitaServer(scripted_models(), WIDE_DEADLINES, PANDA,
                        config=ServerConfig(port=0, out_dir=tmp_path, image_shape=(32, 32, 3)),
                        runtime_config=RuntimeConfig(clock="real", workers="process",
                                                     chunk_pace_ticks=WIDE_PACE_TICKS))
    first = server.live_processes()
    assert first is not None and all(p.alive for p in first.values())  # warm before serving
    pids = {k: p.process.pid for k, p in first.items()}

    def session() -> dict[str, str]:
        c = RobotClient(robot, ClientConfig(url=st.url))
        c.connect()
        c.say("what do you see")
        rec = c.run(stop_when=lambda cl: bool(cl.record.decisions) or cl.tick > 200)
        c.close()
        return rec.decisions

    with ServerThread(server) as st:
        assert session() == {"1": "answered"}
        assert {k: p.process.pid for k, p in server.live_processes().items()} == pids
        first["II"].kill()  # a child that died between two sessions
        assert session() == {"1": "answered"}
        now = server.live_processes()
        assert all(p.alive for p in now.values())
        assert not set(pids.values()) & {p.process.pid for p in now.values()}
    assert all(not p.alive for p in now.values())  # stopped with the server
    records = sorted(tmp_path.glob("session-*/record.json"))
    assert len(records) == 2
    faults = [f for r in records for f in json.loads(r.read_text())["faults"]]
    assert all(f["model"] is None for f in faults), faults  # only the connections' ends


def test_the_run_and_its_timeline_count_from_the_sessions_first_state(server, robot):
    """A server may take a while to warm its models up (longer on a loaded machine): the
    run's seconds and the timeline's times start at the session's first state, not at the
    connection, so a scenario's stop is said when the scenario says, however slow the start."""
    from vita_e.scenario.schema import Step

    c = RobotClient(robot, ClientConfig(url=server.url))
    c.connect()
    said_at: list[int] = []
    original = c.say

    def say(text: str, label: str | None = None) -> int:
        said_at.append(c.tick)
        return original(text, label)

    c.say = say  # type: ignore[method-assign]
    c.run(seconds=1.0, timeline=(Step(at=0.5, say="what do you see?"),), settle_s=60.0)
    assert c.ready_tick is not None and c.ready_tick > 0  # the first state came after connecting
    assert c.tick - c.ready_tick >= 20  # a whole second of the ready session, at 20 Hz
    assert said_at == [c.ready_tick + 10]  # 0.5 s after the session was ready
