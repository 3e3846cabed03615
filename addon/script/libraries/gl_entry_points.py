"""Which GL entry points and capabilities the importer models, and how the rest answer.

Every entry point <GL/gl.h> declares is one of: implemented (``gl_library`` and its
parts); ignored with a warning, because it changes neither lighting nor geometry
(``IGNORED``, ``IGNORED_PATTERN``); rejected with a ScriptError naming the family
it belongs to and why (``REJECTED_FAMILIES``); or else unsupported, a ScriptError
that says so. ``unmodelled_entry_point`` builds the callable for the last three.

Capabilities likewise: the ones the GL state models (lights and
``STATE_CAPABILITIES``), cosmetic ones that are tracked but change nothing
(``COSMETIC_CAPABILITIES``: enabling one warns), and textures and clip planes,
which are refused.
"""
from __future__ import annotations

import re
from typing import Callable

from ...gl.enums import (GL_COLOR_MATERIAL, GL_CULL_FACE, GL_DEPTH_TEST, GL_LIGHT0, GL_LIGHTING, GL_NORMALIZE,
                         GL_RESCALE_NORMAL, MAX_LIGHTS)
from ..runtime.interface import ScriptError

# Enumerants beyond lighting (values of <GL/gl.h>).
GL_FILL = 0x1B02
GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D = 0x0DE0, 0x0DE1, 0x806F
GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q = 0x0C60, 0x0C61, 0x0C62, 0x0C63
GL_TEXTURE_CUBE_MAP = 0x8513
GL_CLIP_PLANE0 = 0x3000
CLIP_PLANES = 6
GL_DITHER = 0x0BD0
# Capabilities that change neither lighting nor geometry: enabling one is a warning.
COSMETIC_CAPABILITIES = {
    0x0B10: "GL_POINT_SMOOTH", 0x0B20: "GL_LINE_SMOOTH", 0x0B24: "GL_LINE_STIPPLE",
    0x0B41: "GL_POLYGON_SMOOTH", 0x0B42: "GL_POLYGON_STIPPLE", 0x0BC0: "GL_ALPHA_TEST",
    GL_DITHER: "GL_DITHER", 0x0BE2: "GL_BLEND", 0x0BF1: "GL_INDEX_LOGIC_OP", 0x0BF2: "GL_COLOR_LOGIC_OP",
    0x0C11: "GL_SCISSOR_TEST", 0x0B90: "GL_STENCIL_TEST", 0x0B60: "GL_FOG",
    0x2A01: "GL_POLYGON_OFFSET_LINE", 0x2A02: "GL_POLYGON_OFFSET_POINT", 0x8037: "GL_POLYGON_OFFSET_FILL",
    0x0D80: "GL_AUTO_NORMAL", 0x809D: "GL_MULTISAMPLE", 0x809E: "GL_SAMPLE_ALPHA_TO_COVERAGE",
    0x809F: "GL_SAMPLE_ALPHA_TO_ONE", 0x80A0: "GL_SAMPLE_COVERAGE",
    **{base + i: f"GL_MAP{dimension}_{n}" for dimension, base in ((1, 0x0D90), (2, 0x0DB0))
       for i, n in enumerate(("COLOR_4", "INDEX", "NORMAL", "TEXTURE_COORD_1", "TEXTURE_COORD_2",
                              "TEXTURE_COORD_3", "TEXTURE_COORD_4", "VERTEX_3", "VERTEX_4"))},
}
TEXTURE_CAPABILITIES = {GL_TEXTURE_1D: "GL_TEXTURE_1D", GL_TEXTURE_2D: "GL_TEXTURE_2D",
                        GL_TEXTURE_3D: "GL_TEXTURE_3D", GL_TEXTURE_CUBE_MAP: "GL_TEXTURE_CUBE_MAP",
                        GL_TEXTURE_GEN_S: "GL_TEXTURE_GEN_S", GL_TEXTURE_GEN_T: "GL_TEXTURE_GEN_T",
                        GL_TEXTURE_GEN_R: "GL_TEXTURE_GEN_R", GL_TEXTURE_GEN_Q: "GL_TEXTURE_GEN_Q"}
STATE_CAPABILITIES = {GL_LIGHTING, GL_COLOR_MATERIAL, GL_NORMALIZE, GL_RESCALE_NORMAL,
                      GL_CULL_FACE, GL_DEPTH_TEST}

