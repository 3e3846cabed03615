"""Script to first image, stage by stage: where ``./legacygl render`` spends its time.

Not collected by pytest (run it directly; it imports bpy unless --no-blender):

    .venv/bin/python tests/benchmarks/pipeline_profile.py [SCENE.c] [--repeat N] [--engine cycles|eevee]
        [--no-blender] [--profile STAGE] [--size WxH] [--gn-evaluation]

SCENE defaults to tests/benchmarks/strips_1m.c (1000 strips of 1000 vertices, 8 positional
attenuated lights with specular). Each stage's time is printed per run, then the median of
the runs; peak memory is the process's maximum resident set (it includes bpy once loaded).
The stages, in the order ``render`` runs them:

  interpreter  compile and run the script (``import_script``: GL calls recorded)
  describe     group the recorded primitives into batches (``describe``), less triangulate
  triangulate  primitives to triangles (``rasterised_triangles``, called by describe)
  corners      depth plan and per-corner data, numpy lighting included (``plan_depths``, ``corner_data``)
  mesh         writing the Blender meshes (``scene_builder._write_mesh``)
  nodes        materials, lights, node groups and drivers (``build_material``, ``install_node_shading``)
  other        the rest of ``build_scene`` (camera, world, collection)
  render       the first frame (``pipeline.render_png``; it evaluates the geometry-nodes lighting)

``--gn-evaluation`` also times one evaluation of the built scene after the render (apart from
the total), which is mostly the geometry-nodes lighting of every mesh point (corners of one GL
vertex share a point: ``corner_data.shared_points``), and counts the points and corners lit.
``--corner-path`` builds every corner as a point of its own (the lighting then runs per corner,
as before shared points), for a side-by-side measurement.

``--profile STAGE`` runs cProfile over one stage (interpreter, describe, build, render) of the
first run and prints its 25 most expensive functions by cumulative and by own time.
"""
from __future__ import annotations

import argparse
import contextlib
import cProfile
import pstats
import resource
import statistics
import sys
import tempfile
import time
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
DEFAULT_SCENE = ROOT / "tests" / "benchmarks" / "strips_1m.c"
STAGES = ("interpreter", "describe", "triangulate", "corners", "mesh", "nodes", "other", "render")


class StageClock:
    """Seconds per stage, wall clock and this process's CPU time (all its threads: on a shared
    machine the CPU time of a single-threaded stage is the steadier figure); ``wrap`` times a
    function wherever the pipeline calls it."""

    def __init__(self):
        self.seconds: dict[str, float] = defaultdict(float)
        self.cpu: dict[str, float] = defaultdict(float)

    def wrap(self, stage: str, function):
        def timed(*args, **kwargs):
            with self.stage(stage):
                return function(*args, **kwargs)
        return timed

    @contextlib.contextmanager
    def stage(self, stage: str):
        started, cpu = time.perf_counter(), time.process_time()
        try:
            yield
        finally:
            self.seconds[stage] += time.perf_counter() - started
            self.cpu[stage] += time.process_time() - cpu


@contextlib.contextmanager
def profiled(enabled: bool, title: str):
    if not enabled:
        yield
        return
    from legacy_gl.addon.script.c import program
    profile = cProfile.Profile()
    run_with_big_stack = program.run_with_big_stack

    def in_script_thread(function, *args):  # the script runs in a thread of its own
        return run_with_big_stack(lambda: profile.runcall(function), *args)
    program.run_with_big_stack = in_script_thread
    profile.enable()
    try:
        yield
    finally:
        profile.disable()
        program.run_with_big_stack = run_with_big_stack
        print(f"--- cProfile: {title} ---")
        stats = pstats.Stats(profile, stream=sys.stdout)
        stats.sort_stats("cumulative").print_stats(25)
        stats.sort_stats("tottime").print_stats(25)


@contextlib.contextmanager
def patched(module, name: str, replacement):
    original = getattr(module, name)
    setattr(module, name, replacement)
    try:
        yield
    finally:
        setattr(module, name, original)


