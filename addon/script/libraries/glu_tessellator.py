"""The GLU tessellator a script calls: gluNewTess, gluTessCallback, gluTessVertex..., with the
output sent to the script's own callbacks (or to GL entry points passed as callbacks, such
as glBegin and glVertex3dv), as GLU 9 (libglu1-mesa) sends it.

The contours gathered between gluTessBeginPolygon and gluTessEndPolygon (or the old
gluBeginPolygon, gluNextContour, gluEndPolygon) are tessellated by ``scene.tessellate``
with the winding rule, GLU_TESS_BOUNDARY_ONLY and the normal set; gluTessEndPolygon then
calls GLU_TESS_BEGIN(GL_TRIANGLES) (GL_LINE_LOOP for each boundary), GLU_TESS_VERTEX with
each vertex's data pointer, and GLU_TESS_END; with a GLU_TESS_EDGE_FLAG callback the flag
before each vertex that changes it (the edge from that vertex on the boundary of the kept
region); the _DATA variants also get gluTessBeginPolygon's data, and take precedence, as
in GLU. Call-order mistakes call GLU_TESS_ERROR with GLU's codes and recover as GLU does.

Where contours cross, GLU_TESS_COMBINE is called for each crossing with GLU's arguments
(the new vertex's coordinates, the data of the two edges' ends and GLU's weights, from L1
distances in the projection plane) and its output vertex data used like any other;
coincident vertices are made one, as libtess merges them (GLU_TESS_COMBINE with weights 0.5
and 0.5 where there is one); edges are split where another contour's vertex lies on them
(touching and overlapping edges), which GLU does without a new vertex.

One contour of at most 100 vertices whose fan from its first vertex turns one way (libtess's
quick path, convex polygons among them) is sent exactly as GLU 9 sends it: one
GL_TRIANGLE_FAN (GL_TRIANGLES for three vertices, GL_LINE_LOOP for boundary-only) in GLU's
vertex order, so its colours may vary freely. Elsewhere GLU 9 may split a region along other
diagonals than the importer, which shows only on interior edges, and only where the colour
varies: so a polygon off the quick path whose output vertices differ in colour or normal, or
that a positional light or a local viewer lights, is refused (not modelled).
"""
from __future__ import annotations

from typing import Callable

import numpy as np

from ...gl.enums import GL_TRIANGLES
from ...scene.tessellate import (WINDING_ABS_GEQ_TWO, WINDING_NEGATIVE, WINDING_NONZERO, WINDING_ODD,
                                 WINDING_POSITIVE, NotTessellated, tessellate)
from ..runtime.interface import ScriptError
from ..runtime.memory import Ptr

GL_LINE_LOOP = 0x0002
GLU_INVALID_ENUM, GLU_INVALID_VALUE = 100900, 100901
(GLU_TESS_BEGIN, GLU_TESS_VERTEX, GLU_TESS_END, GLU_TESS_ERROR, GLU_TESS_EDGE_FLAG, GLU_TESS_COMBINE,
 GLU_TESS_BEGIN_DATA, GLU_TESS_VERTEX_DATA, GLU_TESS_END_DATA, GLU_TESS_ERROR_DATA, GLU_TESS_EDGE_FLAG_DATA,
 GLU_TESS_COMBINE_DATA) = range(100100, 100112)
GLU_TESS_WINDING_RULE, GLU_TESS_BOUNDARY_ONLY, GLU_TESS_TOLERANCE = 100140, 100141, 100142
(GLU_TESS_MISSING_BEGIN_POLYGON, GLU_TESS_MISSING_BEGIN_CONTOUR, GLU_TESS_MISSING_END_POLYGON,
 GLU_TESS_MISSING_END_CONTOUR, GLU_TESS_COORD_TOO_LARGE, GLU_TESS_NEED_COMBINE_CALLBACK) = range(100151, 100157)
GLU_TESS_MAX_COORD = 1.0e150
RULES = (WINDING_ODD, WINDING_NONZERO, WINDING_POSITIVE, WINDING_NEGATIVE, WINDING_ABS_GEQ_TWO)
# callback kind -> (plain, with polygon data)
KINDS = {"begin": (GLU_TESS_BEGIN, GLU_TESS_BEGIN_DATA), "vertex": (GLU_TESS_VERTEX, GLU_TESS_VERTEX_DATA),
         "end": (GLU_TESS_END, GLU_TESS_END_DATA), "error": (GLU_TESS_ERROR, GLU_TESS_ERROR_DATA),
         "edge_flag": (GLU_TESS_EDGE_FLAG, GLU_TESS_EDGE_FLAG_DATA),
         "combine": (GLU_TESS_COMBINE, GLU_TESS_COMBINE_DATA)}
