"""A shape's GL calls, built once per parameter set and replayed onto any GL.

Shapes are expensive to build (float32 arithmetic replicated step by step) and
cheap to replay, so each builder returns a ``Drawing``: the exact sequence of
glBegin / glNormal3f / glVertex3f / glEnd calls the C library makes, with the
values already rounded as the library rounds them.  Replaying it costs one
Python call per GL call.
"""
from __future__ import annotations

import functools
import math
from collections import OrderedDict

import numpy as np

from ...runtime.memory import round_to_float32 as fl  # a C ``float`` conversion, as a Python float

BEGIN, END, NORMAL, VERTEX = range(4)

float32 = np.float32  # numpy's float32 scalar: the shapes' arithmetic stays in float32, as freeglut's C does


class Drawing:
    """Recorded GL calls: ``ops`` is a tuple of (call, arguments).

    ``from_arrays`` marks a drawing that the C library makes with vertex arrays
    (glDrawArrays/glDrawElements): those leave GL's current normal as it was (Mesa
    does not copy array values into the current state), so replaying one restores
    the current normal afterwards, where ``gl`` exposes it as ``current_normal``."""

    __slots__ = ("ops", "from_arrays")

    def __init__(self, ops, from_arrays: bool = False):
        self.ops = tuple(ops)
        self.from_arrays = from_arrays

    def replay(self, gl) -> None:
        saved_normal = getattr(gl, "current_normal", None) if self.from_arrays else None
        calls = (gl.glBegin, gl.glEnd, gl.glNormal3f, gl.glVertex3f)
        for call, arguments in self.ops:
            calls[call](*arguments)
        if saved_normal is not None:
            gl.glNormal3f(*saved_normal)

    def primitives(self) -> list[tuple[int, int]]:
        """(mode, vertex count) of each glBegin/glEnd, for tests and diagnostics."""
        result, mode, count = [], None, 0
        for call, arguments in self.ops:
            if call == BEGIN:
                mode, count = arguments[0], 0
            elif call == VERTEX:
                count += 1
            elif call == END:
                result.append((mode, count))
        return result


class DrawingBuilder:
    """Collects GL calls; values are stored as float32-rounded Python floats."""

    def __init__(self):
        self.ops: list = []

    def begin(self, mode: int) -> None:
        self.ops.append((BEGIN, (mode,)))

    def end(self) -> None:
        self.ops.append((END, ()))

    def normal(self, x, y, z) -> None:
        self.ops.append((NORMAL, (fl(x), fl(y), fl(z))))

    def vertex(self, x, y, z) -> None:
        self.ops.append((VERTEX, (fl(x), fl(y), fl(z))))

    def indexed(self, positions: np.ndarray, normals: np.ndarray | None, parts) -> None:
        """``parts`` as (mode, indices): one glBegin/glEnd each of the indexed vertices, as
        glDrawElements draws them (with a normal array: every vertex gets its own normal)."""
        position_rows = [tuple(row) for row in positions.astype(np.float64).tolist()]
        normal_rows = None if normals is None else [tuple(row) for row in normals.astype(np.float64).tolist()]
        ops = self.ops
        for mode, indices in parts:
            ops.append((BEGIN, (mode,)))
            for index in indices:
                if normal_rows is not None:
                    ops.append((NORMAL, normal_rows[index]))
                ops.append((VERTEX, position_rows[index]))
            ops.append((END, ()))

    def drawing(self, from_arrays: bool = False) -> Drawing:
        return Drawing(self.ops, from_arrays)


def c_sin(angle: float) -> float:
    """C's sin: NaN for an infinite angle (where Python's raises ValueError)."""
    return math.sin(angle) if math.isfinite(angle) else math.nan


def c_cos(angle: float) -> float:
    """C's cos: NaN for an infinite angle."""
    return math.cos(angle) if math.isfinite(angle) else math.nan


# Built drawings kept for reuse, least recently used dropped first, bounded by the
# calls they hold so that a script sweeping through many large shapes cannot fill memory.
CACHE_CALL_BUDGET = 2_000_000


def cached_drawing(build):
    """Memoises a ``(*parameters) -> Drawing`` builder within CACHE_CALL_BUDGET calls."""
    cache: OrderedDict = OrderedDict()
    held = [0]

    @functools.wraps(build)
    def cached(*parameters):
        drawing = cache.get(parameters)
        if drawing is not None:
            cache.move_to_end(parameters)
            return drawing
        # float32 overflow (to inf) and 0/0 (to NaN) are what the C libraries compute for
        # huge and degenerate sizes: results, not faults, so numpy is not to warn of them
        with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
            drawing = build(*parameters)
        size = len(drawing.ops)
        if size <= CACHE_CALL_BUDGET:
            cache[parameters] = drawing
            held[0] += size
            while held[0] > CACHE_CALL_BUDGET:
                _, dropped = cache.popitem(last=False)
                held[0] -= len(dropped.ops)
        return drawing

    cached.cache_clear = lambda: (cache.clear(), held.__setitem__(0, 0))
    return cached
