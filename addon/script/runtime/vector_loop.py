"""Running a vectorised loop (``c.compile_vector_loop.VectorLoop``) over its whole index range.

``evaluate`` computes every GL call's arguments for every iteration as numpy arrays: C ``int`` as
int64 holding int32 values (wrapped after ``+ - *`` and negation as the scalar path wraps them),
``float`` as float32, ``double`` as float64; each operation's operands have the one kind C's
conversions gave them, so numpy's result is the scalar path's (float32 + - * / round once, as the
scalar path's float64 operation then float32 rounding does). It is pure: where the scalar loop
would fail (an integer division by zero) it raises ``Fallback`` and the scalar loop runs instead,
from the start, and reports the fault as it always does.
"""
from __future__ import annotations

import numpy as np

_DTYPES = {"i": np.int64, "f": np.float32, "d": np.float64}
_HALF, _MASK = 1 << 31, (1 << 32) - 1
INT_MAX = (1 << 31) - 1


class Fallback(Exception):
    """The loop must run as the scalar loop (a fault the scalar loop reports with its position)."""


def _wrap(values):
    return ((values + _HALF) & _MASK) - _HALF


def _truncating_divide(a, b, op: str):
    if np.any(b == 0):
        raise Fallback("integer division by zero")
    magnitude = np.abs(a) // np.abs(b) if op == "/" else np.abs(a) % np.abs(b)
    if op == "/":
        return _wrap(np.where((a < 0) == (b < 0), magnitude, -magnitude))
    return np.where(a < 0, -magnitude, magnitude)


class _Evaluator:
    def __init__(self, index, invariants, locals_count: int):
        self.index = index
        self.invariants = invariants
        self.locals = [None] * locals_count

    def value(self, expression):
        tag = expression[0]
        if tag == "const":
            return _DTYPES[expression[1]](expression[2])
        if tag == "index":
            return self.index
        if tag == "invariant":
            return self.invariants[expression[1]]
        if tag == "local":
            return self.locals[expression[1]]
        if tag == "convert":
            value = self.value(expression[2])
            return np.asarray(value).astype(_DTYPES[expression[1]])[()] if np.ndim(value) == 0 \
                else value.astype(_DTYPES[expression[1]])
        if tag == "binary":
            return self.binary(expression[1], expression[2], self.value(expression[3]), self.value(expression[4]))
        if tag == "compare":
            a, b = self.value(expression[2]), self.value(expression[3])
            result = {"<": np.less, ">": np.greater, "<=": np.less_equal, ">=": np.greater_equal,
                      "==": np.equal, "!=": np.not_equal}[expression[1]](a, b)
            return np.asarray(result).astype(np.int64)
        if tag == "logic":
            a, b = self.value(expression[2]) != 0, self.value(expression[3]) != 0
            return np.asarray(a & b if expression[1] == "&&" else a | b).astype(np.int64)
        if tag == "not":
            return np.asarray(self.value(expression[1]) == 0).astype(np.int64)
        if tag == "negate":
            value = -self.value(expression[2])
            return _wrap(value) if expression[1] == "i" else value
        if tag == "invert":
            return ~self.value(expression[1])
        if tag == "select":
            chosen = np.where(self.value(expression[2]) != 0, self.value(expression[3]), self.value(expression[4]))
            return chosen.astype(_DTYPES[expression[1]], copy=False)
        raise ValueError(f"unknown vector expression {tag!r}")

    @staticmethod
    def binary(op: str, kind: str, a, b):
        if kind == "i":
            if op in "+-*":
                return _wrap(a + b if op == "+" else a - b if op == "-" else a * b)
            if op in "/%":
                return _truncating_divide(np.asarray(a), np.asarray(b), op)
            return a & b if op == "&" else a | b if op == "|" else a ^ b
        if op == "+":
            return a + b
        if op == "-":
            return a - b
        if op == "*":
            return a * b
        return np.divide(a, b)


def iterations(start: int, bound: int, inclusive: bool) -> int | None:
    """How many times the loop's body runs (None: the index would wrap, which the scalar loop meets)."""
    if inclusive:
        if bound >= INT_MAX:
            return None
        bound += 1
    return max(0, bound - start)


BLOCK = 1 << 16   # iterations evaluated at a time: the temporaries stay small whatever the range


def evaluate(program, start: int, count: int, invariants) -> list[tuple[str, str, list]]:
    """The body's GL calls in order, each (kind, position name, [argument arrays of ``count``
    float32 values]). Raises ``Fallback`` where the scalar loop must run."""
    values = [_DTYPES[kind](value) for kind, value in zip(program.invariant_kinds, invariants)]
    for kind, value, held in zip(program.invariant_kinds, invariants, values):
        if held != value and value == value:  # not what the scalar path holds (never, for a C float)
            raise Fallback("an invariant the array kind does not hold exactly")
    calls = [(statement[1], statement[2], [np.empty(count, dtype=np.float32) for _ in statement[3]])
             for statement in program.body if statement[0] == "call"]
    with np.errstate(all="ignore"):
        for offset in range(0, count, BLOCK):
            end = min(count, offset + BLOCK)
            evaluator = _Evaluator(np.arange(start + offset, start + end, dtype=np.int64), values,
                                   program.locals_count)
            outputs = iter(calls)
            for statement in program.body:
                if statement[0] == "set":
                    evaluator.locals[statement[1]] = evaluator.value(statement[2])
                    continue
                for output, argument in zip(next(outputs)[2], statement[3]):
                    output[offset:end] = evaluator.value(argument)  # float32 already (or a float32 scalar)
    return calls