DORMANT, IN_POLYGON, IN_CONTOUR = 0, 1, 2


class TessHandle:
    """What gluNewTess returns to the script."""

    def __init__(self) -> None:
        self.callbacks: dict[int, Callable] = {}
        self.rule = WINDING_ODD
        self.boundary_only = False
        self.tolerance = 0.0
        self.normal = (0.0, 0.0, 0.0)
        self.state = DORMANT
        self.polygon_data = None
        self.points: list = []
        self.data: list = []
        self.contours: list = []
        self.deleted = False

    def __repr__(self) -> str:
        return "<GLUtesselator>"


class GLUTessellator:
    """The tessellator entry points of one ``GLULibrary``."""

    def __init__(self, gl) -> None:
        self.gl = gl

    def functions(self) -> dict[str, Callable]:
        return {
            "gluNewTess": TessHandle, "gluDeleteTess": self.delete,
            "gluTessCallback": self.callback, "gluTessProperty": self.set_property,
            "gluGetTessProperty": self.get_property, "gluTessNormal": self.set_normal,
            "gluTessBeginPolygon": self.begin_polygon, "gluTessBeginContour": self.begin_contour,
            "gluTessVertex": self.vertex, "gluTessEndContour": self.end_contour,
            "gluTessEndPolygon": self.end_polygon,
            "gluBeginPolygon": self.old_begin, "gluNextContour": self.old_next, "gluEndPolygon": self.old_end,
        }

    # -- the handle and its settings -----------------------------------------------------------
    def _tess(self, function: str, handle) -> TessHandle:
        if handle is None:
            raise ScriptError(f"{function}: the tessellator is NULL (did gluNewTess fail or was it never called?)")
        if not isinstance(handle, TessHandle):
            raise ScriptError(f"{function}: the first argument is not a tessellator from gluNewTess")
        if handle.deleted:
            raise ScriptError(f"{function}: the tessellator was deleted with gluDeleteTess")
        return handle

    def delete(self, handle) -> None:
        if handle is not None:
            tess = self._tess("gluDeleteTess", handle)
            self._require(tess, DORMANT)
            tess.deleted = True

    def callback(self, handle, which, function) -> None:
        tess = self._tess("gluTessCallback", handle)
        if not any(which in pair for pair in KINDS.values()):
            self._error(tess, GLU_INVALID_ENUM)
            return
        if function is None:
            tess.callbacks.pop(which, None)
        else:
            tess.callbacks[which] = function

    def set_property(self, handle, which, value) -> None:
        tess = self._tess("gluTessProperty", handle)
        if which == GLU_TESS_TOLERANCE:
            if not 0.0 <= value <= 1.0:
                self._error(tess, GLU_INVALID_VALUE)
                return
            tess.tolerance = float(value)
        elif which == GLU_TESS_WINDING_RULE:
            if value != int(value) or int(value) not in RULES:
                self._error(tess, GLU_INVALID_VALUE)
                return
            tess.rule = int(value)
        elif which == GLU_TESS_BOUNDARY_ONLY:
            tess.boundary_only = value != 0
        else:
            self._error(tess, GLU_INVALID_ENUM)

    def get_property(self, handle, which, pointer) -> None:
        tess = self._tess("gluGetTessProperty", handle)
        values = {GLU_TESS_TOLERANCE: tess.tolerance, GLU_TESS_WINDING_RULE: float(tess.rule),
                  GLU_TESS_BOUNDARY_ONLY: float(tess.boundary_only)}
        if which not in values:
            self._error(tess, GLU_INVALID_ENUM)
            values[which] = 0.0
        self.gl.store("gluGetTessProperty", pointer, [values[which]])

    def set_normal(self, handle, x, y, z) -> None:
        tess = self._tess("gluTessNormal", handle)
        self.gl.check_finite("gluTessNormal", x, y, z)
        tess.normal = (float(x), float(y), float(z))

    # -- GLU's state machine (libtess's RequireState / GotoState) ------------------------------
    def _error(self, tess: TessHandle, code: int) -> None:
        self._call(tess, "error", code)

    def _require(self, tess: TessHandle, state: int) -> None:
        while tess.state != state:
            if tess.state < state:
                if tess.state == DORMANT:
                    self._error(tess, GLU_TESS_MISSING_BEGIN_POLYGON)
                    self._start(tess, None)
                else:
                    self._error(tess, GLU_TESS_MISSING_BEGIN_CONTOUR)
                    tess.contours.append([])
                    tess.state = IN_CONTOUR
            elif tess.state == IN_CONTOUR:
                self._error(tess, GLU_TESS_MISSING_END_CONTOUR)
                tess.state = IN_POLYGON
            else:
                self._error(tess, GLU_TESS_MISSING_END_POLYGON)
                self._start(tess, None)       # GLU's MakeDormant: the polygon so far is dropped
                tess.state = DORMANT

    def _start(self, tess: TessHandle, data) -> None:
        tess.state = IN_POLYGON
        tess.polygon_data = data
        tess.points, tess.data, tess.contours = [], [], []

    def begin_polygon(self, handle, data) -> None:
        tess = self._tess("gluTessBeginPolygon", handle)
        self._require(tess, DORMANT)
        self._start(tess, data)

    def begin_contour(self, handle) -> None:
        tess = self._tess("gluTessBeginContour", handle)
        self._require(tess, IN_POLYGON)
        tess.contours.append([])
        tess.state = IN_CONTOUR

    def vertex(self, handle, location, data) -> None:
        tess = self._tess("gluTessVertex", handle)
        self._require(tess, IN_CONTOUR)
        coords = [float(v) for v in self.gl.load("gluTessVertex", location, 3)]
        if any(abs(v) > GLU_TESS_MAX_COORD for v in coords):
            coords = [max(-GLU_TESS_MAX_COORD, min(GLU_TESS_MAX_COORD, v)) for v in coords]
            self._error(tess, GLU_TESS_COORD_TOO_LARGE)
        self.gl.check_finite("gluTessVertex", *coords)
        tess.contours[-1].append(len(tess.points))
        tess.points.append(coords)
        tess.data.append(data)
        self.gl.context.charge(1)

    def end_contour(self, handle) -> None:
        tess = self._tess("gluTessEndContour", handle)
        self._require(tess, IN_CONTOUR)
        tess.state = IN_POLYGON

    def end_polygon(self, handle) -> None:
        tess = self._tess("gluTessEndPolygon", handle)
        self._require(tess, IN_POLYGON)
        tess.state = DORMANT
        try:
            wants_flags = any(which in tess.callbacks for which in KINDS["edge_flag"])
            result = tessellate(tess.points, tess.contours, tess.normal, tess.rule, tess.boundary_only,
                                edge_flags=wants_flags)
        except NotTessellated as reason:
            self.gl.refuse(f"gluTessEndPolygon: this polygon ({reason}) is not modelled")
            return
        self._merge(tess, result.merges)
        if result.crossings and not self._combine(tess, result.crossings):
            return
        self._output(tess, result)

    def _merge(self, tess: TessHandle, merges: list) -> None:
        """Coincident vertices: GLU_TESS_COMBINE, if there is one, makes the kept vertex's data
        from both (weights 0.5, 0.5, the other two data NULL, as libtess's SpliceMergeVertices);
        without one the kept vertex keeps its own."""
        if not any(which in tess.callbacks for which in KINDS["combine"]):
            return
        for dropped, kept in merges:
            out = Ptr([None], 0, 8)
            self._call(tess, "combine", Ptr(list(tess.points[kept]), 0, 8),
                       Ptr([tess.data[kept], tess.data[dropped], None, None], 0, 8), Ptr([0.5, 0.5, 0.0, 0.0], 0, 4),
                       out)
            tess.data[kept] = out.mem[0]

    def _combine(self, tess: TessHandle, crossings: list) -> bool:
        """GLU_TESS_COMBINE for each crossing, as GLU calls it (coords, the four vertices' data,
        their weights, where to put the new vertex's data); without the callback GLU reports
        GLU_TESS_NEED_COMBINE_CALLBACK and draws nothing."""
        plain, with_data = KINDS["combine"]
        if plain not in tess.callbacks and with_data not in tess.callbacks:
            self._error(tess, GLU_TESS_NEED_COMBINE_CALLBACK)
            return False
        for coords, sources, weights in crossings:
            out = Ptr([None], 0, 8)
            self._call(tess, "combine", Ptr(list(coords), 0, 8), Ptr([tess.data[v] for v in sources], 0, 8),
                       Ptr(list(weights), 0, 4), out)
            tess.data.append(out.mem[0])
        return True

    def old_begin(self, handle) -> None:
        self.begin_polygon(handle, None)
        self.begin_contour(handle)

    def old_next(self, handle, kind) -> None:
        tess = self._tess("gluNextContour", handle)
        if tess.state == IN_CONTOUR:
            self.end_contour(handle)
        self.begin_contour(handle)

    def old_end(self, handle) -> None:
        self.end_contour(handle)
        self.end_polygon(handle)

    # -- output ----------------------------------------------------------------------------------
    def _call(self, tess: TessHandle, kind: str, *args) -> None:
        plain, with_data = KINDS[kind]
        if with_data in tess.callbacks:
            tess.callbacks[with_data](*args, tess.polygon_data)
        elif plain in tess.callbacks:
            tess.callbacks[plain](*args)

    def _output(self, tess: TessHandle, result) -> None:
        if result.fan is not None:          # GLU's quick path: its very primitive, any colours
            if result.fan:
                self._call(tess, "begin", result.fan_mode)
                for index in result.fan:
                    self._call(tess, "vertex", tess.data[index])
                self._call(tess, "end")
            return
        gl = self.gl
        check = _UniformOutput(gl)
        if tess.boundary_only:
            for loop in result.loops:
                self._call(tess, "begin", GL_LINE_LOOP)
                for index in loop:
                    self._call(tess, "vertex", tess.data[index])
                self._call(tess, "end")
        elif result.triangles:
            flags = KINDS["edge_flag"][0] in tess.callbacks or KINDS["edge_flag"][1] in tess.callbacks
            self._call(tess, "begin", GL_TRIANGLES)
            last = None
            for triangle, edges in zip(result.triangles, result.edge_flags):
                for index, edge in zip(triangle, edges):
                    if flags and edge != last:
                        self._call(tess, "edge_flag", int(edge))
                        last = edge
                    self._call(tess, "vertex", tess.data[index])
            self._call(tess, "end")
        check.finish()


