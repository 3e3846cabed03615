"""glPushAttrib / glPopAttrib for the state the importer models (GL 1.5 table 6.x, by group).

The groups holding modelled state are saved and restored: current (colour and
normal), enable, lighting, polygon, transform (with the clip planes), viewport, and the colour and depth
buffers' enables; and, by the same groups, the unmodelled settings and capabilities
``gl_unmodelled`` keeps (so that state a program restores no longer counts at a draw);
16 deep, as Mesa. Each group restores the enable flags of its own capabilities, as GL does.
"""
from __future__ import annotations

from dataclasses import replace

from ...gl.enums import (GL_CLIP_PLANE0, GL_COLOR_MATERIAL, GL_CULL_FACE, GL_DEPTH_TEST, GL_LIGHTING, GL_NORMALIZE,
                         GL_RESCALE_NORMAL, GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW)
from .gl_entry_points import CLIP_PLANE_CAPABILITIES, STATE_CAPABILITIES

GL_CURRENT_BIT, GL_POLYGON_BIT, GL_LIGHTING_BIT, GL_DEPTH_BUFFER_BIT = 0x1, 0x8, 0x40, 0x100
GL_VIEWPORT_BIT, GL_TRANSFORM_BIT, GL_ENABLE_BIT, GL_COLOR_BUFFER_BIT = 0x800, 0x1000, 0x2000, 0x4000
MAX_ATTRIB_STACK_DEPTH = 16   # Mesa's GL_MAX_ATTRIB_STACK_DEPTH


class AttribStack:
    """The attribute stack of one ``GLLibrary`` (its state, viewport, clear colour and
    unmodelled state)."""

    def __init__(self, library) -> None:
        self._library = library
        self._saved: list[dict] = []

    def push(self, mask: int) -> None:
        library = self._library
        state = library.state
        if not state._outside_begin_end("glPushAttrib"):
            return
        if len(self._saved) >= MAX_ATTRIB_STACK_DEPTH:
            state._error(GL_STACK_OVERFLOW, "glPushAttrib", f"attribute stack is full ({MAX_ATTRIB_STACK_DEPTH} deep)")
            return
        state.flush_current()   # Mesa flushes the current values it pushes
        saved = {"mask": mask, "enabled": set(state.enabled), "unmodelled": library.unmodelled.save(),
                 "light_enables": [light.enabled for light in state.lights],
                 "evaluators": library.evaluators.save()}
        if mask & GL_CURRENT_BIT:
            saved["current"] = (state.current_color, state.current_normal)
        if mask & GL_LIGHTING_BIT:
            saved["lighting"] = (list(state.lights), dict(state.materials), state.light_model,
                                 state.color_material_face, state.color_material_mode, state.shade_model)
        if mask & GL_POLYGON_BIT:
            saved["polygon"] = (state.cull_face_mode, state.front_face)
        if mask & GL_TRANSFORM_BIT:
            saved["transform"] = (state.matrix_mode, list(state.clip_plane_equations))
        if mask & GL_VIEWPORT_BIT:
            saved["viewport"] = library.viewport
        if mask & GL_COLOR_BUFFER_BIT:
            saved["color_buffer"] = library.clear_color
        self._saved.append(saved)

    def pop(self) -> None:
        library = self._library
        state = library.state
        if not state._outside_begin_end("glPopAttrib"):
            return
        if not self._saved:
            state._error(GL_STACK_UNDERFLOW, "glPopAttrib", "attribute stack is empty")
            return
        saved = self._saved.pop()
        mask = saved["mask"]
        state.flush_tracked_color()
        if "current" in saved:
            state.current_color, state.current_normal = saved["current"]
            state._mesa_color = state.current_color
        if "lighting" in saved:
            lights, materials, state.light_model, state.color_material_face, \
                state.color_material_mode, state.shade_model = saved["lighting"]
            state.lights, state.materials = list(lights), dict(materials)
        if "polygon" in saved:
            state.cull_face_mode, state.front_face = saved["polygon"]
        if "transform" in saved:
            state.matrix_mode, equations = saved["transform"]
            for index, (now, restored) in enumerate(zip(state.clip_plane_equations, equations)):
                cap = GL_CLIP_PLANE0 + index
                if now != restored and cap in state.enabled and cap in saved["enabled"]:
                    library.warn_once(f"glPopAttrib restores clip plane {index} while it stays enabled: the "
                                      f"import clips by the restored plane, as GL specifies; Mesa 22.3 goes on "
                                      f"clipping by the plane as it was when something was drawn with it")
            state.clip_plane_equations = list(equations)
        if "viewport" in saved:
            library.viewport = saved["viewport"]
        if "color_buffer" in saved:
            library.clear_color = saved["color_buffer"]
        restored = _restored_enables(mask)
        for cap in restored:
            (state.enabled.add if cap in saved["enabled"] else state.enabled.discard)(cap)
        library.unmodelled.restore(saved["unmodelled"], mask, restored)
        library.evaluators.restore(saved["evaluators"], mask)
        if mask & (GL_ENABLE_BIT | GL_LIGHTING_BIT):
            state.lights = [replace(light, enabled=on) for light, on in zip(state.lights, saved["light_enables"])]
        state._changed()


def _restored_enables(mask: int) -> set[int]:
    """GLState's capabilities whose enable flags the groups in ``mask`` restore (the
    unmodelled ones: ``UnmodelledState.restore``)."""
    restored = set()
    if mask & GL_ENABLE_BIT:
        restored |= STATE_CAPABILITIES
    if mask & GL_LIGHTING_BIT:
        restored |= {GL_LIGHTING, GL_COLOR_MATERIAL}
    if mask & GL_POLYGON_BIT:
        restored |= {GL_CULL_FACE}
    if mask & GL_TRANSFORM_BIT:
        restored |= {GL_NORMALIZE, GL_RESCALE_NORMAL, *CLIP_PLANE_CAPABILITIES}
    if mask & GL_DEPTH_BUFFER_BIT:
        restored |= {GL_DEPTH_TEST}
    return restored
