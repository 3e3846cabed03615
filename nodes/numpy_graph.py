"""The node-graph emitter's numpy backend: each Blender node as float32 arrays over N corners.

``NumpyGraph`` has ``graph.Graph``'s interface (the operations and their folding are
``graph_base.GraphBase``'s), so ``EquationEmitter`` evaluates the very equation a
key's node group contains, without Blender. Every primitive follows what Blender's
geometry nodes compute (its multi-functions, ``NOD_math_functions.hh``), in float32:

* Math: DIVIDE is safe (x / 0 = 0); POWER is ``safe_powf`` (a negative base with a
  non-integer exponent gives 0, else ``powf``, the C library's, as Blender
  calls it); MINIMUM/MAXIMUM are ``std::min``/``max`` (``b < a ? b : a``, ``a < b ? b : a``:
  a NaN first operand is kept, a NaN second one dropped, -0 kept against 0);
  GREATER_THAN gives 1 or 0; COMPARE is ``a == b or |a - b| <= max(epsilon, FLT_EPSILON)``;
  use_clamp is ``CLAMP`` (NaN stays NaN).
* Vector Math: component-wise ADD/SUBTRACT/MULTIPLY, SCALE, and MINIMUM/MAXIMUM as the
  scalar ones per component (so clamping a NaN to [0, 1] leaves it NaN); DOT_PRODUCT is
  ``x·x' + y·y' + z·z'`` summed in that order, LENGTH its square root; NORMALIZE divides
  by the length where the squared length is over 1e-35 and is 0 otherwise (NaN too).
* Mix (factor not clamped): ``a·(1 - t) + b·t`` (``math::interpolate``), not a + t·(b - a).

(``tests/test_graph_backend.py`` checks each against Blender.) Shader nodes as Cycles
or EEVEE run them may differ in such corners (Cycles' normalize, say): this models
the per-vertex geometry-nodes group. No bpy here.
"""
from __future__ import annotations

import ctypes
import ctypes.util
import functools
from typing import Callable, Mapping

import numpy as np

from ..addon.lighting.key import LightingKey
from .equation_emitter import EquationEmitter, GeometrySources
from .graph_base import FLT_EPSILON, GraphBase, is_const

F32 = np.float32
_NORMALIZE_THRESHOLD = F32(1.0e-35)
_INT_MIN, _INT_MAX_PLUS_ONE = -2.0 ** 31, 2.0 ** 31


def _scalar(value) -> np.ndarray:
    """A scalar value as an array of at least one dimension: (1,) or (N,)."""
    array = np.asarray(value, dtype=F32)
    return array.reshape(1) if array.ndim == 0 else array


def _vector(value) -> np.ndarray:
    """A vector value as (1, 3) or (N, 3)."""
    array = np.asarray(value, dtype=F32)
    return array.reshape(1, 3) if array.ndim == 1 else array


def _column(scalar: np.ndarray) -> np.ndarray:
    return scalar[:, None]


def safe_powf(base: np.ndarray, exponent: np.ndarray) -> np.ndarray:
    """Blender's ``safe_powf``: 0 where ``base < 0`` and ``exponent != (int)exponent``, else powf."""
    base, exponent = np.broadcast_arrays(base, exponent)
    # (int)exponent is exponent truncated where it fits an int (and INT_MIN otherwise, as x86 converts).
    fits = (exponent >= _INT_MIN) & (exponent < _INT_MAX_PLUS_ONE)
    integral = fits & (exponent == np.trunc(exponent))
    return np.where((base < 0) & ~integral, F32(0), _libm_powf(base, exponent)).astype(F32, copy=False)


@functools.cache
def _powf():
    """The C library's powf, which Blender calls. numpy's float32 power is not it: on CPUs with
    AVX-512 numpy uses its own kernel, which differs by an ulp on some values."""
    libm = ctypes.CDLL(ctypes.util.find_library("m"))
    libm.powf.restype, libm.powf.argtypes = ctypes.c_float, (ctypes.c_float, ctypes.c_float)
    return np.frompyfunc(libm.powf, 2, 1)


def _libm_powf(base: np.ndarray, exponent: np.ndarray) -> np.ndarray:
    """powf elementwise, called once per distinct (base, exponent) pair."""
    pairs = np.stack([base.astype(F32).ravel(), exponent.astype(F32).ravel()], axis=1)
    distinct, inverse = np.unique(pairs.view(np.uint64), return_inverse=True)
    distinct = distinct.view(F32).reshape(-1, 2)
    values = _powf()(distinct[:, 0], distinct[:, 1]).astype(F32)
    return values[inverse.ravel()].reshape(base.shape)


def _dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return a[:, 0] * b[:, 0] + a[:, 1] * b[:, 1] + a[:, 2] * b[:, 2]


_MATH = {
    "ADD": lambda a, b: a + b,
    "SUBTRACT": lambda a, b: a - b,
    "MULTIPLY": lambda a, b: a * b,
    "DIVIDE": lambda a, b: np.where(b != 0, a / np.where(b != 0, b, F32(1)), F32(0)),
    "POWER": safe_powf,
    "MINIMUM": lambda a, b: np.where(b < a, b, a),
    "MAXIMUM": lambda a, b: np.where(a < b, b, a),
    "GREATER_THAN": lambda a, b: (a > b).astype(F32),
    "COMPARE": lambda a, b, c: ((a == b) | (np.abs(a - b) <= np.fmax(c, F32(FLT_EPSILON)))).astype(F32),
}


