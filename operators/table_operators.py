"""Material tables in the .blend, and the operators that use them.

* **File › Import › GL material table** (``import_scene.legacy_gl_material_table``): any table
  form the add-on reads (``addon/materials/table_forms.py``: JSON, CSV, C headers, MTL) is stored as
  a text datablock holding its normalised JSON (``TABLE_PROPERTY`` set on it), so it is saved
  with the file and read back bit for bit.
* **Apply GL Material** (``object.legacy_gl_apply_table_material``): the selected objects' material
  slots all get one GL material made from a named entry of a loaded table, lit by the scene's GL
  lights (GL light empties, or else its Blender lights made GL lights as Apply GL Lighting does)
  under Apply GL Lighting's light model (the world's colour as ambient, local viewer).
* **File › Import › Wavefront OBJ with GL materials** (``import_scene.legacy_gl_obj``): the OBJ
  through Blender's importer, its MTL materials as GL materials, lit by a lights JSON
  (``operators/table_materials.import_obj``).
"""
from __future__ import annotations

from pathlib import Path

import bpy
from bpy.props import EnumProperty, StringProperty
from bpy_extras.io_utils import ImportHelper

from ..addon.gl.state import LightModel
from ..addon.materials.mtl import NS_CHOICES, NS_DESCRIPTIONS
from ..addon.materials.table import TableError
from ..addon.materials.table_forms import READERS, read_any, table_from_text, table_to_text
from .conversions import _selected_meshes, prepare_geometry, scene_gl_lights, world_ambient
from .table_materials import fill_from_entry, write_unlit_colours

TABLE_PROPERTY = "legacy_gl_material_table"   # on a text datablock: it holds a table's normalised JSON
_SEPARATOR = "\x1f"                           # between table (text) name and entry name in an enum id
SHADING_ITEMS = [("GOURAUD", "GL-exact (per vertex)", "GL's lighting per vertex, interpolated"),
                 ("PHONG", "Per pixel", "GL's equation per pixel")]
NS_ITEMS = [(choice.upper().replace("-", "_"), choice, NS_DESCRIPTIONS[choice]) for choice in NS_CHOICES]


def loaded_tables() -> list:
    """The text datablocks that hold material tables, by name."""
    return sorted((text for text in bpy.data.texts if text.get(TABLE_PROPERTY)), key=lambda text: text.name)


def store_table(table, name: str):
    """A new text datablock holding ``table`` (replacing one of the same name)."""
    old = bpy.data.texts.get(name)
    if old is not None and old.get(TABLE_PROPERTY):
        bpy.data.texts.remove(old)
    text = bpy.data.texts.new(name)
    text.from_string(table_to_text(table))
    text[TABLE_PROPERTY] = True
    return text


def table_of(text):
    return table_from_text(text.as_string(), text.name)


_enum_items_alive: list = []   # Blender keeps only pointers to an enum callback's strings


def _entry_items(self, context):
    items = []
    for text in loaded_tables():
        try:
            table = table_of(text)
        except (TableError, ValueError):
            continue
        for entry in table.entries:
            items.append((f"{text.name}{_SEPARATOR}{entry.name}", f"{entry.name}", f"{entry.name} from {text.name}"))
    if not items:
        items = [("NONE", "No table loaded", "File › Import › GL material table first")]
    _enum_items_alive[:] = items
    return items


def scene_lights(scene, report=None) -> list:
    """The scene's GL light empties, or else its Blender lights made GL lights."""
    empties = sorted((obj for obj in scene.objects if obj.type == "EMPTY" and obj.legacy_gl_light.is_light
                      and obj.legacy_gl_light.enabled), key=lambda obj: obj.legacy_gl_light.index)
    return empties or scene_gl_lights(scene, report)


class IMPORT_SCENE_OT_legacy_gl_material_table(bpy.types.Operator, ImportHelper):
    """Load a table of named GL materials into this file (saved with it), for Apply GL Material"""
    bl_idname = "import_scene.legacy_gl_material_table"
    bl_label = "GL Material Table"
    bl_options = {"REGISTER", "UNDO"}

    filter_glob: StringProperty(default=";".join(f"*{suffix}" for suffix in READERS), options={"HIDDEN"})

    def execute(self, context):
        path = Path(self.filepath)
        try:
            table = read_any(path)
        except (TableError, ValueError, OSError, UnicodeDecodeError) as error:
            self.report({"ERROR"}, str(error))
            return {"CANCELLED"}
        for warning in table.warnings:
            self.report({"WARNING"}, str(warning))
        for problem in table.problems:
            self.report({"WARNING"}, f"skipped: {problem}")
        text = store_table(table, f"GL table {path.name}")
        self.report({"INFO"}, f"{len(table.entries)} GL materials in text {text.name!r}")
        return {"FINISHED"}


