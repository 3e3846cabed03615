"""File › Import › Legacy GL USD and File › Export › Legacy GL USD, with Blender's own ``pxr``.

Import rebuilds the scene a USD file of ours holds from the frame it carries
(``addon/usd/scene_usd.read_scene``): the description, and so the Blender scene, is the one
its script gave, built as a script import builds it. A material table's file gives its GL
materials. A file that cannot be read is reported
(``file: cause``) and leaves the Blender file as it was. Export writes the scene the current
Blender scene was imported from (its ``legacy_gl.source``: a script, interpreted again with
the dialog's keys and clicks, or a USD file of ours), as ``./legacygl convert`` does.
"""
from __future__ import annotations

import os
from pathlib import Path

import bpy
from bpy.props import CollectionProperty, EnumProperty, IntProperty, StringProperty
from bpy_extras.io_utils import ExportHelper, ImportHelper

from ..addon.blender_contract import SHADING_ITEMS
from ..addon.materials.table import TableError

USD_GLOB = "*.usda;*.usdc;*.usd"


def import_usd(scene, path: str | Path, shading: str = "AUTO"):
    """Builds the scene of a USD file of ours into ``scene`` (a BuiltScene), or for a material
    table makes its GL materials (a list); raises TableError for a file that is neither."""
    from ..addon.scene.description import describe
    from ..addon.usd.scene_sources import usd_content
    from ..addon.usd.scene_usd import read_scene
    from . import scene_builder
    from .usd_pxr import blender_usd
    usd = blender_usd()
    if usd_content(Path(path)) == "table":
        return import_table(Path(path), usd)
    frame, _name = read_scene(Path(path), usd=usd)
    return scene_builder.build_scene(scene, describe(frame), str(path), shading)


def import_table(path: Path, usd) -> list:
    """One GL material per entry (``Material.legacy_gl`` bit for bit), shown by its closest
    Principled BSDF until Object › Apply GL Lighting shades the objects it is given GL-exact."""
    from ..addon.gl.state import LightingSetup
    from ..addon.usd.table_usd import read_table
    from .conversions import convert_to_principled
    from .gl_materials import fill_properties
    table = read_table(path, usd=usd)
    made = []
    try:
        for entry in table.entries:
            material = bpy.data.materials.new(entry.name)
            made.append(material)
            setup = LightingSetup(lighting=entry.lighting, front=entry.front, back=entry.back_material)
            fill_properties(material, setup, False, {})
            convert_to_principled(material)
    except BaseException:
        for material in made:  # a failed import leaves the file as it was
            bpy.data.materials.remove(material)
        raise
    return made


def export_usd(scene, path: str | Path, keys: str = "", clicks: int = 0) -> list[str]:
    """Writes the scene ``scene`` was imported from to ``path``; returns the warnings."""
    from ..addon.usd.scene_sources import script_frame
    from ..addon.usd.scene_usd import read_scene, write_scene
    from .usd_pxr import blender_usd
    source = bpy.path.abspath(scene.legacy_gl.source) if scene.legacy_gl.source else ""
    usd = blender_usd()
    if source.lower().endswith(".c"):
        frame, warnings, name = script_frame(Path(source), keys, clicks)
    elif source.lower().endswith((".usda", ".usdc", ".usd")):
        (frame, name), warnings = read_scene(Path(source), usd=usd), []
    else:
        raise TableError(_where(path), "this scene was not imported from a Legacy GL script or USD file")
    warnings = warnings + write_scene(frame, Path(path), name, usd=usd)
    edited = _edited_materials(scene, Path(source).name, frame)
    if edited:
        warnings.append(f"{', '.join(edited)}: edited in Blender since the import; the export holds "
                        f"{Path(source).name}'s values (saved .blend files keep the edits)")
    return warnings


def _material_part(setup):
    """What a GL material holds of a setup (its lights are objects of their own)."""
    return (setup.lighting, setup.front, setup.back, setup.model, setup.color_material, setup.normalize,
            setup.rescale_normal)


