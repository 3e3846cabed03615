"""Every GL entry point <GL/gl.h> declares, and every glEnable capability, in one of three classes.

* ``MODELLED``: the importer does what GL does (the tests that compare with Mesa prove it);
* ``HARMLESS``: ignored with a warning, because it cannot change the frame (some only because
  what would read them is refused: glTexCoord changes nothing without a texture);
* ``UNMODELLED``: not modelled, and it changes the frame. ``refused`` says where the import
  stops (exit status 2): at the ``"call"`` itself, or, for state, at the first ``"draw"`` the
  state changes (a glBegin/glEnd primitive, a glRect, a GLUT or GLU shape, a glClear), with
  a message naming the call that set it and that draw. Many are argument-dependent: a
  setting that cannot change the frame (GL's default, or a value llvmpipe draws the same
  way) passes, and so does any setting while what it acts on is off at every draw
  (glBlendFunc with GL_BLEND off, glDepthFunc(GL_GREATER) with the depth test off).
  ``approximable``: with ``--approximate`` (the import operator's "Approximate unmodelled
  state") the import goes on without it, with a warning; queries stay refused, since the
  program would read an answer the importer does not have.

``ROWS`` is the table, by family; ``classify(name)`` and ``classify_capability(value)`` look
entries up; ``readme_table()`` writes the README's table (``python -m
legacy_gl.addon.script.libraries.gl_classification`` rewrites it in place), and the tests
check that the README holds what it writes and that every declared entry point and every
capability Mesa's glEnable accepts has exactly one row. The behaviour lives in the libraries
(``gl_library`` and its parts, ``gl_unmodelled`` for argument-dependent state,
``gl_entry_points`` for the ignored and the refused), which read the ``reason`` texts here.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from itertools import product

from .declarations import declared_functions, header_constant

MODELLED, HARMLESS, UNMODELLED = "modelled", "ignored (warning)", "not modelled"
CLASSES = (MODELLED, HARMLESS, UNMODELLED)


@dataclass(frozen=True)
class Row:
    family: str
    kind: str                        # MODELLED, HARMLESS or UNMODELLED
    names: str = ""                  # a regular expression (fullmatch) over gl.h's entry points
    capabilities: tuple[str, ...] = ()  # glEnable capabilities, named as in gl.h
    rule: str = ""                   # for the README: what the import does, and when it passes
    reason: str = ""                 # the warning's or the refusal's text at run time
    refused: str = ""                # UNMODELLED: "call" or "draw"
    approximable: bool = True        # UNMODELLED: --approximate may go on without it


def _lights() -> tuple[str, ...]:
    return tuple(f"GL_LIGHT{i}" for i in range(8))


TEXTURES = "textures are outside what Legacy GL Lighting imports; texturing is not modelled"
NO_FRAME = "it does not change the frame"

ROWS: tuple[Row, ...] = (
    # -- what the importer models ----------------------------------------------------------
    Row("lighting", MODELLED, r"glLight(Model)?[fi]v?|glGetLight[fi]v", ("GL_LIGHTING", *_lights()),
        "GL's lighting equation, per vertex as Mesa evaluates it"),
    Row("materials, colours and normals", MODELLED,
        r"glMaterial[fi]v?|glGetMaterial[fi]v|glColorMaterial|glColor[34](b|s|i|f|d|ub|us|ui)v?|"
        r"glNormal3[bsifd]v?", ("GL_COLOR_MATERIAL", "GL_NORMALIZE", "GL_RESCALE_NORMAL"),
        "front and back materials, colour material, the current colour and normal"),
    Row("shading and faces", MODELLED, r"glShadeModel|glFrontFace|glCullFace", ("GL_CULL_FACE",),
        "flat and smooth shading, winding, culling"),
    Row("matrices and viewport", MODELLED,
        r"glMatrixMode|glLoadIdentity|gl(Load|Mult)(Transpose)?Matrix[fd]|glTranslate[fd]|glRotate[fd]|"
        r"glScale[fd]|glOrtho|glFrustum|gl(Push|Pop)Matrix|glViewport", (),
        "the matrix stacks as Mesa stores them (float32), and the viewport"),
    Row("geometry", MODELLED, r"glBegin|glEnd|glVertex[234][sifd]v?|glRect[sifd]v?", (),
        "every primitive type, split into triangles as llvmpipe splits them; points 1 pixel, lines 1 pixel wide"),
    Row("geometry", HARMLESS, r"glEdgeFlagv?", (),
        "edge flags only matter to polygons drawn as outlines or points, which are refused (glPolygonMode)",
        reason="edge flags only matter to polygons drawn as outlines or points (glPolygonMode)"),
    Row("display lists", MODELLED,
        r"gl(New|End)List|glCallLists?|glGenLists|glDeleteLists|glIsList|glListBase", (),
        "compiled with their argument values, replayed with their source positions"),
    Row("enables", MODELLED, r"glEnable|glDisable", (),
        "each capability as its family's row says; an unknown one is GL_INVALID_ENUM"),
    Row("queries and the attribute stack", MODELLED,
        r"glGet(Boolean|Integer|Float|Double)v|glIsEnabled|glGetError|glGetString|gl(Push|Pop)Attrib", (),
        "answered from the modelled state (another parameter is GL_INVALID_ENUM); glPushAttrib saves "
        "the modelled groups and the settings below"),
    Row("the frame buffer", MODELLED, r"glClearColor", (), "the world colour the frame is drawn on"),
    Row("the frame buffer", HARMLESS, r"glClear", (),
        "the imported frame starts cleared, to the clear colour of its last glClear(GL_COLOR_BUFFER_BIT); "
        "refused (not modelled) are a colour clear after something was drawn in the frame, a depth clear "
        "after a depth-tested draw, and a clear that the colour mask, the scissor box, the draw buffer or "
        "glDepthMask(GL_FALSE) would limit",
        reason="the imported frame starts cleared to its clear colour", refused="call"),
    Row("the frame buffer", HARMLESS, r"glFlush|glFinish", (), NO_FRAME, reason=NO_FRAME),
    Row("the frame buffer", HARMLESS, r"glReadBuffer", (),
        "only pixel reads use it (the reference reads its frame from the buffer it draws)",
        reason="only pixel reads use it"),
    Row("the frame buffer", HARMLESS, r"glHint", (),
        "llvmpipe ignores hints (measured: the frame is unchanged)",
        reason="llvmpipe draws the same whatever the hint"),
    Row("the frame buffer", UNMODELLED, r"glColorMask|glDrawBuffer", (),
        "masking red, green or blue, and drawing to a buffer other than the frame's (GL_BACK with "
        "GLUT_DOUBLE, GL_FRONT otherwise; GL_LEFT and GL_FRONT_AND_BACK include it), are refused at a "
        "draw; the alpha mask passes (the frame has no alpha)",
        reason="colour masks and draw buffers are not modelled", refused="draw"),
    Row("the frame buffer", HARMLESS, "", ("GL_DITHER",),
        "on by default; llvmpipe does not dither an 8-bit frame (measured: the frame is unchanged)",
        reason="llvmpipe does not dither the frame"),
    Row("colour index", HARMLESS, r"glIndex(d|f|i|s|ub)v?|glClearIndex|glIndexMask", ("GL_INDEX_LOGIC_OP",),
        "colour-index state: the window is RGBA (GLUT_INDEX is refused); GL_INDEX_LOGIC_OP is GL_LOGIC_OP, "
        "measured to change nothing in RGBA",
        reason="the window is RGBA, not colour-index"),
    Row("multisampling", HARMLESS, r"glSampleCoverage",
        ("GL_MULTISAMPLE", "GL_SAMPLE_ALPHA_TO_COVERAGE", "GL_SAMPLE_ALPHA_TO_ONE", "GL_SAMPLE_COVERAGE",
         "GL_SAMPLE_COVERAGE_INVERT"),
        "the reference's window has no multisample buffer (GLUT_WINDOW_NUM_SAMPLES is 0); GL_MULTISAMPLE "
        "is on by default, and Mesa's glEnable also takes GL_SAMPLE_COVERAGE_INVERT",
        reason="the window has no multisample buffer"),
    # -- depth -----------------------------------------------------------------------------
    Row("depth buffer", MODELLED, "", ("GL_DEPTH_TEST",), "GL_LESS, the depth buffer cleared to 1"),
    Row("depth buffer", UNMODELLED, r"glDepthFunc|glDepthMask|glDepthRange|glClearDepth", (),
        "pass with GL_LESS or GL_LEQUAL (they differ only between equal depths, and depth-tested "
        "geometry drawn onto coplanar geometry is refused at the frame's end), GL_TRUE, [0, 1] and 1, and whatever they are while the depth test is off; "
        "otherwise refused at the first draw with the depth test on",
        reason="depth functions, masks, ranges and clear values other than GL's defaults are not modelled",
        refused="draw"),
    # -- rasterisation ---------------------------------------------------------------------
    Row("points, lines and polygons", UNMODELLED, r"glPointSize|glLineWidth|glPolygonMode|glPolygonOffset",
        ("GL_POINT_SMOOTH", "GL_LINE_SMOOTH", "GL_POLYGON_OFFSET_FILL"),
        "size 1, width 1 and GL_FILL are modelled; another point size, line width or polygon mode, "
        "antialiased points or lines, and a non-zero polygon offset with GL_POLYGON_OFFSET_FILL and the "
        "depth test on, are refused at the first draw of that kind (points, lines, unculled polygons)",
        reason="point sizes, line widths, polygon modes, offsets and antialiasing are not modelled",
        refused="draw"),
    Row("points, lines and polygons", HARMLESS, "",
        ("GL_POLYGON_OFFSET_LINE", "GL_POLYGON_OFFSET_POINT", "GL_POLYGON_SMOOTH"),
        "the offsets only act on polygons drawn as outlines or points (refused); llvmpipe does not "
        "antialias polygons (measured: the frame is unchanged)",
        reason="it does not change a filled polygon as llvmpipe draws it"),
    Row("blending", MODELLED, r"glBlendFunc", ("GL_BLEND",),
        "glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA) and (GL_ONE, GL_ONE) with GL_FUNC_ADD, on filled "
        "polygons, with the lit alpha (the diffuse alpha; the colour's with lighting off), where no window "
        "pixel gets two blended fragments in the frame and nothing is drawn without blending after them "
        "(\"Fog and blending\", below the table); GL_ONE, GL_ZERO (GL's default) draws opaque. Other factors, blended "
        "points and lines, overlapping blended fragments and opaque drawing after blending are refused at "
        "that draw",
        reason="blending is modelled only for single layers of GL_SRC_ALPHA/GL_ONE_MINUS_SRC_ALPHA or "
               "GL_ONE/GL_ONE over what was drawn before"),
    Row("blending", UNMODELLED, r"glBlendEquation|glBlendColor", (),
        "refused at the first draw with GL_BLEND on and an equation other than GL_FUNC_ADD (GL_FUNC_SUBTRACT "
        "passes with GL's default factors); the blend colour only matters to the GL_CONSTANT_* factors, "
        "which are refused",
        reason="blend equations other than GL_FUNC_ADD are not modelled", refused="draw"),
    Row("fragment tests and logic ops", UNMODELLED, r"glAlphaFunc|glScissor|glLogicOp",
        ("GL_ALPHA_TEST", "GL_SCISSOR_TEST", "GL_COLOR_LOGIC_OP"),
        "refused at the first draw with the test or operation on, unless it passes everything: "
        "GL_ALWAYS, a scissor box holding the viewport, GL_COPY (the defaults)",
        reason="alpha tests, scissor boxes and logic operations are not modelled", refused="draw"),
    Row("stencil buffer", UNMODELLED, r"glStencilFunc", ("GL_STENCIL_TEST",),
        "refused at the first draw with the stencil test on, a function other than GL_ALWAYS and a "
        "stencil buffer (GLUT_STENCIL: without one, measured, the test passes everything)",
        reason="the stencil test is not modelled", refused="draw"),
    Row("stencil buffer", HARMLESS, r"glStencilOp|glStencilMask|glClearStencil", (),
        "they change only the stencil buffer, which only a refused stencil function reads",
        reason="it changes only the stencil buffer, which nothing modelled reads"),
    Row("fog", MODELLED, r"glFog[fi]v?", ("GL_FOG",),
        "GL_LINEAR, GL_EXP and GL_EXP2 with their density, start, end and colour, as llvmpipe evaluates "
        "them: the fog coordinate |z_eye| per vertex (Mesa's default GL_EYE_PLANE_ABSOLUTE_NV), interpolated "
        "per pixel, the factor from Mesa's float32 parameters, clamped to [0, 1], mixing the colour sum "
        "towards the fog colour (the clear colour is not fogged), on polygons, lines and points; in display "
        "lists and glPushAttrib(GL_FOG_BIT), also without the depth test under perspective. GL_FOG_COORD_SRC = "
        "GL_FOG_COORD is refused at the draw",
        reason="fog from glFogCoord's coordinates is not modelled"),
    Row("stipple", UNMODELLED, r"glLineStipple|glPolygonStipple", ("GL_LINE_STIPPLE", "GL_POLYGON_STIPPLE"),
        "refused at the first line (polygon) draw with stippling on and a pattern that is not all ones "
        "(GL's default, which draws every pixel)",
        reason="stippling is not modelled", refused="draw"),
    Row("stipple", MODELLED, r"glGetPolygonStipple", (), "answers the pattern glPolygonStipple set"),
    # -- pixels ----------------------------------------------------------------------------
    Row("raster position, bitmaps and pixels", HARMLESS,
        r"glRasterPos[234][sifd]v?|glPixelZoom|glPixelStore[fi]|glPixelTransfer[fi]|glPixelMap(fv|uiv|usv)",
        (), "read only by the pixel drawing and reading calls, which are refused",
        reason="only glBitmap, glDrawPixels, glCopyPixels and glReadPixels read it"),
    Row("raster position, bitmaps and pixels", UNMODELLED, r"glBitmap|glDrawPixels|glCopyPixels", (),
        "refused at the call, which draws at the raster position (GLUT's bitmap and stroke text too); "
        "one of width or height 0 draws nothing and passes",
        reason="drawing at the raster position is not modelled", refused="call"),
    Row("raster position, bitmaps and pixels", UNMODELLED, r"glReadPixels|glGetPixelMap(fv|uiv|usv)", (),
        "refused at the call: the program would read pixels or maps the importer does not have",
        reason="reading pixels and pixel maps is not modelled", refused="call", approximable=False),
    Row("textures", UNMODELLED,
        r"glTex(Gen|Env|Parameter)[fid]v?|glTex(Sub)?Image[123]D|glCopyTex(Sub)?Image[123]D|"
        r"glCompressedTex(Sub)?Image[123]D|gl(Gen|Delete|Bind|Prioritize)Textures?|gl(Client)?ActiveTexture",
        ("GL_TEXTURE_1D", "GL_TEXTURE_2D", "GL_TEXTURE_3D", "GL_TEXTURE_CUBE_MAP", "GL_TEXTURE_GEN_S",
         "GL_TEXTURE_GEN_T", "GL_TEXTURE_GEN_R", "GL_TEXTURE_GEN_Q"),
        "refused at the call (a program that makes a texture draws with it)", reason=TEXTURES, refused="call"),
    Row("textures", UNMODELLED,
        r"glGetTex(Gen|Env|Parameter|LevelParameter)[fid]v|glGetTexImage|glGetCompressedTexImage|"
        r"glAreTexturesResident|glIsTexture", (),
        "refused at the call: the program would read texture state", reason=TEXTURES, refused="call",
        approximable=False),
    Row("textures", HARMLESS, r"glTexCoord[1234][sifd]v?|glMultiTexCoord[1234][sifd]v?", (),
        "texture coordinates change nothing without a texture", reason="there is no texture to apply"),
    Row("clip planes", MODELLED, r"glClipPlane|glGetClipPlane", tuple(f"GL_CLIP_PLANE{i}" for i in range(6)),
        "in eye space, as GL defines them (the plane times the inverse of the modelview at the call; "
        "kept where plane · eye >= 0), all 8 of llvmpipe's (GL_MAX_CLIP_PLANES); primitives are clipped "
        "at import as llvmpipe clips them: each triangle, as it is rasterised, against each enabled "
        "plane in turn (Sutherland–Hodgman), lines to their kept segment, points dropped; a new "
        "vertex's colour interpolates its edge's lit colours (the provoking vertex's under flat shading)"),
    # -- other modes -------------------------------------------------------------------------
    Row("selection and feedback", UNMODELLED, r"glRenderMode", (),
        "GL_RENDER, the mode the frame is drawn in, passes (and answers 0); GL_SELECT and GL_FEEDBACK "
        "are refused at the call (the program would read hits or feedback)",
        reason="selection mode (and feedback mode) is not modelled", refused="call", approximable=False),
    Row("selection and feedback", HARMLESS,
        r"glSelectBuffer|glFeedbackBuffer|glInitNames|glLoadName|glPushName|glPopName|glPassThrough", (),
        "GL ignores them outside selection and feedback mode",
        reason="GL ignores it outside selection and feedback mode"),
    Row("accumulation buffer", UNMODELLED, r"glAccum", (), "refused at the call",
        reason="the accumulation buffer is outside what Legacy GL Lighting imports; it is not modelled",
        refused="call"),
    Row("accumulation buffer", HARMLESS, r"glClearAccum", (), "only glAccum, refused, reads the accumulation buffer",
        reason="only glAccum reads the accumulation buffer"),
    Row("evaluators", MODELLED,
        r"glMap[12][fd]|glMapGrid[12][fd]|glEvalCoord[12][fd]v?|glEvalPoint[12]|glEvalMesh[12]|glGetMap[dfi]v",
        ("GL_AUTO_NORMAL", *(f"GL_MAP{d}_{n}" for d in (1, 2) for n in ("COLOR_4", "NORMAL", "VERTEX_3",
                                                                       "VERTEX_4"))),
        "Mesa's evaluation in float32 (Horner; de Casteljau's partial derivatives for GL_AUTO_NORMAL, "
        "normalised), its grid walk (u1 + i1·du, then += du), GL_FILL as one triangle strip per row; "
        "each vertex goes through glVertex with its evaluated colour and normal, which do not become "
        "current; in display lists (glMap keeps its points); GL_AUTO_NORMAL with a map of order 1 is refused"),
    Row("evaluators", HARMLESS, "",
        tuple(f"GL_MAP{d}_{n}" for d in (1, 2) for n in ("INDEX", "TEXTURE_COORD_1", "TEXTURE_COORD_2",
                                                         "TEXTURE_COORD_3", "TEXTURE_COORD_4")),
        "texture-coordinate maps change nothing without a texture (textures are refused), colour-index "
        "maps nothing in RGBA; glMap keeps their points for glGetMap",
        reason="that map feeds only texture coordinates or colour indices, which change nothing here"),
    Row("vertex arrays", MODELLED,
        r"gl(Vertex|Normal|Color)Pointer|glArrayElement|glDraw(Range)?(Arrays|Elements)|glInterleavedArrays|"
        r"gl(Enable|Disable)ClientState|glGetPointerv|gl(Push|Pop)ClientAttrib",
        ("GL_VERTEX_ARRAY", "GL_NORMAL_ARRAY", "GL_COLOR_ARRAY"),
        "drawn as the glBegin/glEnd calls they stand for, with Mesa's fetch conversions and current values, "
        "in and out of display lists (a list captures the values when compiled); glInterleavedArrays in the "
        "formats without textures; strides in bytes over arrays and structs; Mesa's glEnable also takes the "
        "client arrays"),
    Row("vertex arrays", HARMLESS, r"gl(Index|EdgeFlag)Pointer", ("GL_INDEX_ARRAY", "GL_EDGE_FLAG_ARRAY"),
        "colour indices and edge flags change neither lighting nor filled geometry",
        reason="that array changes neither lighting nor filled geometry"),
    Row("vertex arrays", UNMODELLED, r"glTexCoordPointer", ("GL_TEXTURE_COORD_ARRAY",),
        "refused at the call, as textures are (the textured glInterleavedArrays formats too)",
        reason=TEXTURES, refused="call"),
    Row("imaging subset", HARMLESS,
        r"glColorTable|glColorSubTable|glColorTableParameter[fi]v|glCopyColor(Sub)?Table|glHistogram|"
        r"glResetHistogram|glMinmax|glResetMinmax|glConvolutionFilter[12]D|glConvolutionParameter[fi]v?|"
        r"glCopyConvolutionFilter[12]D|glSeparableFilter2D", (),
        "only pixel transfers (glDrawPixels, glCopyPixels, glReadPixels, glTexImage: refused) use them",
        reason="only pixel transfers use the imaging subset"),
    Row("imaging subset", UNMODELLED,
        r"glGetColorTable(Parameter[fi]v)?|glGetHistogram(Parameter[fi]v)?|glGetMinmax(Parameter[fi]v)?|"
        r"glGetConvolution(Filter|Parameter[fi]v)|glGetSeparableFilter", (),
        "refused at the call: the program would read it",
        reason="the imaging subset is outside what Legacy GL Lighting imports; it is not modelled",
        refused="call", approximable=False),
    Row("imaging subset", MODELLED, "",
        ("GL_COLOR_TABLE", "GL_POST_CONVOLUTION_COLOR_TABLE", "GL_POST_COLOR_MATRIX_COLOR_TABLE",
         "GL_CONVOLUTION_1D", "GL_CONVOLUTION_2D", "GL_SEPARABLE_2D", "GL_HISTOGRAM", "GL_MINMAX"),
        "GL_INVALID_ENUM, as Mesa answers (llvmpipe has no imaging subset; measured)"),
)


# -- look-ups -------------------------------------------------------------------------------
@lru_cache(maxsize=None)
def _name_rows() -> dict[str, Row]:
    table = {}
    for name in declared_functions("gl.h"):
        matches = [row for row in ROWS if row.names and re.fullmatch(row.names, name)]
        if len(matches) == 1:
            table[name] = matches[0]
    return table


def classify(name: str) -> Row | None:
    """The row of a gl.h entry point (None: unclassified, or in two rows; the tests forbid both)."""
    return _name_rows().get(name)


def rows_of(name: str) -> list[Row]:
    """Every row whose pattern takes ``name`` (the tests want exactly one)."""
    return [row for row in ROWS if row.names and re.fullmatch(row.names, name)]


@lru_cache(maxsize=None)
def capabilities() -> dict[int, tuple[str, Row]]:
    """glEnable capability value → (its name, its row)."""
    return {header_constant("gl.h", name): (name, row) for row in ROWS for name in row.capabilities}


def classify_capability(value: int) -> tuple[str, Row] | None:
    return capabilities().get(value)


def capability_name(value: int) -> str:
    entry = capabilities().get(value)
    return entry[0] if entry else f"{value:#x}"


# -- the README's table --------------------------------------------------------------------
_SUFFIX = re.compile(r"^(?P<stem>gl[A-Za-z]+?)(?P<count>[1-4])?(?P<type>b|s|i|f|d|ub|us|ui)(?P<v>v?)$")
_TYPE_ORDER = ("b", "s", "i", "f", "d", "ub", "us", "ui")


def _compact(names: list[str]) -> list[str]:
    """Entry-point names with their type-suffix variants folded: glVertex{2,3,4}{s,i,f,d}[v]."""
    groups: dict[str, list] = {}
    order: list[str] = []
    loose = []
    for name in names:
        match = _SUFFIX.match(name)
        if not match or match["stem"] in names:
            loose.append(name)
            continue
        stem = match["stem"]
        if stem not in groups:
            groups[stem] = []
            order.append(stem)
        groups[stem].append((match["count"] or "", match["type"], match["v"]))
    out = [(names.index(name), name) for name in loose]
    for stem in order:
        variants = set(groups[stem])
        if len(variants) == 1:
            count, kind, v = next(iter(variants))
            text = f"{stem}{count}{kind}{v}"
        else:
            counts = sorted({c for c, _, _ in variants})
            kinds = sorted({t for _, t, _ in variants}, key=_TYPE_ORDER.index)
            vs = sorted({v for _, _, v in variants})
            if variants != set(product(counts, kinds, vs)):
                out += [(names.index(f"{stem}{c}{t}{v}"), f"{stem}{c}{t}{v}") for c, t, v in sorted(variants)]
                continue

            def braces(values):
                return values[0] if len(values) == 1 else "{" + ",".join(values) + "}"
            text = stem + braces(counts) + braces(kinds) + ("[v]" if vs == ["", "v"] else vs[0])
        first = min(names.index(f"{stem}{c}{t}{v}") for c, t, v in variants)
        out.append((first, text))
    return [text for _, text in sorted(out)]


def row_names(row: Row) -> list[str]:
    """The gl.h entry points in ``row``, in the header's order."""
    return [name for name in declared_functions("gl.h") if classify(name) is row]


