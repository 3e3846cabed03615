"""Wavefront MTL material libraries read into a ``MaterialTable`` (bpy-free).

The mapping (README "OBJ + MTL"): Ka → ambient, Kd → diffuse, Ks → specular, Ke → emission;
``d`` (or ``Tr`` = 1 − d) → the alpha of every colour (GL's lit alpha is the diffuse alpha; GL
shows it only with blending). ``illum`` 0 → the colour alone, lighting off (``lighting=False``,
drawn in Kd); 1 → no specular (Ks kept in ``extras["mtl_Ks"]``); 2 → GL's Blinn model; 3–10
(reflection, refraction, ray tracing) → 2 with a warning (``extras["mtl_illum"]``). A statement
that is absent leaves GL's glMaterial default (ambient 0.2, diffuse 0.8, specular and emission 0,
shininess 0); a material without ``illum`` is read as 2.

Ns (MTL 0–1000) becomes GL's shininess (0–128) by one of :data:`NS_CHOICES`; a changed value keeps
the original in ``extras["mtl_Ns"]``.

Statements the reader does not model: those that cannot change a GL frame are set aside with a
warning (``Ni``, ``Tf``, ``sharpness``: used only by illum 4–9's refraction and reflection; the
PBR extension's ``Pr Pm Ps Pc Pcr aniso anisor``: another renderer's description of the same
surface); those that would (texture maps, bump and displacement, ``d -halo``, spectral and CIE
XYZ colours) and unknown statements refuse the file, ``file:line:column: cause``
(``TableError``), so nothing half-read is used.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

from ..gl.state import Material
from .table import GL_MAX_SHININESS, MaterialTable, SourceLocation, TableEntry, TableError, gl_material

MTL_MAX_NS = 1000.0
NS_CHOICES = ("clamp", "scale", "assimp", "passthrough", "blender-roughness")
NS_DESCRIPTIONS = {
    "clamp": "shininess = Ns, clamped at 128 with a warning (default)",
    "scale": "shininess = Ns × 128 / 1000 (MTL's range onto GL's)",
    "assimp": "shininess = Ns × 4, clamped at 128 with a warning (assimp's OBJ importer before "
              "2016, pull request #1079; it passes Ns unchanged since)",
    "passthrough": "shininess = Ns; Ns above 128 refuses the file",
    "blender-roughness": "Blender's OBJ importer's Roughness 1 − sqrt(Ns / 1000), taken back to a "
                         "shininess by Apply GL Lighting's formula (s = 2 / r⁴ − 2, clamped to 0–128)",
}
GL_DEFAULT = Material()

# Statements set aside with a warning, and why they cannot change a GL frame.
HARMLESS = {
    "ni": "optical density (refraction, illum 6–7) does not enter GL's equation",
    "tf": "the transmission filter (illum 4, 6, 7, 9) does not enter GL's equation",
    "sharpness": "reflection-map sharpness: no reflection map is drawn",
    **{name: "a physically based extension value, not part of the GL look"
       for name in ("pr", "pm", "ps", "pc", "pcr", "aniso", "anisor")},
}
TEXTURE_STATEMENTS = {"map_ka", "map_kd", "map_ks", "map_ke", "map_ns", "map_d", "map_tr", "map_bump", "bump",
                      "disp", "decal", "refl", "norm", "map_pr", "map_pm", "map_ps", "map_refl"}
_COLOURS = {"ka": "ambient", "kd": "diffuse", "ks": "specular", "ke": "emission"}


@dataclass
class _Token:
    text: str
    column: int


def _tokens(line: str) -> list[_Token]:
    found, column = [], 0
    for part in line.split():
        column = line.index(part, column)
        found.append(_Token(part, column + 1))
        column += len(part)
    return found


def roughness_from_ns(ns: float) -> float:
    """Blender's OBJ importer's Principled Roughness for an Ns (MTL 0–1000, clamped first)."""
    return 1.0 - math.sqrt(min(max(ns, 0.0), MTL_MAX_NS) / MTL_MAX_NS)


def shininess_from_roughness(roughness: float) -> float:
    """Apply GL Lighting's formula (operators/conversions.py, the same there): α = r²,
    s = 2 / α² − 2, clamped to GL's 0–128."""
    alpha = float(roughness) ** 2
    if alpha <= 0.0:
        return GL_MAX_SHININESS
    return min(max(2.0 / (alpha * alpha) - 2.0, 0.0), GL_MAX_SHININESS)


