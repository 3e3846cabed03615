"""An OBJ + MTL asset as the frame a GL program drawing it would give (bpy-free), for USD.

The program is the one ``tests/materials/make_asset.py`` writes for Mesa: the lights JSON's
calls (``lights_json.LightsSetup.gl_state``: projection, gluLookAt, lights, light model), the
depth test on, and each run of faces of one material drawn with that material — lit ones
through glMaterialfv on GL_FRONT_AND_BACK, unlit ones (MTL illum 0) with lighting off in their
Kd — as GL_TRIANGLES (a face of more corners as its own GL_POLYGON), each corner's glNormal
(``vn``) before its glVertex. OBJ coordinates are GL object coordinates. The calls go through
``GLState``, so the frame is what the interpreter records for that program.

Read: ``v``, ``vn``, ``f`` (``v//vn`` or ``v/vt/vn``; negative indices count back), ``usemtl``,
``mtllib`` (read by ``addon/materials/mtl.py``); ``o``, ``g``, ``s`` and ``vt`` change nothing
GL draws here and are passed over. A face without normals, lines, points, free-form geometry,
an unknown statement or a malformed one is refused (``TableError``, ``file:line:column: cause``).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from ..gl.enums import (GL_AMBIENT, GL_DEPTH_TEST, GL_DIFFUSE, GL_EMISSION, GL_FRONT_AND_BACK, GL_LIGHTING,
                        GL_POLYGON, GL_SHININESS, GL_SPECULAR, GL_TRIANGLES)
from ..gl.state import Material
from ..materials.lights_json import LightsSetup, framing_camera, lights_from_json, read_lights
from ..materials.mtl import obj_material_table
from ..materials.table import MaterialTable, SourceLocation, TableEntry, TableError
from ..scene.description import Frame

_PASSED_OVER = {"o", "g", "s", "vt"}
_REFUSED = {"l": "lines", "p": "points", "curv": "curves", "curv2": "curves", "surf": "surfaces",
            "cstype": "free-form geometry", "vp": "free-form geometry"}
DEFAULT_ENTRY = TableEntry("GL default", Material())


class _Faces:
    def __init__(self, path: Path):
        self.path = path
        self.positions: list[tuple[float, float, float]] = []
        self.normals: list[tuple[float, float, float]] = []
        self.faces: list[tuple[str | None, list[tuple[int, int]], SourceLocation]] = []
        self.libraries: list[tuple[Path, SourceLocation]] = []
        self.uses: list[tuple[str, SourceLocation]] = []  # each usemtl, where it is

    def where(self, number: int, line: str, word: str = "") -> SourceLocation:
        return SourceLocation(str(self.path), number, (line.find(word) + 1) if word else 1)

    def numbers(self, words, count_range, number, line) -> tuple[float, ...]:
        try:
            values = tuple(float(w) for w in words[1:])
        except ValueError:
            raise TableError(self.where(number, line, words[0]), f"{words[0]} needs numbers") from None
        if not count_range[0] <= len(values) <= count_range[1]:
            raise TableError(self.where(number, line, words[0]), f"{words[0]} has {len(values)} numbers")
        return values

    def index(self, text: str, count: int, number: int, line: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise TableError(self.where(number, line, text), f"{text!r} is not an index") from None
        index = value - 1 if value > 0 else count + value
        if value == 0 or not 0 <= index < count:
            raise TableError(self.where(number, line, text), f"index {value} names no element (of {count})")
        return index

    def face(self, words, material, number, line) -> None:
        corners = []
        for word in words[1:]:
            parts = word.split("/")
            if len(parts) != 3 or not parts[2]:
                raise TableError(self.where(number, line, word), f"{word}: a corner without a normal (v//vn): "
                                 "GL needs each vertex's normal, and computing one is not modelled")
            corners.append((self.index(parts[0], len(self.positions), number, line),
                            self.index(parts[2], len(self.normals), number, line)))
        if len(corners) < 3:
            raise TableError(self.where(number, line, "f"), "a face needs at least three corners")
        self.faces.append((material, corners, self.where(number, line, "f")))

    def read(self) -> "_Faces":
        material = None
        for number, raw in enumerate(self.path.read_text(encoding="utf-8").splitlines(), 1):
            line = raw.split("#", 1)[0]
            words = line.split()
            if not words:
                continue
            keyword = words[0]
            if keyword == "v":
                values = self.numbers(words, (3, 4), number, line)
                self.positions.append(values[:3] if len(values) == 3 else tuple(v / values[3] for v in values[:3]))
            elif keyword == "vn":
                self.normals.append(self.numbers(words, (3, 3), number, line))
            elif keyword == "f":
                self.face(words, material, number, line)
            elif keyword == "usemtl":
                if len(words) != 2:
                    raise TableError(self.where(number, line, keyword), "usemtl needs one name")
                material = words[1]
                self.uses.append((material, self.where(number, line, material)))
            elif keyword == "mtllib":
                for name in words[1:]:
                    self.libraries.append((self.path.parent / name, self.where(number, line, name)))
            elif keyword in _REFUSED:
                raise TableError(self.where(number, line, keyword), f"{_REFUSED[keyword]} are not modelled")
            elif keyword not in _PASSED_OVER:
                raise TableError(self.where(number, line, keyword), f"unknown statement {keyword!r}")
        return self


def _materials(faces: _Faces, ns_choice: str) -> MaterialTable:
    return obj_material_table(faces.path.name, faces.libraries, faces.uses, ns_choice)


def _use(gl, entry: TableEntry) -> None:
    if entry.lighting:
        gl.glEnable(GL_LIGHTING)
        for name, parameter in (("ambient", GL_AMBIENT), ("diffuse", GL_DIFFUSE), ("specular", GL_SPECULAR),
                                ("emission", GL_EMISSION)):
            gl.glMaterialfv(GL_FRONT_AND_BACK, parameter, getattr(entry.front, name))
        gl.glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, entry.front.shininess)
    else:
        gl.glDisable(GL_LIGHTING)
        gl.glColor4f(*entry.front.diffuse)


def obj_frame(path: Path, lights: Path | None = None, ns_choice: str = "clamp") -> tuple[Frame, list[str]]:
    """(the frame, warnings) of the OBJ drawn under ``lights`` (a lights JSON; GL's default light 0
    and a framing camera without one). Raises TableError for what it cannot draw exactly."""
    path = Path(path)
    faces = _Faces(path).read()
    table = _materials(faces, ns_choice)
    setup: LightsSetup = read_lights(lights) if lights else lights_from_json({}, "defaults")
    positions = np.asarray(faces.positions, dtype=np.float64).reshape(-1, 3)
    camera = setup.camera or framing_camera(positions.min(axis=0), positions.max(axis=0)) if len(positions) \
        else setup.camera or framing_camera((-1, -1, -1), (1, 1, 1))
    gl = setup.gl_state(camera)
    view = gl.modelview.copy()
    gl.glEnable(GL_DEPTH_TEST)
    current, mode = object(), None
    for material, corners, _where in faces.faces:
        wanted = GL_TRIANGLES if len(corners) == 3 else GL_POLYGON
        if material != current or mode != wanted or wanted == GL_POLYGON:
            if mode is not None:
                gl.glEnd()
            if material != current:
                _use(gl, DEFAULT_ENTRY if material is None else table.entry(material))
                current = material
            gl.glBegin(wanted)
            mode = wanted
        for vertex, normal in corners:
            gl.glNormal3f(*faces.normals[normal])
            gl.glVertex3f(*faces.positions[vertex])
    if mode is not None:
        gl.glEnd()
    width, height = setup.window
    frame = Frame(primitives=list(gl.primitives), window_size=(width, height), viewport=(0, 0, width, height),
                  clear_color=tuple(float(np.float32(v)) for v in setup.clear_color), view=view)
    return frame, [str(warning) for warning in table.warnings]
