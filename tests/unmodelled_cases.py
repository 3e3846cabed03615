"""One C program per display mode that draws the same small scene after a chosen case of GL state:
the programs ``test_classification`` imports (each refused feature must stop the import at its
position, each harmless one must pass) and runs with Mesa (each harmless one must leave Mesa's
frame as it is, each refused one that Mesa draws differently must change it).

A case is chosen by the key replayed before the frame: ``key(index)``. The scene is a
triangle, a line and two points with alpha 0.5 and different depths (``scene()``), drawn
after the case's statements."""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path


@dataclass(frozen=True)
class Case:
    name: str
    code: str                  # C statements, on one line of display()'s switch
    mesa: str | None = None    # "same" as ``baseline`` in Mesa's frame, "differs", or None (not compared)
    refused: str = ""          # the call the refusal leads with ("" when the case passes)
    draw: str = ""             # the primitive the refusal names (GL_TRIANGLES, GL_LINES, GL_POINTS), if any
    baseline: str = "base"     # the case Mesa's frame is compared with
    approximable: bool = True


CASES = (
    Case("base", ""),
    Case("depth test", "glEnable(GL_DEPTH_TEST);"),
    Case("both faces culled", "glEnable(GL_CULL_FACE); glCullFace(GL_FRONT_AND_BACK);"),
    # -- harmless: Mesa draws the baseline's frame, the import passes ---------------------
    Case("blending on with GL's factors", "glEnable(GL_BLEND);", "same"),
    Case("glBlendFunc with blending off", "glBlendFunc(GL_SRC_ALPHA, GL_ONE);", "same"),  # unmodelled factors: a warning
    Case("glBlendFunc, blending on and off again",
         "glBlendFunc(GL_ONE, GL_ONE); glEnable(GL_BLEND); glDisable(GL_BLEND);", "same"),
    Case("glDepthFunc(GL_GREATER) with the depth test off", "glDepthFunc(GL_GREATER);", "same"),
    Case("glDepthFunc(GL_GREATER), the depth test on and off again",
         "glEnable(GL_DEPTH_TEST); glDepthFunc(GL_GREATER); glDisable(GL_DEPTH_TEST);", "same"),
    Case("GL_LEQUAL with the depth test", "glEnable(GL_DEPTH_TEST); glDepthFunc(GL_LEQUAL);", "same",
         baseline="depth test"),
    Case("depth state with the depth test off",
         "glDepthMask(GL_FALSE); glDepthRange(0.2, 0.4); glClearDepth(0.5);", "same"),
    Case("attributes pushed and popped",
         "glPushAttrib(GL_COLOR_BUFFER_BIT | GL_ENABLE_BIT | GL_FOG_BIT | GL_LINE_BIT); glEnable(GL_FOG); "
         "glEnable(GL_BLEND); glBlendFunc(GL_ONE, GL_ONE); glLineWidth(4.0f); glPopAttrib();", "same"),
    Case("polygon smoothing", "glEnable(GL_POLYGON_SMOOTH); glHint(GL_POLYGON_SMOOTH_HINT, GL_NICEST);", "same"),
    Case("dithering off", "glDisable(GL_DITHER);", "same"),
    Case("hints", "glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_FASTEST); glHint(GL_LINE_SMOOTH_HINT, GL_NICEST); "
         "glHint(GL_POINT_SMOOTH_HINT, GL_NICEST); glHint(GL_FOG_HINT, GL_NICEST);", "same"),
    Case("index logic op", "glEnable(GL_INDEX_LOGIC_OP); glLogicOp(GL_XOR);", "same"),
    Case("multisampling", "glDisable(GL_MULTISAMPLE); glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE); "
         "glEnable(GL_SAMPLE_COVERAGE); glSampleCoverage(0.2f, GL_TRUE);", "same"),
    Case("alpha write mask", "glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);", "same"),
    Case("alpha test passing everything", "glEnable(GL_ALPHA_TEST); glAlphaFunc(GL_ALWAYS, 0.9f);", "same"),
    Case("logic op GL_COPY", "glEnable(GL_COLOR_LOGIC_OP); glLogicOp(GL_COPY);", "same"),
    Case("stencil test without a stencil buffer", "glEnable(GL_STENCIL_TEST); glStencilFunc(GL_NEVER, 0, 0); "
         "glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO); glStencilMask(0); glClearStencil(1);", "same"),
    Case("scissor box holding the viewport", "glEnable(GL_SCISSOR_TEST); glScissor(0, 0, 96, 96);", "same"),
    Case("solid stipple patterns", "glEnable(GL_LINE_STIPPLE); glLineStipple(3, 0xFFFF); "
         "glEnable(GL_POLYGON_STIPPLE); glPolygonStipple(solid);", "same"),
    Case("stipple patterns, stippling off", "glLineStipple(1, 0x0F0F); glPolygonStipple(holes);", "same"),
    Case("polygon offset without the depth test", "glEnable(GL_POLYGON_OFFSET_FILL); glPolygonOffset(4.0f, 8.0f); "
         "glEnable(GL_POLYGON_OFFSET_LINE); glEnable(GL_POLYGON_OFFSET_POINT);", "same"),
    Case("fog parameters, fog off", "glFogi(GL_FOG_MODE, GL_LINEAR); glFogf(GL_FOG_START, 0.0f); "
         "glFogf(GL_FOG_END, 0.5f); glFogfv(GL_FOG_COLOR, red);", "same"),
    Case("raster position and pixel state", "glRasterPos2f(0.1f, 0.1f); glPixelZoom(2.0f, 2.0f); "
         "glPixelStorei(GL_UNPACK_ALIGNMENT, 1); glPixelStorei(GL_PACK_ALIGNMENT, 2); "
         "glPixelTransferf(GL_RED_SCALE, 0.5f); glPixelTransferi(GL_MAP_COLOR, GL_TRUE); "
         "glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 1, red); "
         "glBitmap(0, 0, 0.0f, 0.0f, 4.0f, 4.0f, bits);", "same"),
    Case("selection calls in render mode", "glSelectBuffer(4, names); glInitNames(); glPushName(1); glLoadName(2); "
         "glPopName(); glPassThrough(1.0f); glRenderMode(GL_RENDER);", "same"),
    Case("edge flags, texture coordinates, accumulation value", "glEdgeFlag(GL_FALSE); glTexCoord2f(0.5f, 0.5f); "
         "glMultiTexCoord2f(GL_TEXTURE0, 0.5f, 0.5f); glClearAccum(0.5f, 0.5f, 0.5f, 0.5f); glReadBuffer(GL_FRONT);",
         "same"),
    Case("evaluator state", "glEnable(GL_AUTO_NORMAL); glEnable(GL_MAP1_VERTEX_3); glMapGrid1f(4, 0.0f, 1.0f);",
         "same"),
    Case("polygon mode with every polygon culled",
         "glEnable(GL_CULL_FACE); glCullFace(GL_FRONT_AND_BACK); glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);", "same",
         baseline="both faces culled"),
    # -- not modelled: refused (the import stops), and Mesa's frame changes -----------------
    Case("fog from glFogCoord", "glEnable(GL_FOG); glFogi(0x8450, 0x8451);", None,
         "glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD)", "GL_TRIANGLES"),
    Case("blending", "glEnable(GL_BLEND); glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);", "differs",
         "glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)", "GL_LINES"),  # lines (the triangle: modelled)
    Case("blending with other factors", "glEnable(GL_BLEND); glBlendFunc(GL_SRC_ALPHA, GL_ONE);", "differs",
         "glBlendFunc(GL_SRC_ALPHA, GL_ONE)", "GL_TRIANGLES"),
    Case("blended fragments over blended fragments", "glEnable(GL_BLEND); glBlendFunc(GL_ONE, GL_ONE); "
         "glRectf(-0.5f, -0.5f, 0.5f, 0.5f);", "differs", "glBlendFunc(GL_ONE, GL_ONE)", "GL_TRIANGLES"),
    Case("opaque drawing after blending", "glEnable(GL_BLEND); glBlendFunc(GL_ONE, GL_ONE); "
         "glRectf(-1.0f, -1.0f, -0.8f, -0.8f); glDisable(GL_BLEND);", "differs", "glBlendFunc(GL_ONE, GL_ONE)",
         "GL_TRIANGLES"),
    Case("blend equation", "glEnable(GL_BLEND); glBlendEquation(GL_FUNC_REVERSE_SUBTRACT);", "differs",
         "glBlendEquation(GL_FUNC_REVERSE_SUBTRACT)", "GL_TRIANGLES"),
    Case("blending from a display list", "glNewList(1, GL_COMPILE); glBlendFunc(GL_ONE, GL_ONE); glEndList(); "
         "glEnable(GL_BLEND); glCallList(1);", "differs", "glBlendFunc(GL_ONE, GL_ONE)", "GL_LINES"),
    Case("line stipple", "glEnable(GL_LINE_STIPPLE); glLineStipple(1, 0x0F0F);", "differs",
         "glLineStipple(1, 0x0f0f)", "GL_LINES"),
    Case("polygon stipple", "glEnable(GL_POLYGON_STIPPLE); glPolygonStipple(holes);", "differs",
         "glPolygonStipple", "GL_TRIANGLES"),
    Case("glDepthFunc(GL_GREATER) with the depth test", "glEnable(GL_DEPTH_TEST); glDepthFunc(GL_GREATER);",
         "differs", "glDepthFunc(GL_GREATER)", "GL_TRIANGLES", baseline="depth test"),
    Case("depth mask", "glEnable(GL_DEPTH_TEST); glDepthMask(GL_FALSE);", "differs", "glDepthMask(GL_FALSE)",
         "GL_TRIANGLES", baseline="depth test"),
    Case("depth range", "glEnable(GL_DEPTH_TEST); glDepthRange(1.0, 0.0);", "differs", "glDepthRange(1, 0)",
         "GL_TRIANGLES", baseline="depth test"),
    Case("depth clear value", "glEnable(GL_DEPTH_TEST); glClearDepth(0.3); glClear(GL_DEPTH_BUFFER_BIT);",
         "differs", "glClearDepth(0.3)", "GL_TRIANGLES", baseline="depth test"),
    Case("colour mask", "glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE);", "differs",
         "glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE)", "GL_TRIANGLES"),
    Case("alpha test", "glEnable(GL_ALPHA_TEST); glAlphaFunc(GL_GREATER, 0.6f);", "differs",
         "glAlphaFunc(GL_GREATER, 0.6)", "GL_TRIANGLES"),
    Case("logic op", "glEnable(GL_COLOR_LOGIC_OP); glLogicOp(GL_XOR);", "differs", "glLogicOp(GL_XOR)",
         "GL_TRIANGLES"),
    Case("scissor test", "glEnable(GL_SCISSOR_TEST); glScissor(10, 10, 30, 30);", "differs",
         "glScissor(10, 10, 30, 30)", "GL_TRIANGLES"),
    Case("point size", "glPointSize(4.0f);", "differs", "glPointSize(4)", "GL_POINTS"),
    Case("line width", "glLineWidth(3.0f);", "differs", "glLineWidth(3)", "GL_LINES"),
    Case("antialiased points", "glEnable(GL_POINT_SMOOTH);", "differs", "glEnable(GL_POINT_SMOOTH)", "GL_POINTS"),
    Case("antialiased lines", "glEnable(GL_LINE_SMOOTH);", "differs", "glEnable(GL_LINE_SMOOTH)", "GL_LINES"),
    Case("polygon mode", "glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);", "differs",
         "glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)", "GL_TRIANGLES"),
    Case("polygon offset with the depth test",
         "glEnable(GL_DEPTH_TEST); glEnable(GL_POLYGON_OFFSET_FILL); glPolygonOffset(0.0f, 3000000.0f);",
         "differs", "glPolygonOffset(0, 3e+06)", "GL_TRIANGLES", baseline="depth test"),
    Case("draw buffer", "glDrawBuffer(GL_NONE);", None, "glDrawBuffer(GL_NONE)", "GL_TRIANGLES"),
    Case("glClear after a draw", "glRectf(-1.0f, -1.0f, -0.6f, -0.6f); glClear(GL_COLOR_BUFFER_BIT);", None,
         "glClear(GL_COLOR_BUFFER_BIT)"),
    Case("depth clear after a depth-tested draw",
         "glEnable(GL_DEPTH_TEST); glRectf(-1.0f, -1.0f, -0.6f, -0.6f); glClear(GL_DEPTH_BUFFER_BIT);", None,
         "glClear(GL_DEPTH_BUFFER_BIT)"),
    Case("clear through a colour mask", "glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE); "
         "glClear(GL_COLOR_BUFFER_BIT); glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);", None,
         "glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE)"),
    Case("bitmap", "glRasterPos2f(-0.9f, 0.8f); glBitmap(8, 8, 0.0f, 0.0f, 0.0f, 0.0f, bits);", "differs",
         "glBitmap"),
    Case("pixels drawn", "glRasterPos2f(0.7f, -0.9f); glDrawPixels(4, 4, GL_RGB, GL_UNSIGNED_BYTE, image);",
         "differs", "glDrawPixels"),
    Case("pixels copied", "glCopyPixels(0, 0, 20, 20, GL_COLOR);", None, "glCopyPixels"),
    Case("bitmap text", "glRasterPos2f(-0.8f, -0.8f); glutBitmapCharacter(GLUT_BITMAP_9_BY_15, 'A');", "differs",
         "glutBitmapCharacter"),
    Case("stroke text", "glPushMatrix(); glScalef(0.01f, 0.01f, 1.0f); glutStrokeCharacter(GLUT_STROKE_ROMAN, 'W'); "
         "glPopMatrix();", "differs", "glutStrokeCharacter"),
    Case("texture", "glEnable(GL_TEXTURE_2D);", None, "glEnable(GL_TEXTURE_2D)"),
    Case("selection mode", "glSelectBuffer(4, names); glRenderMode(GL_SELECT);", "differs",
         "glRenderMode(GL_SELECT)", approximable=False),
    Case("accumulation buffer", "glAccum(GL_LOAD, 1.0f);", None, "glAccum"),
    Case("evaluator draw in a GL_COMPILE_AND_EXECUTE list",
         "glNewList(90, GL_COMPILE_AND_EXECUTE); glEvalCoord1f(0.5f); glEndList();", None, "glEvalCoord1f"),
    Case("texture coordinate array", "glTexCoordPointer(2, GL_FLOAT, 0, bits);", None, "glTexCoordPointer"),
)
# Cases of the double-buffered program with a stencil buffer.
STENCIL_CASES = (
    Case("base", ""),
    Case("stencil test with a stencil buffer", "glEnable(GL_STENCIL_TEST); glStencilFunc(GL_NEVER, 0, 0);",
         "differs", "glStencilFunc(GL_NEVER, 0, 0)", "GL_TRIANGLES"),
    Case("stencil test passing everything", "glEnable(GL_STENCIL_TEST); glStencilFunc(GL_ALWAYS, 1, 1); "
         "glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);", "same"),
    Case("the back buffer named", "glDrawBuffer(GL_BACK);", "same"),
    Case("the front buffer in a double-buffered window", "glDrawBuffer(GL_FRONT);", None,
         "glDrawBuffer(GL_FRONT)", "GL_TRIANGLES"),
)

