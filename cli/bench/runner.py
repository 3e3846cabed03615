"""Runs a plan: Mesa's timed frames and images, the Blender processes, the image errors.
Returns one JSON-able dict of everything measured; ``report.py`` and ``plots.py`` read it."""
from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from ...addon.reference import compare, images
from . import machine, mesa_timing
from .plan import REFERENCE_OF_METHOD, Plan
from .scenes import Scene


def _say(message: str) -> None:
    print(f"bench: {message}", file=sys.stderr, flush=True)


def mesa_key(scene: str, reference: str, size, lighting: bool = True) -> str:
    return f"{scene}|{reference}|{size[0]}x{size[1]}|{'lit' if lighting else 'unlit'}"


# The program with every polygon culled: frames of vertex work alone, lit and unlit, whose
# difference is Mesa's time to light the vertices without rasterisation's noise in it.
VERTEX_WORK = "vertex work"


class MesaRuns:
    """Each distinct Mesa run once: (scene, shade model, size, lighting)."""

    def __init__(self, out: Path, frames: int):
        self.out, self.frames = out, frames
        self.results: dict[str, dict] = {}
        self.images: dict[str, object] = {}
        self.gl: dict[str, str] = {}

    def run(self, scene: Scene, reference: str, size, lighting: bool = True) -> str:
        key = mesa_key(scene.name, reference, size, lighting)
        if key in self.results:
            return key
        shade = {"flat": "flat", "smooth": "smooth"}.get(reference, "")
        culled = reference == VERTEX_WORK
        frames = mesa_timing.time_frames(scene.path, scene.keys, scene.clicks, self.frames, shade=shade,
                                         size=tuple(size), lighting=lighting, phong=reference == "phong",
                                         image=not culled, cull_all=culled)
        png = None
        if frames.image is not None:
            png = self.out / f"{key.replace('|', '-')}.png"
            images.write_png(png, frames.image)
            self.images[key] = frames.image
        self.gl = {"renderer": frames.renderer, "version": frames.version}
        self.results[key] = {"scene": scene.name, "reference": reference, "size": list(size), "lighting": lighting,
                             "first_s": frames.first, "frames_s": frames.frames, "png": png and str(png)}
        return key


def _blender(jobs: list[dict], label: str, timeout: float, shader_cache: Path | None = None) -> list[dict]:
    """One Blender process for ``jobs``; its results, the partial ones if it dies or times out.

    Mesa keeps compiled shaders on disk (``~/.cache/mesa_shader_cache``), so an EEVEE process
    after an earlier one skips most compilation. Each process gets an empty cache of its own, as
    on a user's first run, unless ``shader_cache`` names one to reuse."""
    with tempfile.TemporaryDirectory(prefix="legacygl-bench-") as folder:
        jobs_path, results_path = Path(folder, "jobs.json"), Path(folder, "results.json")
        jobs_path.write_text(json.dumps(jobs))
        env = dict(os.environ, MESA_SHADER_CACHE_DIR=str(shader_cache or Path(folder, "mesa-shader-cache")))
        started = time.perf_counter()
        try:
            completed = subprocess.run([sys.executable, "-m", "legacy_gl.cli.bench.blender_worker", str(jobs_path),
                                        str(results_path)], capture_output=True, text=True, timeout=timeout,
                                       env=env)
            problem = None if completed.returncode == 0 else f"status {completed.returncode}: {completed.stderr[-1500:]}"
        except subprocess.TimeoutExpired:
            problem = f"timed out after {timeout:g} s"
        results = json.loads(results_path.read_text()) if results_path.exists() else []
    if problem:
        _say(f"the {label} Blender process failed ({problem}); {len(results)} of {len(jobs)} jobs finished")
    _say(f"{label}: {len(results)} jobs in {time.perf_counter() - started:.0f} s")
    for result in results:
        if "error" in result:
            _say(f"{label}: job {result['id']} failed: {result['error']}")
    return results


def _render_jobs(plan: Plan, engine: str, out: Path) -> list[dict]:
    jobs = []
    for scene in plan.matrix:
        for method in plan.methods:
            jobs.append({"id": f"{scene.name}-{method}-{engine}", "kind": "render", "script": str(scene.path),
                         "keys": scene.keys, "clicks": scene.clicks, "method": method, "engine": engine,
                         "sizes": [list(size) for size in plan.sizes[scene.name]], "repeats": plan.repeats[engine],
                         "output": str(out), "scene": scene.name})
    return jobs


def _growth_jobs(plan: Plan, out: Path) -> list[dict]:
    jobs = []
    live_names = {scene.name for scene in plan.live}
    # Ascending peak memory: the light sweep (100k) first, then 1k to 1M vertices, so that the
    # process's peak after the largest scene's render is that scene's.
    for role, group in (("lights", plan.light_growth), ("vertices", plan.growth)):
        for scene in group:
            jobs.append({"id": f"growth-{role}-{scene.name}", "kind": "render", "script": str(scene.path),
                         "method": "gouraud_gn", "engine": "cycles", "sizes": [list(scene.window)],
                         "repeats": plan.repeats["cycles"], "output": str(out), "scene": scene.name, "role": role})
            if role == "vertices" and scene.name in live_names:
                for method in ("GEOMETRY_NODES", "NUMPY"):
                    jobs.append({"id": f"live-{scene.name}-{method}", "kind": "live", "script": str(scene.path),
                                 "vertex_method": method, "repeats": plan.live_repeats, "scene": scene.name})
    for scene in plan.live:  # a live scene outside the growth sweep
        if scene.name not in {s.name for s in plan.growth}:
            for method in ("GEOMETRY_NODES", "NUMPY"):
                jobs.append({"id": f"live-{scene.name}-{method}", "kind": "live", "script": str(scene.path),
                             "vertex_method": method, "repeats": plan.live_repeats, "scene": scene.name})
    return jobs


