"""The GL library's drawing calls: glBegin/glEnd, and every glVertex, glNormal, glColor
and glRect variant, converting each argument type as GL does.

Speed: the vertex, normal and colour entry points are closures that test one
attribute (is a list being compiled?) and call the state's fast setters; GL's
float parameters arrive already rounded to float32, so they are stored as given.

Two departures from GL, both errors GL would let pass silently: a nested glBegin
is a ScriptError, and so is a primitive with a NaN or infinite vertex, normal or
colour (Mesa would draw garbage from it), reported at its glEnd.
"""
from __future__ import annotations

from typing import Callable

import numpy as np

from ...gl.enums import GL_INVALID_OPERATION, GL_QUADS
from .gl_values import COMPONENT_TO_FLOAT, round3, round4
from .gl_vertex_loop import VertexLoop
from ..runtime.interface import ScriptError


class DrawingCalls:
    """The drawing entry points of one ``GLLibrary``."""

    def __init__(self, library) -> None:
        self.state, self.lists, self.emit = library.state, library.lists, library.emit
        self._load, self._check_finite = library.load, library.check_finite
        self.compile_begin_open = False     # GL_COMPILE: the list being compiled has an open glBegin
        self.vertex_loop: VertexLoop | None = None

    def functions(self) -> dict[str, Callable]:
        state, lists = self.state, self.lists
        vertex, normal, color = state.vertex, state.normal_f32, state.color_f32
        record = lists.record
        table: dict[str, Callable] = {}

        def begin(mode):
            if lists.recording is not None:
                if self.compile_begin_open and not lists.execute_while_recording:
                    raise ScriptError("glBegin inside glBegin/glEnd (the display list being compiled "
                                      "already has an open glBegin)")
                self.compile_begin_open = True
                record(self.begin, (mode,))
                if not lists.execute_while_recording:
                    return
            self.begin(mode)

        def end():
            if lists.recording is not None:
                self.compile_begin_open = False
                record(self.end, ())
                if not lists.execute_while_recording:
                    return
            self.end()

        table["glBegin"], table["glEnd"] = begin, end

        # glVertex: the hot path. Four fixed-arity closures per component type.
        def vertex2(convert):
            if convert is float:
                def call(x, y):
                    if lists.recording is None:
                        vertex(x, y, 0.0, 1.0)
                    else:
                        self.emit(vertex, x, y, 0.0, 1.0)
            else:
                def call(x, y):
                    self.emit(vertex, float(x), float(y), 0.0, 1.0)
            return call

        def vertex3(convert):
            if convert is float:
                def call(x, y, z):
                    if lists.recording is None:
                        vertex(x, y, z, 1.0)
                    else:
                        self.emit(vertex, x, y, z, 1.0)
            else:
                def call(x, y, z):
                    self.emit(vertex, float(x), float(y), float(z), 1.0)
            return call

        def vertex4(convert):
            def call(x, y, z, w):
                if lists.recording is None:
                    vertex(float(x), float(y), float(z), float(w))
                else:
                    self.emit(vertex, float(x), float(y), float(z), float(w))
            return call

        def vertex_array(name, count):
            integers = name[-2] in "is"

            def call(pointer):
                values = [float(v) for v in self._load(name, pointer, count, integers)]
                values += [0.0, 1.0][len(values) - 2:] if count < 4 else []
                self.emit(vertex, *values)
            return call

        for suffix in ("f", "d", "i", "s"):
            convert = float if suffix in "fd" else int
            table[f"glVertex2{suffix}"] = vertex2(convert)
            table[f"glVertex3{suffix}"] = vertex3(convert)
            table[f"glVertex4{suffix}"] = vertex4(convert)
            for count in (2, 3, 4):
                table[f"glVertex{count}{suffix}v"] = vertex_array(f"glVertex{count}{suffix}v", count)

        # glNormal3: float arrives as float32; others convert as GL does.
        def normal3(suffix):
            if suffix == "f":
                def call(x, y, z):
                    if lists.recording is None:
                        normal(x, y, z)
                    else:
                        self.emit(normal, x, y, z)
            elif suffix == "d":
                def call(x, y, z):
                    self.emit(normal, *round3(x, y, z))
            else:
                convert = COMPONENT_TO_FLOAT[suffix]

                def call(x, y, z):
                    self.emit(normal, convert(x), convert(y), convert(z))
            return call

        def normal_array(suffix):
            name = f"glNormal3{suffix}v"
            convert = COMPONENT_TO_FLOAT[suffix] if suffix not in "fd" else None

            def call(pointer):
                x, y, z = self._load(name, pointer, 3, integers=convert is not None)
                self.emit(normal, *(round3(x, y, z) if convert is None else map(convert, (x, y, z))))
            return call

        for suffix in ("f", "d", "b", "s", "i"):
            table[f"glNormal3{suffix}"] = normal3(suffix)
            table[f"glNormal3{suffix}v"] = normal_array(suffix)
        # A vectorised loop's glNormal3f/glVertex2f/glVertex3f calls, recorded at once (the
        # interpreter finds it under interface.VERTEX_LOOP among the libraries)
        self.vertex_loop = VertexLoop(state, lists, table)

        # glColor: {3,4} × every component type, GL's integer → float mapping.
        def color3(suffix):
            if suffix == "f":
                def call(r, g, b):
                    if lists.recording is None:
                        color(r, g, b, 1.0)
                    else:
                        self.emit(color, r, g, b, 1.0)
            elif suffix == "d":
                def call(r, g, b):
                    self.emit(color, *round3(r, g, b), 1.0)
            else:
                convert = COMPONENT_TO_FLOAT[suffix]

                def call(r, g, b):
                    self.emit(color, convert(r), convert(g), convert(b), 1.0)
            return call

        def color4(suffix):
            if suffix == "f":
                def call(r, g, b, a):
                    if lists.recording is None:
                        color(r, g, b, a)
                    else:
                        self.emit(color, r, g, b, a)
            elif suffix == "d":
                def call(r, g, b, a):
                    self.emit(color, *round4(r, g, b, a))
            else:
                convert = COMPONENT_TO_FLOAT[suffix]

                def call(r, g, b, a):
                    self.emit(color, convert(r), convert(g), convert(b), convert(a))
            return call

        def color_array(suffix, count):
            name = f"glColor{count}{suffix}v"
            convert = COMPONENT_TO_FLOAT[suffix] if suffix not in "fd" else None

            def call(pointer):
                values = self._load(name, pointer, count, integers=convert is not None)
                values = (round4(*values, 1.0)[:count] if count == 3 else round4(*values)) \
                    if convert is None else tuple(convert(v) for v in values)
                self.emit(color, *values, *((1.0,) if count == 3 else ()))
            return call

        for suffix in ("f", "d", "b", "ub", "s", "us", "i", "ui"):
            table[f"glColor3{suffix}"] = color3(suffix)
            table[f"glColor4{suffix}"] = color4(suffix)
            table[f"glColor3{suffix}v"] = color_array(suffix, 3)
            table[f"glColor4{suffix}v"] = color_array(suffix, 4)

        # glRect: a quad in the z = 0 plane (Mesa draws it as GL_QUADS).
        def rect(name):
            def call(x1, y1, x2, y2):
                self._check_finite(name, x1, y1, x2, y2)
                self.emit(self.rect, float(x1), float(y1), float(x2), float(y2))
            return call

        def rect_array(name):
            def call(first, second):
                (x1, y1), (x2, y2) = self._load(name, first, 2), self._load(name, second, 2)
                self.emit(self.rect, float(x1), float(y1), float(x2), float(y2))
            return call

        for suffix in ("f", "d", "i", "s"):
            table[f"glRect{suffix}"] = rect(f"glRect{suffix}")
            table[f"glRect{suffix}v"] = rect_array(f"glRect{suffix}v")
        return table

    def begin(self, mode: int) -> None:
        state = self.state
        if state.inside_begin_end:
            where = ":".join(str(p) for p in state._open.position) if state._open.position else "?"
            raise ScriptError(f"glBegin inside glBegin/glEnd (the primitive begun at {where} has no glEnd yet)")
        state.glBegin(mode)

    def end(self) -> None:
        state = self.state
        count = len(state.primitives)
        state.glEnd()
        if len(state.primitives) > count:
            primitive = state.primitives[-1]
            for label, values in (("vertex", primitive.positions), ("normal", primitive.normals),
                                  ("colour", primitive.colors)):
                if values.size and not np.isfinite(values).all():
                    row = int(np.nonzero(~np.isfinite(values).all(axis=1))[0][0])
                    del state.primitives[-1]
                    raise ScriptError(f"glEnd: {label} {row} of this primitive is NaN or infinite "
                                      f"({values[row].tolist()}); the primitive is not drawn")

    def rect(self, x1, y1, x2, y2) -> None:
        state = self.state
        if state.inside_begin_end:
            state._error(GL_INVALID_OPERATION, "glRect", "not allowed between glBegin and glEnd")
            return
        state.glBegin(GL_QUADS)
        for x, y in ((x1, y1), (x2, y1), (x2, y2), (x1, y2)):
            state.vertex(x, y, 0.0, 1.0)
        state.glEnd()
