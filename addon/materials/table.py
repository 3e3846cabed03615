"""A table of named GL materials, as GL holds them: float32 values, shininess in GL units.

Every reader (CSV, JSON, C headers, MTL, USD) produces a ``MaterialTable``; every writer takes
one. An entry remembers where it was read (file and line) and any original value a reader had to
change to fit GL (``extras``, e.g. an MTL file's Ns before clamping), so nothing is lost.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

from ..gl.state import Material, f32_tuple, round_to_float32

GL_MAX_SHININESS = 128.0


@dataclass(frozen=True)
class SourceLocation:
    file: str
    line: int = 0
    column: int = 0

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.column}" if self.column else f"{self.file}:{self.line}"


class TableError(ValueError):
    """An entry that cannot be read, as ``file:line[:column]: cause``."""
    def __init__(self, where: SourceLocation, cause: str):
        super().__init__(f"{where}: {cause}")
        self.where = where
        self.cause = cause


@dataclass(frozen=True)
class TableEntry:
    name: str
    front: Material
    back: Material | None = None          # None: the back is drawn with the front's values
    lighting: bool = True                 # False: drawn unlit in its diffuse colour (MTL illum 0)
    extras: tuple[tuple[str, float | int | str], ...] = ()  # original values a reader changed
    source: SourceLocation = SourceLocation("")

    @property
    def back_material(self) -> Material:
        return self.front if self.back is None else self.back

    def extra(self, key: str, default=None):
        return dict(self.extras).get(key, default)


@dataclass
class MaterialTable:
    entries: list[TableEntry]
    provenance: str = ""                  # where the numbers come from, in words
    problems: list[TableError] = field(default_factory=list)  # entries skipped while reading
    warnings: list[TableError] = field(default_factory=list)  # harmless input a reader set aside or changed

    def names(self) -> list[str]:
        return [entry.name for entry in self.entries]

    def entry(self, name: str) -> TableEntry:
        for candidate in self.entries:
            if candidate.name == name:
                return candidate
        raise KeyError(name)


def is_finite_number(value) -> bool:
    """A real number a GLfloat can come from (an int too large for a double is not one)."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return False
    try:
        return math.isfinite(float(value))
    except OverflowError:
        return False


def gl_material(where: SourceLocation, ambient, diffuse, specular, emission, shininess) -> Material:
    """A ``Material`` from raw numbers, checked as glMaterial checks them; raises ``TableError``.

    Colours are any finite RGBA (GL 1.x does not clamp material colours on input); shininess is
    GL's 0–128 (glMaterialf raises GL_INVALID_VALUE outside it).
    """
    colours = {}
    for name, values in (("ambient", ambient), ("diffuse", diffuse), ("specular", specular),
                         ("emission", emission)):
        values = list(values)
        if len(values) != 4:
            raise TableError(where, f"{name} has {len(values)} components, not 4 (RGBA)")
        if not all(is_finite_number(v) for v in values):
            raise TableError(where, f"{name} {values} is not four finite numbers")
        colours[name] = f32_tuple(values, 4)
    if not is_finite_number(shininess):
        raise TableError(where, f"shininess {shininess!r} is not a finite number")
    if not 0.0 <= shininess <= GL_MAX_SHININESS:
        raise TableError(where, f"shininess {shininess} is outside GL's 0–128")
    return Material(shininess=round_to_float32(shininess), **colours)
