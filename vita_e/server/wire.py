"""Frames on the wire: msgpack maps, numpy arrays encoded as openpi encodes them.

An array is the map ``{"__ndarray__": True, "data": <bytes>, "dtype": "<f4", "shape": [..]}``
(openpi's ``msgpack_numpy``; keys are msgpack bin on encode, bin or str accepted on
decode). Never pickle: only plain numeric dtypes decode, and a frame that does not
decode raises :class:`ProtocolError` -- one type, whatever was wrong with the bytes.
"""

from __future__ import annotations

from typing import Any

import msgpack
import numpy as np

# numeric kinds only: no object ("O"), void ("V") or complex ("c") arrays, as openpi
_DTYPES = frozenset(
    np.dtype(f"{order}{kind}{size}").str
    for order in "<>|"
    for kind, sizes in (("f", (2, 4, 8)), ("i", (1, 2, 4, 8)), ("u", (1, 2, 4, 8)), ("b", (1,)))
    for size in sizes
)
MAX_ARRAY_DIMS = 8
# What one frame may hold. Every message of the protocol is a small map: the largest lists are
# a report's items (64) and an array's shape (8); images and arrays travel as bin (one item,
# however large). Without these limits 4 MiB of msgpack can be four million empty lists - a
# second and more of decoding in the event loop, and hundreds of MB - so a frame past them is
# refused while it decodes.
MAX_LIST_LEN = 1024  # items in one list
MAX_MAP_LEN = 64  # keys in one map
MAX_STR_LEN = 1 << 20  # bytes of one string
MAX_CONTAINERS = 4096  # lists and maps in one frame, however they nest
MAX_ITEMS = 1 << 16  # list items and map keys in one frame, all lists and maps together


class ProtocolError(ValueError):
    """A frame that is not a valid message; ``code`` is the error reply's code."""

    def __init__(self, code: str, message: str) -> None:
        super().__init__(message if len(message) <= 400 else message[:400] + " ...")
        self.code = code


def _pack_default(obj: Any) -> Any:
    if isinstance(obj, np.ndarray):
        if obj.dtype.str not in _DTYPES:
            raise TypeError(f"array dtype {obj.dtype} cannot go on the wire")
        return {b"__ndarray__": True, b"data": np.ascontiguousarray(obj).tobytes(),
                b"dtype": obj.dtype.str, b"shape": list(obj.shape)}
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, tuple):
        return list(obj)
    raise TypeError(f"cannot encode {type(obj).__name__}")


def encode(obj: Any) -> bytes:
    """A msgpack frame (arrays as openpi encodes them)."""
    return msgpack.packb(obj, default=_pack_default, use_bin_type=True)


def _get(obj: dict, key: str) -> Any:
    return obj[key] if key in obj else obj.get(key.encode())


def _array_hook(obj: dict) -> Any:
    if "__ndarray__" not in obj and b"__ndarray__" not in obj:
        if "__npgeneric__" in obj or b"__npgeneric__" in obj:
            raise ProtocolError("bad_array", "numpy scalars are not accepted; send an array")
        return obj
    data, dtype, shape = _get(obj, "data"), _get(obj, "dtype"), _get(obj, "shape")
    if isinstance(dtype, bytes):
        dtype = dtype.decode("ascii", "replace")
    if not isinstance(data, bytes):
        raise ProtocolError("bad_array", "array 'data' must be bytes")
    if not isinstance(dtype, str) or dtype not in _DTYPES:
        raise ProtocolError("bad_array", f"array dtype {dtype!r} is not a plain numeric dtype")
    if (not isinstance(shape, list | tuple) or len(shape) > MAX_ARRAY_DIMS
            or not all(isinstance(n, int) and not isinstance(n, bool) and n >= 0 for n in shape)):
        raise ProtocolError("bad_array", f"array shape {shape!r} must be a list of sizes >= 0")
    dt = np.dtype(dtype)
    count = int(np.prod(shape, dtype=np.int64)) if shape else 1
    if count * dt.itemsize != len(data):
        raise ProtocolError("bad_array", f"array of shape {list(shape)} and dtype {dtype} needs "
                            f"{count * dt.itemsize} bytes, got {len(data)}")
    return np.frombuffer(data, dtype=dt).reshape(shape)


class _Budget:
    """Counts the frame's lists and maps as they are decoded; past the budget the decoding
    stops (code ``too_costly``: the server closes such a connection)."""

    __slots__ = ("containers", "items")

    def __init__(self) -> None:
        self.containers = MAX_CONTAINERS
        self.items = MAX_ITEMS

    def _spend(self, items: int) -> None:
        self.containers -= 1
        self.items -= items
        if self.containers < 0:
            raise ProtocolError("too_costly", f"a frame holds at most {MAX_CONTAINERS} lists and maps")
        if self.items < 0:  # four million small numbers in lists decode for tens of ms
            raise ProtocolError("too_costly", f"a frame holds at most {MAX_ITEMS} list items "
                                              "and map keys")

    def list_hook(self, items: list) -> list:
        self._spend(len(items))
        return items

    def object_hook(self, obj: dict) -> Any:
        self._spend(len(obj))
        return _array_hook(obj)


def decode(frame: bytes | str) -> Any:
    """The object in a frame; :class:`ProtocolError` if it is not msgpack we accept (code
    ``too_costly`` when it is past the limits above, ``malformed`` for anything else)."""
    if isinstance(frame, str):
        raise ProtocolError("text_frame", "frames are binary msgpack, not text")
    budget = _Budget()
    try:
        return msgpack.unpackb(frame, object_hook=budget.object_hook, list_hook=budget.list_hook,
                               raw=False, strict_map_key=False, max_array_len=MAX_LIST_LEN,
                               max_map_len=MAX_MAP_LEN, max_str_len=MAX_STR_LEN,
                               max_bin_len=len(frame), max_ext_len=0)
    except ProtocolError:
        raise
    except ValueError as exc:
        if "exceeds max_" in str(exc):  # msgpack's own limits
            raise ProtocolError("too_costly", f"frame past the limits: {exc}") from None
        raise ProtocolError("malformed", f"not a msgpack frame: {type(exc).__name__}: {exc}"
                            ) from None
    except (TypeError, msgpack.UnpackException, RecursionError) as exc:
        raise ProtocolError("malformed", f"not a msgpack frame: {type(exc).__name__}: {exc}"
                            ) from None


__all__ = ["encode", "decode", "ProtocolError"]
