"""Blender's own USD exporter and importer carry the GL parameters (``bpy.types.USDHook``).

Export: every GL material (``Material.legacy_gl``) gets our shader on the ``legacygl`` render
context and the ``userProperties:legacygl:*`` beside the UsdPreviewSurface Blender writes.
Import: every Material of ours (our shader, or our user properties) gives its values back to
the Blender material the importer made, bit for bit (Material properties › Legacy GL; Object ›
Apply GL Lighting then shades it GL-exact).
"""
from __future__ import annotations

import bpy

from . import usd_pxr


def _usd():
    return usd_pxr.blender_usd()


class LegacyGLUSDHook(bpy.types.USDHook):
    bl_idname = "legacy_gl_usd_hook"
    bl_label = "Legacy GL parameters"
    bl_description = "Write and read the exact GL 1.x material parameters (LegacyGL_Material shader)"

    @staticmethod
    def on_material_export(export_context, bl_material, usd_material):
        if not bl_material.legacy_gl.is_gl:
            return False
        from ..addon.usd.material_prims import MaterialRecord, write_gl_parameters
        from ..nodes.blender_setup import lighting_setup
        setup, _slots = lighting_setup(bl_material, None)
        write_gl_parameters(_usd(), export_context.get_stage(), usd_material,
                            MaterialRecord(bl_material.name, setup))
        return True

    @staticmethod
    def on_import(import_context):
        from ..addon.usd.material_prims import is_ours, read_material
        from .gl_materials import fill_properties
        usd = _usd()
        stage = import_context.get_stage()
        prim_map = import_context.get_prim_map()
        restored = 0
        for prim in stage.Traverse():
            material = usd.UsdShade.Material(prim)
            if not material or not is_ours(usd, material):
                continue
            record = read_material(usd, material, stage.GetRootLayer().identifier)
            for block in prim_map.get(prim.GetPath(), []):
                if isinstance(block, bpy.types.Material):
                    fill_properties(block, record.setup, False, {})
                    restored += 1
        return restored > 0


def register() -> None:
    usd_pxr.prefer_blender_pxr()
    bpy.utils.register_class(LegacyGLUSDHook)


def unregister() -> None:
    bpy.utils.unregister_class(LegacyGLUSDHook)
    usd_pxr.forget_blender_pxr()
