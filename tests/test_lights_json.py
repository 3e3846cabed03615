"""The lights JSON of ./legacygl render MODEL.obj --lights: validated, and the same GL state as its C calls."""
import json
import subprocess
import sys

import numpy as np
import pytest

from legacy_gl.addon.gl.enums import GL_LIGHT0, GL_POSITION, GL_PROJECTION
from legacy_gl.addon.gl.state import GLState
from legacy_gl.addon.materials.lights_json import LightsError, framing_camera, lights_from_json, read_lights

CAMERA = {"eye": [1, 2, 5], "center": [0, 0, 0], "up": [0, 1, 0],
          "perspective": {"fovy": 40, "near": 1, "far": 20}}


def test_world_lights_are_placed_after_the_view_and_eye_lights_before():
    setup = lights_from_json({"camera": CAMERA, "lights": [{"position": [1, 1, 1, 0]},
                                                           {"space": "eye", "position": [0, 2, 0, 1]}]})
    gl = setup.gl_state(setup.camera)
    expected = GLState()
    expected.gluLookAt(1, 2, 5, 0, 0, 0, 0, 1, 0)
    expected.glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 1.0, 1.0, 0.0))
    assert gl.lights[0].position == expected.lights[0].position
    assert gl.lights[1].position == (0.0, 2.0, 0.0, 1.0)
    assert [light.enabled for light in gl.lights] == [True, True] + [False] * 6
    projection = GLState()
    projection.glMatrixMode(GL_PROJECTION)
    projection.gluPerspective(40.0, 1.0, 1.0, 20.0)
    assert np.array_equal(gl.projection, projection.projection)


def test_defaults_are_gls_light_0_and_model():
    setup = lights_from_json({})
    gl = setup.gl_state(framing_camera((-1, -1, -1), (1, 1, 1)))
    assert gl.lights[0].diffuse == (1.0, 1.0, 1.0, 1.0) and gl.lights[0].enabled
    assert setup.window == (200, 200) and setup.camera is None and setup.normalize


@pytest.mark.parametrize("plain, where", [
    ({"lamps": []}, "unknown key lamps"),
    ({"lights": [{"colour": [1, 1, 1, 1]}]}, "lights[0]: unknown key colour"),
    ({"lights": [{"diffuse": [1, 1, 1]}]}, "lights[0].diffuse: must be 4 finite numbers"),
    ({"lights": [{"spot_cutoff": 120}]}, "lights[0].spot_cutoff"),
    ({"lights": [{"space": "object"}]}, "lights[0].space"),
    ({"lights": [{}] * 9}, "at most 8"),
    ({"window": [0, 10]}, "window"),
    ({"light_model": {"local_viewer": 1}}, "light_model.local_viewer: must be true or false"),
    ({"camera": {"eye": [0, 0, 5]}}, "exactly one of perspective and ortho"),
    ({"camera": {"perspective": {"fovy": 40, "near": 0, "far": 1}}}, "0 < near < far"),
    ({"format": "other"}, "format"),
])
def test_malformed_files_are_refused_naming_the_field(plain, where):
    with pytest.raises(LightsError, match=f"lights.json: .*{where.replace('[', '.').replace(']', '.')}"):
        lights_from_json(plain)


def test_a_json_syntax_error_names_its_line(tmp_path):
    path = tmp_path / "l.json"
    path.write_text('{\n "lights": [\n')
    with pytest.raises(LightsError, match=r"l\.json: line 3"):
        read_lights(path)


def test_render_refuses_a_bad_lights_file_with_exit_2(tmp_path):
    lights = tmp_path / "lights.json"
    lights.write_text(json.dumps({"lights": [{"position": [0, 0, 1]}]}))
    model = tmp_path / "m.obj"
    model.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    run = subprocess.run([sys.executable, "-m", "legacy_gl.cli", "render", str(model), "--lights", str(lights),
                          "-o", str(tmp_path / "out.png")], capture_output=True, text=True, timeout=120)
    assert run.returncode == 2
    assert "lights[0].position: must be 4 finite numbers" in run.stderr
    assert not (tmp_path / "out.png").exists()
