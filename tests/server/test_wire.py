"""Frames and messages: openpi's array encoding both ways, plain numeric dtypes only,
one error type for every bad frame, and the published schema in step with the models."""

from __future__ import annotations

import json
from pathlib import Path

import msgpack
import numpy as np
import pytest

from vita_e.server import messages as m
from vita_e.server.wire import ProtocolError, decode, encode

ROOT = Path(__file__).resolve().parents[2]


def _openpi_pack(obj) -> bytes:
    """openpi's msgpack_numpy.pack_array, verbatim (bytes keys)."""
    def pack_array(o):
        if isinstance(o, np.ndarray):
            return {b"__ndarray__": True, b"data": o.tobytes(), b"dtype": o.dtype.str,
                    b"shape": o.shape}
        return o
    return msgpack.packb(obj, default=pack_array)


def test_arrays_round_trip_and_read_openpi_encoding():
    a = np.arange(24, dtype=np.float32).reshape(2, 3, 4)
    img = np.random.default_rng(0).integers(0, 255, (4, 4, 3), dtype=np.uint8)
    for frame in (encode({"a": a, "img": img}), _openpi_pack({"a": a, "img": img})):
        out = decode(frame)
        np.testing.assert_array_equal(out["a"], a)
        np.testing.assert_array_equal(out["img"], img)
        assert out["a"].dtype == np.float32 and out["img"].dtype == np.uint8


def test_our_frames_decode_with_openpis_unpacker():
    def unpack_array(obj):  # openpi's msgpack_numpy.unpack_array, verbatim
        if b"__ndarray__" in obj:
            return np.ndarray(buffer=obj[b"data"], dtype=np.dtype(obj[b"dtype"]),
                              shape=obj[b"shape"])
        return obj
    a = np.ones((16, 8), np.float32)
    out = msgpack.unpackb(encode({"actions": a}), object_hook=unpack_array)
    np.testing.assert_array_equal(out["actions"], a)


@pytest.mark.parametrize("obj, code", [
    ({"__ndarray__": True, "data": b"", "dtype": "|O", "shape": [0]}, "bad_array"),
    ({"__ndarray__": True, "data": b"\0" * 8, "dtype": "<c8", "shape": [1]}, "bad_array"),
    ({"__ndarray__": True, "data": b"\0" * 7, "dtype": "<f8", "shape": [1]}, "bad_array"),
    ({"__ndarray__": True, "data": b"", "dtype": "<f4", "shape": [-1]}, "bad_array"),
    ({"__ndarray__": True, "data": "text", "dtype": "<f4", "shape": [1]}, "bad_array"),
    ({"__npgeneric__": True, "data": 1, "dtype": "<f4"}, "bad_array"),
])
def test_no_object_arrays_and_no_size_lies(obj, code):
    with pytest.raises(ProtocolError) as info:
        decode(msgpack.packb({"x": obj}))
    assert info.value.code == code


def test_object_arrays_do_not_go_out():
    with pytest.raises(TypeError):
        encode({"x": np.array([object()])})


def test_parse_names_the_field_that_is_wrong():
    with pytest.raises(ProtocolError) as info:
        m.parse_client({"kind": "report", "tick": -1, "timestamp": 0.0})
    assert info.value.code == "invalid" and "tick" in str(info.value)
    with pytest.raises(ProtocolError) as info:
        m.parse_client({"kind": "estop", "action": "press", "extra": 1})
    assert "extra" in str(info.value)


def test_an_openpi_request_is_recognised_without_a_kind():
    req = m.parse_client(decode(_openpi_pack({
        "observation/image": np.zeros((4, 4, 3), np.uint8),
        "observation/state": np.zeros(8, np.float32), "prompt": "pick up the can"})))
    assert isinstance(req, m.OpenpiRequest) and req.prompt == "pick up the can"
    assert req.state.shape == (8,)


def test_server_messages_round_trip():
    msgs = [m.ChunkMsg(model="I", epoch=3, index=7, obs_tick=40,
                       actions=np.zeros((16, 8), np.float32)),
            m.HaltMsg(category=1, reason="halt"), m.SpeechCutMsg(stream=2, spoken="okay i")]
    for msg in msgs:
        back = m.parse_server(decode(encode(m.to_wire(msg))))
        assert type(back) is type(msg)
        assert back.kind == msg.kind


def test_the_published_schema_is_generated_from_the_models():
    doc = json.loads((ROOT / "docs" / "protocol.schema.json").read_text())
    assert doc == json.loads(json.dumps(m.json_schema())), (
        "docs/protocol.schema.json is stale: vita-e protocol schema > docs/protocol.schema.json")
