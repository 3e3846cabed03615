"""File > Import > Legacy GL script (.c): the import as a Blender operator.

A script error cancels the import with an ERROR report naming file, line and column (state
that changes the frame and is not modelled too, unless "Approximate unmodelled state" is
on: then the frame is built without it); every warning of the interpreter is a WARNING
report, position first."""
from __future__ import annotations

import bpy
from bpy.props import BoolProperty, EnumProperty, IntProperty, StringProperty
from bpy_extras.io_utils import ImportHelper

from ..addon.blender_contract import SHADING_ITEMS
from ..addon.script.runtime.interface import NotModelledError, ScriptError



class IMPORT_SCENE_OT_legacy_gl(bpy.types.Operator, ImportHelper):
    """Import a GLUT-era C scene script (interpreted, never compiled or run) lit as GL 1.x did"""
    bl_idname = "import_scene.legacy_gl"
    bl_label = "Import Legacy GL Script"
    bl_options = {"REGISTER", "UNDO", "PRESET"}

    filename_ext = ".c"
    filter_glob: StringProperty(default="*.c", options={"HIDDEN"})
    keys: StringProperty(name="Keys", default="",
                         description="Keys replayed before the frame, e.g. ts or <F1>")
    clicks: IntProperty(name="Left clicks", default=0, min=0, max=10000,
                        description="Left mouse clicks replayed before the frame")
    shading: EnumProperty(name="Shading", items=SHADING_ITEMS, default="AUTO")
    animate_events: BoolProperty(name="Animate events", default=False,
                                 description="One Blender frame per replayed event (the first frame, then one "
                                             "after each key and click), keyframed")
    approximate: BoolProperty(name="Approximate unmodelled state", default=False,
                              description="Build the frame without the GL state that changes it and is not "
                                          "modelled (blending, fog, stipple...), with a warning for each, "
                                          "instead of refusing the script")

    def execute(self, context):
        from . import scene_builder
        try:
            if self.animate_events:
                from .event_animation import import_animated
                built = import_animated(context.scene, self.filepath, self.keys, self.clicks, self.shading,
                                        approximate=self.approximate).built
            else:
                built = scene_builder.import_into(context.scene, self.filepath, self.keys, self.clicks,
                                                  self.shading, approximate=self.approximate)
        except NotModelledError as error:
            hint = " (Approximate unmodelled state builds the frame without it)" if error.approximable else ""
            self.report({"ERROR"}, f"{error}{hint}")
            return {"CANCELLED"}
        except ScriptError as error:
            self.report({"ERROR"}, str(error))
            return {"CANCELLED"}
        except Exception as error:  # the file is unchanged (see scene_builder); say why
            self.report({"ERROR"}, f"{self.filepath}: {type(error).__name__}: {error}")
            return {"CANCELLED"}
        for entry in built.warnings:
            self.report({"WARNING"}, f"{entry.position}: {entry.text}" if entry.position else entry.text)
        self.report({"INFO"}, f"Imported {len(built.objects)} objects, {len(built.lights)} GL lights "
                              f"into collection {built.collection.name!r}")
        return {"FINISHED"}


def _menu_entry(self, context):
    self.layout.operator(IMPORT_SCENE_OT_legacy_gl.bl_idname, text="Legacy GL script (.c)")


def register() -> None:
    bpy.utils.register_class(IMPORT_SCENE_OT_legacy_gl)
    bpy.types.TOPBAR_MT_file_import.append(_menu_entry)


def unregister() -> None:
    bpy.types.TOPBAR_MT_file_import.remove(_menu_entry)
    bpy.utils.unregister_class(IMPORT_SCENE_OT_legacy_gl)
