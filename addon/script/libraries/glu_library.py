"""The GLU library a script calls: viewing transforms and quadrics.

gluLookAt, gluPerspective and gluOrtho2D multiply the current matrix as Mesa's
GLU does (through ``GLState``); inside a display list they are compiled like
the glMultMatrix GLU would send. gluLookAt applied to an identity modelview is
also remembered as the scene's viewing transform (``GLLibrary.view``).

Quadrics are opaque handles holding the shapes module's ``Quadric`` settings;
gluSphere, gluCylinder, gluDisk and gluPartialDisk draw through ``shape_gl``, so
their glBegin/glNormal/glVertex calls are recorded like any other while a
display list is compiled. The tessellator is ``glu_tessellator``'s. Everything else GLU
declares (NURBS, mipmaps, picking) is a ScriptError naming the call. gluProject and gluUnProject
compute in double precision, as GLU does.
"""
from __future__ import annotations

import re
from typing import Callable

import numpy as np

from ...gl.matrices import from_gl_array
from .declarations import declared_functions
from .gl_entry_points import TEXTURES
from .gl_library import GLLibrary
from .gl_values import c_string
from .glu_tessellator import GLUTessellator
from ..runtime.interface import ScriptError
from .shape_gl import draw_shape, shapes_module

GLU_SMOOTH, GLU_FLAT, GLU_NONE = 100000, 100001, 100002
GLU_OUTSIDE, GLU_INSIDE = 100020, 100021
GLU_POINT, GLU_LINE, GLU_FILL, GLU_SILHOUETTE = 100010, 100011, 100012, 100013

GLU_ERROR_STRINGS = {0: "no error", 0x0500: "invalid enumerant", 0x0501: "invalid value",
                     0x0502: "invalid operation", 0x0503: "stack overflow", 0x0504: "stack underflow",
                     0x0505: "out of memory", 100900: "invalid enumerant", 100901: "invalid value",
                     100902: "out of memory", 100904: "invalid operation"}

_REJECTED = [
    (r"gluBuild\w*Mipmap\w*|gluScaleImage", TEXTURES),
    (r"gluPickMatrix", "selection mode is outside what Legacy GL Lighting imports"),
    (r"glu\w*(Nurbs|Curve|Surface|Trim|PwlCurve|SamplingMatrices)\w*|gluLoadSamplingMatrices",
     "NURBS are outside what Legacy GL Lighting imports"),
]


def project_point(point, model, proj, viewport) -> tuple | None:
    """gluProject in double precision: object → window coordinates; None where w is 0."""
    clip = from_gl_array(proj) @ (from_gl_array(model) @ np.array([*point, 1.0]))
    if clip[3] == 0.0:
        return None
    ndc = clip[:3] / clip[3]
    x, y, width, height = viewport
    return ((ndc[0] * 0.5 + 0.5) * width + x, (ndc[1] * 0.5 + 0.5) * height + y, ndc[2] * 0.5 + 0.5)


def unproject_point(window, model, proj, viewport) -> tuple | None:
    """gluUnProject: window → object coordinates; None for a singular matrix or w of 0."""
    x, y, width, height = viewport
    if width == 0 or height == 0:
        return None
    combined = from_gl_array(proj) @ from_gl_array(model)
    if not np.isfinite(combined).all() or abs(np.linalg.det(combined)) == 0.0:
        return None
    ndc = np.array([(window[0] - x) / width * 2.0 - 1.0, (window[1] - y) / height * 2.0 - 1.0,
                    window[2] * 2.0 - 1.0, 1.0])
    point = np.linalg.inv(combined) @ ndc
    if point[3] == 0.0:
        return None
    return tuple(float(v) for v in point[:3] / point[3])


class QuadricHandle:
    """What gluNewQuadric returns to the script."""

    def __init__(self, settings) -> None:
        self.settings = settings
        self.deleted = False

    def __repr__(self) -> str:
        return "<GLUquadric>"


