"""The declared unit of shininess in a material table: GL's 0–128, or a fraction of 128.

Tables in the wild use both (teapots.c stores 0.6 and multiplies by 128; F. S. Hill's table
gives 76.8), and the two cannot be told apart from the numbers, so a table that has shininess
values must declare its unit — in the file (a ``shininess: gl|fraction`` comment line, a
``shininess_gl``/``shininess_fraction`` column or key) or by ``--shininess-unit`` — and two
declarations that disagree are an error. Nothing is guessed.
"""
from __future__ import annotations

import re

from ..gl.state import round_to_float32
from .table import GL_MAX_SHININESS, SourceLocation, TableError, is_finite_number

GL = "gl"
FRACTION = "fraction"
UNITS = (GL, FRACTION)

# "shininess: fraction" alone on a comment line ("# …" in CSV, "// …" or "/* … */" in C)
_DECLARATION = re.compile(r"^\s*(?:#|//|/\*|\*)?\s*shininess\s*:\s*(\w+)\s*(?:\*/)?\s*$", re.IGNORECASE)


def declaration_in_comment(comment: str) -> str | None:
    """The unit a comment line declares ("gl" or "fraction"), or None if it declares none.
    A ``shininess:`` line naming another unit raises ValueError (a typo must not pass)."""
    match = _DECLARATION.match(comment)
    if match is None:
        return None
    unit = match.group(1).lower()
    if unit not in UNITS:
        raise ValueError(f"shininess unit {match.group(1)!r} is neither {GL!r} (0–128) nor {FRACTION!r} (of 128)")
    return unit


def combine(where: SourceLocation, first: str | None, second: str | None, what: str) -> str | None:
    """One unit from two declarations (either may be None); disagreeing ones are an error."""
    if first and second and first != second:
        raise TableError(where, f"the shininess unit is declared twice, as {first!r} and as {second!r} ({what})")
    return first or second


def undeclared(where: SourceLocation) -> TableError:
    return TableError(where, "the table has shininess values but does not declare their unit: add a line "
                             "'shininess: gl' (GL's 0–128) or 'shininess: fraction' (a fraction of 128), "
                             "or pass --shininess-unit gl|fraction")


def to_gl(where: SourceLocation, value, unit: str) -> tuple[float, tuple]:
    """(shininess in GL units, the extras to keep): a fraction is the float32 the table holds
    times 128, as teapots.c's ``shine * 128.0`` computes it (exact: a power of two)."""
    if not is_finite_number(value):
        raise TableError(where, f"shininess {value!r} is not a finite number")
    if unit not in UNITS:
        raise shininess_unit_error(unit)
    if unit == GL:
        return float(value), ()
    if not 0.0 <= value <= 1.0:
        raise TableError(where, f"shininess {value} is outside 0–1 (declared a fraction of 128)")
    return round_to_float32(round_to_float32(value) * GL_MAX_SHININESS), (("shininess_fraction", value),)


def shininess_unit_error(unit) -> ValueError:
    return ValueError(f"shininess unit {unit!r} is neither {GL!r} nor {FRACTION!r}")
