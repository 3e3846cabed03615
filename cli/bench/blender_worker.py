"""The benchmark's Blender process: ``python -m legacy_gl.cli.bench.blender_worker JOBS RESULTS``.

One process per engine runs many jobs, so EEVEE's pipeline compiles once (the first-frame
jobs start processes of their own). Job kinds (JSON objects, written by ``plan.py``):

* ``render``: interpret (timed: the interpreter, then ``describe``), build the scene with one
  method (timed), render at each size: the first frame, then ``repeats`` frames;
* ``live``: build with geometry nodes or numpy colours, then move a light ``repeats`` times and
  time each update until the evaluated mesh holds the new colours;
* ``first_frame``: steps on a fresh process (a plain Principled sphere and a world, its world
  probe at Blender's resolution, then at ours; then scenes by method), each step's first frame
  and its warm frames.

Each result carries the process's peak resident memory so far (``resource.getrusage``).
"""
from __future__ import annotations

import json
import resource
import sys
import time
import traceback
from pathlib import Path

METHODS = {
    # name -> (shading, use_nodes, reinstall): how the scene is built
    "flat": ("FLAT", True, None),
    "gouraud_gn": ("GOURAUD", True, None),
    "gouraud_numpy": ("GOURAUD", False, "NUMPY"),
    "phong": ("PHONG", True, None),
    "phong_all_on": ("PHONG", True, "ALL_ON"),
    "principled": ("GOURAUD", False, "PRINCIPLED"),
}

# The first-frame split's plain steps: a Principled sphere and a world, rendered under our
# EEVEE settings except the world probe's resolution (Blender's default), then under ours.
PLAIN_BLENDER_DEFAULTS, PLAIN_OURS = "plain", "plain_ours"
PLAIN_STEPS = (PLAIN_BLENDER_DEFAULTS, PLAIN_OURS)

_descriptions: dict = {}


def peak_memory_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def describe_scene(job: dict) -> tuple[object, float, float]:
    """The scene's description and the seconds its interpretation and ``describe`` took
    (measured once per process and script; later jobs reuse them)."""
    from ...addon.scene.description import describe
    from ...addon.script.importer import import_script
    key = (job["script"], job.get("keys", ""), job.get("clicks", 0))
    if key not in _descriptions:
        started = time.perf_counter()
        result = import_script(job["script"], keys=key[1], clicks=key[2])
        interpreted = time.perf_counter()
        description = describe(result.frame)
        _descriptions.clear()  # one at a time: a million-vertex description is large
        _descriptions[key] = (description, interpreted - started, time.perf_counter() - interpreted)
    return _descriptions[key]


def build(scene, description, script: str, method: str):
    from ...nodes import materials as node_materials
    from ...operators.scene_builder import build_scene
    from . import principled
    shading, use_nodes, reinstall = METHODS[method]
    built = build_scene(scene, description, script, shading, use_nodes=use_nodes)
    if reinstall == "NUMPY":
        for material in built.materials:
            node_materials.install_shading(material, shading, "NUMPY")
    elif reinstall == "ALL_ON":
        for material in built.materials:
            node_materials.install_shading(material, shading, all_on=True)
    elif reinstall == "PRINCIPLED":
        principled.convert_scene(built)
    return built


def node_counts() -> int:
    import bpy

    from ...nodes.graph import node_count
    # Only groups in use: reinstalling (all-on) leaves the specialised group behind, unused.
    return sum(node_count(group) for group in bpy.data.node_groups if group.users > 0)


def render(scene, engine: str, size, output: Path, method: str) -> float:
    import bpy

    from ...operators import render_settings
    from ...operators.pipeline import blender_stdout_silenced
    from . import principled
    render_settings.configure_colour_management(scene)
    render_settings.configure_engine(scene, engine)
    if method == "principled":
        principled.configure_samples(scene, engine)
    elif method == PLAIN_BLENDER_DEFAULTS:
        render_settings.configure_world_probe(scene, render_settings.default_world_probe_resolution())
    if size:
        scene.render.resolution_x, scene.render.resolution_y = size
    # Repeated frames keep Cycles' scene (Blender's Persistent Data, as for an animation), so a
    # later frame syncs only what changed; EEVEE keeps its GPU data without it.
    scene.render.use_persistent_data = engine == "cycles"
    output.parent.mkdir(parents=True, exist_ok=True)
    started = time.perf_counter()
    with blender_stdout_silenced():
        bpy.ops.render.render(write_still=False, scene=scene.name)
    # Mesa's frame ends with its pixels in the framebuffer: the PNG is encoded outside the timing.
    seconds = time.perf_counter() - started
    bpy.data.images["Render Result"].save_render(str(output), scene=scene)
    return seconds