class GLULibrary:
    def __init__(self, gl: GLLibrary) -> None:
        self.gl = gl
        self.functions: dict[str, Callable] = {}
        for name in declared_functions("glu.h"):
            self.functions[name] = self._rejected(name, next(
                (reason for pattern, reason in _REJECTED if re.fullmatch(pattern, name)),
                "not supported by the importer (outside the GL 1.x lighting and geometry subset)"))
        self.functions.update(self._implemented())
        self.functions.update(GLUTessellator(gl).functions())

    def _rejected(self, name: str, reason: str) -> Callable:
        def call(*args):
            raise ScriptError(f"{name}: {reason}")
        return call

    def _quadric(self, function: str, handle) -> QuadricHandle:
        if handle is None:
            raise ScriptError(f"{function}: the quadric is NULL (did gluNewQuadric fail or was it never called?)")
        if not isinstance(handle, QuadricHandle):
            raise ScriptError(f"{function}: the first argument is not a quadric from gluNewQuadric")
        if handle.deleted:
            raise ScriptError(f"{function}: the quadric was deleted with gluDeleteQuadric")
        return handle

    def _implemented(self) -> dict[str, Callable]:
        gl = self.gl
        state, emit, check = gl.state, gl.emit, gl.check_finite

        def look_at(*args):
            check("gluLookAt", *args)
            emit(gl.look_at, *args)

        def perspective(fovy, aspect, near, far):
            check("gluPerspective", fovy, aspect, near, far)
            emit(state.gluPerspective, fovy, aspect, near, far)

        def ortho2d(left, right, bottom, top):
            check("gluOrtho2D", left, right, bottom, top)
            emit(state.gluOrtho2D, left, right, bottom, top)

        def new_quadric():
            return QuadricHandle(shapes_module().Quadric())

        def delete_quadric(handle):
            if handle is not None:
                self._quadric("gluDeleteQuadric", handle).deleted = True

        def setter(function, field, allowed):
            def call(handle, value):
                quadric = self._quadric(function, handle)
                if value not in allowed:
                    gl.warn_once(f"{function}: invalid value {value} ignored (GLU_INVALID_ENUM)")
                    return
                setattr(quadric.settings, field, value)
            return call

        def texture(handle, flag):
            quadric = self._quadric("gluQuadricTexture", handle)
            quadric.settings.texture = bool(flag)
            if flag:
                gl.warn_once("gluQuadricTexture ignored: texture coordinates are not imported")

        def callback(handle, which, function):
            self._quadric("gluQuadricCallback", handle)
            gl.warn_once("gluQuadricCallback ignored: GLU errors are reported in the import log instead")

        def drawer(function, shape_name):
            def call(handle, *args):
                quadric = self._quadric(function, handle)
                check(function, *args)
                draw = getattr(shapes_module(), shape_name)
                draw_shape(gl, lambda shape_gl, *a: draw(shape_gl, quadric.settings, *a), *args)
            return call

        def error_string(code):
            text = GLU_ERROR_STRINGS.get(code)
            return None if text is None else c_string(text)

        def get_string(name):
            text = {100800: "1.3", 100801: ""}.get(name)   # GLU_VERSION, GLU_EXTENSIONS
            return None if text is None else c_string(text)

        load = gl.load

        def store(function, pointer, value):
            gl.store(function, pointer, [value])

        def project(x, y, z, model, proj, view, win_x, win_y, win_z):
            window = project_point((x, y, z), load("gluProject", model, 16), load("gluProject", proj, 16),
                                   load("gluProject", view, 4, True))
            if window is None:
                return 0
            for pointer, value in zip((win_x, win_y, win_z), window):
                store("gluProject", pointer, value)
            return 1

        def unproject(x, y, z, model, proj, view, obj_x, obj_y, obj_z):
            point = unproject_point((x, y, z), load("gluUnProject", model, 16),
                                    load("gluUnProject", proj, 16), load("gluUnProject", view, 4, True))
            if point is None:
                return 0
            for pointer, value in zip((obj_x, obj_y, obj_z), point):
                store("gluUnProject", pointer, value)
            return 1

        return {
            "gluErrorString": error_string, "gluGetString": get_string,
            "gluProject": project, "gluUnProject": unproject,
            "gluLookAt": look_at, "gluPerspective": perspective, "gluOrtho2D": ortho2d,
            "gluNewQuadric": new_quadric, "gluDeleteQuadric": delete_quadric,
            "gluQuadricNormals": setter("gluQuadricNormals", "normals", (GLU_SMOOTH, GLU_FLAT, GLU_NONE)),
            "gluQuadricOrientation": setter("gluQuadricOrientation", "orientation", (GLU_OUTSIDE, GLU_INSIDE)),
            "gluQuadricDrawStyle": setter("gluQuadricDrawStyle", "draw_style",
                                          (GLU_POINT, GLU_LINE, GLU_FILL, GLU_SILHOUETTE)),
            "gluQuadricTexture": texture, "gluQuadricCallback": callback,
            "gluSphere": drawer("gluSphere", "glu_sphere"),
            "gluCylinder": drawer("gluCylinder", "glu_cylinder"),
            "gluDisk": drawer("gluDisk", "glu_disk"),
            "gluPartialDisk": drawer("gluPartialDisk", "glu_partial_disk"),
        }
