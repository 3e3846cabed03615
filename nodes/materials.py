"""Installs GL shading on a material: the key's node group, its drivers, the per-vertex colours.

* ``PHONG``: the material evaluates the key's shader group per pixel (the interpolated
  ``gl_position``, where GL lights the vertex, and ``gl_normal``; Blender's Backfacing
  as GL's facing; with vertices of w != 1 every value interpolated over 1/w as GL's
  varyings are).
* ``GOURAUD`` / ``FLAT``: the material shows the corner attribute ``gl_lit`` (the
  back colour ``gl_lit_back`` on back faces with two-sided lighting; ``gl_lit_over_w``
  over ``gl_inverse_w`` where vertices have w != 1) as an Emission of strength 1; the corners are lit by the numpy core (``NUMPY``, kept current by a
  depsgraph handler) or by a geometry-nodes modifier running the key's group
  (``GEOMETRY_NODES``, kept current by drivers).

A material with ``legacy_gl.material_per_corner`` (glMaterial between vertices) gets
groups that read each corner's material from its ``gl_front_*`` / ``gl_back_*``
attributes instead of inputs driven by the material's properties.

Everything built here is named ``GL ...`` (the baked shading the builder made first,
``GL baked ...``, too) so that installing again replaces it.
"""
from __future__ import annotations

import bpy

from ..addon.blender_contract import (CLIP_WEIGHTS_ATTRIBUTE, COLOR_ATTRIBUTE, INVERSE_W_ATTRIBUTE, LIT_ATTRIBUTE,
                                      LIT_BACK_ATTRIBUTE, NORMAL_ATTRIBUTE, OVER_W_SUFFIX, POSITION_ATTRIBUTE)
from ..addon.lighting.key import LightingKey, all_on_key
from . import drivers
from .blender_setup import material_key
from .blend_stage import attribute_alpha, blended_colour, blended_surface
from .fog_stage import fogged_colour
from .equation_group import group_key_text, shader_group, vertex_group
from .graph import node_count  # noqa: F401 - callers count a group's nodes through this module
from .vertex_colors import lighting_domain, write_corner_colors
from .shader_nodes import labelled_node

MODES = ("GOURAUD", "FLAT", "PHONG")
METHODS = ("NUMPY", "GEOMETRY_NODES")
# Measured (tests/benchmarks/vertex_colors.py, 2 cores): geometry nodes 2.4 ms / 19.8 ms per update for
# 2k / 200k corners, numpy 5.7 ms / 285 ms; both within 2e-5 of the float64 core. At scales.c's 1e6
# coordinates geometry nodes' float32 gives the numpy core's colours to 0.000 levels (the error once
# seen there was the drivers' F-curve, see drivers.add_driver), so geometry nodes stay the default.
DEFAULT_METHOD = "GEOMETRY_NODES"
_PREFIX = "GL "
_GEOMETRY_INPUTS = ("Position", "Normal", "Color", "Color alpha", "Backfacing", "Geometry", "Material")
MODE_PROPERTY = "legacy_gl_shading"    # on the material: the mode installed
METHOD_PROPERTY = "legacy_gl_vertex_method"
ALL_ON_PROPERTY = "legacy_gl_all_on"
SLOTS_PROPERTY = "legacy_gl_light_slots"


def all_on_group(per_vertex: bool = False) -> bpy.types.NodeTree:
    """The group that evaluates any setup (every light kind and feature chosen by inputs)."""
    return vertex_group(all_on_key()) if per_vertex else shader_group(all_on_key())


def _camera() -> bpy.types.Object | None:
    return bpy.context.scene.camera


def _users(material: bpy.types.Material) -> list[bpy.types.Object]:
    return [obj for obj in bpy.data.objects
            if obj.type == "MESH" and any(slot.material == material for slot in obj.material_slots)]


def _clear(material: bpy.types.Material) -> None:
    tree = material.node_tree
    drivers.remove_drivers(tree, f'nodes["{_PREFIX}')
    for node in list(tree.nodes):
        if node.name.startswith(_PREFIX) or node.bl_idname == "ShaderNodeOutputMaterial":
            tree.nodes.remove(node)


