"""GL's fog in a material: the lit colour mixed towards the fog colour by the fog
factor of the fragment (``addon/lighting/fog.py`` says what llvmpipe computes, and is the
numpy twin of these nodes).

The factor is computed per pixel from the corner attribute ``gl_fog_coordinate`` (|z_eye| of
each corner's vertex), which Blender interpolates perspective-correctly as GL interpolates its
fog varying (with vertices of w != 1, over 1/w like the other varyings); the parameters are
Mesa's float32 "optimised" ones, fixed in the nodes from the material's ``gl_fog`` property
(GL's values, written by the scene builder). A material without that property gets no fog
nodes at all: fog costs nodes only where the scene fogged.
"""
from __future__ import annotations

from ..addon.blender_contract import FOG_COORDINATE_ATTRIBUTE, FOG_PROPERTY, INVERSE_W_ATTRIBUTE, OVER_W_SUFFIX
from ..addon.gl.state import GL_EXP2_FOG, GL_EXP_FOG, GL_LINEAR_FOG, Fog
from ..addon.lighting.fog import optimized_parameters
from .shader_nodes import labelled_node

_PREFIX = "GL fog "


def material_fog(material) -> Fog | None:
    """The fog the material's geometry was drawn with, from its ``gl_fog`` property."""
    data = material.get(FOG_PROPERTY)
    if data is None:
        return None
    return Fog(mode=int(data["mode"]), density=float(data["density"]), start=float(data["start"]),
               end=float(data["end"]), color=tuple(float(c) for c in data["color"]))


def set_material_fog(material, fog: Fog | None) -> None:
    if fog is None:
        if FOG_PROPERTY in material:
            del material[FOG_PROPERTY]
        return
    material[FOG_PROPERTY] = {"mode": fog.mode, "density": fog.density, "start": fog.start, "end": fog.end,
                              "color": list(fog.color)}


def _node(tree, type_name: str, name: str, location, **settings):
    return labelled_node(tree, type_name, _PREFIX + name, location, **settings)


def _math(tree, name: str, operation: str, location, a, b, c=None, clamp: bool = False):
    node = _node(tree, "ShaderNodeMath", name, location, operation=operation, use_clamp=clamp)
    for index, value in enumerate((a, b, c)):
        if value is None:
            continue
        if isinstance(value, float):
            node.inputs[index].default_value = value
        else:
            tree.links.new(value, node.inputs[index])
    return node.outputs[0]


def _coordinate(tree, rational: bool):
    """The interpolated fog coordinate (over 1/w where vertices have w != 1)."""
    if not rational:
        return _node(tree, "ShaderNodeAttribute", "coordinate", (-700, -500),
                     attribute_name=FOG_COORDINATE_ATTRIBUTE).outputs["Fac"]
    value = _node(tree, "ShaderNodeAttribute", "coordinate", (-700, -500),
                  attribute_name=FOG_COORDINATE_ATTRIBUTE + OVER_W_SUFFIX).outputs["Fac"]
    weight = _node(tree, "ShaderNodeAttribute", "coordinate 1/w", (-700, -650),
                   attribute_name=INVERSE_W_ATTRIBUTE).outputs["Fac"]
    return _math(tree, "coordinate over 1/w", "DIVIDE", (-500, -500), value, weight)


def _factor(tree, fog: Fog, z):
    """f in [0, 1], as Mesa's fragment program computes it (MAD, or MUL and EX2; saturated)."""
    scale, bias, exp_density, exp2_density = optimized_parameters(fog)
    if fog.mode == GL_LINEAR_FOG:
        return _math(tree, "linear", "MULTIPLY_ADD", (-300, -500), z, scale, bias, clamp=True)
    if fog.mode == GL_EXP_FOG:
        exponent = _math(tree, "exp density", "MULTIPLY", (-300, -500), z, -exp_density)
    elif fog.mode == GL_EXP2_FOG:
        scaled = _math(tree, "exp2 density", "MULTIPLY", (-300, -500), z, exp2_density)
        squared = _math(tree, "exp2 square", "MULTIPLY", (-150, -500), scaled, scaled)
        exponent = _math(tree, "exp2 negate", "MULTIPLY", (0, -500), squared, -1.0)
    else:
        raise ValueError(f"unknown fog mode {fog.mode:#x}")
    return _math(tree, "exp2", "POWER", (150, -500), 2.0, exponent, clamp=True)


def fogged_colour(material, tree, colour_socket, rational: bool):
    """``colour_socket`` with the material's fog applied, or as it is without fog."""
    fog = material_fog(material)
    if fog is None:
        return colour_socket
    mix = _node(tree, "ShaderNodeMix", "mix", (300, -300), data_type="RGBA", blend_type="MIX",
                clamp_factor=False, clamp_result=False)
    tree.links.new(_factor(tree, fog, _coordinate(tree, rational)), mix.inputs["Factor"])
    mix.inputs[6].default_value = (*fog.color[:3], 1.0)   # A: the fog colour, weight 1 − f
    # B: the fragment's colour, weight f: the colour sum unclamped (with the separate specular
    # colour up to 2; Mesa clamps only when it writes the frame, after fog).
    tree.links.new(colour_socket, mix.inputs[7])
    return mix.outputs[2]
