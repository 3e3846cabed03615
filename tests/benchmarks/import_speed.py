"""Import speed: a script drawing one million vertices (1000 x 1000 nested loops of
glNormal3f/glVertex3f with float arithmetic, one triangle strip per row), run by hand, not collected by pytest:

    .venv/bin/python tests/benchmarks/import_speed.py [--stub] [--size N]

Without --stub it times the full ``import_script``; with --stub it times compile + run
against a library of no-op GL calls and reports steps and library calls per second."""
from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

SCRIPT = r"""
#include <GL/glut.h>
#include <math.h>
#define N %(n)d
#define PRIMITIVE %(primitive)s

void display(void)
{
    int i, j;
    float step = 2.0f / N, half_step = 4.0f / N;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (i = 0; i < N; i++) {
        float y0 = -1.0f + i * step, y1 = y0 + step;
        glBegin(PRIMITIVE);
        for (j = 0; j < N; j++) {
            float x = -1.0f + (j / 2) * half_step;
            float y = (j & 1) ? y1 : y0;
            float z = 0.5f * (x * x - y * y);
            glNormal3f(-x, y, 1.0f);
            glVertex3f(x, y, z);
        }
        glEnd();
    }
    glFlush();
}

void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei) w, (GLsizei) h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (GLfloat) w / (GLfloat) h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(500, 500);
    glutCreateWindow(argv[0]);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
"""


class StubLibrary(dict):
    """No-op GL/GLU/GLUT: counts calls; glutMainLoop calls reshape then display once."""

    def __init__(self, names):
        super().__init__()
        self.calls = 0
        self.callbacks = {}
        for name in names:
            self[name] = self._noop
        for name in ("glutDisplayFunc", "glutReshapeFunc"):
            self[name] = self._register(name)
        self["glutMainLoop"] = self._main_loop
        self["glNormal3f"] = self._counted
        self["glVertex3f"] = self._counted

    def _noop(self, *args):
        return 0

    def _counted(self, x, y, z):
        self.calls += 1

    def _register(self, name):
        def register(callback):
            self.callbacks[name] = callback
        return register

    def _main_loop(self):
        self.callbacks["glutReshapeFunc"](500, 500)
        self.callbacks["glutDisplayFunc"]()


def library_names_from_headers() -> set[str]:
    import re
    headers = Path(__file__).resolve().parents[2] / "addon" / "script" / "headers" / "GL"
    names = set()
    for header in headers.glob("*.h"):
        names |= set(re.findall(r"\b((?:gl|glu|glut)[A-Z][A-Za-z0-9]*)\s*\(", header.read_text()))
    return names


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--stub", action="store_true", help="time against no-op GL calls, not the full import")
    parser.add_argument("--size", type=int, default=1000, help="vertices per side (default 1000: 1M vertices)")
    parser.add_argument("--primitive", default="GL_TRIANGLE_STRIP",
                        help="one strip per row (default GL_TRIANGLE_STRIP; GL_POINTS records without lighting)")
    options = parser.parse_args()
    sys.setrecursionlimit(10000)
    from legacy_gl.addon.script.runtime.interface import ScriptContext
    from legacy_gl.addon.script.c.program import Limits, compile_script

    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "million.c"
        path.write_text(SCRIPT % {"n": options.size, "primitive": options.primitive})
        if not options.stub:
            from legacy_gl.addon.script.importer import import_script
            start = time.perf_counter()
            import_script(path)
            elapsed = time.perf_counter() - start
            vertices = options.size ** 2
            print(f"full import of {vertices:,} vertices: {elapsed:.2f} s "
                  f"({2 * vertices / elapsed:,.0f} GL calls/s)")
            return
        names = library_names_from_headers()
        library = StubLibrary(names)
        start = time.perf_counter()
        program = compile_script(path, library_names=names, limits=Limits(step_budget=10**9))
        compiled = time.perf_counter()
        context = ScriptContext()
        program.run(library, context)
        ran = time.perf_counter()
        run = ran - compiled
        print(f"compile: {compiled - start:.3f} s; run: {run:.2f} s for {library.calls:,} glNormal3f/glVertex3f "
              f"calls ({library.calls / run:,.0f} calls/s), {program.steps_used:,} steps "
              f"({program.steps_used / run:,.0f} steps/s)")


if __name__ == "__main__":
    main()