class _UniformOutput:
    """Refuses tessellated output whose colours could differ inside a region (see the module)."""

    def __init__(self, gl) -> None:
        self.gl = gl
        lists = gl.lists
        self.compiling = lists.recording is not None
        self.first_entry = len(lists.recording) if self.compiling else 0
        self.first_primitive = len(gl.state.primitives)

    def finish(self) -> None:
        gl = self.gl
        state = gl.state
        if self.compiling:
            entries = gl.lists.recording[self.first_entry:]
            colours = {tuple(round(v, 5) for v in args) for run, args, _ in entries if run == state.color_f32}
            normals = {tuple(round(v, 5) for v in args) for run, args, _ in entries if run == state.normal_f32}
            gl.lists.record(self.check_lighting, ())
            if not gl.lists.execute_while_recording:
                self._judge(len(colours) <= 1 and len(normals) <= 1, "its vertices differ in colour or normal")
                return
        primitives = [p for p in state.primitives[self.first_primitive:] if len(p.positions)]
        uniform = True
        if primitives:
            colour, normal = primitives[0].colors[0], primitives[0].normals[0]
            # 1e-5: a vertex GLU_TESS_COMBINE made mixes equal colours with float32 weights
            uniform = all(np.abs(p.colors - colour).max() <= 1e-5 and np.abs(p.normals - normal).max() <= 1e-5
                          and all(s == p.setups[0] for s in p.setups) for p in primitives)
        self._judge(uniform, "its vertices differ in colour or normal")
        self.check_lighting()

    def check_lighting(self) -> None:
        setup = self.gl.state.lighting_setup()
        varying = setup.lighting and (setup.model.local_viewer or any(
            light.position[3] != 0 for _, light in setup.enabled_lights))
        self._judge(not varying, "it is lit by a positional light or a local viewer")

    def _judge(self, fine: bool, why: str) -> None:
        if not fine:
            self.gl.refuse(f"gluTessEndPolygon: a tessellated polygon whose colour may vary across it ({why}: "
                           f"the importer's triangles need not be GLU 9's, which would move colours inside) "
                           f"is not modelled")
