"""Run in a bpy process by tests/test_usd_blender.py: Blender's own pxr reads or writes a file.

    python usd_in_blender.py read-table FILE   -> JSON {"version": [...], "bits": {name: [uint32...]}}
    python usd_in_blender.py write-table JSON USD
    python usd_in_blender.py read-scene FILE   -> JSON {"version": [...], "setups": n, "triangles": n}
    python usd_in_blender.py write-scene SCRIPT USD
    python usd_in_blender.py validate FILE     -> JSON {"version": [...], "problems": [...]}
    python usd_in_blender.py render-pair SCRIPT USD OUTDIR ENGINE
        renders SCRIPT imported as a script and USD imported by File › Import › Legacy GL USD
        (GL-exact, ENGINE cycles or eevee) to OUTDIR/script.png and OUTDIR/usd.png
    python usd_in_blender.py blender-export USD OUT
        imports USD (ours), then Blender's own exporter (bpy.ops.wm.usd_export) writes OUT
    python usd_in_blender.py blender-import FILE -> JSON {"bits": {material: [uint32...]}}
        Blender's own importer (bpy.ops.wm.usd_import) reads FILE; the GL materials' parameters
    python usd_in_blender.py our-export SCRIPT OUT
        imports SCRIPT (File › Import › Legacy GL script), then File › Export › Legacy GL USD writes OUT
    python usd_in_blender.py table-import USD -> JSON {"bits": ..., "lighting": ...}
        File › Import › Legacy GL USD of a material table: its GL materials
    python usd_in_blender.py stock-render USD OUT.png WIDTH HEIGHT
        without the add-on: Blender's own importer reads USD, every mesh is shaded by its
        displayColor (an Attribute node into Emission), Raw colour, rendered with Cycles
"""
from __future__ import annotations

import json
import sys

import bpy  # Blender's build of USD is loaded with it
import numpy as np

from legacy_gl.addon.materials.normalised_json import read_table as read_json
from legacy_gl.addon.usd.pxr_modules import version
from legacy_gl.addon.usd.scene_usd import read_scene, write_scene
from legacy_gl.addon.usd.table_usd import read_table, write_table
from legacy_gl.addon.usd.validation import validation_errors
from legacy_gl.operators.usd_pxr import blender_usd


def _bits(entry) -> list[int]:
    faces = [entry.front, entry.back_material]
    values = [v for face in faces for colour in ("ambient", "diffuse", "specular", "emission")
              for v in getattr(face, colour)] + [face.shininess for face in faces]
    return np.array(values, dtype=np.float32).view(np.uint32).tolist()


def main(command: str, *paths: str) -> dict:
    usd = blender_usd()
    answer = {"version": list(version(usd)), "pxr": usd.package.__file__}
    if command == "read-table":
        table = read_table(paths[0], usd=usd)
        answer["bits"] = {entry.name: _bits(entry) for entry in table.entries}
        answer["problems"] = [str(p) for p in table.problems]
    elif command == "write-table":
        write_table(read_json(paths[0]), paths[1], usd=usd)
    elif command == "read-scene":
        from legacy_gl.addon.scene.description import describe
        frame, name = read_scene(paths[0], usd=usd)
        description = describe(frame)
        answer.update(name=name, batches=len(description.batches),
                      triangles=sum(len(b.triangles) for b in description.batches))
    elif command == "write-scene":
        from legacy_gl.addon.script.importer import import_script
        write_scene(import_script(paths[0]).frame, paths[1], "scene.c", usd=usd)
    elif command == "stock-render":
        answer.update(_stock_render(*paths))
    elif command in ("render-pair", "blender-export", "blender-import", "our-export", "table-import"):
        answer.update(_in_bpy(command, *paths))
    elif command == "validate":
        answer["problems"] = validation_errors(usd, paths[0])
    return answer


def _material_bits(material) -> list[int]:
    from legacy_gl.nodes.blender_setup import lighting_setup
    setup, _ = lighting_setup(material, None)
    faces = [setup.front, setup.back]
    values = [v for face in faces for colour in ("ambient", "diffuse", "specular", "emission")
              for v in getattr(face, colour)] + [face.shininess for face in faces]
    return np.array(values, dtype=np.float32).view(np.uint32).tolist()


