"""Writes the OBJ test's asset: asset.obj + asset.mtl (a sphere of two materials on an unlit
base) and asset.c, the GL program drawing the same triangles with the same materials and the
lights of asset_lights.json, for Mesa. Run from the repository root after changing any of them:
``.venv/bin/python tests/materials/make_asset.py``."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from legacy_gl.addon.materials.lights_json import read_lights
from legacy_gl.addon.materials.mtl import read_mtl

HERE = Path(__file__).resolve().parent
STACKS, SLICES = 8, 12


def _f(value) -> str:
    return repr(float(np.float32(value)))


def sphere():
    """Vertices, normals and (material, triangle) faces of a unit UV sphere, triangles only."""
    positions, faces = [], []
    for stack in range(STACKS + 1):
        phi = math.pi * stack / STACKS
        for slice_ in range(SLICES):
            theta = 2.0 * math.pi * slice_ / SLICES
            positions.append((math.sin(phi) * math.cos(theta), math.cos(phi), -math.sin(phi) * math.sin(theta)))
    for stack in range(STACKS):
        material = "red_plastic" if stack < STACKS // 2 else "matte_blue"
        for slice_ in range(SLICES):
            a = stack * SLICES + slice_
            b = stack * SLICES + (slice_ + 1) % SLICES
            c, d = a + SLICES, b + SLICES
            if stack > 0:
                faces.append((material, (a, c, b)))
            if stack < STACKS - 1:
                faces.append((material, (b, c, d)))
    return positions, faces


def main(folder: Path = HERE) -> None:
    """Writes asset.obj and asset.c into ``folder`` (from asset.mtl and asset_lights.json here)."""
    positions, faces = sphere()
    normals = [tuple(float(np.float32(v)) for v in p) for p in positions]
    base = len(positions)
    positions += [(-1.6, -1.2, 1.6), (1.6, -1.2, 1.6), (1.6, -1.2, -1.6), (-1.6, -1.2, -1.6)]
    normals += [(0.0, 1.0, 0.0)] * 4
    faces += [("flat_yellow", (base, base + 1, base + 2)), ("flat_yellow", (base, base + 2, base + 3))]
    lines = ["# The OBJ test's asset (tests/materials/make_asset.py writes it)", "mtllib asset.mtl", "o asset"]
    lines += [f"v {_f(x)} {_f(y)} {_f(z)}" for x, y, z in positions]
    lines += [f"vn {_f(x)} {_f(y)} {_f(z)}" for x, y, z in normals]
    current = None
    for material, triangle in faces:
        if material != current:
            lines.append(f"usemtl {material}")
            current = material
        lines.append("f " + " ".join(f"{i + 1}//{i + 1}" for i in triangle))
    (folder / "asset.obj").write_text("\n".join(lines) + "\n")

    table = read_mtl(HERE / "asset.mtl")
    setup = read_lights(HERE / "asset_lights.json")
    draw = []
    current = None
    for material, triangle in faces:
        if material != current:
            if current is not None:
                draw.append("    glEnd();")
            entry = table.entry(material)
            if entry.lighting:
                draw.append("    glEnable(GL_LIGHTING);")
                for name in ("ambient", "diffuse", "specular", "emission"):
                    values = ", ".join(_f(v) for v in getattr(entry.front, name))
                    draw.append(f"    {{ GLfloat v[] = {{{values}}}; glMaterialfv(GL_FRONT_AND_BACK, "
                                f"GL_{name.upper()}, v); }}")
                draw.append(f"    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, {_f(entry.front.shininess)});")
            else:
                draw.append("    glDisable(GL_LIGHTING);")
                draw.append("    glColor4f({});".format(", ".join(_f(v) for v in entry.front.diffuse)))
            draw.append("    glBegin(GL_TRIANGLES);")
            current = material
        for i in triangle:
            draw.append("    glNormal3f({}, {}, {}); glVertex3f({}, {}, {});".format(
                *map(_f, normals[i]), *map(_f, positions[i])))
    draw.append("    glEnd();")
    clear = ", ".join(_f(v) for v in setup.clear_color)
    width, height = setup.window
    calls = "\n".join("    " + line for line in setup.c_calls(setup.camera).splitlines())
    source = f"""/* asset.c: asset.obj drawn with the materials of asset.mtl and the lights of
 * asset_lights.json, for the OBJ test (tests/test_obj_assets.py); written by
 * tests/materials/make_asset.py. */
#include <GL/glut.h>

static void display(void)
{{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
{calls}
    glEnable(GL_DEPTH_TEST);
{chr(10).join(draw)}
    glFlush();
}}

static void reshape(int w, int h)
{{
    glViewport(0, 0, w, h);
}}

int main(int argc, char **argv)
{{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize({width}, {height});
    glutCreateWindow("asset");
    glClearColor({clear});
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}}
"""
    (folder / "asset.c").write_text(source)


if __name__ == "__main__":
    main()
