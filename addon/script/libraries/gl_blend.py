"""Blending the importer models, and when: the rule ``gl_unmodelled`` asks at each draw.

GL blends each fragment into the 8-bit frame in drawing order: with glBlendFunc(GL_SRC_ALPHA,
GL_ONE_MINUS_SRC_ALPHA) frame = a·C + (1 − a)·frame, with (GL_ONE, GL_ONE) frame = C + frame
(clamped), where C is the fragment's colour (after fog) and a its alpha, the lit diffuse alpha
(the current colour's alpha with lighting off). Blender gives a material radiance a·C and
transmittance 1 − a (or C and 1): Cycles composites what its ray passes through, EEVEE's
"Blended" surfaces are composited over the opaque depth buffer, sorted per object. Both are
GL's result exactly where each pixel gets at most one blended fragment, on top of what was
drawn opaque before it. So a draw with blending on is modelled when

* the factors are one of those two pairs and the equation GL_FUNC_ADD;
* it draws filled polygons (blended points and lines are refused);
* none of its pixels is covered twice by blended triangles (``blend_coverage``: this primitive's
  own, or those of an earlier blended primitive of the frame), since there GL's order and its
  depth test decide, which neither engine follows (EEVEE sorts objects, not fragments, and
  Cycles shows every layer while GL's depth test would have rejected the later, farther ones);
* nothing is drawn opaque after it (GL's depth test would hide the later geometry behind the
  blended fragment, while Blender shows it through).

Everything else with GL_BLEND on and factors other than GL_ONE, GL_ZERO is refused at the draw.
Frame rounding: GL rounds the frame to 8 bits before it blends into it, Blender once at the
end; over one layer the difference is under half a level times (1 − a).
"""
from __future__ import annotations

import numpy as np

from ...scene.blend_coverage import coverage
from .declarations import header_constant


def _gl(name: str) -> int:
    return header_constant("gl.h", name)


ALPHA, ADD = "ALPHA", "ADD"   # Primitive.blend: the modelled factor pairs
MODELLED_FACTORS = {(_gl("GL_SRC_ALPHA"), _gl("GL_ONE_MINUS_SRC_ALPHA")): ALPHA, (_gl("GL_ONE"), _gl("GL_ONE")): ADD}


class BlendedFrame:
    """The blended pixels of the frame being drawn (reset when a new frame starts)."""

    def __init__(self) -> None:
        self._frame = None
        self.covered: np.ndarray | None = None
        self.first_blended = None     # the first blended primitive of the frame
        self.first_setting = None     # the glBlendFunc setting it was drawn with

    def _for(self, frame: list) -> None:
        if self._frame is not frame:
            self._frame, self.covered, self.first_blended, self.first_setting = frame, None, None, None

    def blended_before(self, frame: list):
        """The first primitive drawn blended in ``frame`` before now, or None."""
        self._for(frame)
        return self.first_blended

    def add(self, frame: list, primitive, viewport, setting) -> tuple[int, int] | None:
        """Adds a blended primitive's pixels; the first (x, y) covered twice, or None."""
        self._for(frame)
        size = (max(viewport[0] + viewport[2], 1), max(viewport[1] + viewport[3], 1))
        counts = coverage(primitive, viewport, size)
        if self.covered is None or self.covered.shape != counts.shape:
            self.covered = np.zeros_like(counts)
        twice = (counts > 1) | ((counts > 0) & (self.covered > 0))
        self.covered += counts
        if self.first_blended is None:
            self.first_blended, self.first_setting = primitive, setting
        if twice.any():
            y, x = np.argwhere(twice)[0]
            return int(x), int(y)
        return None
