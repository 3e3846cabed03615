"""The lighting node groups of a key: per pixel (a shader group) and per vertex (geometry nodes).

Both are the emitter's equation (``nodes/equation_emitter.py``: the GL 1.x lighting
equation specialised to one key, on a graph backend) emitted as Blender nodes
(``nodes/graph.py``); see there for what it computes, and ``nodes/group_inputs.py``
for the group inputs and what drives them.
"""
from __future__ import annotations

import bpy

from ..addon.blender_contract import (CLIP_SOURCE_ATTRIBUTES, CLIP_WEIGHTS_ATTRIBUTE, COLOR_ATTRIBUTE,
                                      INVERSE_W_ATTRIBUTE, LIT_ATTRIBUTE, LIT_BACK_ATTRIBUTE, NORMAL_ATTRIBUTE,
                                      OVER_W_SUFFIX, POSITION_ATTRIBUTE, corner_material_attribute)
from ..addon.lighting.key import LightingKey
from . import group_inputs as inputs
from .equation_emitter import PER_CORNER_SUFFIX, EquationEmitter, GeometrySources
from .graph import Graph, is_const


# -- the two kinds of group -----------------------------------------------------------------
SHADER_PREFIX = "GL lighting"
VERTEX_PREFIX = "GL vertex lighting"
RATIONAL_SUFFIX = " | over w"
CLIPPED_SUFFIX = " | clipped"
PER_POINT_SUFFIX = " | per point"


def group_name(prefix: str, key: LightingKey) -> str:
    return f"{prefix} [{key.name_token()}]"


def group_key_text(key: LightingKey, per_corner: bool = False) -> str:
    """What identifies a group: the key, and whether it reads the material from corner attributes."""
    return str(key) + (PER_CORNER_SUFFIX if per_corner else "")


def _existing(key_text: str, tree_type: str):
    """The group already built for ``key_text`` (found by its full key: names may be digests)."""
    for group in bpy.data.node_groups:
        if group.bl_idname == tree_type and group.get("legacy_gl_key") == key_text:
            return group
    return None


def _float_value(value: str) -> bool:
    return value in ("alpha", "shininess")


def shader_group(key: LightingKey, per_corner: bool = False) -> bpy.types.ShaderNodeTree:
    """The per-pixel group of a key (created once, then shared). ``per_corner``: the
    material comes from the corner attributes, interpolated, instead of group inputs."""
    key_text = group_key_text(key, per_corner)
    group = _existing(key_text, "ShaderNodeTree")
    if group is not None:
        return group
    group = bpy.data.node_groups.new(group_name(SHADER_PREFIX, key) + ("*" if per_corner else ""), "ShaderNodeTree")
    group["legacy_gl_key"] = key_text
    graph = Graph(group)

    def corner_material(side: str, value: str):
        node = graph.node("ShaderNodeAttribute", attribute_type="GEOMETRY",
                          attribute_name=corner_material_attribute(side, value))
        return node.outputs["Fac" if _float_value(value) else "Vector"]

    geometry_input = lambda kind: lambda: graph.input_of(inputs.flag(kind))
    sources = GeometrySources(position=geometry_input(inputs.GEOMETRY_POSITION),
                              normal=geometry_input(inputs.GEOMETRY_NORMAL),
                              color=geometry_input(inputs.GEOMETRY_COLOR),
                              color_alpha=geometry_input(inputs.GEOMETRY_COLOR_ALPHA),
                              backfacing=geometry_input(inputs.BACKFACING),
                              material=corner_material if per_corner else None)
    outputs = EquationEmitter(graph, key, sources).emit_select()
    graph.output("Color", outputs["Color"])
    graph.output("Alpha", outputs["Alpha"], "FLOAT")
    return group


