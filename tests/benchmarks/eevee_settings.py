"""EEVEE's first and warm frames under one setting at a time: what EEVEE spends its seconds on.

Not collected by pytest (run it directly):

    .venv/bin/python tests/benchmarks/eevee_settings.py [--variants A,B,...] [--runs 2] [--warm 5]
        [--scene light|plain] [--method gouraud_gn|phong|phong_all_on] [--size 500x500]

Each (variant, run) is a fresh process with an empty ``MESA_SHADER_CACHE_DIR`` (as on a user's
first render), which builds the scene, applies ``configure_engine`` and then the variant, renders
the first frame and ``--warm`` more; it prints a JSON line. The parent prints, per variant, the
median first frame over the runs, the median warm frame over every run's warm frames (wall clock, and the process's CPU
time: all its threads, the steadier figure on a shared machine), and
whether every PNG is byte-for-byte the baseline's pixels (``same pixels``). The files in the
shader cache after the first frame count the programs Mesa compiled for it, which no load moves.

A variant may join several with "+" (``world_probe_128+shadow_pool_16``).
``--child VARIANT`` is the fresh process's own entry point.
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
LIGHT_C = ROOT / "examples" / "light.c"


def _eevee(**values):
    def apply(scene):
        for name, value in values.items():
            setattr(scene.eevee, name, value)
    return apply


def _render(**values):
    def apply(scene):
        for name, value in values.items():
            setattr(scene.render, name, value)
    return apply


def _no_world(scene):
    scene.world = None


def _plain_world(scene):
    """A world without nodes: EEVEE draws its colour."""
    import bpy
    world = bpy.data.worlds.new("plain")
    world.use_nodes = False
    if scene.world is not None:
        world.color = scene.world.color
    scene.world = world


def _world_probe(resolution: str):
    """The world's light probe (EEVEE bakes the world into a sphere probe on every render)."""
    def apply(scene):
        if scene.world is not None:
            scene.world.probe_resolution = resolution
    return apply


def _objects(**values):
    """Every object's visibility flags (``visible_shadow``: whether EEVEE renders it into shadow maps)."""
    def apply(scene):
        for obj in scene.objects:
            for name, value in values.items():
                if hasattr(obj, name):
                    setattr(obj, name, value)
    return apply


def _preferences(**values):
    """Preferences read when the GPU backend starts (before the first render)."""
    def apply(scene):
        import bpy
        for name, value in values.items():
            setattr(bpy.context.preferences.system, name, value)
    return apply


def _combined(*steps):
    def apply(scene):
        for step in steps:
            step(scene)
    return apply


# name -> (function of the scene, whether it applies before the first render only)
VARIANTS = {
    "baseline": (lambda scene: None, False),
    "shadow_pool_16": (_eevee(shadow_pool_size="16"), False),
    "cubemap_128": (_eevee(gi_cubemap_resolution="128"), False),
    "irradiance_pool_16": (_eevee(gi_irradiance_pool_size="16"), False),
    "volumetric_tile_16": (_eevee(volumetric_tile_size="16", volumetric_samples=1,
                                  use_volumetric_shadows=False), False),
    "no_fast_gi": (_eevee(use_fast_gi=False), False),
    "light_threshold_1": (_eevee(light_threshold=1.0), False),
    "overscan_on": (_eevee(use_overscan=True), False),
    "clamp_1": (_eevee(clamp_surface_direct=1.0, clamp_surface_indirect=1.0), False),
    "high_quality_normals": (_render(use_high_quality_normals=True), False),
    "threads_1": (_render(threads_mode="FIXED", threads=1), False),
    "no_world": (_no_world, False),
    "plain_world": (_plain_world, False),
    "world_probe_128": (_world_probe("128"), False),
    "world_probe_512": (_world_probe("512"), False),
    "world_probe_1024": (_world_probe("1024"), False),  # Blender's default, before configure_engine set 128
    "no_object_shadows": (_objects(visible_shadow=False), False),
    "subprocess_1": (_preferences(shader_compilation_method="SUBPROCESS", gpu_shader_workers=1), True),
    "workers_2": (_preferences(gpu_shader_workers=2), True),
}


def variant(name: str):
    """(apply, before the first render only) for a variant, or for several joined by "+"."""
    parts = [VARIANTS[part] for part in name.split("+")]
    return _combined(*(apply for apply, _ in parts)), any(before for _, before in parts)


