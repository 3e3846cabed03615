"""Per-vertex colours: the numpy core vs the geometry-nodes group, time per update and accuracy.

Not collected by pytest (run it directly):
    .venv/bin/python tests/benchmarks/vertex_colors.py [CORNERS ...]

For each size, a mesh of separate random triangles is lit by a two-light setup
(a directional light with specular, a positional attenuated spot light; local viewer,
two-sided); one light is moved before each timed update. "update" is what it takes
for the new colours to be in the evaluated mesh: for NUMPY the depsgraph handler
(re-lighting and writing gl_lit) and the re-evaluation it causes, for GEOMETRY_NODES
the depsgraph evaluation of the modifier (drivers included). The difference is the
largest per-channel distance of gl_lit/gl_lit_back from the core in float64.
"""
from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import bpy  # noqa: E402

import test_nodes as helpers  # noqa: E402
from legacy_gl.addon.blender_contract import LIT_ATTRIBUTE, LIT_BACK_ATTRIBUTE  # noqa: E402
from legacy_gl.addon.gl.state import LightingSetup, LightModel, LightSource, Material  # noqa: E402
from legacy_gl.nodes import handlers, materials  # noqa: E402


def setup() -> LightingSetup:
    sun = LightSource(diffuse=(1, 1, 1, 1), specular=(1, 1, 1, 1), position=(0, 0, 1, 0), enabled=True)
    spot = LightSource(diffuse=(0.8, 0.6, 0.2, 1), specular=(0.5, 0.5, 0.5, 1), ambient=(0.1, 0.1, 0.1, 1),
                       position=(0, 0, 1, 1), spot_cutoff=60.0, spot_exponent=4.0, linear_attenuation=0.2,
                       enabled=True)
    front = Material(specular=(1, 1, 1, 1), shininess=50.0)
    back = Material(diffuse=(0.2, 0.8, 0.3, 1), specular=(0.3, 0.3, 0.3, 1), shininess=10.0)
    return LightingSetup(lighting=True, lights=(sun, spot) + (LightSource(),) * 6, front=front, back=back,
                         model=LightModel(local_viewer=True, two_side=True))


def measure(corners: int, method: str, repeats: int = 5) -> tuple[float, float]:
    bpy.ops.wm.read_factory_settings(use_empty=True)
    rng = np.random.default_rng(3)
    scene = helpers.RandomScene(bpy.context.scene, rng, setup(), corners=corners)
    materials.install_shading(scene.material, "GOURAUD", method)
    read = helpers.original_corner_colors if method == "NUMPY" else helpers.evaluated_corner_colors
    bpy.context.view_layer.update()
    times, worst = [], 0.0
    for step in range(repeats):
        moved = scene.placements[1][0].copy()
        moved[:3, 3] += (0.3, -0.2, 0.1)
        scene.place_light(1, moved)
        start = time.perf_counter()
        bpy.context.view_layer.update()
        if method == "NUMPY":
            bpy.context.view_layer.update()  # the re-evaluation of the written mesh
        times.append(time.perf_counter() - start)
        front, back = scene.expected()
        worst = max(worst, np.abs(read(scene.object, LIT_ATTRIBUTE) - front).max(),
                    np.abs(read(scene.object, LIT_BACK_ATTRIBUTE) - back).max())
    return float(np.median(times)), worst


def main(sizes: list[int]) -> None:
    from legacy_gl.operators import properties, registration
    registration.register_module(properties)
    handlers.register()
    for corners in sizes:
        for method in ("NUMPY", "GEOMETRY_NODES"):
            seconds, worst = measure(corners - corners % 3, method)
            print(f"{corners:>7} corners  {method:<15} {seconds * 1000:8.1f} ms/update  "
                  f"max |gl_lit - core float64| = {worst:.2e}", flush=True)


if __name__ == "__main__":
    main([int(a) for a in sys.argv[1:]] or [2000, 200000])