def run_once(scene_path: Path, blender: bool, engine: str, profile: str | None, render_size, output: Path,
             gn_evaluation: bool = False, corner_path: bool = False) -> dict:
    from legacy_gl.addon.scene import corner_data as corner_data_module
    from legacy_gl.addon.scene import triangulate
    from legacy_gl.addon.scene.description import describe
    from legacy_gl.addon.script.importer import import_script

    clock = StageClock()
    extra: dict[str, float] = {}
    counts: dict[str, int] = {}
    with clock.stage("interpreter"), profiled(profile == "interpreter", "interpreter"):
        result = import_script(str(scene_path))
    split = clock.wrap("triangulate", triangulate.rasterised_triangles)
    with clock.stage("describe"), profiled(profile == "describe", "describe"):
        description = describe(result.frame, split=split)
    clock.seconds["describe"] -= clock.seconds["triangulate"]
    clock.cpu["describe"] -= clock.cpu["triangulate"]
    if blender:
        import bpy

        from legacy_gl.operators import gl_materials, pipeline, scene_builder
        pipeline.empty_file()
        scene = bpy.context.scene
        wrapped = {"corners": [(scene_builder, "corner_data"), (scene_builder, "plan_depths")],
                   "mesh": [(scene_builder, "_write_mesh")],
                   "nodes": [(gl_materials, "build_material"), (scene_builder, "install_node_shading"),
                             (scene_builder.gl_lights, "build_light")]}
        with contextlib.ExitStack() as stack:
            for stage, targets in wrapped.items():
                for module, name in targets:
                    stack.enter_context(patched(module, name, clock.wrap(stage, getattr(module, name))))
            if corner_path:  # no shared points: every corner lit on its own
                stack.enter_context(patched(corner_data_module, "shared_points", lambda *_: None))
            with clock.stage("build"), profiled(profile == "build", "build_scene"):
                scene_builder.build_scene(scene, description, scene_path, render_size=render_size)
        for measure in (clock.seconds, clock.cpu):
            measure["other"] = measure.pop("build") - sum(measure[s] for s in ("corners", "mesh", "nodes"))
        with clock.stage("render"), profiled(profile == "render", "render"):
            pipeline.render_png(scene, engine, output)
        if gn_evaluation:  # outside the total: the render evaluated its own copy of the scene
            for obj in scene.objects:
                if obj.modifiers:
                    obj.update_tag()  # its geometry-nodes lighting runs again at the next evaluation
            started = time.perf_counter()
            bpy.context.view_layer.update()
            extra["gn evaluation"] = time.perf_counter() - started
            lit = [obj.data for obj in scene.objects if obj.modifiers and obj.type == "MESH"]
            counts["points lit"] = sum(len(mesh.vertices) for mesh in lit)
            counts["corners lit"] = sum(len(mesh.loops) for mesh in lit)
    vertices = sum(len(batch.eye_positions) for batch in description.batches)
    triangles = sum(len(batch.triangles) for batch in description.batches)
    return {"seconds": dict(clock.seconds), "cpu": dict(clock.cpu), "vertices": vertices, "triangles": triangles,
            "batches": len(description.batches), "extra": extra, "counts": counts}


def peak_memory_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("scene", nargs="?", type=Path, default=DEFAULT_SCENE)
    parser.add_argument("--repeat", type=int, default=3, help="runs, of which the median is printed (default 3)")
    parser.add_argument("--engine", choices=("cycles", "eevee"), default="cycles")
    parser.add_argument("--size", default=None, help="render size WxH (default: the script's window)")
    parser.add_argument("--no-blender", action="store_true", help="interpreter and description only")
    parser.add_argument("--profile", choices=("interpreter", "describe", "build", "render"), default=None)
    parser.add_argument("--corner-path", action="store_true",
                        help="a mesh point per corner (no shared points), as before shared points")
    parser.add_argument("--gn-evaluation", action="store_true",
                        help="after the render, time one evaluation of the scene (geometry-nodes lighting "
                             "of every corner), apart from the total")
    options = parser.parse_args()
    render_size = tuple(int(v) for v in options.size.lower().split("x")) if options.size else None
    runs = []
    with tempfile.TemporaryDirectory() as folder:
        for index in range(options.repeat):
            run = run_once(options.scene, not options.no_blender, options.engine,
                           options.profile if index == 0 else None, render_size, Path(folder) / "frame.png",
                           options.gn_evaluation, options.corner_path)
            runs.append(run)
            stages = [s for s in STAGES if s in run["seconds"]]
            print(f"run {index + 1}: " + "  ".join(f"{s} {run['seconds'][s]:.2f}" for s in stages)
                  + f"  total {sum(run['seconds'].values()):.2f} s", flush=True)
    stages = [s for s in STAGES if s in runs[0]["seconds"]]
    first = runs[0]
    print(f"{options.scene.name}: {first['vertices']:,} vertices, {first['triangles']:,} triangles, "
          f"{first['batches']} batches; median of {len(runs)} runs, wall clock and (CPU time):")
    for stage in stages + ["total"]:
        wall, cpu = (statistics.median(sum(run[m].values()) if stage == "total" else run[m][stage] for run in runs)
                     for m in ("seconds", "cpu"))
        note = "  (script to first image, Blender's start-up excluded)" if stage == "total" else ""
        print(f"  {stage:<12} {wall:7.2f} s  ({cpu:6.2f} s){note}")
    for name in runs[0]["extra"]:
        print(f"  {name:<12} {statistics.median(run['extra'][name] for run in runs):7.2f} s  (apart from the total)")
    for name, count in runs[0]["counts"].items():
        print(f"  {name:<12} {count:,}")
    print(f"  peak memory  {peak_memory_mb():7.0f} MB (maximum resident set of this process)")


if __name__ == "__main__":
    main()