def counts() -> dict[str, int]:
    """Entry points per class (capabilities are counted apart, in ``capability_counts``)."""
    result = dict.fromkeys(CLASSES, 0)
    for name in declared_functions("gl.h"):
        row = classify(name)
        if row is not None:
            result[row.kind] += 1
    return result


def capability_counts() -> dict[str, int]:
    result = dict.fromkeys(CLASSES, 0)
    for _, row in capabilities().values():
        result[row.kind] += 1
    return result


def _where(row: Row) -> str:
    if row.kind != UNMODELLED:
        return ""
    where = "at the call" if row.refused == "call" else "at a draw"
    return f" — refused {where}" + ("" if row.approximable else ", also with --approximate")


def readme_table() -> str:
    """The README's table: one line per row, every entry point and capability named."""
    entries, caps = counts(), capability_counts()
    total = sum(entries.values())
    lines = [
        f"{total} entry points of the bundled `<GL/gl.h>` (GL 1.3) and {sum(caps.values())} glEnable "
        f"capabilities (those Mesa's glEnable accepts, and the imaging subset's): "
        + ", ".join(f"{entries[kind]} entry points and {caps[kind]} capabilities {kind}" for kind in CLASSES)
        + ".",
        "",
        "| family | class | entry points and capabilities | what the import does |",
        "| --- | --- | --- | --- |",
    ]
    for row in ROWS:
        named = [f"`{text}`" for text in _compact(row_names(row))] + [f"`{cap}`" for cap in _caps_compact(row)]
        lines.append(f"| {row.family} | {row.kind}{_where(row)} | {', '.join(named)} | {row.rule} |")
    return "\n".join(lines)