@dataclass
class _Pending:
    """One material while its statements are read."""
    name: str
    where: SourceLocation
    colours: dict = field(default_factory=dict)   # "ambient" … → (r, g, b)
    alpha: float = 1.0
    alpha_where: SourceLocation | None = None
    ns: float | None = None
    ns_where: SourceLocation | None = None
    illum: int = 2
    illum_where: SourceLocation | None = None


class _Reader:
    def __init__(self, path: Path, ns_choice: str):
        if ns_choice not in NS_CHOICES:
            raise ValueError(f"unknown Ns choice {ns_choice!r}: one of {', '.join(NS_CHOICES)}")
        self.path, self.ns_choice = path, ns_choice
        self.table = MaterialTable([], provenance=f"Wavefront MTL {path.name} (Ns: {NS_DESCRIPTIONS[ns_choice]})")
        self.pending: _Pending | None = None
        self.names: set[str] = set()

    def where(self, line: int, token: _Token) -> SourceLocation:
        return SourceLocation(str(self.path), line, token.column)

    def warn(self, where: SourceLocation, cause: str) -> None:
        self.table.warnings.append(TableError(where, cause))

    def number(self, line: int, token: _Token, what: str) -> float:
        try:
            value = float(token.text)
        except ValueError:
            raise TableError(self.where(line, token), f"{what}: {token.text!r} is not a number") from None
        if not math.isfinite(value):
            raise TableError(self.where(line, token), f"{what}: {token.text} is not a finite number")
        return value

    def read(self, text: str) -> MaterialTable:
        for number, raw in enumerate(text.splitlines(), start=1):
            tokens = _tokens(raw.split("#", 1)[0])
            if tokens:
                self.statement(number, tokens)
        self.finish()
        return self.table

    def statement(self, line: int, tokens: list[_Token]) -> None:
        keyword, arguments = tokens[0].text.lower(), tokens[1:]
        at = self.where(line, tokens[0])
        if keyword == "newmtl":
            self.finish()
            if not arguments:
                raise TableError(at, "newmtl needs a material name")
            name = " ".join(token.text for token in arguments)
            if name in self.names:
                raise TableError(self.where(line, arguments[0]), f"a second material named {name!r}")
            self.names.add(name)
            self.pending = _Pending(name, SourceLocation(str(self.path), line))
            return
        if keyword in TEXTURE_STATEMENTS:
            raise TableError(at, f"{tokens[0].text}: textures are not modelled (a texture would change the frame)")
        if keyword not in HARMLESS and keyword not in _COLOURS and keyword not in ("d", "tr", "ns", "illum"):
            raise TableError(at, f"{tokens[0].text}: not an MTL statement this reader models")
        if self.pending is None:
            raise TableError(at, f"{tokens[0].text} before the first newmtl")
        if keyword in HARMLESS:
            self.warn(at, f"{tokens[0].text} set aside: {HARMLESS[keyword]}")
        elif keyword in _COLOURS:
            self.colour(line, tokens)
        elif keyword in ("d", "tr"):
            self.dissolve(line, tokens)
        elif keyword == "ns":
            self.pending.ns = self.single(line, tokens, "Ns")
            self.pending.ns_where = at
            if self.pending.ns < 0.0:
                raise TableError(at, f"Ns {self.pending.ns} is negative")
        else:
            value = self.single(line, tokens, "illum")
            if value != int(value) or not 0 <= value <= 10:
                raise TableError(self.where(line, tokens[1]), f"illum {tokens[1].text}: MTL's models are 0 to 10")
            self.pending.illum, self.pending.illum_where = int(value), at

    def single(self, line: int, tokens: list[_Token], what: str) -> float:
        if len(tokens) != 2:
            raise TableError(self.where(line, tokens[0]), f"{what} takes one number, not {len(tokens) - 1}")
        return self.number(line, tokens[1], what)

    def colour(self, line: int, tokens: list[_Token]) -> None:
        keyword, arguments = tokens[0].text, tokens[1:]
        if arguments and arguments[0].text.lower() in ("spectral", "xyz"):
            raise TableError(self.where(line, arguments[0]),
                             f"{keyword} {arguments[0].text}: only RGB colours are modelled")
        if len(arguments) not in (1, 3):
            raise TableError(self.where(line, tokens[0]), f"{keyword} takes r [g b], not {len(arguments)} values")
        values = [self.number(line, token, keyword) for token in arguments]
        self.pending.colours[_COLOURS[keyword.lower()]] = tuple(values * 3 if len(values) == 1 else values)

    def dissolve(self, line: int, tokens: list[_Token]) -> None:
        keyword = tokens[0].text
        if len(tokens) > 1 and tokens[1].text.lower() == "-halo":
            raise TableError(self.where(line, tokens[1]), "d -halo: a dissolve that depends on the view "
                                                          "is not modelled")
        value = self.single(line, tokens, keyword)
        if not 0.0 <= value <= 1.0:
            raise TableError(self.where(line, tokens[1]), f"{keyword} {tokens[1].text} is outside 0–1")
        alpha = value if keyword.lower() == "d" else 1.0 - value
        if self.pending.alpha_where is not None and alpha != self.pending.alpha:
            self.warn(self.where(line, tokens[0]), f"{keyword} overrides the material's earlier d/Tr "
                                                   f"(alpha {self.pending.alpha:g} → {alpha:g})")
        self.pending.alpha, self.pending.alpha_where = alpha, self.where(line, tokens[0])

    def shininess(self, pending: _Pending, extras: dict) -> float:
        if pending.ns is None:
            return GL_DEFAULT.shininess
        ns, where, choice = pending.ns, pending.ns_where, self.ns_choice
        if choice == "passthrough":
            if ns > GL_MAX_SHININESS:
                raise TableError(where, f"Ns {ns:g} is above GL's 128 (choose another Ns mapping: "
                                        f"{', '.join(c for c in NS_CHOICES if c != 'passthrough')})")
            value = ns
        elif choice == "scale":
            value = ns * GL_MAX_SHININESS / MTL_MAX_NS
        elif choice == "blender-roughness":
            value = shininess_from_roughness(roughness_from_ns(ns))
        else:
            value = ns * 4.0 if choice == "assimp" else ns
            if value > GL_MAX_SHININESS:
                self.warn(where, f"Ns {ns:g} gives shininess {value:g}, above GL's 128: clamped at 128")
                value = GL_MAX_SHININESS
        if value != ns:
            extras["mtl_Ns"] = ns
        return value

    def finish(self) -> None:
        pending, self.pending = self.pending, None
        if pending is None:
            return
        extras: dict = {}
        alpha = pending.alpha
        rgb = {name: pending.colours.get(name, getattr(GL_DEFAULT, name)[:3]) for name in _COLOURS.values()}
        if pending.illum == 1 and "specular" in pending.colours:
            extras["mtl_Ks"] = " ".join(f"{v:g}" for v in pending.colours["specular"])
            rgb["specular"] = (0.0, 0.0, 0.0)
        elif pending.illum >= 3:
            extras["mtl_illum"] = pending.illum
            self.warn(pending.illum_where, f"illum {pending.illum} (reflection, refraction or ray tracing) is "
                                           f"drawn as illum 2, GL's Blinn model")
        if alpha != 1.0:
            self.warn(pending.alpha_where, f"alpha {alpha:g} in every colour of {pending.name!r}: GL shows it "
                                           f"only with blending, which a material does not enable")
        shininess = self.shininess(pending, extras)
        material = gl_material(pending.where, *((*rgb[name], alpha) for name in _COLOURS.values()), shininess)
        self.table.entries.append(TableEntry(pending.name, material, None, pending.illum != 0,
                                             tuple(sorted(extras.items())), pending.where))