TEXTURES = "textures are outside what Legacy GL Lighting imports"
CLIP_PLANES_REFUSED = "user clip planes are outside what Legacy GL Lighting imports"
REJECTED_FAMILIES = [
    (r"glTex(Gen|Env|Parameter|Image|SubImage)\w*|glGetTex\w*|glCopyTex\w*|glCompressedTex\w*|"
     r"glGetCompressedTexImage|gl(Gen|Delete|Bind|Prioritize)Textures?|glAreTexturesResident|"
     r"glIsTexture|gl(Client)?ActiveTexture", TEXTURES),
    (r"gl(Read|Draw|Copy)Pixels", "reading, drawing and copying pixels is outside what Legacy GL Lighting imports"),
    (r"glSelectBuffer|glRenderMode|glInitNames|glLoadName|glPushName|glPopName",
     "selection mode is outside what Legacy GL Lighting imports"),
    (r"glFeedbackBuffer|glPassThrough", "feedback mode is outside what Legacy GL Lighting imports"),
    (r"glAccum|glClearAccum", "the accumulation buffer is outside what Legacy GL Lighting imports"),
    (r"glStencil\w+|glClearStencil", "the stencil buffer is outside what Legacy GL Lighting imports"),
    (r"glMap[12][fd]|glGetMap\w+|glEvalCoord\w+|glMapGrid\w+|glEvalPoint\w+|glEvalMesh\w+",
     "evaluators are outside what Legacy GL Lighting imports"),
    (r"gl(Vertex|Normal|Color|Index|TexCoord|EdgeFlag)Pointer|glGetPointerv|glArrayElement|"
     r"glDraw(Range)?(Arrays|Elements)|glInterleavedArrays",
     "vertex arrays are outside what Legacy GL Lighting imports (draw with glBegin/glEnd)"),
    (r"gl(Get)?ClipPlane", CLIP_PLANES_REFUSED),
    (r"gl\w*(ColorTable|ColorSubTable|Histogram|Minmax|Convolution\w*|SeparableFilter\w*)\w*",
     "the imaging subset is outside what Legacy GL Lighting imports"),
]
IGNORED = {
    "glClearIndex": "colour-index mode is not imported", "glClear": "", "glIndexMask": "",
    "glColorMask": "", "glAlphaFunc": "", "glBlendFunc": "blending is not imported",
    "glLogicOp": "", "glPointSize": "", "glLineWidth": "", "glLineStipple": "",
    "glPolygonOffset": "", "glPolygonStipple": "", "glGetPolygonStipple": "", "glEdgeFlag": "",
    "glEdgeFlagv": "", "glScissor": "", "glDrawBuffer": "", "glReadBuffer": "", "glHint": "",
    "glClearDepth": "", "glDepthFunc": "", "glDepthMask": "",
    "glDepthRange": "the depth range is not imported (depth is [0, 1])",
    "glFinish": "", "glFlush": "", "glPushClientAttrib": "", "glPopClientAttrib": "",
    "glEnableClientState": "", "glDisableClientState": "",
    "glBitmap": "bitmaps are not imported", "glPixelZoom": "", "glPixelStoref": "", "glPixelStorei": "",
    "glPixelTransferf": "", "glPixelTransferi": "", "glPixelMapfv": "", "glPixelMapuiv": "",
    "glPixelMapusv": "", "glGetPixelMapfv": "", "glGetPixelMapuiv": "", "glGetPixelMapusv": "",
    "glFogf": "fog is not imported", "glFogi": "fog is not imported", "glFogfv": "fog is not imported",
    "glFogiv": "fog is not imported", "glBlendEquation": "blending is not imported",
    "glBlendColor": "blending is not imported", "glSampleCoverage": "",
}
IGNORED_PATTERN = re.compile(r"glIndex[dfisub]+v?|glTexCoord\d[dfis]v?|glMultiTexCoord\d[dfis]v?|"
                             r"glRasterPos\d[dfis]v?")


def is_light(cap: int) -> bool:
    """Whether ``cap`` is a light (GL_LIGHT0..7)."""
    return 0 <= cap - GL_LIGHT0 < MAX_LIGHTS


def is_clip_plane(cap: int) -> bool:
    return 0 <= cap - GL_CLIP_PLANE0 < CLIP_PLANES


def refused_capability(cap: int, function: str) -> str | None:
    """The ScriptError text for enabling a texture or clip-plane capability, else None."""
    if cap in TEXTURE_CAPABILITIES:
        return f"{function}({TEXTURE_CAPABILITIES[cap]}): {TEXTURES}"
    if is_clip_plane(cap):
        return f"{function}(GL_CLIP_PLANE{cap - GL_CLIP_PLANE0}): {CLIP_PLANES_REFUSED}"
    return None


def rejected(name: str, reason: str) -> Callable:
    """An entry point that is a ScriptError naming ``name`` and ``reason``."""
    def call(*args):
        raise ScriptError(f"{name}: {reason}")
    return call


def unmodelled_entry_point(name: str, warn_once: Callable[[str], None]) -> Callable:
    """The callable for an entry point no part of the library implements: ignored with a
    warning, rejected with its family's reason, or unsupported."""
    for pattern, reason in REJECTED_FAMILIES:
        if re.fullmatch(pattern, name):
            return rejected(name, reason)
    if name in IGNORED or IGNORED_PATTERN.fullmatch(name):
        text = f"{name} ignored: {IGNORED.get(name) or 'it changes neither lighting nor geometry'}"

        def ignored(*args):
            warn_once(text)
            return 0
        return ignored
    def unsupported(*args):
        raise ScriptError(f"{name} is not supported by the importer (outside the GL 1.x "
                          f"lighting and geometry subset)")
    return unsupported
