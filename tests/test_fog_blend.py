"""Fog and blending state as the importer records it (the images against Mesa are
test_blender_parity's fog_*.c and blend_*.c scenes; the refusals test_classification's).

* glFog keeps Mesa's values (float32, the colour clamped, integer colours on [-1, 1]) and GL's
  errors, follows display lists and glPushAttrib(GL_FOG_BIT), and reaches exactly the filled
  primitives drawn with GL_FOG on;
* the fog factors are Mesa's optimised float32 evaluation of GL's three formulas;
* the blended-pixel coverage counts a tessellated surface once per pixel.
"""
from __future__ import annotations

import numpy as np

from legacy_gl.addon.gl.enums import GL_INVALID_ENUM, GL_INVALID_VALUE, GL_TRIANGLES
from legacy_gl.addon.gl.state import GL_EXP2_FOG, GL_EXP_FOG, GL_LINEAR_FOG, Fog, GLState
from legacy_gl.addon.lighting.fog import fog_factors, fogged, optimized_parameters
from legacy_gl.addon.scene.blend_coverage import coverage
from legacy_gl.addon.script.libraries.declarations import header_constant
from test_script_gl import Arr, ArrayPointer, Session

GL = {name: header_constant("gl.h", name) for name in (
    "GL_FOG", "GL_FOG_MODE", "GL_FOG_DENSITY", "GL_FOG_START", "GL_FOG_END", "GL_FOG_COLOR", "GL_LINEAR",
    "GL_EXP2", "GL_FOG_BIT", "GL_COMPILE", "GL_QUADS", "GL_MODELVIEW", "GL_PROJECTION")}


def _triangle(session: Session) -> None:
    session.call("glBegin", GL_TRIANGLES)
    for x, y in ((0.0, 0.0), (1.0, 0.0), (0.0, 1.0)):
        session.call("glVertex3f", x, y, -2.0)
    session.call("glEnd")


def _last_fog(session: Session):
    return session.gl.state.primitives[-1].fog


def test_fog_parameters_are_kept_as_mesa_keeps_them_and_reach_only_fogged_draws():
    session = Session()
    session.call("glFogi", GL["GL_FOG_MODE"], GL["GL_LINEAR"])
    session.call("glFogf", GL["GL_FOG_START"], 0.5)
    session.call("glFogi", GL["GL_FOG_END"], 7)
    session.call("glFogfv", GL["GL_FOG_COLOR"], Arr("GLfloat", [1.5, -0.5, 0.25, 1.0]))
    _triangle(session)
    assert _last_fog(session) is None  # GL_FOG is off
    session.call("glEnable", GL["GL_FOG"])
    assert session.call("glIsEnabled", GL["GL_FOG"]) == 1
    _triangle(session)
    assert _last_fog(session) == Fog(mode=GL_LINEAR_FOG, start=0.5, end=7.0, color=(1.0, 0.0, 0.25, 1.0))
    session.call("glFogiv", GL["GL_FOG_COLOR"], Arr("GLint", [2147483647, 0, 1073741823, 2147483647]))
    session.call("glFogi", GL["GL_FOG_MODE"], 0x1234)           # GL_INVALID_ENUM: no change
    session.call("glFogf", GL["GL_FOG_DENSITY"], -1.0)          # GL_INVALID_VALUE: no change
    assert [e.code for e in session.gl.state.errors] == [GL_INVALID_ENUM, GL_INVALID_VALUE]
    _triangle(session)
    fog = _last_fog(session)
    assert fog.mode == GL_LINEAR_FOG and fog.density == 1.0
    assert fog.color == (1.0, 0.0, float(np.float32(1073741823 / 2147483647)), 1.0)
    assert not [entry for entry in session.context.log if entry.text.startswith(("glFog", "glEnable(GL_FOG)"))]
    colour, end, mode = ArrayPointer([0.0] * 4), ArrayPointer([0.0]), ArrayPointer([0])
    session.call("glGetFloatv", GL["GL_FOG_COLOR"], colour)
    session.call("glGetFloatv", GL["GL_FOG_END"], end)
    session.call("glGetIntegerv", GL["GL_FOG_MODE"], mode)
    assert colour.values == list(fog.color) and end.values == [7.0] and mode.values == [GL["GL_LINEAR"]]
    assert len(session.gl.state.errors) == 2   # the queries are answered


def test_fog_follows_display_lists_and_the_attribute_stack():
    session = Session()
    session.call("glEnable", GL["GL_FOG"])
    session.call("glNewList", 1, GL["GL_COMPILE"])
    session.call("glFogi", GL["GL_FOG_MODE"], GL["GL_EXP2"])
    session.call("glFogf", GL["GL_FOG_DENSITY"], 0.25)
    session.call("glEndList")
    _triangle(session)
    assert _last_fog(session) == Fog()                 # compiled, not executed
    session.call("glCallList", 1)
    session.call("glPushAttrib", GL["GL_FOG_BIT"])
    session.call("glFogf", GL["GL_FOG_DENSITY"], 4.0)
    session.call("glDisable", GL["GL_FOG"])
    _triangle(session)
    assert _last_fog(session) is None
    session.call("glPopAttrib")
    _triangle(session)
    assert _last_fog(session) == Fog(mode=GL_EXP2_FOG, density=0.25)


