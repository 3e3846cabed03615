"""GL evaluators as Mesa 22.3 runs them: glMap1/2, glMapGrid1/2, glEvalCoord, glEvalPoint,
glEvalMesh, GL_AUTO_NORMAL, glGetMap, and their enables and queries.

What Mesa does, and so what this does (``src/mesa/main/eval.c``, ``vbo/vbo_exec_api.c``,
``vbo/vbo_exec_eval.c``, ``math/m_eval.c``; the maths is ``gl.bezier``):

* glMap copies the control points as float32 into a dense net (u outermost); the map
  keeps ``du = 1 / (u2 - u1)`` in float32, and a coordinate maps to ``(u - u1) * du``;
* glEvalCoord evaluates every enabled map at the coordinate (colour, normal, then the
  vertex: VERTEX_4 before VERTEX_3; GL_AUTO_NORMAL's normal from de Casteljau's partial
  derivatives, over a normal map's) and issues the vertex through the ordinary glVertex
  path, with the evaluated colour and normal as that vertex's attributes; the current
  colour and normal are then put back (GL: evaluated values never become current);
  without an enabled vertex map it draws nothing;
* glMapGrid keeps ``du = (u2 - u1) / n`` in float32; glEvalMesh walks the grid by adding
  ``du`` in float32 from ``u1 + i1 * du`` (not by i/n), GL_FILL as one GL_TRIANGLE_STRIP
  per row, ``v`` and ``v + dv`` alternating; GL_LINE as row strips then column strips;
  GL_POINT as one GL_POINTS; glEvalPoint computes ``i * du + u1`` with ``du`` afresh;
* compiled into a display list (GL_COMPILE), glMap keeps the points it had, the other
  calls run with the state in force when the list runs. Under GL_COMPILE_AND_EXECUTE
  Mesa 22.3 runs glEvalMesh/glEvalCoord/glEvalPoint through the compiling dispatch, so
  the Begin/End and the evaluated vertices and normals they issue are compiled into the
  list as well (measured: the list then draws each vertex twice and leaves the compiled
  normals current): refused.

Texture-coordinate and colour-index maps are kept (glGetMap answers them) but change
nothing: textures are refused and the frame is RGBA. GL_AUTO_NORMAL with a vertex map of
order 1 is refused (Mesa's de Casteljau reads past the control points there).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from ...gl import bezier
from ...gl.enums import (GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, GL_LINE_STRIP, GL_POINTS,
                         GL_TRIANGLE_STRIP)
from .declarations import header_constant
from ..runtime.interface import ScriptError


def _gl(name: str) -> int:
    return header_constant("gl.h", name)


F32 = np.float32
GL_POINT, GL_LINE, GL_FILL = _gl("GL_POINT"), _gl("GL_LINE"), _gl("GL_FILL")
GL_COEFF, GL_ORDER, GL_DOMAIN = _gl("GL_COEFF"), _gl("GL_ORDER"), _gl("GL_DOMAIN")
GL_AUTO_NORMAL = _gl("GL_AUTO_NORMAL")
GL_EVAL_BIT, GL_ENABLE_BIT = _gl("GL_EVAL_BIT"), _gl("GL_ENABLE_BIT")
GL_MAP1_GRID_DOMAIN, GL_MAP1_GRID_SEGMENTS = _gl("GL_MAP1_GRID_DOMAIN"), _gl("GL_MAP1_GRID_SEGMENTS")
GL_MAP2_GRID_DOMAIN, GL_MAP2_GRID_SEGMENTS = _gl("GL_MAP2_GRID_DOMAIN"), _gl("GL_MAP2_GRID_SEGMENTS")
GL_MAX_EVAL_ORDER = _gl("GL_MAX_EVAL_ORDER")

# Each target's components and GL's default control point (GL 1.5 table 5.1, section 5.1).
_KINDS = {"VERTEX_3": (0.0, 0.0, 0.0), "VERTEX_4": (0.0, 0.0, 0.0, 1.0), "INDEX": (1.0,),
          "COLOR_4": (1.0, 1.0, 1.0, 1.0), "NORMAL": (0.0, 0.0, 1.0), "TEXTURE_COORD_1": (0.0,),
          "TEXTURE_COORD_2": (0.0, 0.0), "TEXTURE_COORD_3": (0.0, 0.0, 0.0),
          "TEXTURE_COORD_4": (0.0, 0.0, 0.0, 1.0)}
DEFAULT_POINTS = {_gl(f"GL_MAP{d}_{kind}"): point for d in (1, 2) for kind, point in _KINDS.items()}
MAP1_TARGETS = frozenset(_gl(f"GL_MAP1_{kind}") for kind in _KINDS)
MAP2_TARGETS = frozenset(_gl(f"GL_MAP2_{kind}") for kind in _KINDS)
# The enables whose maps reach the frame (the others are gl_classification's harmless ones).
DRAWN = {d: {kind: _gl(f"GL_MAP{d}_{kind}") for kind in ("VERTEX_3", "VERTEX_4", "NORMAL", "COLOR_4")}
         for d in (1, 2)}
CAPABILITIES = frozenset({GL_AUTO_NORMAL, *DRAWN[1].values(), *DRAWN[2].values()})


@dataclass(frozen=True)
class Map:
    """One map as Mesa keeps it: ``points`` (order, dim) or (uorder, vorder, dim) float32."""
    points: np.ndarray
    u1: float = 0.0
    u2: float = 1.0
    v1: float = 0.0
    v2: float = 1.0

    @property
    def du(self) -> F32:
        return F32(1) / (F32(self.u2) - F32(self.u1))

    @property
    def dv(self) -> F32:
        return F32(1) / (F32(self.v2) - F32(self.v1))


@dataclass(frozen=True)
class Grid:
    """glMapGrid's settings; ``du`` as Mesa stores it: (u2 - u1) / n in float32."""
    un: int = 1
    u1: float = 0.0
    u2: float = 1.0
    vn: int = 1
    v1: float = 0.0
    v2: float = 1.0

    @property
    def du(self) -> F32:
        return (F32(self.u2) - F32(self.u1)) / F32(self.un)

    @property
    def dv(self) -> F32:
        return (F32(self.v2) - F32(self.v1)) / F32(self.vn)


