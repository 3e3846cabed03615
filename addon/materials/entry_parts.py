"""One table entry from the parts a wild table gives (CSV row, JSON object, C arrays), with
GL's defaults for the parts it leaves out (the caller warns about those)."""
from __future__ import annotations

from ..gl.state import Material
from . import shininess_unit
from .table import SourceLocation, TableEntry, TableError, gl_material

COLOUR_PARTS = ("ambient", "diffuse", "specular", "emission")
PARTS = COLOUR_PARTS + ("shininess",)
GL_DEFAULT = Material()                      # glMaterial's initial values


def default_text(part: str) -> str:
    value = getattr(GL_DEFAULT, part)
    return f"{value:g}" if part == "shininess" else "(" + ", ".join(f"{v:g}" for v in value) + ")"


def build_entry(where: SourceLocation, name: str, colours: dict, shininess, unit: str | None,
                extras: tuple = ()) -> tuple[TableEntry, list[str]]:
    """(the entry, the parts taken from GL's defaults). ``colours`` maps parts to four numbers;
    ``shininess`` is None when not given, else a number in the declared ``unit``."""
    if not name:
        raise TableError(where, "the material has no name")
    missing = [part for part in COLOUR_PARTS if part not in colours]
    values = {part: colours.get(part, getattr(GL_DEFAULT, part)) for part in COLOUR_PARTS}
    if shininess is None:
        missing.append("shininess")
        gl_shininess = GL_DEFAULT.shininess
    else:
        if unit is None:
            raise shininess_unit.undeclared(where)
        gl_shininess, kept = shininess_unit.to_gl(where, shininess, unit)
        extras = tuple(extras) + kept
    material = gl_material(where, values["ambient"], values["diffuse"], values["specular"], values["emission"],
                           gl_shininess)
    return TableEntry(name, material, extras=tuple(sorted(extras)), source=where), missing


def missing_warning(where: SourceLocation, name: str, missing: list[str]) -> TableError:
    parts = ", ".join(f"{part} {default_text(part)}" for part in missing)
    return TableError(where, f"material {name!r} does not give {', '.join(missing)}: GL's default"
                             f"{'s' if len(missing) > 1 else ''} ({parts})")