def _edited_materials(scene, collection_name: str, frame) -> list[str]:
    """The GL materials of the source's collection whose values no setup of the frame has."""
    from ..addon.scene.description import describe
    from ..nodes.blender_setup import lighting_setup
    collection = bpy.data.collections.get(collection_name)
    if collection is None:
        return []
    drawn = {_material_part(setup) for batch in describe(frame).batches for setup in batch.vertex_setups}
    edited = set()
    for obj in collection.all_objects:
        for slot in getattr(obj, "material_slots", ()):
            material = slot.material
            if material is not None and material.legacy_gl.is_gl and not material.legacy_gl.material_per_corner:
                if _material_part(lighting_setup(material, None)[0]) not in drawn:
                    edited.add(material.name)
    return sorted(edited)


def _where(path):
    from ..addon.materials.table import SourceLocation
    return SourceLocation(str(path))


class IMPORT_SCENE_OT_legacy_gl_usd(bpy.types.Operator, ImportHelper):
    """Import scenes converted by Legacy GL Lighting to USD, rebuilt GL-exact"""
    bl_idname = "import_scene.legacy_gl_usd"
    bl_label = "Import Legacy GL USD"
    bl_options = {"REGISTER", "UNDO"}

    filename_ext = ".usda"
    filter_glob: StringProperty(default=USD_GLOB, options={"HIDDEN"})
    files: CollectionProperty(type=bpy.types.OperatorFileListElement, options={"HIDDEN", "SKIP_SAVE"})
    directory: StringProperty(subtype="DIR_PATH", options={"HIDDEN", "SKIP_SAVE"})
    shading: EnumProperty(name="Shading", items=SHADING_ITEMS, default="AUTO")

    def execute(self, context):
        names = [item.name for item in self.files if item.name]
        paths = [os.path.join(self.directory, n) for n in names] if names and self.directory else [self.filepath]
        imported = 0
        for path in paths:
            try:
                built = import_usd(context.scene, path, self.shading)
            except TableError as error:
                self.report({"ERROR"}, str(error))
                continue
            except Exception as error:  # the file is unchanged (scene_builder restores it); say why
                self.report({"ERROR"}, f"{path}: {type(error).__name__}: {error}")
                continue
            imported += 1
            if isinstance(built, list):
                self.report({"INFO"}, f"Imported {len(built)} GL materials from {os.path.basename(path)}")
            else:
                self.report({"INFO"}, f"Imported {len(built.objects)} objects into collection "
                                      f"{built.collection.name!r}")
        return {"FINISHED"} if imported else {"CANCELLED"}


class EXPORT_SCENE_OT_legacy_gl_usd(bpy.types.Operator, ExportHelper):
    """Export the Legacy GL scene as USD: exact GL parameters, baked GL lighting, UsdLux lights, camera"""
    bl_idname = "export_scene.legacy_gl_usd"
    bl_label = "Export Legacy GL USD"

    filename_ext = ".usda"
    filter_glob: StringProperty(default=USD_GLOB, options={"HIDDEN"})
    keys: StringProperty(name="Keys", default="", description="Keys replayed before the frame (a script source)")
    clicks: IntProperty(name="Left Clicks", default=0, min=0, max=10000,
                        description="Left mouse clicks replayed before the frame (a script source)")

    def execute(self, context):
        from ..addon.script.runtime.interface import ScriptError
        try:
            warnings = export_usd(context.scene, self.filepath, self.keys, self.clicks)
        except (TableError, ScriptError, OSError, ValueError) as error:
            self.report({"ERROR"}, str(error))
            return {"CANCELLED"}
        for warning in warnings:
            self.report({"WARNING"}, warning)
        self.report({"INFO"}, f"Wrote {self.filepath}")
        return {"FINISHED"}


def _import_entry(self, context):
    self.layout.operator(IMPORT_SCENE_OT_legacy_gl_usd.bl_idname, text="Legacy GL USD (.usda, .usdc)")


def _export_entry(self, context):
    self.layout.operator(EXPORT_SCENE_OT_legacy_gl_usd.bl_idname, text="Legacy GL USD (.usda, .usdc)")


CLASSES = (IMPORT_SCENE_OT_legacy_gl_usd, EXPORT_SCENE_OT_legacy_gl_usd)


MENUS = (("TOPBAR_MT_file_import", _import_entry), ("TOPBAR_MT_file_export", _export_entry))