def _stock_render(source: str, output: str, width: str, height: str) -> dict:
    """What any Blender shows of our USD: its stock importer and the baked displayColor."""
    from legacy_gl.operators import render_settings  # plain render settings; nothing is registered
    bpy.ops.wm.read_factory_settings(use_empty=True)
    assert not hasattr(bpy.types.Material, "legacy_gl"), "the add-on must not be registered"
    assert bpy.ops.wm.usd_import(filepath=source) == {"FINISHED"}
    scene = bpy.context.scene
    shader = bpy.data.materials.new("displayColor")
    tree = shader.node_tree if shader.node_tree else None
    if tree is None:
        shader.use_nodes = True
        tree = shader.node_tree
    tree.nodes.clear()
    attribute = tree.nodes.new("ShaderNodeAttribute")
    attribute.attribute_name = "displayColor"
    emission = tree.nodes.new("ShaderNodeEmission")
    out = tree.nodes.new("ShaderNodeOutputMaterial")
    tree.links.new(attribute.outputs["Color"], emission.inputs["Color"])
    tree.links.new(emission.outputs["Emission"], out.inputs["Surface"])
    meshes = [obj for obj in scene.objects if obj.type == "MESH"]
    for obj in meshes:
        assert "displayColor" in obj.data.color_attributes or "displayColor" in obj.data.attributes
        obj.data.materials.clear()
        obj.data.materials.append(shader)
    scene.camera = next(obj for obj in scene.objects if obj.type == "CAMERA")
    # The clear colour: a stock importer has no use for it; read here with Blender's pxr.
    from pxr import Usd
    stage = Usd.Stage.Open(source)
    clear = stage.GetDefaultPrim().GetAttribute("legacygl:clearColor").Get()
    world = bpy.data.worlds.new("clear colour")
    if world.node_tree is None:
        world.use_nodes = True
    world.node_tree.nodes["Background"].inputs["Color"].default_value = (*clear[:3], 1.0)
    scene.world = world
    corrected = False
    if scene.camera.data.type == "ORTHO":
        # USD gives apertures in tenths of a scene unit (Gf's frustum of our camera is GL's glOrtho
        # window); Blender 5.0's importer takes an orthographic aperture as scene units.
        scene.camera.data.ortho_scale *= 0.1
        corrected = True
    render_settings.configure_colour_management(scene)
    render_settings.configure_output(scene, int(width), int(height))
    render_settings.configure_engine(scene, "cycles")
    scene.render.filepath = str(output)
    bpy.ops.render.render(write_still=True)
    return {"meshes": len(meshes), "ortho_scale_corrected": corrected}


def _in_bpy(command: str, *paths: str) -> dict:
    from pathlib import Path

    from legacy_gl.operators import pipeline, scene_builder
    pipeline.empty_file()
    if command == "render-pair":
        script, usd_file, folder, engine = paths
        scene_builder.import_into(bpy.context.scene, script)
        pipeline.render_png(bpy.context.scene, engine, Path(folder) / "script.png")
        pipeline.empty_file()
        result = bpy.ops.import_scene.legacy_gl_usd(filepath=usd_file)
        assert result == {"FINISHED"}, result
        pipeline.render_png(bpy.context.scene, engine, Path(folder) / "usd.png")
        return {"objects": len(bpy.context.scene.objects)}
    if command == "our-export":
        script, target = paths
        assert bpy.ops.import_scene.legacy_gl(filepath=script) == {"FINISHED"}
        assert bpy.ops.export_scene.legacy_gl_usd(filepath=target) == {"FINISHED"}
        from legacy_gl.operators.usd_operators import export_usd
        unedited = export_usd(bpy.context.scene, target + ".again.usda")
        material = next(m for m in bpy.data.materials if m.legacy_gl.is_gl)
        material.legacy_gl.front.shininess = 3.0
        edited = export_usd(bpy.context.scene, target + ".again.usda")
        return {"unedited": unedited, "edited": edited}
    if command == "table-import":
        [source] = paths
        assert bpy.ops.import_scene.legacy_gl_usd(filepath=source) == {"FINISHED"}
        return {"bits": {m.name: _material_bits(m) for m in bpy.data.materials if m.legacy_gl.is_gl},
                "lighting": {m.name: m.legacy_gl.lighting for m in bpy.data.materials if m.legacy_gl.is_gl}}
    if command == "blender-export":
        source, target = paths
        assert bpy.ops.import_scene.legacy_gl_usd(filepath=source) == {"FINISHED"}
        assert bpy.ops.wm.usd_export(filepath=target, export_materials=True) == {"FINISHED"}
        return {"bits": {m.name: _material_bits(m) for m in bpy.data.materials if m.legacy_gl.is_gl}}
    [source] = paths
    assert bpy.ops.wm.usd_import(filepath=source) == {"FINISHED"}
    return {"bits": {m.name: _material_bits(m) for m in bpy.data.materials if m.legacy_gl.is_gl}}


if __name__ == "__main__":
    print("RESULT " + json.dumps(main(*sys.argv[1:])))