def corner_count(built) -> int:
    """How many elements the lighting evaluates: a mesh's points where it lights shared points,
    else its face corners (the report's "corners" column counts this)."""
    from ...nodes.vertex_colors import lighting_domain
    return sum(len(obj.data.vertices) if lighting_domain(obj.data) == "POINT" else len(obj.data.loops)
               for obj in built.objects if obj.type == "MESH")


def run_render(job: dict) -> dict:
    import bpy

    from ...operators.pipeline import empty_file
    description, interpret_s, describe_s = describe_scene(job)
    empty_file()
    scene = bpy.context.scene
    started = time.perf_counter()
    built = build(scene, description, job["script"], job["method"])
    bpy.context.view_layer.update()  # geometry nodes evaluate here, not in the renderer's timing
    build_s = time.perf_counter() - started
    renders = []
    for size in job["sizes"]:
        output = Path(job["output"]) / f"{job['id']}-{size[0]}x{size[1]}.png"
        first = render(scene, job["engine"], size, output, job["method"])
        frames = [render(scene, job["engine"], size, output.with_suffix(".again.png"), job["method"])
                  for _ in range(job["repeats"])]
        renders.append({"size": size, "png": str(output), "first_s": first, "frames_s": frames})
    return {"interpret_s": interpret_s, "describe_s": describe_s, "build_s": build_s, "nodes": node_counts(),
            "corners": corner_count(built), "renders": renders}


def _light_to_move(built):
    return next(obj for obj in built.lights if obj.legacy_gl_light.enabled)


def run_live(job: dict) -> dict:
    import bpy
    import numpy as np

    from ...addon.blender_contract import LIT_ATTRIBUTE
    from ...operators.pipeline import empty_file
    description, _, _ = describe_scene(job)
    empty_file()
    scene = bpy.context.scene
    method = "gouraud_gn" if job["vertex_method"] == "GEOMETRY_NODES" else "gouraud_numpy"
    built = build(scene, description, job["script"], method)
    bpy.context.view_layer.update()
    light = _light_to_move(built)
    updates, changed = [], []
    for step in range(job["repeats"]):
        before = _evaluated_colours(built, LIT_ATTRIBUTE)
        light.location.x += 0.05 if step % 2 == 0 else -0.03
        started = time.perf_counter()
        bpy.context.view_layer.update()
        if job["vertex_method"] == "NUMPY":
            bpy.context.view_layer.update()  # the depsgraph handler wrote the mesh: evaluate it again
        updates.append(time.perf_counter() - started)
        changed.append(float(np.abs(_evaluated_colours(built, LIT_ATTRIBUTE) - before).max()))
    return {"updates_s": updates, "largest_change": max(changed), "corners": corner_count(built),
            "geometry_nodes": geometry_node_count(built)}


def geometry_node_count(built) -> int:
    """Working nodes of the geometry node groups the scene's modifiers evaluate (0: none)."""
    from ...nodes.graph import node_count
    groups = {modifier.node_group for obj in built.objects if obj.type == "MESH"
              for modifier in obj.modifiers if modifier.type == "NODES" and modifier.node_group}
    return sum(node_count(group) for group in groups)


def _evaluated_colours(built, attribute: str):
    import bpy
    import numpy as np
    depsgraph = bpy.context.evaluated_depsgraph_get()
    parts = []
    for obj in built.objects:
        if obj.type != "MESH":
            continue
        mesh = obj.evaluated_get(depsgraph).data
        layer = mesh.attributes.get(attribute)
        if layer is None:
            continue
        values = np.empty(len(layer.data) * 4, dtype=np.float32)
        layer.data.foreach_get("color", values)
        parts.append(values)
    return np.concatenate(parts) if parts else np.zeros(0, np.float32)


