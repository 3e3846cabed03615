"""What a bench run measures: the full matrix (3 to 13 minutes on 2 cores, by their load) or ``--quick``
(one small scene, two methods, one resolution, Cycles: about a minute)."""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from . import scenes as scene_module
from .scenes import Scene

ALL_METHODS = ("flat", "gouraud_gn", "gouraud_numpy", "phong", "phong_all_on", "principled")
# The shade model Mesa draws for each method's error: GL_FLAT, GL_SMOOTH, the per-fragment
# reference, or the program as it is (what the user's Principled scene stands in for).
REFERENCE_OF_METHOD = {"flat": "flat", "gouraud_gn": "smooth", "gouraud_numpy": "smooth", "phong": "phong",
                       "phong_all_on": "phong", "principled": "program"}


@dataclass
class Plan:
    quick: bool
    matrix: list[Scene]                 # time against error: every method, engine and size
    methods: tuple[str, ...]
    engines: tuple[str, ...]
    sizes: dict[str, list[tuple[int, int]]]  # scene name -> render sizes
    repeats: dict[str, int]             # engine -> timed frames after the first, per render
    growth: list[Scene]                 # cost growth against vertex count (8 lights)...
    light_growth: list[Scene]           # ... and light count
    live: list[Scene]                   # live editing (moving a light)
    first_frame: Scene | None           # EEVEE's first frame split (light.c), None: not measured
    mesa_frames: int = 25  # frames take milliseconds: many, for a median that shared cores move little
    live_repeats: int = 5
    notes: list[str] = field(default_factory=list)


def _sizes(scene: Scene, quick: bool) -> list[tuple[int, int]]:
    width, height = scene.window
    if quick:
        return [(width, height)]
    return [(width // 2, height // 2), (width, height)]


def quick_plan(folder: Path) -> Plan:
    small = scene_module.generated_scene(folder, 1000, 2, "spot+attenuation", window=(100, 100))
    bigger = scene_module.generated_scene(folder, 4000, 2, "spot+attenuation", window=(100, 100))
    return Plan(quick=True, matrix=[small], methods=("flat", "gouraud_gn"), engines=("cycles",),
                sizes={small.name: _sizes(small, True)}, repeats={"cycles": 3}, growth=[small, bigger], light_growth=[],
                live=[small], first_frame=None, mesa_frames=9, live_repeats=3,
                notes=["--quick: one generated scene, flat and GL-exact Gouraud (geometry nodes), Cycles only, "
                       "one resolution; growth from two sizes; no EEVEE, no million-vertex scene."])


def full_plan(folder: Path) -> Plan:
    # 1 light without spot and attenuation, 8 with: the ends of the family at 10k vertices (EEVEE's
    # frames take seconds here; 2 lights and the other combinations are in the growth sweep).
    family = [scene_module.generated_scene(folder, 10_000, 1, "directional"),
              scene_module.generated_scene(folder, 10_000, 8, "spot+attenuation")]
    matrix = scene_module.example_scenes() + family
    growth = [scene_module.generated_scene(folder, count, 8, "positional+attenuation", window=(500, 500))
              for count in (1000, 10_000, 100_000)] + [scene_module.issue_scene(folder)]
    light_growth = [scene_module.generated_scene(folder, 100_000, lights, "directional", window=(500, 500))
                    for lights in (1, 2, 8)]
    light_c = matrix[0]
    return Plan(quick=False, matrix=matrix, methods=ALL_METHODS, engines=("cycles", "eevee"),
                sizes={scene.name: _sizes(scene, False) for scene in matrix}, repeats={"cycles": 3, "eevee": 2},
                growth=growth,
                light_growth=light_growth, live=[growth[2], growth[3]], first_frame=light_c,
                notes=["Time against error: the three examples and the generated family at 10k vertices with "
                       "1 directional light and with 8 spot lights with attenuation, every method, both engines, "
                       "at half and full window size. Cost growth: 1k to 1M vertices with 8 positional "
                       "attenuated lights (1M: the scene of issue 14), and 1, 2, 8 directional lights at 100k, "
                       "GL-exact Gouraud (geometry nodes) in Cycles."])