def _node(tree, type_name: str, name: str, location, **settings):
    return labelled_node(tree, type_name, _PREFIX + name, location, **settings)


def _front_face(material: bpy.types.Material) -> str:
    """GL's glFrontFace winding of the material's faces (``material.legacy_gl.front_face``)."""
    winding = material.legacy_gl.front_face
    if winding not in ("CCW", "CW"):
        raise ValueError(f"material {material.name!r}: front-face winding {winding!r} is not CCW or CW")
    return winding


def _facing(tree, material: bpy.types.Material):
    """1 on GL's back faces: Blender's Backfacing, inverted when GL's front faces wind clockwise."""
    geometry = _node(tree, "ShaderNodeNewGeometry", "geometry", (-900, 200))
    if _front_face(material) != "CW":
        return geometry.outputs["Backfacing"]
    invert = _node(tree, "ShaderNodeMath", "front face CW", (-700, 200), operation="SUBTRACT")
    invert.inputs[0].default_value = 1.0
    tree.links.new(geometry.outputs["Backfacing"], invert.inputs[1])
    return invert.outputs[0]


def _emit(tree, color_socket, material, rational: bool, alpha) -> None:
    """The material's output: the colour, fogged (gl_fog), emitted, blended (gl_blend);
    ``alpha``: a callable giving the lit alpha socket, read only where blending needs it."""
    color_socket = fogged_colour(material, tree, color_socket, rational)  # unchanged without fog
    color_socket = blended_colour(material, tree, color_socket)           # unchanged when opaque
    emission = _node(tree, "ShaderNodeEmission", "emission", (200, 0))
    emission.inputs["Strength"].default_value = 1.0
    tree.links.new(color_socket, emission.inputs["Color"])
    output = _node(tree, "ShaderNodeOutputMaterial", "output", (600, 0))
    output.is_active_output = True
    tree.links.new(blended_surface(material, tree, emission.outputs[0], alpha), output.inputs["Surface"])


def _group_inputs(group: bpy.types.NodeTree):
    return [item for item in group.interface.items_tree
            if getattr(item, "in_out", None) == "INPUT" and item.item_type == "SOCKET"]


def _drive(owner: bpy.types.ID, path_of, names_and_sockets, material, lights, camera) -> None:
    """Drivers for every parameter input; ``path_of(index)`` is the data path of socket ``index``."""
    for index, (name, socket_type) in enumerate(names_and_sockets):
        if name in _GEOMETRY_INPUTS:
            continue
        parts = drivers.components(name, material, lights, camera)
        if parts is None:
            continue
        for component_index, component in enumerate(parts):
            drivers.add_driver(owner, path_of(index), component_index if len(parts) > 1 else -1, component)


def _per_corner(material) -> bool:
    return bool(material.legacy_gl.material_per_corner)


def _rational(material) -> bool:
    """Some mesh of the material has vertices of w != 1 (the ``gl_inverse_w`` attribute)."""
    return any(INVERSE_W_ATTRIBUTE in obj.data.attributes for obj in _users(material))


def _varying(tree, attribute: str, output: str, location, rational: bool, name: str | None = None):
    """A corner attribute interpolated as GL interpolates a varying: with vertices of w != 1,
    (value / w) interpolated over (1 / w) interpolated. ``name``: of its nodes (after ``GL ``)."""
    name = name or f"{attribute} {output}"
    if not rational:
        return _node(tree, "ShaderNodeAttribute", name, location, attribute_name=attribute).outputs[output]
    value = _node(tree, "ShaderNodeAttribute", name, location, attribute_name=attribute + OVER_W_SUFFIX)
    weight = _node(tree, "ShaderNodeAttribute", name + " 1/w", (location[0], location[1] - 100),
                   attribute_name=INVERSE_W_ATTRIBUTE)
    kind = "ShaderNodeMath" if output == "Alpha" else "ShaderNodeVectorMath"
    divide = _node(tree, kind, name + " over 1/w", (location[0] + 150, location[1]), operation="DIVIDE")
    tree.links.new(value.outputs[output], divide.inputs[0])
    tree.links.new(weight.outputs["Fac"], divide.inputs[1])
    return divide.outputs[0]