def _plain_scene(scene, size, world: bool = False) -> None:
    """A UV sphere with Blender's default Principled material, a camera and a sun: EEVEE's own
    pipeline with the simplest material a user makes; ``world``: and a new world, as a user's
    default scene has (EEVEE bakes it into a sphere probe on every render)."""
    import bpy
    bpy.ops.mesh.primitive_uv_sphere_add(radius=1.0)
    sphere = bpy.context.active_object
    material = bpy.data.materials.new("plain")
    material.use_nodes = True
    sphere.data.materials.append(material)
    camera = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    camera.location = (0.0, -5.0, 0.0)
    camera.rotation_euler = (1.5708, 0.0, 0.0)
    scene.collection.objects.link(camera)
    scene.camera = camera
    sun = bpy.data.objects.new("sun", bpy.data.lights.new("sun", "SUN"))
    scene.collection.objects.link(sun)
    if world:
        scene.world = bpy.data.worlds.new("plain")
    scene.render.resolution_x, scene.render.resolution_y = size


def run_first_frame(job: dict) -> dict:
    import bpy

    from ...operators.pipeline import empty_file
    steps = []
    for step in job["steps"]:
        empty_file()
        scene = bpy.context.scene
        started = time.perf_counter()
        if step["method"] in PLAIN_STEPS:
            _plain_scene(scene, job["size"], world=True)
            nodes = 0
        else:
            description, _, _ = describe_scene(job)
            build(scene, description, job["script"], step["method"])
            bpy.context.view_layer.update()
            nodes = node_counts()
        build_s = time.perf_counter() - started
        output = Path(job["output"]) / f"{job['id']}-{step['method']}.png"
        first = render(scene, "eevee", job["size"], output, step["method"])
        warm = [render(scene, "eevee", job["size"], output, step["method"]) for _ in range(job["repeats"])]
        steps.append({"method": step["method"], "build_s": build_s, "first_s": first, "frames_s": warm,
                      "nodes": nodes})
    return {"steps": steps}


KINDS = {"render": run_render, "live": run_live, "first_frame": run_first_frame}


def warm_up(engine: str | None, folder: Path) -> None:
    """Imports the interpreter's and the builder's modules and renders a plain scene once, so
    that the first job's times do not include loading Python modules or the render engine's
    kernels (Blender's start-up, which the measurements exclude)."""
    import bpy

    from ...addon.script.importer import import_script
    from ...operators.pipeline import empty_file
    from .scenes import EXAMPLES, generated_scene
    import_script(str(EXAMPLES / "light.c"))
    import_script(str(generated_scene(folder, 16, 1, "spot+attenuation").path))
    if engine is None:
        return
    empty_file()
    _plain_scene(bpy.context.scene, (32, 32))
    render(bpy.context.scene, engine, None, folder / "warm-up.png", "plain")


def main(argv: list[str]) -> int:
    import bpy
    jobs = json.loads(Path(argv[0]).read_text())
    # EEVEE's first-frame jobs measure exactly what a warm-up would hide.
    engines = {job.get("engine") for job in jobs if job["kind"] == "render"}
    if jobs and all(job["kind"] != "first_frame" for job in jobs):
        warm_up(engines.pop() if len(engines) == 1 else None, Path(argv[1]).parent)
    results = []
    for job in jobs:
        result = {"id": job["id"], "scene": job.get("scene"), "role": job.get("role"),
                  "bpy": bpy.app.version_string}
        try:
            result.update(KINDS[job["kind"]](job))
        except Exception as error:  # one failed measurement must not lose the others
            result["error"] = f"{type(error).__name__}: {error}"
            result["traceback"] = traceback.format_exc()
        result["peak_memory_mb"] = peak_memory_mb()
        results.append(result)
        Path(argv[1]).write_text(json.dumps(results, indent=1))  # partial results survive a timeout
        print(f"bench: {job['id']} done", file=sys.stderr, flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
