"""Fuzz the server's decoder: any bytes, any msgpack structure. It returns a message or
raises ProtocolError -- nothing else, and never hangs (each example is timed)."""

from __future__ import annotations

import contextlib
import time

import msgpack
from hypothesis import given, settings
from hypothesis import strategies as st

from vita_e.server.messages import CLIENT_KINDS, parse_client
from vita_e.server.wire import ProtocolError, decode

scalars = st.one_of(st.none(), st.booleans(), st.integers(-2**63, 2**64 - 1),
                    st.floats(allow_nan=True), st.text(max_size=20), st.binary(max_size=40))
keys = st.one_of(st.sampled_from(["kind", "text", "tick", "timestamp", "state", "velocity",
                                  "images", "role", "items", "__ndarray__", "data", "dtype",
                                  "shape", "observation/state", "observation/image", "prompt",
                                  "action", "audio"]), st.text(max_size=8))
values = st.recursive(
    st.one_of(scalars, st.sampled_from(CLIENT_KINDS), st.sampled_from(["<f4", "|u1", "|O", "<c8"])),
    lambda inner: st.one_of(st.lists(inner, max_size=4),
                            st.dictionaries(keys, inner, max_size=6)),
    max_leaves=30)


def _check(frame: bytes) -> None:
    t0 = time.perf_counter()
    with contextlib.suppress(ProtocolError):
        parse_client(decode(frame))
    assert time.perf_counter() - t0 < 1.0


@settings(max_examples=400)
@given(st.binary(max_size=512))
def test_random_bytes(frame: bytes) -> None:
    _check(frame)


@settings(max_examples=400)
@given(st.dictionaries(keys, values, max_size=8))
def test_random_structures(obj: dict) -> None:
    _check(msgpack.packb(obj, use_bin_type=True))


@settings(max_examples=200)
@given(st.sampled_from(CLIENT_KINDS), st.dictionaries(keys, values, max_size=8))
def test_every_kind_with_random_fields(kind: str, obj: dict) -> None:
    _check(msgpack.packb({**obj, "kind": kind}, use_bin_type=True))


arrays = st.fixed_dictionaries({
    "__ndarray__": st.just(True), "data": st.binary(max_size=64),
    "dtype": st.sampled_from(["<f4", "<f8", "|u1", "<i8", "|O", "|V8", "<c8", "f4", "xx"]),
    "shape": st.lists(st.integers(-5, 2**63 - 1) | st.integers(0, 8), max_size=9)})


@settings(max_examples=300)
@given(arrays)
def test_array_maps_that_lie_about_their_size(arr: dict) -> None:
    _check(msgpack.packb({"kind": "observation", "tick": 1, "timestamp": 0.0, "state": arr,
                          "velocity": arr}, use_bin_type=True))