_PROLOGUE = r"""#include <GL/glut.h>
static int which = 0;
static GLubyte holes[128], solid[128];
static const GLubyte bits[8] = {0xFF, 0x81, 0x81, 0x81, 0x81, 0x81, 0x81, 0xFF};
static GLubyte image[48];
static const GLfloat red[4] = {1.0f, 0.0f, 0.0f, 1.0f};
static GLuint names[4];
static void keyboard(unsigned char key, int x, int y)
{
    which = key - '!';
    (void) x; (void) y;
}
static void scene(void)
{
    glBegin(GL_TRIANGLES);
    glColor4f(0.8f, 0.3f, 0.2f, 0.5f); glVertex3f(-0.7f, -0.6f, 0.2f);
    glColor4f(0.2f, 0.7f, 0.3f, 0.5f); glVertex3f(0.8f, -0.5f, -0.3f);
    glColor4f(0.3f, 0.2f, 0.9f, 0.5f); glVertex3f(0.1f, 0.9f, 0.0f);
    glEnd();
    glBegin(GL_LINES);
    glColor4f(1.0f, 1.0f, 0.0f, 0.5f); glVertex3f(-0.9f, 0.7f, 0.5f); glVertex3f(0.9f, -0.2f, -0.5f);
    glEnd();
    glBegin(GL_POINTS);
    glColor4f(0.0f, 1.0f, 1.0f, 0.5f); glVertex3f(-0.41f, 0.43f, 0.0f); glVertex3f(0.62f, 0.58f, 0.0f);
    glEnd();
}
static void display(void)
{
    glClearColor(0.1f, 0.1f, 0.1f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    switch (which) {
"""
_EPILOGUE = r"""    }
    scene();
    FINISH
}
int main(int argc, char **argv)
{
    int i;
    for (i = 0; i < 128; i++) {
        holes[i] = (GLubyte) ((i / 4) % 2 ? 0x0F : 0xF0);
        solid[i] = 0xFF;
    }
    for (i = 0; i < 48; i++)
        image[i] = (GLubyte) (i * 5);
    glutInit(&argc, argv);
    glutInitDisplayMode(MODE);
    glutInitWindowSize(96, 96);
    glutCreateWindow("unmodelled");
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
"""


