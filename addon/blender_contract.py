"""What the Blender side agrees on, named once: corner attributes, custom properties, enums.

The scene builder writes these names, the node groups and the numpy method read them,
and the property definitions offer these enum items. No bpy here, so the planning under
``addon/scene/`` and the tests use the same names without Blender.
"""
from __future__ import annotations

from .gl.enums import (GL_AMBIENT, GL_AMBIENT_AND_DIFFUSE, GL_BACK, GL_DIFFUSE, GL_EMISSION, GL_FRONT,
                       GL_FRONT_AND_BACK, GL_SPECULAR)

# -- corner attributes (mesh face-corner domain; on the POINT domain where corners of one GL
# vertex share a mesh point, corner_data.shared_points: the per-vertex lighting then runs per point)
NORMAL_ATTRIBUTE = "gl_normal"        # GL's normal as given (Blender would normalise a custom normal)
POSITION_ATTRIBUTE = "gl_position"    # where GL lights the corner (the provoking vertex's, when flat)
COLOR_ATTRIBUTE = "gl_color"          # the current colour, RGBA
LIT_ATTRIBUTE = "gl_lit"              # the lit front colour, RGBA
LIT_BACK_ATTRIBUTE = "gl_lit_back"    # the lit back colour, with two-sided lighting
INVERSE_W_ATTRIBUTE = "gl_inverse_w"  # 1 / eye w (w != 1), or 1 / clip w (flattened, corner_data)
OVER_W_SUFFIX = "_over_w"             # a colour attribute premultiplied by gl_inverse_w
LIT_ATTRIBUTES = (LIT_ATTRIBUTE, LIT_BACK_ATTRIBUTE,
                  LIT_ATTRIBUTE + OVER_W_SUFFIX, LIT_BACK_ATTRIBUTE + OVER_W_SUFFIX)
# Clipped geometry (user clip planes) lit per vertex: a corner's lit colour is the mix of three
# corners' lighting (addon/scene/corner_data.py): their indices (INT) and weights (FLOAT_VECTOR).
CLIP_SOURCE_ATTRIBUTES = ("gl_clip_source_0", "gl_clip_source_1", "gl_clip_source_2")
CLIP_WEIGHTS_ATTRIBUTE = "gl_clip_weights"
# Fog (addon/lighting/fog.py): each corner's fog coordinate |z_eye| (FLOAT), where the batch is fogged.
FOG_COORDINATE_ATTRIBUTE = "gl_fog_coordinate"

MATERIAL_SIDES = ("front", "back")


def corner_material_attribute(side: str, value: str) -> str:
    """The corner attribute of one per-corner material value: ``side`` "front"/"back",
    ``value`` an RGB term ("ambient"...), "alpha" (the diffuse alpha) or "shininess"."""
    return f"gl_{side}_{value}"


# -- registered properties -------------------------------------------------------------------------
# On the scene: the frame's light model (operators/light_model.py); the materials that follow it
# take its values when it is edited, and, keyed, at each frame (nodes/handlers.py).
SCENE_LIGHT_MODEL = "legacy_gl_light_model"

# -- custom properties -----------------------------------------------------------------------------
# On the camera object: how far GL's eye lies along its -Z (an orthographic near plane at or
# behind the eye, which a Blender camera cannot start at, stands the camera back).
EYE_OFFSET_PROPERTY = "gl_eye_offset"
# On the world: the RGBA glClearColor set, as given (the world colour is its clamped value).
CLEAR_COLOR_PROPERTY = "gl_clear_color"
# On a material drawn with fog: GL's fog parameters, {"mode": GL_LINEAR/GL_EXP/GL_EXP2 (int),
# "density", "start", "end" (float), "color" (RGBA)}; absent without fog.
FOG_PROPERTY = "gl_fog"
# On a material drawn blended (addon/script/libraries/gl_blend.py): "ALPHA" (GL_SRC_ALPHA,
# GL_ONE_MINUS_SRC_ALPHA) or "ADD" (GL_ONE, GL_ONE); absent for opaque geometry.
BLEND_PROPERTY = "gl_blend"

# -- enums: (identifier, name, description), in the order Blender stores their indices --------------
COLOR_MATERIAL_FACE_ITEMS = (("NONE", "Off", "GL_COLOR_MATERIAL disabled"), ("FRONT", "Front", ""),
                             ("BACK", "Back", ""), ("FRONT_AND_BACK", "Front and back", ""))
COLOR_MATERIAL_MODE_ITEMS = (("AMBIENT", "Ambient", ""), ("DIFFUSE", "Diffuse", ""),
                             ("SPECULAR", "Specular", ""), ("EMISSION", "Emission", ""),
                             ("AMBIENT_AND_DIFFUSE", "Ambient and diffuse", ""))
# GL's enum for each identifier (NONE: colour material off).
COLOR_MATERIAL_FACES = {"FRONT": GL_FRONT, "BACK": GL_BACK, "FRONT_AND_BACK": GL_FRONT_AND_BACK}
COLOR_MATERIAL_MODES = {"AMBIENT": GL_AMBIENT, "DIFFUSE": GL_DIFFUSE, "SPECULAR": GL_SPECULAR,
                        "EMISSION": GL_EMISSION, "AMBIENT_AND_DIFFUSE": GL_AMBIENT_AND_DIFFUSE}

SHADING_ITEMS = (("AUTO", "Auto", "Follow the script's glShadeModel"),
                 ("FLAT", "Flat", "One colour per face, from GL's provoking vertex"),
                 ("GOURAUD", "Gouraud", "Lit per vertex, interpolated: GL-exact"),
                 ("PHONG", "Phong", "Lit per pixel"))
SHADING_MODES = tuple(identifier for identifier, _, _ in SHADING_ITEMS if identifier != "AUTO")


def enum_index(items, identifier: str) -> int:
    """The index Blender stores for ``identifier`` (what a driver variable reads from an enum)."""
    return [item[0] for item in items].index(identifier)
