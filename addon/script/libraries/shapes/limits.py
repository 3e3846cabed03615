"""Checks on a shape call's arguments, and how much one call may draw: a script asking
for a 10,000 × 10,000 sphere gets a clear error instead of exhausting memory."""
from __future__ import annotations

import numbers

from ...runtime.interface import ScriptError

MAX_SHAPE_VERTICES = 4_000_000


def check_size(function: str, vertices: int) -> None:
    """Raises ScriptError (the interpreter adds the call's position) when a call would
    send more than MAX_SHAPE_VERTICES vertices."""
    if vertices > MAX_SHAPE_VERTICES:
        raise ScriptError(f"{function} would draw {vertices:,} vertices, more than the "
                          f"importer's limit of {MAX_SHAPE_VERTICES:,} for one shape")


def subdivisions(function: str, **counts) -> dict[str, int]:
    """The integer arguments as C ints; a non-integral count is the interpreter's bug or a
    script error, never silently truncated here."""
    result = {}
    for name, value in counts.items():
        if isinstance(value, bool) or not isinstance(value, numbers.Integral):
            if isinstance(value, float) and value.is_integer():
                value = int(value)
            else:
                raise ScriptError(f"{function}: {name} must be an integer, not {value!r}")
        result[name] = int(value)
    return result


def sponge_offset(function: str, offset) -> tuple[float, float, float]:
    """glut*SierpinskiSponge's ``double offset[3]``, from a sequence or a script Pointer."""
    if offset is None:
        raise ScriptError(f"{function}: the offset pointer is NULL")
    values = offset.load(3) if hasattr(offset, "load") else list(offset)
    if len(values) != 3:
        raise ScriptError(f"{function}: the offset needs 3 values, not {len(values)}")
    return tuple(float(v) for v in values)