class OBJECT_OT_legacy_gl_apply_table_material(bpy.types.Operator):
    """Give the selected objects a named GL material from a loaded material table, lit by the scene's
    GL lights"""
    bl_idname = "object.legacy_gl_apply_table_material"
    bl_label = "Apply GL Material"
    bl_options = {"REGISTER", "UNDO"}
    bl_property = "material"

    material: EnumProperty(name="Material", items=_entry_items)
    shading: EnumProperty(name="Shading", items=SHADING_ITEMS, default="GOURAUD")

    @classmethod
    def poll(cls, context):
        return context.scene is not None and bool(_selected_meshes(context))

    def invoke(self, context, event):
        context.window_manager.invoke_search_popup(self)
        return {"RUNNING_MODAL"}

    def execute(self, context):
        scene = context.scene
        if self.material == "NONE" or _SEPARATOR not in self.material:
            self.report({"ERROR"}, "no GL material table loaded (File › Import › GL material table)")
            return {"CANCELLED"}
        if scene.camera is None:
            self.report({"ERROR"}, "GL lights in eye space: the scene needs a camera")
            return {"CANCELLED"}
        text_name, entry_name = self.material.split(_SEPARATOR, 1)
        text = bpy.data.texts.get(text_name)
        try:
            entry = table_of(text).entry(entry_name)
        except (AttributeError, KeyError, TableError) as error:
            self.report({"ERROR"}, f"{text_name}: {entry_name}: {error}")
            return {"CANCELLED"}
        lights = scene_lights(scene, self.report)
        material = bpy.data.materials.new(f"GL {entry.name}")
        objects = _selected_meshes(context)
        for obj in objects:
            if not obj.material_slots:
                obj.data.materials.append(material)
            for slot in obj.material_slots:
                slot.material = material
            write_unlit_colours(obj, [entry.front.diffuse] * len(obj.material_slots))
            prepare_geometry(obj)
        fill_from_entry(material, entry, LightModel(ambient=world_ambient(scene), local_viewer=True), lights,
                        self.shading)
        self.report({"INFO"}, f"{entry.name} on {len(objects)} object(s), {len(lights)} GL light(s)")
        return {"FINISHED"}


class IMPORT_SCENE_OT_legacy_gl_obj(bpy.types.Operator, ImportHelper):
    """Import a Wavefront OBJ with its MTL materials as GL materials, lit by GL lights from a lights JSON"""
    bl_idname = "import_scene.legacy_gl_obj"
    bl_label = "Wavefront OBJ with GL Materials"
    bl_options = {"REGISTER", "UNDO"}

    filter_glob: StringProperty(default="*.obj", options={"HIDDEN"})
    lights_path: StringProperty(name="Lights JSON", subtype="FILE_PATH",
                                description="GL lights, light model and camera (empty: GL's light 0, a "
                                            "camera framing the model)")
    shading: EnumProperty(name="Shading", items=SHADING_ITEMS, default="GOURAUD")
    ns_choice: EnumProperty(name="MTL Ns", items=NS_ITEMS, default="CLAMP")

    def execute(self, context):
        from ..addon.materials.lights_json import LightsError, lights_from_json, read_lights
        from .table_materials import import_obj
        try:
            setup = read_lights(Path(bpy.path.abspath(self.lights_path))) if self.lights_path else \
                lights_from_json({}, "defaults")
            asset = import_obj(context.scene, Path(self.filepath), setup, self.shading,
                               self.ns_choice.lower().replace("_", "-"))
        except (LightsError, TableError, ValueError, OSError, RuntimeError) as error:  # the file is unchanged
            self.report({"ERROR"}, str(error))
            return {"CANCELLED"}
        for warning in asset.warnings:
            self.report({"WARNING"}, str(warning))
        self.report({"INFO"}, f"{len(asset.objects)} objects, {len(asset.materials)} GL materials, "
                              f"{len(asset.lights.lights)} GL lights")
        return {"FINISHED"}


def _import_menu(self, context):
    self.layout.operator(IMPORT_SCENE_OT_legacy_gl_material_table.bl_idname, text="GL material table")
    self.layout.operator(IMPORT_SCENE_OT_legacy_gl_obj.bl_idname, text="Wavefront OBJ with GL materials (.obj)")


def _object_menu(self, context):
    self.layout.operator_menu_enum(OBJECT_OT_legacy_gl_apply_table_material.bl_idname, "material",
                                   text="Apply GL Material")


CLASSES = (IMPORT_SCENE_OT_legacy_gl_material_table, OBJECT_OT_legacy_gl_apply_table_material,
           IMPORT_SCENE_OT_legacy_gl_obj)
MENUS = (("TOPBAR_MT_file_import", _import_menu), ("VIEW3D_MT_object", _object_menu))
