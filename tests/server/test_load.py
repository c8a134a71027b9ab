"""Load over loopback: the client's 20 Hz observation stream plus a burst of utterances
while acting. No utterance is lost: each gets an ack and a decision, in the client's
record and in the server's trace. Bounded: 20 utterances, at most 25 s."""

from __future__ import annotations

import json

from tests.server.conftest import make_server
from vita_e.server.client import ClientConfig, RobotClient
from vita_e.server.server import ServerThread

BURST = ["what do you see", "noise", "what are you doing", "noise"] * 5  # 20 utterances


def test_a_burst_of_utterances_during_a_20hz_stream_loses_none(tmp_path, robot):
    with ServerThread(make_server(tmp_path)) as st:
        c = RobotClient(robot, ClientConfig(url=st.url))
        c.connect()
        c.say("pick up the can")
        sent: list[int] = []

        def script(cl: RobotClient) -> bool:
            if not sent and cl.task is not None and cl.record.chunks >= 3:
                sent.append(cl.tick)
            if sent and len(sent) <= 4:  # 5 utterances a tick for 4 ticks
                for text in BURST[(len(sent) - 1) * 5: len(sent) * 5]:
                    cl.say(text)
                sent.append(cl.tick)
            done = len(cl.record.decisions) >= 1 + len(BURST)
            return (done and cl.tick > sent[-1] + 10) if sent else cl.tick > 200
        rec = c.run(stop_when=script, seconds=25.0)
        st.server.session.ended.wait(5.0)
    ids = {s["id"] for s in rec.sent if "id" in s}
    assert len(ids) == 1 + len(BURST)
    assert set(rec.decisions) == ids, f"no decision for {sorted(ids - set(rec.decisions))}"
    assert not rec.watchdog and not [e for e in rec.errors if e["code"] == "rate_limited"]
    server_rec = json.loads((tmp_path / "session-1" / "record.json").read_text())
    decided = {c["uid"] for c in server_rec["commands"] if c.get("kind") == "decided"}
    said = {i["uid"] for i in server_rec["inputs"] if i["kind"] == "utterance"}
    assert len(said) == 1 + len(BURST) and said <= decided