def read_mtl(path: Path, ns_choice: str = "clamp") -> MaterialTable:
    """The materials of an MTL file; raises ``TableError`` (``file:line:column: cause``) at the first
    statement that is malformed or would change the frame unmodelled. Warnings are ``table.warnings``."""
    path = Path(path)
    return _Reader(path, ns_choice).read(path.read_text(encoding="utf-8", errors="strict"))


def obj_material_table(obj_name: str, libraries, uses, ns_choice: str = "clamp") -> MaterialTable:
    """Every material of an OBJ's MTL files in one table.

    ``libraries``: (path, where the OBJ names it) for each ``mtllib``; ``uses``: (name, where)
    for each ``usemtl``. ``TableError`` for a missing or malformed file, a name two files define,
    or a ``usemtl`` none defines — all found before anything is built from the table.
    """
    table = MaterialTable([], provenance=f"the MTL files of {obj_name}")
    for path, where in libraries:
        if not Path(path).is_file():
            raise TableError(where, f"mtllib {Path(path).name}: no such file")
        library = read_mtl(path, ns_choice)
        for entry in library.entries:
            if entry.name in table.names():
                raise TableError(entry.source, f"material {entry.name!r} is defined in two MTL files")
        table.entries += library.entries
        table.warnings += library.warnings
    names = set(table.names())
    for material, where in uses:
        if material not in names:
            raise TableError(where, f"usemtl {material}: no MTL of the OBJ defines it")
    return table