def key(index: int) -> str:
    """The key choosing case ``index``: '!' onwards (the harness writes '<' as <LT>)."""
    character = chr(ord("!") + index)
    return "<LT>" if character == "<" else character


@dataclass(frozen=True)
class Program:
    path: Path
    cases: tuple[Case, ...]
    case_lines: dict[str, int]    # case name → the line of its first statement
    draw_lines: dict[str, int]    # GL_TRIANGLES, GL_LINES, GL_POINTS → the glBegin's line

    def position_of(self, case: Case, call: str) -> str:
        """file:line:column of the first ``call`` among the case's statements."""
        name = call.split("(")[0] + "("
        lines = self.path.read_text().splitlines()
        number = self.case_lines[case.name]
        while name not in lines[number - 1]:
            number += 1
            assert "break;" not in lines[number - 2], f"{call} is not in case {case.name}"
        return f"{self.path}:{number}:{lines[number - 1].index(name) + 1}"

    def keys(self, case: Case) -> str:
        return key(self.cases.index(case))

    def case(self, name: str) -> Case:
        return next(c for c in self.cases if c.name == name)


def write_program(folder: Path, name: str, cases=CASES, mode: str = "GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH",
                  finish: str = "glFlush();") -> Program:
    assert len(cases) <= 94, "one printable key per case, '!' onwards"
    lines = _PROLOGUE.splitlines()
    case_lines = {}
    for index, case in enumerate(cases):
        if case.code:
            # one statement a line: the interpreter's columns count from the line's start after
            # macro expansion, so a macro earlier on the line would move them
            lines.append(f"    case {index}:")
            case_lines[case.name] = len(lines) + 1
            lines += [f"        {statement.strip()};" for statement in case.code.split(";") if statement.strip()]
            lines.append("        break;")
    lines += _EPILOGUE.replace("FINISH", finish).replace("MODE", mode).splitlines()
    text = "\n".join(lines) + "\n"
    path = folder / f"{name}.c"
    path.write_text(text)
    draw_lines = {mode_name: next(i + 1 for i, line in enumerate(lines) if f"glBegin({mode_name})" in line)
                  for mode_name in ("GL_TRIANGLES", "GL_LINES", "GL_POINTS")}
    return Program(path, tuple(cases), case_lines, draw_lines)


def write_programs(folder: Path) -> tuple[Program, Program]:
    """The single-buffered program (no stencil buffer) and the double-buffered one with a stencil buffer."""
    return (write_program(folder, "unmodelled"),
            write_program(folder, "unmodelled_stencil", STENCIL_CASES,
                          "GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL", "glutSwapBuffers();"))