def _install_phong(material, key: LightingKey, lights) -> None:
    tree = material.node_tree
    group = shader_group(key, _per_corner(material))
    node = _node(tree, "ShaderNodeGroup", "lighting", (0, 0), node_tree=group)
    rational = _rational(material)
    # Where GL lights the fragment: the interpolated gl_position (the vertices' eye x, y, z
    # in the world), not the surface hit, which the builder may have moved in depth to
    # reproduce drawing order without the depth test.
    users = _users(material)
    if users and all(POSITION_ATTRIBUTE in obj.data.attributes for obj in users):
        position = lambda: _varying(tree, POSITION_ATTRIBUTE, "Vector", (-500, 200), rational)
    else:  # a mesh not made by the scene builder: its surface is where it is lit
        position = lambda: _node(tree, "ShaderNodeNewGeometry", "position", (-500, 200)).outputs["Position"]
    feeds = {"Position": position,
             "Normal": lambda: _varying(tree, NORMAL_ATTRIBUTE, "Vector", (-500, 0), rational),
             "Color": lambda: _varying(tree, COLOR_ATTRIBUTE, "Color", (-500, -200), rational),
             "Color alpha": lambda: _varying(tree, COLOR_ATTRIBUTE, "Alpha", (-500, -400), rational)}
    for socket in node.inputs:
        if socket.name in feeds:
            tree.links.new(feeds[socket.name](), socket)
        elif socket.name == "Backfacing":
            tree.links.new(_facing(tree, material), socket)
    _drive(tree, lambda i: f'nodes["{node.name}"].inputs[{i}].default_value',
           [(s.name, s.type) for s in node.inputs], material, lights, _camera())
    _emit(tree, node.outputs["Color"], material, rational, lambda: node.outputs["Alpha"])


def _install_vertex_display(material, key: LightingKey) -> None:
    tree = material.node_tree
    rational = _rational(material)
    color = front = _varying(tree, LIT_ATTRIBUTE, "Color", (-400, 0), rational, name="lit")
    if key.back is not None:
        back = _varying(tree, LIT_BACK_ATTRIBUTE, "Color", (-400, -250), rational, name="lit back")
        mix = _node(tree, "ShaderNodeMix", "facing", (0, -100), data_type="RGBA", clamp_factor=False)
        tree.links.new(_facing(tree, material), mix.inputs["Factor"])
        tree.links.new(front, mix.inputs[6])
        tree.links.new(back, mix.inputs[7])
        color = mix.outputs[2]
    two_sided = key.back is not None
    _emit(tree, color, material, rational,
          lambda: attribute_alpha(tree, rational, LIT_ATTRIBUTE, LIT_BACK_ATTRIBUTE if two_sided else None,
                                  factor=_facing(tree, material) if two_sided else None))


def _modifier_name(material) -> str:
    return f"{_PREFIX}vertex lighting {material.name}"[:63]


def remove_vertex_modifier(obj: bpy.types.Object, material: bpy.types.Material) -> None:
    name = _modifier_name(material)
    drivers.remove_drivers(obj, f'modifiers["{name}"]')
    modifier = obj.modifiers.get(name)
    if modifier is not None:
        obj.modifiers.remove(modifier)