def _normalize(a: np.ndarray) -> np.ndarray:
    squared = _dot(a, a)
    keep = squared > _NORMALIZE_THRESHOLD
    length = np.sqrt(np.where(keep, squared, F32(1)))
    return np.where(_column(keep), a / _column(length), F32(0))


_VECTOR_MATH = {
    "ADD": lambda a, b: a + b,
    "SUBTRACT": lambda a, b: a - b,
    "MULTIPLY": lambda a, b: a * b,
    "MINIMUM": lambda a, b: np.where(b < a, b, a),
    "MAXIMUM": lambda a, b: np.where(a < b, b, a),
    "NORMALIZE": _normalize,
}
_VECTOR_TO_SCALAR = {
    "DOT_PRODUCT": _dot,
    "LENGTH": lambda a: np.sqrt(_dot(a, a)),
}


class NumpyGraph(GraphBase):
    """Evaluates the emitter's operations at once on float32 arrays: scalars (N,) and vectors
    (N, 3), or (1,) and (1, 3) where uniform. ``inputs(name)`` gives a group input's value
    (a float, a 3-sequence, or an array per corner); None where no driver feeds it, which
    leaves the socket's default (the table's, or 0)."""

    def __init__(self, inputs: Callable[[str], object] | Mapping[str, object]):
        self._lookup = inputs.get if isinstance(inputs, Mapping) else inputs
        self._inputs: dict[str, np.ndarray] = {}

    # -- values ---------------------------------------------------------------------------
    @staticmethod
    def _as_vector(value) -> np.ndarray:
        if is_const(value) and not isinstance(value, tuple):
            value = (float(value),) * 3
        return _vector(value)

    def input(self, name: str, kind: str = "VECTOR", default=None) -> np.ndarray:
        if name not in self._inputs:
            value = self._lookup(name)
            if value is None:
                value = default if default is not None else (0.0, 0.0, 0.0) if kind == "VECTOR" else 0.0
            self._inputs[name] = _vector(value) if kind == "VECTOR" else _scalar(value)
        return self._inputs[name]

    # -- the primitives ---------------------------------------------------------------------
    # (Infinities and NaN are results here, as in Blender: evaluate_vertex silences numpy's
    # warnings about them; a direct caller may want np.errstate(all="ignore") too.)
    def math(self, operation: str, *operands, clamp: bool = False) -> np.ndarray:
        result = _MATH[operation](*(_scalar(operand) for operand in operands)).astype(F32, copy=False)
        if clamp:  # CLAMP(value, 0, 1): NaN is neither below nor above, and stays
            result = np.where(result < 0, F32(0), np.where(result > 1, F32(1), result))
        return result

    def vmath(self, operation: str, *operands, output: str = "Vector") -> np.ndarray:
        if operation == "SCALE":
            vector, scalar = operands
            return (self._as_vector(vector) * _column(_scalar(scalar))).astype(F32, copy=False)
        vectors = [self._as_vector(operand) for operand in operands]
        if operation in _VECTOR_TO_SCALAR:
            assert output == "Value", operation
            return _VECTOR_TO_SCALAR[operation](*vectors).astype(F32, copy=False)
        assert output == "Vector", operation
        return _VECTOR_MATH[operation](*vectors).astype(F32, copy=False)

    def mix_node(self, data_type: str, factor, a, b) -> np.ndarray:
        t = _scalar(factor)
        if data_type == "FLOAT":
            return (_scalar(a) * (F32(1) - t) + _scalar(b) * t).astype(F32, copy=False)
        t = _column(t)
        return (self._as_vector(a) * (F32(1) - t) + self._as_vector(b) * t).astype(F32, copy=False)

    # -- results --------------------------------------------------------------------------
    def corners(self, value, count: int, vector: bool) -> np.ndarray:
        """``value`` (an output, perhaps uniform or a folded constant) as (count, 3) or (count,)."""
        if vector:
            return np.broadcast_to(self._as_vector(value), (count, 3)).copy()
        return np.broadcast_to(_scalar(value), (count,)).copy()


def evaluate_vertex(key: LightingKey, inputs, positions, normals, colors, material=None,
                    primary: bool = False) -> dict[str, np.ndarray]:
    """The per-vertex group's outputs (``vertex_group``: "Color", "Alpha", and with two-sided
    lighting "Back Color", "Back Alpha") at N corners: ``positions`` and ``normals`` (N, 3)
    (gl_position and gl_normal), ``colors`` (N, 4) (gl_color), ``inputs`` the group inputs'
    values (see :class:`NumpyGraph`), ``material(side, value)`` the per-corner material
    (gl_front_* / gl_back_*), if any. ``primary``: also "Primary" ("Back Primary"), the colour
    without the separate specular one. Colours are (N, 3), alphas (N,), float32."""
    graph = NumpyGraph(inputs)
    colors = np.asarray(colors, dtype=F32)
    count = colors.shape[0]
    per_corner = None
    if material is not None:
        def per_corner(side: str, value: str):
            values = material(side, value)
            return _scalar(values) if value in ("alpha", "shininess") else _vector(values)
    sources = GeometrySources(position=lambda: _vector(positions), normal=lambda: _vector(normals),
                              color=lambda: colors[:, :3], color_alpha=lambda: colors[:, 3],
                              material=per_corner)
    with np.errstate(all="ignore"):
        outputs = EquationEmitter(graph, key, sources).emit_both(primary=primary)
    return {name: graph.corners(value, count, vector="Alpha" not in name) for name, value in outputs.items()}
