"""GL's blending in a material (``addon/script/libraries/gl_blend.py`` says when the importer
models it): the emitted colour C becomes radiance a·C with transmittance 1 − a for
glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA), radiance C with transmittance 1 for
(GL_ONE, GL_ONE); a is the lit alpha (the ``gl_lit`` corner colour's alpha per vertex, the
group's Alpha per pixel). Cycles composites what its ray passes through; EEVEE needs the
"Blended" render method (its default, dithered transparency, is stochastic). A material
without the ``gl_blend`` property stays an opaque emission.
"""
from __future__ import annotations

from ..addon.blender_contract import BLEND_PROPERTY, INVERSE_W_ATTRIBUTE, OVER_W_SUFFIX

_PREFIX = "GL blend "
ALPHA, ADD = "ALPHA", "ADD"


def set_material_blend(material, blend: str | None) -> None:
    if blend is None:
        if BLEND_PROPERTY in material:
            del material[BLEND_PROPERTY]
        return
    if blend not in (ALPHA, ADD):
        raise ValueError(f"unknown blend mode {blend!r}")
    material[BLEND_PROPERTY] = blend


def material_blend(material) -> str | None:
    return material.get(BLEND_PROPERTY)


def _node(tree, type_name: str, name: str, location, **settings):
    node = tree.nodes.new(type_name)
    node.name = node.label = _PREFIX + name
    node.location = location
    for attribute, value in settings.items():
        setattr(node, attribute, value)
    return node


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


def blended_surface(material, tree, emission_shader, alpha):
    """The surface shader: ``emission_shader`` as it is without blending; otherwise composited
    as GL blends. ``alpha``: a callable giving the lit alpha socket (read only for GL_SRC_ALPHA)."""
    blend = material_blend(material)
    if blend is None:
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
    tree.links.new(alpha(), mix.inputs["Fac"])
    tree.links.new(transparent.outputs[0], mix.inputs[1])   # weight 1 − a: what lies behind
    tree.links.new(emission_shader, mix.inputs[2])          # weight a: the fragment's colour
    return mix.outputs[0]