def _first_frame_jobs(plan: Plan, out: Path) -> tuple[list[dict], list[dict]]:
    scene = plan.first_frame
    common = {"kind": "first_frame", "script": str(scene.path), "keys": scene.keys, "clicks": scene.clicks,
              "size": list(scene.window), "repeats": 2, "output": str(out), "scene": scene.name}
    split = dict(common, id="first-frame-split",
                 steps=[{"method": m} for m in ("plain", "plain_ours", "gouraud_gn", "phong", "phong_all_on")])
    cold = dict(common, id="first-frame-cold", steps=[{"method": "gouraud_gn"}])
    return [cold], [split]


def _first_frames(plan: Plan, out: Path) -> dict:
    """light.c's first EEVEE frame in a fresh process with an empty shader cache, again in a fresh
    process with the cache that run left (Mesa's disk cache warm), and the split."""
    cold_jobs, split_jobs = _first_frame_jobs(plan, out)
    with tempfile.TemporaryDirectory(prefix="legacygl-bench-cache-") as cache:
        cold = _blender(cold_jobs, "first frame (empty shader cache)", timeout=900, shader_cache=Path(cache))
        again = _blender([dict(job, id="first-frame-disk-cache") for job in cold_jobs],
                         "first frame (Mesa's disk cache warm)", timeout=900, shader_cache=Path(cache))
    split = _blender(split_jobs, "first frame (split, empty shader cache)", timeout=1200)
    return {"cold": cold, "disk_cache": again, "split": split}


def run_plan(plan: Plan, out: Path) -> dict:
    started = time.perf_counter()
    data = {"quick": plan.quick, "machine": machine.machine(), "versions": machine.versions(),
            "load_before": machine.load_average(), "notes": plan.notes,
            "started": time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime())}
    renders_dir, mesa_dir = out / "blender", out / "mesa"
    mesa = MesaRuns(mesa_dir, plan.mesa_frames)
    mesa_dir.mkdir(parents=True, exist_ok=True)
    scenes = {scene.name: scene for scene in [*plan.matrix, *plan.growth, *plan.light_growth, *plan.live]}
    data["scenes"] = {name: {"vertices": s.vertices, "lights": s.lights, "light_kind": s.light_kind,
                             "window": list(s.window), "path": str(s.path)} for name, s in scenes.items()}

    _say("Mesa: timed frames")
    for scene in plan.matrix:
        for size in plan.sizes[scene.name]:
            for method in plan.methods:
                mesa.run(scene, REFERENCE_OF_METHOD[method], size)
        mesa.run(scene, "program", scene.window, lighting=True)
    for scene in [*plan.matrix, *plan.growth, *plan.light_growth, *plan.live]:
        mesa.run(scene, "program", scene.window, lighting=True)
        mesa.run(scene, VERTEX_WORK, scene.window, lighting=True)
        mesa.run(scene, VERTEX_WORK, scene.window, lighting=False)
    _say(f"Mesa: {len(mesa.results)} runs of {plan.mesa_frames} timed frames")

    blender_results = []
    for engine in plan.engines:
        _say(f"Blender, {engine}: the time-against-error matrix")
        blender_results += _blender(_render_jobs(plan, engine, renders_dir), f"matrix {engine}", timeout=1500)
    _say("Blender: cost growth and live editing")
    growth = _blender(_growth_jobs(plan, renders_dir), "growth", timeout=1500)
    first = {}
    if plan.first_frame is not None:
        _say("Blender, eevee: light.c's first frame in fresh processes, then the split")
        first = _first_frames(plan, renders_dir)

    data["renders"] = _errors(blender_results, mesa)
    data["growth"] = [r for r in growth if r["id"].startswith("growth-")]
    data["live"] = [r for r in growth if r["id"].startswith("live-")]
    data["first_frame"] = first
    data["mesa"] = mesa.results
    data["versions"].update(mesa.gl)
    bpy_versions = {r.get("bpy") for r in [*blender_results, *growth] if r.get("bpy")}
    data["versions"]["bpy"] = ", ".join(sorted(bpy_versions)) or "not run"
    data["load_after"] = machine.load_average()
    data["wall_s"] = time.perf_counter() - started
    return data


def _errors(results: list[dict], mesa: MesaRuns) -> list[dict]:
    """One row per (job, size): times and the error against Mesa's same shade model."""
    rows = []
    for result in results:
        scene, method, engine = result["id"].rsplit("-", 2)
        if "error" in result:
            rows.append({"scene": scene, "method": method, "engine": engine, "error": result["error"]})
            continue
        for render in result["renders"]:
            key = mesa_key(scene, REFERENCE_OF_METHOD[method], render["size"])
            error = compare.compare_images(mesa.images[key], images.read_image(render["png"]))
            rows.append({"scene": scene, "method": method, "engine": engine, "size": render["size"],
                         "first_s": render["first_s"], "frames_s": render["frames_s"],
                         "interpret_s": result["interpret_s"], "describe_s": result["describe_s"],
                         "build_s": result["build_s"], "nodes": result["nodes"], "corners": result["corners"],
                         "within_1": error.within_1, "mean": error.mean_abs, "mesa": key,
                         "peak_memory_mb": result["peak_memory_mb"]})
    return rows