def _default_map(target: int) -> Map:
    point = np.asarray(DEFAULT_POINTS[target], F32)
    return Map(point.reshape(1, -1) if target in MAP1_TARGETS else point.reshape(1, 1, -1))


class Evaluators:
    """The evaluator state and entry points of one ``GLLibrary``."""

    def __init__(self, library) -> None:
        self.library = library
        self.state = library.state
        self.maps = {target: _default_map(target) for target in (*MAP1_TARGETS, *MAP2_TARGETS)}
        self.enabled: set[int] = set()
        self.grid1 = Grid()
        self.grid2 = Grid()

    # -- entry points ---------------------------------------------------------------------
    def functions(self) -> dict[str, Callable]:
        emit, library = self.library.emit, self.library

        def map1(name):
            def call(target, u1, u2, stride, order, pointer):
                points = self._control_points(name, target, MAP1_TARGETS, (stride,), (order,), pointer, u1 == u2)
                if points is not None:
                    emit(self._set_map, target, (float(F32(u1)), float(F32(u2)), 0.0, 1.0), points, (order,))
            return call

        def map2(name):
            def call(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, pointer):
                points = self._control_points(name, target, MAP2_TARGETS, (ustride, vstride), (uorder, vorder),
                                              pointer, u1 == u2 or v1 == v2)
                if points is not None:
                    emit(self._set_map, target, tuple(float(F32(x)) for x in (u1, u2, v1, v2)), points,
                         (uorder, vorder))
            return call

        def grid1(name):
            def call(un, u1, u2):
                library.check_finite(name, u1, u2)
                emit(self._set_grid, name, 1, un, float(F32(u1)), float(F32(u2)), 1, 0.0, 1.0)
            return call

        def grid2(name):
            def call(un, u1, u2, vn, v1, v2):
                library.check_finite(name, u1, u2, v1, v2)
                emit(self._set_grid, name, 2, un, float(F32(u1)), float(F32(u2)), vn, float(F32(v1)),
                     float(F32(v2)))
            return call

        def draw(name, run, *args):
            """An evaluator draw: emitted, except into a GL_COMPILE_AND_EXECUTE list (refused)."""
            lists = library.lists
            if lists.recording is not None and lists.execute_while_recording:
                library.refuse(f"{name}: drawing with evaluators into a GL_COMPILE_AND_EXECUTE list (Mesa 22.3 "
                               f"compiles the vertices it evaluates into the list as well: measured, the list then "
                               f"draws them twice and leaves their normals current; GL_COMPILE is modelled) "
                               f"is not modelled")
            emit(run, *args)

        def coord1(name):
            def call(u):
                draw(name, self.eval_coord1, float(F32(u)))
            return call

        def coord2(name):
            def call(u, v):
                draw(name, self.eval_coord2, float(F32(u)), float(F32(v)))
            return call

        def coord_array(name, count):
            def call(pointer):
                values = [float(F32(x)) for x in library.load(name, pointer, count)]
                draw(name, self.eval_coord1 if count == 1 else self.eval_coord2, *values)
            return call

        table = {
            "glMap1f": map1("glMap1f"), "glMap1d": map1("glMap1d"),
            "glMap2f": map2("glMap2f"), "glMap2d": map2("glMap2d"),
            "glMapGrid1f": grid1("glMapGrid1f"), "glMapGrid1d": grid1("glMapGrid1d"),
            "glMapGrid2f": grid2("glMapGrid2f"), "glMapGrid2d": grid2("glMapGrid2d"),
            "glEvalPoint1": lambda i: draw("glEvalPoint1", self.eval_point1, int(i)),
            "glEvalPoint2": lambda i, j: draw("glEvalPoint2", self.eval_point2, int(i), int(j)),
            "glEvalMesh1": lambda mode, i1, i2: draw("glEvalMesh1", self.eval_mesh1, mode, int(i1), int(i2)),
            "glEvalMesh2": lambda mode, i1, i2, j1, j2: draw("glEvalMesh2", self.eval_mesh2, mode, int(i1), int(i2),
                                                            int(j1), int(j2)),
            "glGetMapfv": lambda target, query, pointer: self._get_map("glGetMapfv", target, query, pointer, "f"),
            "glGetMapdv": lambda target, query, pointer: self._get_map("glGetMapdv", target, query, pointer, "d"),
            "glGetMapiv": lambda target, query, pointer: self._get_map("glGetMapiv", target, query, pointer, "i"),
        }
        for suffix in ("f", "d"):
            table[f"glEvalCoord1{suffix}"] = coord1(f"glEvalCoord1{suffix}")
            table[f"glEvalCoord2{suffix}"] = coord2(f"glEvalCoord2{suffix}")
            table[f"glEvalCoord1{suffix}v"] = coord_array(f"glEvalCoord1{suffix}v", 1)
            table[f"glEvalCoord2{suffix}v"] = coord_array(f"glEvalCoord2{suffix}v", 2)
        return table

    def _control_points(self, name, target, targets, strides, orders, pointer, empty_domain) -> tuple | None:
        """The points glMap copies (GL's errors checked first, in Mesa's order), flat float32 values."""
        state = self.state
        if state.inside_begin_end:
            state._error(GL_INVALID_OPERATION, name, "not allowed between glBegin and glEnd")
            return None
        if empty_domain:
            state._error(GL_INVALID_VALUE, name, "the domain is empty (u1 == u2 or v1 == v2)")
            return None
        if any(not 1 <= order <= bezier.MAX_EVAL_ORDER for order in orders):
            state._error(GL_INVALID_VALUE, name, f"order {orders} outside 1..{bezier.MAX_EVAL_ORDER}")
            return None
        if target not in targets:
            state._error(GL_INVALID_ENUM, name, f"invalid target {target:#x}")
            return None
        size = len(DEFAULT_POINTS[target])
        if any(stride < size for stride in strides):
            state._error(GL_INVALID_VALUE, name, f"stride {strides} below the {size} components of a point")
            return None
        if len(orders) == 1:
            offsets = [i * strides[0] for i in range(orders[0])]
        else:
            offsets = [i * strides[0] + j * strides[1] for i in range(orders[0]) for j in range(orders[1])]
        values = self.library.load_finite(name, pointer, max(offsets) + size)
        with np.errstate(over="ignore"):
            return tuple(float(F32(values[offset + k])) for offset in offsets for k in range(size))

    # -- executors (run at the call, or when a display list runs) ---------------------------
    def _set_map(self, target: int, domain: tuple, points: tuple, orders: tuple) -> None:
        if not self.state._outside_begin_end("glMap"):
            return
        self.state.flush_vertices()
        net = np.asarray(points, F32).reshape(*orders, len(DEFAULT_POINTS[target]))
        self.maps[target] = Map(net, *domain)

    def _set_grid(self, name: str, dimension: int, un, u1, u2, vn, v1, v2) -> None:
        if not self.state._outside_begin_end(name):
            return
        if un < 1 or vn < 1:
            self.state._error(GL_INVALID_VALUE, name, f"segments {un}, {vn} below 1")
            return
        self.state.flush_vertices()
        if dimension == 1:
            self.grid1 = Grid(un, u1, u2)
        else:
            self.grid2 = Grid(un, u1, u2, vn, v1, v2)

    def set_enabled(self, cap: int, on: bool, function: str) -> None:
        if not self.state._outside_begin_end(function):
            return
        if (cap in self.enabled) != on:
            self.state.flush_vertices()
            (self.enabled.add if on else self.enabled.discard)(cap)

    def eval_coord1(self, u: float) -> None:
        self._emit_curve(np.array([u], F32))

    def eval_coord2(self, u: float, v: float) -> None:
        self._emit_patch(np.array([u], F32), np.array([v], F32))

    def eval_point1(self, i: int) -> None:
        grid = self.grid1
        self._emit_curve(np.array([F32(i) * grid.du + F32(grid.u1)], F32))

    def eval_point2(self, i: int, j: int) -> None:
        grid = self.grid2
        self._emit_patch(np.array([F32(i) * grid.du + F32(grid.u1)], F32),
                         np.array([F32(j) * grid.dv + F32(grid.v1)], F32))

    def eval_mesh1(self, mode: int, i1: int, i2: int) -> None:
        if not self._mesh_allowed("glEvalMesh1", mode, (GL_POINT, GL_LINE)):
            return
        if not self._vertex_map(1):
            return
        grid = self.grid1
        self.library.context.charge(max(0, i2 - i1 + 1))
        us = _walk(F32(grid.u1) + F32(i1) * grid.du, grid.du, i2 - i1 + 1)
        self._primitive(GL_POINTS if mode == GL_POINT else GL_LINE_STRIP, lambda: self._emit_curve(us))

    def eval_mesh2(self, mode: int, i1: int, i2: int, j1: int, j2: int) -> None:
        if not self._mesh_allowed("glEvalMesh2", mode, (GL_POINT, GL_LINE, GL_FILL)):
            return
        if not self._vertex_map(2):
            return
        grid = self.grid2
        columns, rows = max(0, i2 - i1 + 1), max(0, j2 - j1 + 1)
        self.library.context.charge(2 * columns * rows)
        us = _walk(F32(grid.u1) + F32(i1) * grid.du, grid.du, columns)
        vs = _walk(F32(grid.v1) + F32(j1) * grid.dv, grid.dv, rows)
        if mode == GL_POINT:
            u_all, v_all = np.tile(us, rows), np.repeat(vs, columns)
            self._primitive(GL_POINTS, lambda: self._emit_patch(u_all, v_all))
        elif mode == GL_LINE:
            for v in vs:
                self._primitive(GL_LINE_STRIP, lambda: self._emit_patch(us, np.full(columns, v, F32)))
            for u in us:
                self._primitive(GL_LINE_STRIP, lambda: self._emit_patch(np.full(rows, u, F32), vs))
        else:
            for v in vs[:max(0, j2 - j1)]:
                pair = np.array([v, v + grid.dv], F32)
                self._primitive(GL_TRIANGLE_STRIP, lambda: self._emit_patch(np.repeat(us, 2), np.tile(pair, columns)))

    # -- evaluation -------------------------------------------------------------------------
    def _mesh_allowed(self, name: str, mode: int, modes: tuple) -> bool:
        state = self.state
        if state.inside_begin_end:
            self.library.refuse(f"{name} between glBegin and glEnd: Mesa's result there is not modelled",
                                approximable=False)
            return False
        if mode not in modes:
            state._error(GL_INVALID_ENUM, name, f"invalid mode {mode:#x}")
            return False
        return True

    def _primitive(self, mode: int, vertices: Callable) -> None:
        drawing = self.library.drawing
        drawing.begin(mode)
        vertices()
        drawing.end()

    def _vertex_map(self, dimension: int) -> Map | None:
        maps = DRAWN[dimension]
        for kind in ("VERTEX_4", "VERTEX_3"):
            if maps[kind] in self.enabled:
                return self.maps[maps[kind]]
        return None

    def _attribute_map(self, dimension: int, kind: str) -> Map | None:
        target = DRAWN[dimension][kind]
        return self.maps[target] if target in self.enabled else None

    def _emit_curve(self, u: np.ndarray) -> None:
        vertex_map = self._vertex_map(1)
        if vertex_map is None:
            return
        color_map, normal_map = self._attribute_map(1, "COLOR_4"), self._attribute_map(1, "NORMAL")
        colors = None if color_map is None else bezier.horner_curve(list(color_map.points), _local(u, color_map))
        normals = None if normal_map is None else bezier.horner_curve(list(normal_map.points), _local(u, normal_map))
        positions = bezier.horner_curve(list(vertex_map.points), _local(u, vertex_map))
        self._emit(positions, colors, normals)

    def _emit_patch(self, u: np.ndarray, v: np.ndarray) -> None:
        vertex_map = self._vertex_map(2)
        if vertex_map is None:
            return
        color_map, normal_map = self._attribute_map(2, "COLOR_4"), self._attribute_map(2, "NORMAL")

        def evaluate(map_: Map) -> np.ndarray:
            return bezier.horner_patch(map_.points, _local(u, map_), _local(v, map_, second=True))

        colors = None if color_map is None else evaluate(color_map)
        normals = None if normal_map is None else evaluate(normal_map)
        if GL_AUTO_NORMAL in self.enabled and min(vertex_map.points.shape[:2]) < 2:
            self.library.refuse("glEvalCoord2f: GL_AUTO_NORMAL with a vertex map of order 1 (where Mesa's de "
                                "Casteljau reads past the map's control points) is not modelled")
        if GL_AUTO_NORMAL in self.enabled and min(vertex_map.points.shape[:2]) >= 2:
            positions, du, dv = bezier.de_casteljau_patch(vertex_map.points, _local(u, vertex_map),
                                                          _local(v, vertex_map, second=True))
            normals = bezier.auto_normals(positions, du, dv)
        else:
            positions = evaluate(vertex_map)
        self._emit(positions, colors, normals)

    def _emit(self, positions: np.ndarray, colors, normals) -> None:
        """The evaluated vertices through glVertex, each with its evaluated attributes; the
        current colour and normal are put back afterwards, as Mesa restores its vertex."""
        state = self.state
        if not np.isfinite(positions).all():
            raise ScriptError("an evaluator produced a NaN or infinite vertex (Mesa would draw garbage from it)")
        saved_color, saved_normal = state.current_color, state.current_normal
        if positions.shape[1] == 3:
            positions = np.concatenate([positions, np.ones((len(positions), 1), F32)], axis=1)
        rows = positions.tolist()
        color_rows = None if colors is None else colors.tolist()
        normal_rows = None if normals is None else normals.tolist()
        for index, position in enumerate(rows):
            if color_rows is not None:
                state.color_f32(*color_rows[index])
            if normal_rows is not None:
                state.normal_f32(*normal_rows[index])
            state.vertex(*position)
        state.current_color, state.current_normal = saved_color, saved_normal

    # -- queries and the attribute stack ------------------------------------------------------
    def _get_map(self, name: str, target: int, query: int, pointer, kind: str) -> None:
        state = self.state
        if state.inside_begin_end:
            state._error(GL_INVALID_OPERATION, name, "not allowed between glBegin and glEnd")
            return
        map_ = self.maps.get(target)
        if map_ is None:
            state._error(GL_INVALID_ENUM, name, f"invalid target {target:#x}")
            return
        two = target in MAP2_TARGETS
        if query == GL_COEFF:
            values = [float(x) for x in map_.points.reshape(-1)]
        elif query == GL_ORDER:
            values = [float(n) for n in map_.points.shape[:2 if two else 1]]
        elif query == GL_DOMAIN:
            values = [map_.u1, map_.u2, map_.v1, map_.v2] if two else [map_.u1, map_.u2]
        else:
            state._error(GL_INVALID_ENUM, name, f"invalid query {query:#x}")
            return
        if kind == "i":
            values = [_lround(x) for x in values]
        self.library.store(name, pointer, values)

    def is_enabled(self, cap: int) -> bool | None:
        """Whether an evaluator capability is on (None: not one of them)."""
        return (cap in self.enabled) if cap in CAPABILITIES else None

    def query(self, pname: int) -> list[tuple[float, str]] | None:
        """glGet's answer for the evaluator parameters (None: not one of them)."""
        if pname in CAPABILITIES:
            return [(int(pname in self.enabled), "bool")]
        one, two = self.grid1, self.grid2
        answers = {GL_MAP1_GRID_DOMAIN: lambda: [(one.u1, "float"), (one.u2, "float")],
                   GL_MAP1_GRID_SEGMENTS: lambda: [(one.un, "int")],
                   GL_MAP2_GRID_DOMAIN: lambda: [(x, "float") for x in (two.u1, two.u2, two.v1, two.v2)],
                   GL_MAP2_GRID_SEGMENTS: lambda: [(two.un, "int"), (two.vn, "int")],
                   GL_MAX_EVAL_ORDER: lambda: [(bezier.MAX_EVAL_ORDER, "int")]}
        produce = answers.get(pname)
        return None if produce is None else produce()

    def save(self) -> tuple:
        return set(self.enabled), self.grid1, self.grid2

    def restore(self, saved: tuple, mask: int) -> None:
        """glPopAttrib: GL_EVAL_BIT restores the enables and the grids, GL_ENABLE_BIT the enables."""
        enabled, grid1, grid2 = saved
        if mask & (GL_EVAL_BIT | GL_ENABLE_BIT):
            self.enabled = set(enabled)
        if mask & GL_EVAL_BIT:
            self.grid1, self.grid2 = grid1, grid2


def _walk(start: F32, step: F32, count: int) -> np.ndarray:
    """``start``, then ``+= step`` in float32, ``count`` values (Mesa's grid loop)."""
    out = np.empty(max(count, 0), F32)
    value = F32(start)
    with np.errstate(over="ignore", invalid="ignore"):
        for index in range(len(out)):
            out[index] = value
            value = F32(value + step)
    return out


def _local(coordinate: np.ndarray, map_: Map, second: bool = False) -> np.ndarray:
    """The map's parameter for a coordinate: (u - u1) * du in float32."""
    with np.errstate(over="ignore", invalid="ignore"):
        if second:
            return ((coordinate - F32(map_.v1)) * map_.dv).astype(F32)
        return ((coordinate - F32(map_.u1)) * map_.du).astype(F32)


def _lround(value: float) -> int:
    """C's lroundf: halves away from zero."""
    if value != value:
        return 0
    magnitude = int(abs(value) + 0.5)
    return -magnitude if value < 0 else magnitude