def child(arguments) -> None:
    import bpy

    from legacy_gl.cli.bench import blender_worker
    from legacy_gl.operators import render_settings
    from legacy_gl.operators.pipeline import blender_stdout_silenced, empty_file
    apply, before_only = variant(arguments.child)
    size = tuple(int(v) for v in arguments.size.split("x"))
    started = time.perf_counter()
    empty_file()
    scene = bpy.context.scene
    if arguments.scene == "plain":
        blender_worker._plain_scene(scene, size)
    else:
        job = {"script": str(LIGHT_C)}
        description, _, _ = blender_worker.describe_scene(job)
        blender_worker.build(scene, description, str(LIGHT_C), arguments.method)
        bpy.context.view_layer.update()
    build_s = time.perf_counter() - started
    out = Path(arguments.out)
    times, cpu = [], []
    for frame in range(1 + arguments.warm):
        render_settings.configure_colour_management(scene)
        render_settings.configure_engine(scene, "eevee")
        if frame == 0 or not before_only:
            apply(scene)
        scene.render.resolution_x, scene.render.resolution_y = size
        scene.render.filepath = str(out / f"frame{frame}.png")
        wall, used = time.perf_counter(), time.process_time()
        with blender_stdout_silenced():
            bpy.ops.render.render(write_still=True, scene=scene.name)
        times.append(time.perf_counter() - wall)
        cpu.append(time.process_time() - used)
        if frame == 0:
            compiled = _cache_entries()
    print(json.dumps({"variant": arguments.child, "build_s": build_s, "first_s": times[0],
                      "warm_s": times[1:], "first_cpu_s": cpu[0], "warm_cpu_s": cpu[1:],
                      "cache_entries": compiled[0], "cache_bytes": compiled[1]}), flush=True)


def _cache_entries() -> tuple[int, int]:
    """Files and bytes in Mesa's shader cache: the programs Mesa compiled so far, a count the
    machine's load does not move."""
    files = [p for p in Path(os.environ["MESA_SHADER_CACHE_DIR"]).rglob("*") if p.is_file() and p.name != "index"]
    return len(files), sum(p.stat().st_size for p in files)


def _pixels(png: Path):
    from legacy_gl.addon.reference import images
    return images.read_image(str(png))


def parent(arguments) -> None:
    import numpy as np
    variants = arguments.variants.split(",")
    rows = {}
    baseline_pixels = None
    with tempfile.TemporaryDirectory(prefix="eevee-settings-") as folder:
        for run in range(arguments.runs):
            for variant in variants:  # interleaved: load changes hit every variant alike
                out = Path(folder, f"{variant}-{run}")
                out.mkdir()
                env = dict(os.environ, MESA_SHADER_CACHE_DIR=str(out / "mesa-shader-cache"))
                command = [sys.executable, __file__, "--child", variant, "--out", str(out),
                           "--scene", arguments.scene, "--method", arguments.method, "--size", arguments.size,
                           "--warm", str(arguments.warm)]
                completed = subprocess.run(command, capture_output=True, text=True, env=env, timeout=900)
                lines = [line for line in completed.stdout.splitlines() if line.startswith("{")]
                if completed.returncode != 0 or not lines:
                    print(f"{variant} run {run} failed: {completed.stderr[-2000:]}", file=sys.stderr)
                    continue
                result = json.loads(lines[-1])
                frames = [_pixels(png) for png in sorted(out.glob("frame*.png"))]
                if variant == "baseline" and baseline_pixels is None:
                    baseline_pixels = frames[0]
                result["frames_agree"] = all(np.array_equal(frames[0], f) for f in frames)
                result["pixels"] = frames[0]
                rows.setdefault(variant, []).append(result)
                print(f"{variant} run {run}: first {result['first_s']:.2f} s (cpu {result['first_cpu_s']:.2f}), "
                      f"warm {statistics.median(result['warm_s']):.2f} s (cpu {statistics.median(result['warm_cpu_s']):.2f}), build {result['build_s']:.2f} s, "
                      f"Mesa cache {result['cache_entries']} files {result['cache_bytes'] / 1e6:.1f} MB, "
                      f"load {os.getloadavg()[0]:.1f}", flush=True)
    print("\n| variant | first frame, wall (CPU) | Mesa programs compiled | warm frame, wall (CPU) "
          "| same pixels as baseline |")
    print("| --- | --- | --- | --- | --- |")
    for variant, results in rows.items():
        first = statistics.median(r["first_s"] for r in results)
        warm = statistics.median(t for r in results for t in r["warm_s"])
        first_cpu = statistics.median(r["first_cpu_s"] for r in results)
        warm_cpu = statistics.median(t for r in results for t in r["warm_cpu_s"])
        same = "no baseline" if baseline_pixels is None else (
            "yes" if all(np.array_equal(r["pixels"], baseline_pixels) and r["frames_agree"] for r in results)
            else f"no (max diff {max(int(np.abs(r['pixels'].astype(int) - baseline_pixels.astype(int)).max()) for r in results)})")
        entries = statistics.median(r["cache_entries"] for r in results)
        print(f"| {variant} | {first:.2f} s ({first_cpu:.2f} s), {len(results)} runs | {entries:.0f} "
              f"| {warm:.2f} s ({warm_cpu:.2f} s) "
              f"| {same} |")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--variants", default="baseline")
    parser.add_argument("--runs", type=int, default=2)
    parser.add_argument("--warm", type=int, default=5)
    parser.add_argument("--scene", choices=("light", "plain"), default="light")
    parser.add_argument("--method", default="gouraud_gn")
    parser.add_argument("--size", default="500x500")
    parser.add_argument("--child")
    parser.add_argument("--out")
    arguments = parser.parse_args()
    if arguments.child:
        child(arguments)
    else:
        parent(arguments)


if __name__ == "__main__":
    main()