def vertex_group(key: LightingKey, per_corner: bool = False, rational: bool = False,
                 clipped: bool = False, per_point: bool = False) -> bpy.types.GeometryNodeTree:
    """The per-vertex geometry-nodes group of a key: stores gl_lit (and gl_lit_back) on corners,
    or with ``per_point`` on points (a mesh whose corners of one GL vertex share a point, its
    attributes on the POINT domain: corner_data.shared_points), lighting each point once.

    Flat shading reads the provoking vertex's position from a ``gl_position`` corner
    attribute where the mesh has one (its normal and colour are already copied).
    ``per_corner``: each corner's material from its ``gl_front_*`` / ``gl_back_*`` attributes.
    Where the mesh has ``gl_inverse_w`` (vertices with w != 1), the colours are also stored
    premultiplied by it (``gl_lit_over_w``...), for GL's interpolation (``rational``).
    ``clipped``: the mesh holds corners made by user clip planes, whose colour is the mix of
    three corners' lighting (``gl_clip_source_0..2`` and ``gl_clip_weights``, see
    addon/scene/corner_data.py); the group lights every corner, then mixes."""
    key_text = (group_key_text(key, per_corner) + (RATIONAL_SUFFIX if rational else "")
                + (CLIPPED_SUFFIX if clipped else "") + (PER_POINT_SUFFIX if per_point else ""))
    group = _existing(key_text, "GeometryNodeTree")
    if group is not None:
        return group
    group = bpy.data.node_groups.new(group_name(VERTEX_PREFIX, key) + ("*" if per_corner else "")
                                     + ("/w" if rational else "") + (" clipped" if clipped else "")
                                     + (" points" if per_point else ""),
                                     "GeometryNodeTree")
    group["legacy_gl_key"] = key_text
    graph = Graph(group)
    geometry = graph.input_of(inputs.flag(inputs.GEOMETRY))
    selection = graph.node("GeometryNodeMaterialSelection")
    graph.feed(selection.inputs["Material"], graph.input_of(inputs.flag(inputs.MATERIAL_INPUT)))

    def named(name: str, data_type: str):
        node = graph.node("GeometryNodeInputNamedAttribute", data_type=data_type)
        node.inputs["Name"].default_value = name
        return node

    def position():
        provoking = named(POSITION_ATTRIBUTE, "FLOAT_VECTOR")
        switch = graph.node("GeometryNodeSwitch", input_type="VECTOR")
        graph.feed(switch.inputs["Switch"], provoking.outputs["Exists"])
        graph.feed(switch.inputs["False"], graph.node("GeometryNodeInputPosition").outputs[0])
        graph.feed(switch.inputs["True"], provoking.outputs["Attribute"])
        return switch.outputs[0]

    color_node = {}

    def color_attribute():
        if not color_node:
            color_node["node"] = named(COLOR_ATTRIBUTE, "FLOAT_COLOR")
        return color_node["node"].outputs["Attribute"]

    def color_alpha():
        split = graph.node("FunctionNodeSeparateColor")
        graph.feed(split.inputs[0], color_attribute())
        return split.outputs["Alpha"]

    def corner_material(side: str, value: str):
        return named(corner_material_attribute(side, value), "FLOAT" if _float_value(value) else "FLOAT_VECTOR"
                     ).outputs["Attribute"]

    sources = GeometrySources(position=position,
                              normal=lambda: named(NORMAL_ATTRIBUTE, "FLOAT_VECTOR").outputs["Attribute"],
                              color=color_attribute, color_alpha=color_alpha,
                              material=corner_material if per_corner else None)
    outputs = EquationEmitter(graph, key, sources).emit_both()
    stored = [(LIT_ATTRIBUTE, outputs["Color"], outputs["Alpha"])]
    if "Back Color" in outputs:
        stored.append((LIT_BACK_ATTRIBUTE, outputs["Back Color"], outputs["Back Alpha"]))
    if clipped:
        mix = _clip_mixer(graph, named)
        stored = [(attribute, mix(color, "FLOAT_VECTOR"), mix(alpha, "FLOAT")) for attribute, color, alpha in stored]
    if rational:
        inverse_w = named(INVERSE_W_ATTRIBUTE, "FLOAT").outputs["Attribute"]
        stored += [(attribute + OVER_W_SUFFIX, graph.scale(color, inverse_w), graph.mul(alpha, inverse_w))
                   for attribute, color, alpha in stored]
    for attribute, color, alpha in stored:
        split = graph.node("ShaderNodeSeparateXYZ")
        graph.feed(split.inputs[0], color)
        combine = graph.node("FunctionNodeCombineColor")
        for channel, axis in zip(("Red", "Green", "Blue"), ("X", "Y", "Z")):
            graph.feed(combine.inputs[channel], split.outputs[axis])
        graph.feed(combine.inputs["Alpha"], alpha)
        store = graph.node("GeometryNodeStoreNamedAttribute", data_type="FLOAT_COLOR",
                           domain="POINT" if per_point else "CORNER")
        store.inputs["Name"].default_value = attribute
        graph.feed(store.inputs["Geometry"], geometry)
        graph.feed(store.inputs["Selection"], selection.outputs["Selection"])
        graph.feed(store.inputs["Value"], combine.outputs[0])
        geometry = store.outputs["Geometry"]
    graph.output("Geometry", geometry, "GEOMETRY")
    return group


def _clip_mixer(graph: Graph, named):
    """value ↦ Σ_k w_k · value at corner s_k: the lit colour of a corner made by clipping, as GL
    interpolates it from the lit colours of the vertices it was made from (a corner not made by
    clipping names itself with weight 1: exactly its own value)."""
    weights = graph.node("ShaderNodeSeparateXYZ")
    graph.feed(weights.inputs[0], named(CLIP_WEIGHTS_ATTRIBUTE, "FLOAT_VECTOR").outputs["Attribute"])
    indices = [named(name, "INT").outputs["Attribute"] for name in CLIP_SOURCE_ATTRIBUTES]

    def mix(value, data_type: str):
        if is_const(value):
            return value  # the same at every corner, so its mix (the weights sum to 1)
        total = None
        for index, axis in zip(indices, ("X", "Y", "Z")):
            at = graph.node("GeometryNodeFieldAtIndex", data_type=data_type, domain="CORNER")
            graph.feed(at.inputs["Index"], index)
            graph.feed(at.inputs["Value"], value)
            weight = weights.outputs[axis]
            term = (graph.vmath("SCALE", at.outputs["Value"], weight) if data_type == "FLOAT_VECTOR"
                    else graph.math("MULTIPLY", at.outputs["Value"], weight))
            total = term if total is None else (graph.vmath("ADD", total, term) if data_type == "FLOAT_VECTOR"
                                                else graph.math("ADD", total, term))
        return total
    return mix
