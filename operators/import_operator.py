"""File › Import › Legacy GL script (.c), and dropping .c files on the viewport.

As Blender's glTF and FBX importers do: several files at once (``files`` + ``directory``),
each into a collection of its own; a ``draw()`` with property split and sub-panels; a
``FileHandler`` for drag and drop. A file that fails (a script error, or state that changes
the frame and is not modelled, unless "Approximate unmodelled state" is on: then the frame
is built without it) is reported as ``file:line:column: cause`` and leaves nothing of itself
behind; the others still import. Every warning of the interpreter is a WARNING report,
position first.
"""
from __future__ import annotations

import os

import bpy
from bpy.props import BoolProperty, CollectionProperty, EnumProperty, IntProperty, StringProperty
from bpy_extras.io_utils import ImportHelper, poll_file_object_drop

from ..addon.blender_contract import SHADING_ITEMS
from ..addon.script.runtime.interface import NotModelledError, ScriptError


class IMPORT_SCENE_OT_legacy_gl(bpy.types.Operator, ImportHelper):
    """Import GLUT-era C scene scripts (interpreted, never compiled or run) lit as GL 1.x did"""
    bl_idname = "import_scene.legacy_gl"
    bl_label = "Import Legacy GL Script"
    bl_options = {"REGISTER", "UNDO", "PRESET"}

    filename_ext = ".c"
    filter_glob: StringProperty(default="*.c", options={"HIDDEN"})
    files: CollectionProperty(type=bpy.types.OperatorFileListElement, options={"HIDDEN", "SKIP_SAVE"})
    directory: StringProperty(subtype="DIR_PATH", options={"HIDDEN", "SKIP_SAVE"})
    keys: StringProperty(name="Keys", default="",
                         description="Keys replayed before the frame, e.g. ts or <F1>")
    clicks: IntProperty(name="Left Clicks", default=0, min=0, max=10000,
                        description="Left mouse clicks replayed before the frame")
    shading: EnumProperty(name="Shading", items=SHADING_ITEMS, default="AUTO")
    animate_events: BoolProperty(name="Animate Events", default=False,
                                 description="One Blender frame per replayed event (the first frame, then one "
                                             "after each key and click), keyframed")
    approximate: BoolProperty(name="Approximate unmodelled state", default=False,
                              description="Build the frame without the GL state that changes it and is not "
                                          "modelled (blending, fog, stipple...), with a warning for each, "
                                          "instead of refusing the script")

    def paths(self) -> list[str]:
        """The chosen files: every name in ``files`` under ``directory``, else ``filepath``."""
        names = [item.name for item in self.files if item.name]
        if names and self.directory:
            return [os.path.join(self.directory, name) for name in names]
        return [self.filepath] if self.filepath else []

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        layout.use_property_decorate = False
        header, body = layout.panel("LEGACY_GL_import_events", default_closed=False)
        header.label(text="Events")
        if body:
            body.prop(self, "keys")
            body.prop(self, "clicks")
            body.prop(self, "animate_events")
        header, body = layout.panel("LEGACY_GL_import_shading", default_closed=False)
        header.label(text="Shading")
        if body:
            body.prop(self, "shading")
            body.prop(self, "approximate")

    def invoke(self, context, event):
        # A drop (the FileHandler) sets the files: ask for the options in a dialog, as glTF does.
        return self.invoke_popup(context)

    def _import_one(self, context, path: str):
        from . import scene_builder
        if self.animate_events:
            from .event_animation import import_animated
            return import_animated(context.scene, path, self.keys, self.clicks, self.shading,
                                   approximate=self.approximate).built
        return scene_builder.import_into(context.scene, path, self.keys, self.clicks, self.shading,
                                         approximate=self.approximate)

    def execute(self, context):
        paths = self.paths()
        if not paths:
            self.report({"ERROR"}, "no file chosen")
            return {"CANCELLED"}
        imported = 0
        for path in paths:
            try:
                built = self._import_one(context, path)
            except NotModelledError as error:
                hint = " (Approximate unmodelled state builds the frame without it)" if error.approximable else ""
                self.report({"ERROR"}, f"{error}{hint}")
                continue
            except ScriptError as error:  # already file:line:column: cause
                self.report({"ERROR"}, str(error))
                continue
            except Exception as error:  # the file is unchanged (see scene_builder); say why
                self.report({"ERROR"}, f"{path}: {type(error).__name__}: {error}")
                continue
            imported += 1
            for entry in built.warnings:
                self.report({"WARNING"}, f"{entry.position}: {entry.text}" if entry.position else entry.text)
            self.report({"INFO"}, f"Imported {len(built.objects)} objects, {len(built.lights)} GL lights "
                                  f"into collection {built.collection.name!r}")
        return {"FINISHED"} if imported else {"CANCELLED"}


class IO_FH_legacy_gl(bpy.types.FileHandler):
    """Drag and drop: a .c file dropped on the 3D Viewport or the Outliner imports."""
    bl_idname = "IO_FH_legacy_gl"
    bl_label = "Legacy GL script"
    bl_import_operator = IMPORT_SCENE_OT_legacy_gl.bl_idname
    bl_file_extensions = ".c"

    @classmethod
    def poll_drop(cls, context):
        return poll_file_object_drop(context)


def _menu_entry(self, context):
    self.layout.operator(IMPORT_SCENE_OT_legacy_gl.bl_idname, text="Legacy GL script (.c)")


CLASSES = (IMPORT_SCENE_OT_legacy_gl, IO_FH_legacy_gl)


MENUS = (("TOPBAR_MT_file_import", _menu_entry),)
