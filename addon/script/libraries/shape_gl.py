"""How GLUT's and GLU's shapes (the ``shapes`` package) draw into a script's GL.

``draw_shape(gl, draw, *args)`` runs one shape function onto a ``ShapeGL``: the
script's own glBegin/glEnd/glNormal3f/glVertex3f entry points, so that a shape drawn
while a display list is compiled is recorded like any other calls.

Three things freeglut does beyond its vertices are kept:

* freeglut draws with vertex arrays, which leave GL's current normal as it was, drawn
  directly or from a display list (Mesa, measured by the shape tests). Drawn
  directly, the shape reads ``current_normal`` and sends it back afterwards. While a
  list is compiled the normal at compile time means nothing: the list instead gets
  an entry that notes the normal when the list runs and one that puts it back;
* where freeglut's normals are NaN (0/0 at the teaspoon's degenerate patch corners, on
  the sides of a cone of base and height 0) the shape sends a zero normal instead: Mesa
  lights a NaN normal as a zero one (ambient and emission only; measured by the shape
  tests), and the importer refuses NaN from the script itself;
* the teapot keeps the normals of its first size per GL context, so every
  ``ShapeGL`` of one import names the same ``shape_context``: the ``GLLibrary``.
"""
from __future__ import annotations

from typing import Callable

from ..runtime.interface import ScriptError


class ShapeGL:
    """What shape code draws with, routed through the script's GL entry points; counts
    vertices so the call can be charged to the step budget. The shapes module hands over
    values already rounded to float32 (its contract), as the interpreter does for a
    script's calls."""

    def __init__(self, gl) -> None:
        functions = gl.functions
        self.glBegin = functions["glBegin"]
        self.glEnd = functions["glEnd"]
        self._normal = functions["glNormal3f"]
        self._vertex = functions["glVertex3f"]
        self._gl = gl
        self.shape_context = gl
        self.vertices = 0
        self._normal_at_playback: list = []   # filled by the list entry that notes it
        self.keeps_normal_in_list = False

    def glNormal3f(self, x, y, z) -> None:
        if x != x or y != y or z != z:
            x = y = z = 0.0   # a NaN normal, lit as a zero one (see the module docstring)
        self._normal(x, y, z)

    def glVertex3f(self, x, y, z) -> None:
        self.vertices += 1
        self._vertex(x, y, z)

    @property
    def current_normal(self) -> tuple | None:
        """The normal a vertex-array shape sends back when it is done. Read only by such a
        shape, before its first call; while a list is compiled it is None (nothing to send
        back then) and the list gets the entry that notes the normal when it runs."""
        gl = self._gl
        if gl.lists.recording is None:
            return gl.state.current_normal
        self.keeps_normal_in_list = True
        gl.emit(self._note_normal)
        return None

    def _note_normal(self) -> None:
        self._normal_at_playback[:] = [self._gl.state.current_normal]

    def _restore_noted_normal(self) -> None:
        self._gl.state.normal_f32(*self._normal_at_playback[0])

    def finish(self) -> None:
        """After the shape: a list being compiled gets the entry restoring the noted normal."""
        if self.keeps_normal_in_list:
            self._gl.emit(self._restore_noted_normal)


def draw_shape(gl, draw: Callable, *args) -> None:
    """Runs a shape function (``draw(shape_gl, *args)``) and charges its vertices."""
    shape_gl = ShapeGL(gl)
    draw(shape_gl, *args)
    shape_gl.finish()
    gl.context.charge(shape_gl.vertices)


def shapes_module():
    """The shape geometry (the ``shapes`` package), imported when first drawn."""
    try:
        from . import shapes
    except ImportError as error:  # the package is part of the add-on; missing means a broken install
        raise ScriptError(f"the shape library is not available ({error})") from None
    return shapes
