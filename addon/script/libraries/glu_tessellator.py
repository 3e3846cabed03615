"""The GLU tessellator a script calls: gluNewTess, gluTessCallback, gluTessVertex..., with the
output sent to the script's own callbacks (or to GL entry points passed as callbacks, such
as glBegin and glVertex3dv), as GLU 9 (libglu1-mesa) sends it.

The contours gathered between gluTessBeginPolygon and gluTessEndPolygon (or the old
gluBeginPolygon, gluNextContour, gluEndPolygon) are tessellated by ``scene.tessellate``
(libtess's quick path, or its general path ported in ``scene.libtess``) with the winding
rule, GLU_TESS_BOUNDARY_ONLY, the normal set and whether there is an edge-flag callback.
gluTessEndPolygon then replays GLU's very calls: GLU_TESS_COMBINE for each vertex libtess
makes (crossings, and coincident vertices merged) with its coordinates, data and float32
weights, then GLU_TESS_BEGIN with GL_TRIANGLE_FAN, GL_TRIANGLE_STRIP or GL_TRIANGLES
(GL_LINE_LOOP for boundaries), GLU_TESS_VERTEX with each vertex's data pointer in GLU's
order, GLU_TESS_EDGE_FLAG where GLU calls it, and GLU_TESS_END. The triangles, their vertex
order (so flat shading's provoking vertex) and the combined vertices are GLU's, so colours
and normals may vary freely across a polygon. The _DATA variants also get
gluTessBeginPolygon's data, and take precedence, as in GLU. Call-order mistakes call
GLU_TESS_ERROR with GLU's codes and recover as GLU does.
"""
from __future__ import annotations

from typing import Callable

from ...scene.tessellate import (WINDING_ABS_GEQ_TWO, WINDING_NEGATIVE, WINDING_NONZERO, WINDING_ODD,
                                 WINDING_POSITIVE, NotTessellated, tessellate)
from ..runtime.interface import ScriptError
from ..runtime.memory import Ptr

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
        if result.fan is not None:          # GLU's quick path: its one primitive
            if result.fan:
                self._call(tess, "begin", result.fan_mode)
                for index in result.fan:
                    self._call(tess, "vertex", tess.data[index])
                self._call(tess, "end")
            return
        if self._combine(tess, result.combines):
            self._output(tess, result.events)

    def _combine(self, tess: TessHandle, combines: list) -> bool:
        """GLU_TESS_COMBINE for each vertex GLU makes, as libtess's CallCombine calls it: the new
        vertex's coordinates, the four vertices' data, their weights, where to put the new data.
        A NULL answer (or no callback) leaves coincident vertices the first one's data; for a
        crossing GLU reports GLU_TESS_NEED_COMBINE_CALLBACK (once) and draws nothing."""
        has_callback = any(which in tess.callbacks for which in KINDS["combine"])
        fatal = False
        for combine in combines:
            sources = [None if v is None else tess.data[v] for v in combine.sources]
            made = None
            if has_callback:
                out = Ptr([None], 0, 8)
                self._call(tess, "combine", Ptr(list(combine.coords), 0, 8), Ptr(sources, 0, 8),
                           Ptr(list(combine.weights), 0, 4), out)
                made = out.mem[0]
            if made is None:
                if not combine.needed:
                    made = sources[0]
                elif not fatal:
                    self._error(tess, GLU_TESS_NEED_COMBINE_CALLBACK)
                    fatal = True
            tess.data.append(made)
        return not fatal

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

    def _output(self, tess: TessHandle, events: list) -> None:
        for event in events:
            if event[0] == "vertex":
                self._call(tess, "vertex", None if event[1] is None else tess.data[event[1]])
            elif event[0] == "begin":
                self._call(tess, "begin", event[1])
            elif event[0] == "edge_flag":
                self._call(tess, "edge_flag", event[1])
            else:
                self._call(tess, "end")