def _caps_compact(row: Row) -> list[str]:
    caps = list(row.capabilities)
    out, i = [], 0
    while i < len(caps):
        match = re.fullmatch(r"(GL_\w*?)(\d+)", caps[i])
        j = i
        if match:
            while j + 1 < len(caps) and caps[j + 1] == f"{match[1]}{int(match[2]) + j + 1 - i}":
                j += 1
        if j > i + 1:
            out.append(f"{caps[i]}–{caps[j][len(match[1]):]}")
        else:
            out += caps[i:j + 1]
        i = j + 1
    return out


README_BEGIN = "<!-- gl-classification: generated by gl_classification.readme_table(), do not edit -->"
README_END = "<!-- gl-classification: end -->"


def readme_section(readme_text: str) -> str:
    """The generated part of the README (between the markers)."""
    start = readme_text.index(README_BEGIN) + len(README_BEGIN)
    return readme_text[start:readme_text.index(README_END)].strip("\n")


def rewrite_readme(path) -> bool:
    """Puts ``readme_table()`` between the README's markers; True if the file changed."""
    from pathlib import Path
    path = Path(path)
    text = path.read_text()
    start = text.index(README_BEGIN) + len(README_BEGIN)
    new = text[:start] + "\n" + readme_table() + "\n" + text[text.index(README_END):]
    if new != text:
        path.write_text(new)
    return new != text


if __name__ == "__main__":
    import sys
    from pathlib import Path
    readme = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parents[3] / "README.md"
    print(f"{readme}: {'rewritten' if rewrite_readme(readme) else 'already up to date'}")
