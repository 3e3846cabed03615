"""The names our USD files use, once: the shader, its inputs, our attributes and user properties.

A material's exact GL parameters live on a shader of our own (``info:id`` ``LegacyGL_Material``)
connected to the material's ``legacygl`` render-context output; ``shader_definitions/`` ships
its Sdr definition. The same values are written again as ``userProperties:legacygl:*`` on the
material prim (what a plain Blender USD import keeps as custom properties). Everything else of
ours is a custom attribute in the ``legacygl:`` namespace.
"""
from __future__ import annotations

from ..gl.enums import (GL_AMBIENT, GL_AMBIENT_AND_DIFFUSE, GL_BACK, GL_DIFFUSE, GL_EMISSION, GL_FRONT,
                        GL_FRONT_AND_BACK, GL_SPECULAR)

SHADER_ID = "LegacyGL_Material"
RENDER_CONTEXT = "legacygl"
NAMESPACE = "legacygl"
USER_PROPERTIES = "userProperties:legacygl"
FORMAT_VERSION = 1

# The GL material of one face, as shader inputs "<face><Colour>" (color4f) and "<face>Shininess".
FACES = ("front", "back")
COLOURS = ("ambient", "diffuse", "specular", "emission")
# Scalars of the lighting setup beside the two faces: name -> Sdf type name.
SETUP_INPUTS = {
    "lighting": "bool",            # False: drawn unlit in its current (or diffuse) colour
    "separateBack": "bool",        # False: a table entry whose back is drawn with the front's values
    "colorMaterialFace": "token",  # GL_COLOR_MATERIAL's face, or "none" while it is off
    "colorMaterialMode": "token",
    "lightModelAmbient": "color4f",
    "localViewer": "bool",
    "twoSide": "bool",
    "separateSpecular": "bool",
    "normalize": "bool",
    "rescaleNormal": "bool",
}
NO_COLOR_MATERIAL = "none"
FACE_TOKENS = {GL_FRONT: "front", GL_BACK: "back", GL_FRONT_AND_BACK: "front_and_back"}
MODE_TOKENS = {GL_AMBIENT: "ambient", GL_DIFFUSE: "diffuse", GL_SPECULAR: "specular",
               GL_EMISSION: "emission", GL_AMBIENT_AND_DIFFUSE: "ambient_and_diffuse"}


def colour_input(face: str, colour: str) -> str:
    return f"{face}{colour.capitalize()}"


def shininess_input(face: str) -> str:
    return f"{face}Shininess"


# A GL light's exact parameters, as custom attributes of its UsdLux prim (double: lossless for the
# float32 GL holds and for the float64 eye positions the importer computes).
LIGHT_ATTRIBUTES = {
    "index": "int", "ambient": "double4", "diffuse": "double4", "specular": "double4",
    "eyePosition": "double4", "eyeSpotDirection": "double3", "spotExponent": "double",
    "spotCutoff": "double", "constantAttenuation": "double", "linearAttenuation": "double",
    "quadraticAttenuation": "double",
}
LIGHT_FIELDS = {"ambient": "ambient", "diffuse": "diffuse", "specular": "specular",
                "eyePosition": "position", "eyeSpotDirection": "spot_direction",
                "spotExponent": "spot_exponent", "spotCutoff": "spot_cutoff",
                "constantAttenuation": "constant_attenuation", "linearAttenuation": "linear_attenuation",
                "quadraticAttenuation": "quadratic_attenuation"}


def attribute(name: str) -> str:
    return f"{NAMESPACE}:{name}"
