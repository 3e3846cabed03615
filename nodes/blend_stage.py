"""GL's blending in a material (``addon/script/libraries/gl_blend.py`` says when the importer
models it): the emitted colour C becomes radiance a·C with transmittance 1 − a for
glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA), radiance C with transmittance 1 for
(GL_ONE, GL_ONE); a is the lit alpha (the ``gl_lit`` corner colour's alpha per vertex, the
group's Alpha per pixel). Cycles composites what its ray passes through; EEVEE needs the
"Blended" render method (its default, dithered transparency, is stochastic). A material
without the ``gl_blend`` property stays an opaque emission; with ``OPAQUE_LEVELS`` (opaque, in a
frame that blends) it emits its colour rounded to the 8-bit level GL writes, which the blended
surfaces then composite over as GL blends into its 8-bit frame.
"""
from __future__ import annotations

from ..addon.blender_contract import BLEND_PROPERTY, INVERSE_W_ATTRIBUTE, OVER_W_SUFFIX
from .shader_nodes import labelled_node

_PREFIX = "GL blend "
ALPHA, ADD = "ALPHA", "ADD"
# Opaque geometry of a frame that also blends: it shows its 8-bit level exactly, so that what a
# blended surface composites over is the frame GL blends into (GL rounds the frame to 8 bits first).
OPAQUE_LEVELS = "OPAQUE_LEVELS"


def set_material_blend(material, blend: str | None) -> None:
    if blend is None:
        if BLEND_PROPERTY in material:
            del material[BLEND_PROPERTY]
        return
    if blend not in (ALPHA, ADD, OPAQUE_LEVELS):
        raise ValueError(f"unknown blend mode {blend!r}")
    material[BLEND_PROPERTY] = blend


def material_blend(material) -> str | None:
    return material.get(BLEND_PROPERTY)


def _node(tree, type_name: str, name: str, location, **settings):
    return labelled_node(tree, type_name, _PREFIX + name, location, **settings)


def _attribute_alpha(tree, attribute: str, rational: bool, location):
    """A colour attribute's alpha, interpolated as GL interpolates it (over 1/w where w != 1)."""
    if not rational:
        return _node(tree, "ShaderNodeAttribute", attribute, location, attribute_name=attribute).outputs["Alpha"]
    value = _node(tree, "ShaderNodeAttribute", attribute, location,
                  attribute_name=attribute + OVER_W_SUFFIX).outputs["Alpha"]
    weight = _node(tree, "ShaderNodeAttribute", attribute + " 1/w", (location[0], location[1] - 150),
                   attribute_name=INVERSE_W_ATTRIBUTE).outputs["Fac"]
    divide = _node(tree, "ShaderNodeMath", attribute + " over 1/w", (location[0] + 150, location[1]),
                   operation="DIVIDE")
    tree.links.new(value, divide.inputs[0])
    tree.links.new(weight, divide.inputs[1])
    return divide.outputs[0]


def attribute_alpha(tree, rational: bool, first: str, second: str | None = None, factor=None):
    """The lit alpha from corner colour attributes: ``first``'s, or with ``factor`` (1 where
    ``second`` applies: GL's back faces) the mix of the two."""
    alpha = _attribute_alpha(tree, first, rational, (-700, -800))
    if second is None:
        return alpha
    other = _attribute_alpha(tree, second, rational, (-700, -1000))
    mix = _node(tree, "ShaderNodeMix", "facing alpha", (-400, -900), data_type="FLOAT", clamp_factor=True)
    tree.links.new(factor, mix.inputs["Factor"])
    tree.links.new(alpha, mix.inputs["A"])
    tree.links.new(other, mix.inputs["B"])
    return mix.outputs["Result"]


def _quantised_vector(tree, socket, name: str):
    """round(clamp(x) · 255) / 255 per component: llvmpipe blends in 8-bit fixed point, so the
    fragment's colour reaches the blend as the level it would be written as."""
    low = _node(tree, "ShaderNodeVectorMath", name + " clamp low", (-250, -600), operation="MAXIMUM")
    tree.links.new(socket, low.inputs[0])
    low.inputs[1].default_value = (0.0, 0.0, 0.0)
    high = _node(tree, "ShaderNodeVectorMath", name + " clamp high", (-100, -600), operation="MINIMUM")
    tree.links.new(low.outputs[0], high.inputs[0])
    high.inputs[1].default_value = (1.0, 1.0, 1.0)
    scaled = _node(tree, "ShaderNodeVectorMath", name + " levels", (50, -600), operation="MULTIPLY_ADD")
    tree.links.new(high.outputs[0], scaled.inputs[0])
    scaled.inputs[1].default_value = (255.0, 255.0, 255.0)
    scaled.inputs[2].default_value = (0.5, 0.5, 0.5)
    floor = _node(tree, "ShaderNodeVectorMath", name + " floor", (200, -600), operation="FLOOR")
    tree.links.new(scaled.outputs[0], floor.inputs[0])
    back = _node(tree, "ShaderNodeVectorMath", name + " unit", (350, -600), operation="DIVIDE")
    tree.links.new(floor.outputs[0], back.inputs[0])
    back.inputs[1].default_value = (255.0, 255.0, 255.0)
    return back.outputs[0]


def _quantised_scalar(tree, socket, name: str):
    levels = _node(tree, "ShaderNodeMath", name + " levels", (50, -750), operation="MULTIPLY", use_clamp=False)
    tree.links.new(socket, levels.inputs[0])
    levels.inputs[1].default_value = 255.0
    rounded = _node(tree, "ShaderNodeMath", name + " round", (200, -750), operation="ROUND")
    tree.links.new(levels.outputs[0], rounded.inputs[0])
    unit = _node(tree, "ShaderNodeMath", name + " unit", (350, -750), operation="DIVIDE", use_clamp=True)
    tree.links.new(rounded.outputs[0], unit.inputs[0])
    unit.inputs[1].default_value = 255.0
    return unit.outputs[0]


def blended_colour(material, tree, colour_socket):
    """The colour the emission shows: as it is for opaque geometry, at 8-bit levels in a frame
    that blends (the blended fragment's colour, and the opaque frame under it)."""
    if material_blend(material) is None:
        return colour_socket
    return _quantised_vector(tree, colour_socket, "source")


def blended_surface(material, tree, emission_shader, alpha):
    """The surface shader: ``emission_shader`` as it is without blending; otherwise composited
    as GL blends. ``alpha``: a callable giving the lit alpha socket (read only for GL_SRC_ALPHA)."""
    blend = material_blend(material)
    if blend in (None, OPAQUE_LEVELS):
        return emission_shader
    if hasattr(material, "surface_render_method"):  # EEVEE: exact compositing, not dithering
        material.surface_render_method = "BLENDED"
    transparent = _node(tree, "ShaderNodeBsdfTransparent", "transparent", (200, -300))
    transparent.inputs["Color"].default_value = (1.0, 1.0, 1.0, 1.0)
    if blend == ADD:
        add = _node(tree, "ShaderNodeAddShader", "add", (350, -100))
        tree.links.new(emission_shader, add.inputs[0])
        tree.links.new(transparent.outputs[0], add.inputs[1])
        return add.outputs[0]
    mix = _node(tree, "ShaderNodeMixShader", "alpha", (350, -100))
    tree.links.new(_quantised_scalar(tree, alpha(), "alpha"), mix.inputs["Fac"])
    tree.links.new(transparent.outputs[0], mix.inputs[1])   # weight 1 − a: what lies behind
    tree.links.new(emission_shader, mix.inputs[2])          # weight a: the fragment's colour
    return mix.outputs[0]