def install_vertex_modifier(obj: bpy.types.Object, material, key: LightingKey, lights) -> bpy.types.Modifier:
    """A geometry-nodes modifier lighting ``material``'s corners of ``obj`` with the key's group."""
    remove_vertex_modifier(obj, material)
    attributes = obj.data.attributes
    group = vertex_group(key, _per_corner(material), INVERSE_W_ATTRIBUTE in attributes,
                         clipped=CLIP_WEIGHTS_ATTRIBUTE in attributes, 
                         per_point=lighting_domain(obj.data) == "POINT")
    name = _modifier_name(material)
    modifier = obj.modifiers.new(name, "NODES")
    modifier.node_group = group
    inputs = _group_inputs(group)
    for item in inputs:
        if item.name == "Material":
            modifier[item.identifier] = material
    _drive(obj, lambda i: f'modifiers["{name}"]["{inputs[i].identifier}"]',
           [(item.name, item.socket_type) for item in inputs], material, lights, _camera())
    return modifier


def _group_key(key: LightingKey, material) -> str:
    return group_key_text(key, _per_corner(material))


def install_shading(material: bpy.types.Material, mode: str, method: str | None = None,
                    all_on: bool = False) -> LightingKey:
    """Build ``material``'s GL shading from ``material.legacy_gl`` (idempotent) and return its key.

    ``method`` chooses how per-vertex colours are computed (``NUMPY`` or
    ``GEOMETRY_NODES``; default ``DEFAULT_METHOD``); ``all_on`` uses the all-on group."""
    if mode not in MODES:
        raise ValueError(f"material {material.name!r}: shading mode {mode!r} is not one of {MODES}")
    method = method or material.get(METHOD_PROPERTY) or DEFAULT_METHOD
    if method not in METHODS:
        raise ValueError(f"material {material.name!r}: vertex method {method!r} is not one of {METHODS}")
    key, lights = material_key(material)
    if all_on:
        from .blender_setup import light_objects
        lights = light_objects(material)
        key = all_on_key()
    if material.node_tree is None:
        material.use_nodes = True  # only older files lack a tree (the property goes in Blender 6)
    _clear(material)
    users = _users(material)
    for obj in users:
        remove_vertex_modifier(obj, material)
    if mode == "PHONG":
        _install_phong(material, key, lights)
    else:
        _install_vertex_display(material, key)
        for obj in users:
            if method == "GEOMETRY_NODES":
                install_vertex_modifier(obj, material, key, lights)
            else:
                write_corner_colors(obj, material, _camera())
    material.legacy_gl.group_key = _group_key(key, material)
    material[MODE_PROPERTY] = mode
    material[METHOD_PROPERTY] = method
    material[ALL_ON_PROPERTY] = all_on
    material[SLOTS_PROPERTY] = ",".join(light.name for light in lights)
    return key


def remove_shading(material: bpy.types.Material) -> None:
    """Take the GL shading off ``material`` (its ``GL ...`` nodes and drivers, the vertex
    modifiers, what the install recorded); ``material.legacy_gl`` is left as it is."""
    if material.node_tree is not None:
        _clear(material)
    for obj in _users(material):
        remove_vertex_modifier(obj, material)
    for name in (MODE_PROPERTY, METHOD_PROPERTY, ALL_ON_PROPERTY, SLOTS_PROPERTY):
        if name in material:
            del material[name]
    material.legacy_gl.group_key = ""


def refresh(scene: bpy.types.Scene | None = None) -> None:
    """Bring every installed GL material up to date: a new key (a term became zero or
    non-zero, a light was switched...) gets its group; numpy corner colours are re-lit."""
    scene = scene or bpy.context.scene
    for material in bpy.data.materials:
        if not material.legacy_gl.is_gl or MODE_PROPERTY not in material:
            continue
        mode, method, all_on = material[MODE_PROPERTY], material[METHOD_PROPERTY], bool(material[ALL_ON_PROPERTY])
        key, lights = material_key(material)
        current = _group_key(all_on_key() if all_on else key, material)
        slots = ",".join(light.name for light in lights)
        if current != material.legacy_gl.group_key or (not all_on and slots != material[SLOTS_PROPERTY]):
            install_shading(material, mode, method, all_on)
        elif mode != "PHONG" and method == "NUMPY" and scene.camera is not None:
            for obj in _users(material):
                write_corner_colors(obj, material, scene.camera)
