"""One Blender material per GL lighting setup, its ``legacy_gl`` properties filled.

The node tree comes from the node-group generator (``nodes.materials.install_shading``)
unless the import asks for baked colours; then from :func:`install_baked_shading`, which shows the
numpy core's lit colours baked into the ``gl_lit`` / ``gl_lit_back`` corner
attributes (GL-exact for the camera and lights as imported).
"""
from __future__ import annotations

from ..addon.blender_contract import (COLOR_MATERIAL_FACES, COLOR_MATERIAL_MODES, INVERSE_W_ATTRIBUTE,
                                      LIT_ATTRIBUTE, LIT_BACK_ATTRIBUTE, OVER_W_SUFFIX, SHADING_MODES)
from ..addon.gl.enums import GL_CW
from ..addon.gl.state import LightingSetup, Material
from ..nodes.blend_stage import attribute_alpha, blended_colour, blended_surface, set_material_blend
from ..nodes.fog_stage import fogged_colour, set_material_fog

_FACE_NAMES = {face: name for name, face in COLOR_MATERIAL_FACES.items()}
_MODE_NAMES = {mode: name for name, mode in COLOR_MATERIAL_MODES.items()}


def _fill_face(face, material: Material) -> None:
    face.ambient, face.diffuse = material.ambient, material.diffuse
    face.specular, face.emission = material.specular, material.emission
    face.shininess = material.shininess


def fill_properties(material, setup: LightingSetup, flat: bool, light_objects: dict[int, object]) -> None:
    """``light_objects``: GL light index → its empty, for the setup's enabled lights."""
    gl = material.legacy_gl
    gl.is_gl = True
    gl.lighting = setup.lighting
    _fill_face(gl.front, setup.front)
    _fill_face(gl.back, setup.back)
    gl.model_ambient = setup.model.ambient
    gl.local_viewer = setup.model.local_viewer
    gl.two_side = setup.model.two_side
    gl.separate_specular = setup.model.separate_specular
    if setup.color_material is None:
        gl.color_material_face = "NONE"
    else:
        face, mode = setup.color_material
        gl.color_material_face = _FACE_NAMES[face]
        gl.color_material_mode = _MODE_NAMES[mode]
    gl.normalize = setup.normalize
    gl.rescale_normal = setup.rescale_normal
    gl.shade_model = "FLAT" if flat else "SMOOTH"
    gl.lights.clear()
    for index, _light in setup.enabled_lights:
        gl.lights.add().light = light_objects[index]


BAKED_PREFIX = "GL baked "  # the baked shading's nodes; the node groups' install removes them


def _new_node(tree, type_name: str, label: str):
    node = tree.nodes.new(type_name)
    node.name = node.label = BAKED_PREFIX + label
    return node


def _colour_attribute(tree, name: str, rational: bool):
    """The socket giving a baked colour attribute, interpolated as GL does: with vertices of
    w != 1 as (colour / w) interpolated over (1 / w) interpolated."""
    attribute = _new_node(tree, "ShaderNodeAttribute", name)
    attribute.attribute_type = "GEOMETRY"
    attribute.attribute_name = name + OVER_W_SUFFIX if rational else name
    if not rational:
        return attribute.outputs["Color"]
    weight = _new_node(tree, "ShaderNodeAttribute", f"{name} {INVERSE_W_ATTRIBUTE}")
    weight.attribute_type = "GEOMETRY"
    weight.attribute_name = INVERSE_W_ATTRIBUTE
    divide = _new_node(tree, "ShaderNodeVectorMath", f"{name} over w")
    divide.operation = "DIVIDE"
    tree.links.new(attribute.outputs["Color"], divide.inputs[0])
    tree.links.new(weight.outputs["Fac"], divide.inputs[1])
    return divide.outputs["Vector"]


def install_baked_shading(material, two_sided: bool, front_face: int, rational: bool = False) -> None:
    """Emission (strength 1) of the baked ``gl_lit`` colour; with two-sided lighting the
    back colour ``gl_lit_back`` where GL sees the back (Blender's backfacing, inverted for GL_CW).
    ``rational``: the mesh has vertices of w != 1 (see ``_colour_attribute``)."""
    tree = material.node_tree
    tree.nodes.clear()
    output = _new_node(tree, "ShaderNodeOutputMaterial", "output")
    emission = _new_node(tree, "ShaderNodeEmission", "emission")
    emission.inputs["Strength"].default_value = 1.0
    front = _colour_attribute(tree, LIT_ATTRIBUTE, rational)
    if not two_sided:
        tree.links.new(blended_colour(material, tree, fogged_colour(material, tree, front, rational)),
                       emission.inputs["Color"])
        surface = blended_surface(material, tree, emission.outputs["Emission"],
                                  lambda: attribute_alpha(tree, rational, LIT_ATTRIBUTE))
        tree.links.new(surface, output.inputs["Surface"])
        return
    back = _colour_attribute(tree, LIT_BACK_ATTRIBUTE, rational)
    geometry = _new_node(tree, "ShaderNodeNewGeometry", "geometry")
    mix = _new_node(tree, "ShaderNodeMix", "facing")
    mix.data_type = "RGBA"
    mix.clamp_factor = True
    tree.links.new(geometry.outputs["Backfacing"], mix.inputs["Factor"])
    # Blender's front is GL's front for GL_CCW (the mesh keeps GL's winding).
    first, second = (back, front) if front_face == GL_CW else (front, back)
    tree.links.new(first, mix.inputs["A"])
    tree.links.new(second, mix.inputs["B"])
    tree.links.new(blended_colour(material, tree, fogged_colour(material, tree, mix.outputs["Result"], rational)),
                   emission.inputs["Color"])
    alpha = lambda: attribute_alpha(tree, rational, *((LIT_ATTRIBUTE, LIT_BACK_ATTRIBUTE) if front_face != GL_CW  # noqa: E731
                                                      else (LIT_BACK_ATTRIBUTE, LIT_ATTRIBUTE)),
                                    factor=geometry.outputs["Backfacing"])
    tree.links.new(blended_surface(material, tree, emission.outputs["Emission"], alpha), output.inputs["Surface"])


def build_material(name: str, setup: LightingSetup, mode: str, front_face: int,
                   light_objects: dict[int, object], two_sided: bool, rational: bool = False, fog=None,
                   blend=None):
    """A material with its GL properties and the baked shading (``mode``: FLAT, GOURAUD or
    PHONG; ``two_sided``: the mesh has back colours, some vertex lit two-sided; ``fog``: the
    ``Fog`` its geometry was drawn with, or None; ``blend``: "ALPHA" or "ADD" where it was drawn
    blended). Replace the
    shading with ``scene_builder.install_node_shading`` once the material's objects are in the scene."""
    import bpy

    if mode not in SHADING_MODES:
        raise ValueError(f"unknown shading mode {mode!r}")
    material = bpy.data.materials.new(name)
    if material.node_tree is None:
        material.use_nodes = True
    fill_properties(material, setup, mode == "FLAT", light_objects)
    material.legacy_gl.front_face = "CW" if front_face == GL_CW else "CCW"
    set_material_fog(material, fog)
    set_material_blend(material, blend)
    install_baked_shading(material, two_sided, front_face, rational)
    return material

