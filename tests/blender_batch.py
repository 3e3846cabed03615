"""The tests' Blender batch process: the product's job kinds plus ``feedback``.

A ``feedback`` job (the calibration) rebuilds Mesa's own lit triangles, as GL
feedback reports them (window x, y, z and colour), as a mesh with a corner colour
attribute, and renders it through the product's camera and render settings:

* ``"camera": "window"`` — an orthographic camera over the window, the mesh in
  window coordinates (colours interpolate linearly on screen);
* ``"camera": "projection"`` — the triangles taken back to eye space through the
  scene's projection and viewport, seen by the camera the product builds from
  that projection (colours interpolate perspective-correctly, as in Mesa).

Run through ``legacy_gl.cli.batch_render.render_batch(jobs, module="blender_batch",
python_path=(tests folder,))`` (test_blender_parity.render_batch does).
"""
from __future__ import annotations

import json
import sys

import numpy as np


def _build_feedback_job(scene, job: dict) -> None:
    import bpy

    from legacy_gl.addon.scene.corner_data import unproject
    from legacy_gl.operators import camera as camera_module
    from legacy_gl.operators import gl_materials, render_settings
    from legacy_gl.operators.scene_builder import _world_with_colour

    with open(job["feedback"]) as handle:
        data = json.load(handle)
    triangles = np.asarray(data["triangles"], dtype=np.float64)  # (T, 3, 7)
    width, height = data["window_size"]
    corners = triangles.reshape(-1, 7).copy()
    if job.get("snap"):
        corners[:, :2] = np.round(corners[:, :2] * job["snap"]) / job["snap"]
    if job["camera"] == "window":
        positions = np.stack([corners[:, 0], corners[:, 1], -corners[:, 2]], axis=1)
        # glOrtho(0, width, 0, height, -1, 1): window x, y are eye x, y; depth -z in [0, 1].
        projection = np.array([[2.0 / width, 0, 0, -1.0], [0, 2.0 / height, 0, -1.0],
                               [0, 0, -1.0, 0.0], [0, 0, 0, 1.0]])
        viewport = (0, 0, width, height)
        camera, settings = camera_module.build_camera("window camera", projection, np.eye(4), viewport,
                                                      (width, height))
    else:
        viewport = tuple(data["viewport"])
        projection = np.asarray(data["projection"], dtype=np.float64)
        positions = unproject(corners[:, :3], projection, viewport)
        camera, settings = camera_module.build_camera("camera", projection, np.eye(4), viewport,
                                                      (width, height))
    count = len(triangles)
    mesh = bpy.data.meshes.new("feedback")
    mesh.vertices.add(3 * count)
    mesh.vertices.foreach_set("co", positions.astype(np.float32).ravel())
    mesh.loops.add(3 * count)
    mesh.loops.foreach_set("vertex_index", np.arange(3 * count, dtype=np.int32))
    mesh.polygons.add(count)
    mesh.polygons.foreach_set("loop_start", np.arange(0, 3 * count, 3, dtype=np.int32))
    mesh.update(calc_edges=True)
    mesh.color_attributes.new("gl_lit", "FLOAT_COLOR", "CORNER").data.foreach_set(
        "color", corners[:, 3:7].astype(np.float32).ravel())
    material = bpy.data.materials.new("feedback colours")
    if material.node_tree is None:
        material.use_nodes = True
    gl_materials.install_baked_shading(material, two_sided=False, front_face=0)
    mesh.materials.append(material)
    obj = bpy.data.objects.new("feedback", mesh)
    scene.collection.objects.link(obj)
    scene.collection.objects.link(camera)
    scene.camera = camera
    scene.world = _world_with_colour("clear", data["clear_color"])
    render_settings.configure_output(scene, width, height, settings.pixel_aspect)


def main(argv: list[str]) -> int:
    from legacy_gl.cli import batch_render
    batch_render.JOB_KINDS["feedback"] = _build_feedback_job
    return batch_render.main(argv)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