def test_fog_factors_are_mesa_s_optimised_float32_formulas():
    z = np.linspace(0.0, 12.0, 97, dtype=np.float32)
    linear = Fog(mode=GL_LINEAR_FOG, start=1.5, end=9.0)
    exp, exp2 = Fog(mode=GL_EXP_FOG, density=0.3), Fog(mode=GL_EXP2_FOG, density=0.3)
    assert np.allclose(fog_factors(linear, z), np.clip((9.0 - z) / 7.5, 0, 1), atol=2e-7)
    assert np.allclose(fog_factors(exp, z), np.exp(-0.3 * z), atol=5e-7)
    assert np.allclose(fog_factors(exp2, z), np.exp(-(0.3 * z) ** 2), atol=5e-7)
    assert optimized_parameters(Fog(mode=GL_LINEAR_FOG, start=2.0, end=2.0))[:2] == (1.0, -2.0)  # Mesa's guard
    # the colour sum is fogged unclamped (the frame clamps): 1.6 under f = 0.75 stays above 1
    colour = fogged(np.array([[1.6, 0.2, 0.0, 0.5]]), Fog(mode=GL_LINEAR_FOG, start=0.0, end=4.0,
                                                          color=(0.0, 0.0, 1.0, 1.0)), np.array([1.0]))
    assert np.allclose(colour, [[1.2, 0.15, 0.25, 0.5]], atol=1e-6)


def test_blend_coverage_counts_a_tessellated_surface_once_per_pixel():
    state = GLState()
    state.glMatrixMode(GL["GL_PROJECTION"])
    state.glOrtho(0.0, 10.0, 0.0, 10.0, -1.0, 1.0)
    state.glMatrixMode(GL["GL_MODELVIEW"])
    state.glBegin(GL["GL_QUADS"])  # split along its diagonal, which runs through pixel centres
    for x, y in ((0.0, 0.0), (10.0, 0.0), (10.0, 10.0), (0.0, 10.0)):
        state.glVertex3f(x, y, 0.0)
    state.glEnd()
    state.glBegin(GL_TRIANGLES)    # a fan of thin triangles around a pixel centre
    centre = (4.5, 4.5)
    angles = np.linspace(0.0, 2.0 * np.pi, 13)
    for a, b in zip(angles[:-1], angles[1:]):
        state.glVertex3f(*centre, 0.0)
        state.glVertex3f(centre[0] + 3 * np.cos(a), centre[1] + 3 * np.sin(a), 0.0)
        state.glVertex3f(centre[0] + 3 * np.cos(b), centre[1] + 3 * np.sin(b), 0.0)
    state.glEnd()
    quad, fan = (coverage(p, (0, 0, 10, 10), (10, 10)) for p in state.primitives)
    assert quad.max() == 1 and quad.sum() == 100
    assert fan.max() == 1 and fan[4, 4] == 1


def test_a_fogged_line_carries_its_ends_fog_coordinates_on_its_quad():
    from legacy_gl.addon.gl.enums import GL_LINES
    from legacy_gl.addon.scene.description import Frame, describe
    from legacy_gl.addon.scene.line_geometry import line_and_point_corners, line_and_point_fog_coordinates
    state = GLState()
    state.glMatrixMode(GL["GL_PROJECTION"])
    state.gluPerspective(50.0, 1.0, 1.0, 20.0)
    state.glMatrixMode(GL["GL_MODELVIEW"])
    state.glBegin(GL_LINES)
    state.glVertex3f(-0.5, 0.0, -2.0)
    state.glVertex3f(0.5, 0.2, -6.0)
    state.glEnd()
    state.primitives[-1].fog = Fog(mode=GL_LINEAR_FOG)
    description = describe(Frame(state.primitives, (64, 64), (0, 0, 64, 64), (0.0, 0.0, 0.0, 0.0)))
    line = description.unlit_primitives[0]
    positions, _ = line_and_point_corners(line, description)
    coordinates = line_and_point_fog_coordinates(line, description)
    assert coordinates.shape == (len(positions),)
    assert set(np.round(coordinates, 6)) == {2.0, 6.0}      # each corner its own end's |z_eye|


def test_fog_without_the_depth_test_at_varying_perspective_depths_is_drawn_fogged():
    """Such geometry gets one depth per triangle (draw_order); its corners carry 1 / clip w
    (corner_data.interpolation_weights), so the fog coordinate is interpolated as GL does it
    (the image against Mesa: test_blender_parity's draworder.c)."""
    session = Session()
    session.call("glMatrixMode", GL["GL_PROJECTION"])
    session.call("gluPerspective", 50.0, 1.0, 1.0, 20.0)
    session.call("glMatrixMode", GL["GL_MODELVIEW"])
    session.call("glEnable", GL["GL_FOG"])
    session.call("glBegin", GL_TRIANGLES)
    for x, y, z in ((0.0, 0.0, -2.0), (1.0, 0.0, -5.0), (0.0, 1.0, -2.0)):
        session.call("glVertex3f", x, y, z)
    session.call("glEnd")
    assert _last_fog(session) is not None
