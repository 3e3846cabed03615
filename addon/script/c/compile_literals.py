"""C literals (integer, floating, character, string) parsed into Python values, and
Python literals for them that are safe to put in generated code."""
from __future__ import annotations

import math
import re
from fractions import Fraction

import numpy as np

from .ctypes_model import (CType, INT, UINT, LONG, ULONG, LLONG, ULLONG, FLOAT, DOUBLE, CHAR)
from ..runtime.interface import ScriptError, SourcePosition
from ..runtime.memory import round_to_float32

_INT_RE = re.compile(r"^(0[xX][0-9a-fA-F]+|0[bB][01]+|0[0-7]*|[1-9][0-9]*)([uUlL]*)$")
_ESCAPES = {"n": 10, "t": 9, "r": 13, "0": 0, "a": 7, "b": 8, "f": 12, "v": 11,
            "\\": 92, "'": 39, '"': 34, "?": 63, "e": 27}


def parse_int(text: str, position: SourcePosition) -> tuple[int, CType]:
    match = _INT_RE.match(text)
    if not match:
        raise ScriptError(f"malformed integer constant '{text}'", position)
    digits, suffix = match.groups()
    suffix = suffix.lower()
    if suffix not in ("", "u", "l", "ul", "lu", "ll", "ull", "llu"):
        raise ScriptError(f"malformed integer suffix in '{text}'", position)
    if digits[:2] in ("0x", "0X"):
        value, decimal = int(digits[2:], 16), False
    elif digits[:2] in ("0b", "0B"):
        value, decimal = int(digits[2:], 2), False
    elif digits.startswith("0") and len(digits) > 1:
        value, decimal = int(digits, 8), False
    else:
        value, decimal = int(digits), True
    unsigned = "u" in suffix
    longness = suffix.count("l")
    if unsigned:
        candidates = [UINT, ULONG, ULLONG][min(longness, 2):]
    elif decimal:
        candidates = [INT, LONG, LLONG][min(longness, 2):]
    else:
        candidates = [INT, UINT, LONG, ULONG, LLONG, ULLONG][2 * min(longness, 2):]
    for ctype in candidates:
        if ctype.min <= value <= ctype.max:
            return value, ctype
    raise ScriptError(f"integer constant '{text}' is too large for any integer type", position)


def parse_float(text: str, position: SourcePosition) -> tuple[float, CType]:
    body, ctype = text, DOUBLE
    hexadecimal = body.lower().startswith("0x")
    if body[-1:] in "fF" and (not hexadecimal or "p" in body.lower()):
        body, ctype = body[:-1], FLOAT
    elif body[-1:] in "lL":
        body = body[:-1]
    try:
        value = float.fromhex(body) if hexadecimal else float(body)
    except ValueError:
        raise ScriptError(f"malformed floating constant '{text}'", position) from None
    if ctype is FLOAT:
        value = nearest_float32(_exact_hex(body) if hexadecimal else Fraction(body), value)
    return value, ctype


_HEX_FLOAT = re.compile(r"^0[xX]([0-9a-fA-F]*)(?:\.([0-9a-fA-F]*))?[pP]([+-]?[0-9]+)$")


def _exact_hex(body: str) -> Fraction:
    whole, fraction, exponent = _HEX_FLOAT.match(body).groups()
    fraction = fraction or ""
    return Fraction(int(whole + fraction or "0", 16)) * Fraction(2) ** (int(exponent) - 4 * len(fraction))


def nearest_float32(exact: Fraction, double: float) -> float:
    """The float32 nearest the constant's exact value, as gcc rounds ``…f`` (ties to even), given
    the double nearest it. Rounding that double instead can differ when the constant lies just
    past a float32 midpoint."""
    single = round_to_float32(double)
    if not math.isfinite(single) or double == 0.0:
        return single
    with np.errstate(over="ignore"):
        below, above = (float(np.nextafter(np.float32(single), np.float32(bound))) for bound in (-math.inf, math.inf))
    candidates = [c for c in (below, single, above) if math.isfinite(c)]
    distances = [abs(Fraction(c) - exact) for c in candidates]
    best = min(distances)
    nearest = [c for c, d in zip(candidates, distances) if d == best]
    return min(nearest, key=lambda c: int(np.float32(c).view(np.uint32)) & 1)   # a tie: the even one


def _unescape(body: str, position: SourcePosition) -> bytes:
    out = bytearray()
    i = 0
    while i < len(body):
        c = body[i]
        if c != "\\":
            out += c.encode("utf-8")
            i += 1
            continue
        i += 1
        if i >= len(body):
            raise ScriptError("malformed escape sequence at the end of a literal", position)
        c = body[i]
        if c in "01234567":
            j = i
            while j < len(body) and j < i + 3 and body[j] in "01234567":
                j += 1
            out.append(int(body[i:j], 8) & 0xFF)
            i = j
        elif c == "x":
            j = i + 1
            while j < len(body) and body[j] in "0123456789abcdefABCDEF":
                j += 1
            if j == i + 1:
                raise ScriptError("\\x escape without hex digits", position)
            out.append(int(body[i + 1:j], 16) & 0xFF)
            i = j
        elif c in _ESCAPES:
            out.append(_ESCAPES[c])
            i += 1
        else:
            raise ScriptError(f"unknown escape sequence '\\{c}'", position)
    return bytes(out)


def parse_char(text: str, position: SourcePosition) -> tuple[int, CType]:
    if not (text.startswith("'") and text.endswith("'")) or len(text) < 3:
        raise ScriptError(f"unsupported character constant {text} (wide and multi-byte ones are not supported)",
                          position)
    data = _unescape(text[1:-1], position)
    if len(data) != 1:
        raise ScriptError(f"multi-character constant {text} is not supported", position)
    return CHAR.wrap(data[0]), INT


def parse_string(text: str, position: SourcePosition) -> bytes:
    if not (text.startswith('"') and text.endswith('"')):
        raise ScriptError(f"unsupported string literal {text[:20]} (wide strings are not supported)", position)
    return _unescape(text[1:-1], position)


def py_literal(value) -> str:
    """Python source for a number the compiler computed (never text from the script)."""
    if value is None:
        return "None"
    if isinstance(value, bool):
        return "1" if value else "0"
    if isinstance(value, int):
        return repr(int(value))
    if isinstance(value, float):
        if math.isnan(value):
            return "_NAN"
        if math.isinf(value):
            return "_INF" if value > 0 else "(-_INF)"
        return repr(value)
    raise TypeError(f"not a literal: {value!r}")
