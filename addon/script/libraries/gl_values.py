"""Values crossing between a script and the GL library: float32 rounding, GL's integer →
float component mappings, finiteness checks, and strings returned to the script."""
from __future__ import annotations

import math
import struct
from typing import Callable

from ..runtime.memory import round_to_float32

_pack3 = struct.Struct("3f")
_pack4 = struct.Struct("4f")


def round3(x, y, z) -> tuple:
    """Three values as float32, the way C converts double to float (overflow → ±inf)."""
    try:
        return _pack3.unpack(_pack3.pack(x, y, z))
    except OverflowError:
        return _round_overflowing((x, y, z))


def round4(x, y, z, w) -> tuple:
    try:
        return _pack4.unpack(_pack4.pack(x, y, z, w))
    except OverflowError:
        return _round_overflowing((x, y, z, w))


def _round_overflowing(values: tuple) -> tuple:
    return tuple(round_to_float32(value) for value in values)


# GL's integer → float component mappings, as Mesa computes them (float32 arithmetic).
_F255, _F65535 = round_to_float32(1.0 / 255.0), round_to_float32(1.0 / 65535.0)
_UBYTE_TO_FLOAT = [round_to_float32(i / 255.0) for i in range(256)]


def _byte_to_float(b: int) -> float:
    return round_to_float32(round_to_float32(2.0 * b + 1.0) * _F255)


def _short_to_float(s: int) -> float:
    return round_to_float32(round_to_float32(2.0 * s + 1.0) * _F65535)


def _ushort_to_float(s: int) -> float:
    return round_to_float32(s * _F65535)


def _int_to_float(i: int) -> float:
    return round_to_float32(round_to_float32(2.0 * round_to_float32(i) + 1.0) * (1.0 / 4294967294.0))


def _uint_to_float(u: int) -> float:
    return round_to_float32(u * (1.0 / 4294967295.0))


COMPONENT_TO_FLOAT: dict[str, Callable[[object], float]] = {
    "f": float, "d": round_to_float32, "b": _byte_to_float, "ub": lambda u: _UBYTE_TO_FLOAT[u & 0xFF],
    "s": _short_to_float, "us": _ushort_to_float, "i": _int_to_float, "ui": _uint_to_float,
}


def finite(values) -> bool:
    for value in values:
        if value != value or value in (math.inf, -math.inf):
            return False
    return True


def c_string(text: str):
    """A NUL-terminated string in script memory, as a library returns ``const GLubyte *``."""
    from ..runtime.memory import Ptr, string_block
    return Ptr(string_block(text.encode("ascii")), 0, 1)
