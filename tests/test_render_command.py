"""``./legacygl render``: headless import and render, its options and its exit statuses."""
from __future__ import annotations

import pytest

from command_line import ROOT, render_command
from legacy_gl.addon.reference import compare, harness, images

LIGHT = ROOT / "examples" / "light.c"


def _assert_matches(image, reference) -> None:
    error = compare.compare_images(image, reference)
    print(error.summary())
    assert error.within_1 >= 0.999 and error.mean_abs <= 0.1, error.summary()


def test_render_writes_mesa_s_picture_and_the_blend(tmp_path):
    output, blend = tmp_path / "light.png", tmp_path / "light.blend"
    result = render_command(LIGHT, "-o", output, "--blend", blend)
    assert result.returncode == 0, result.stderr
    assert "render" in result.stdout and str(output) in result.stdout
    _assert_matches(images.read_png(output), harness.render_reference(LIGHT))
    import bpy

    from legacy_gl.operators import pipeline
    pipeline.ensure_registered()
    bpy.ops.wm.open_mainfile(filepath=str(blend))
    material = next(m for m in bpy.data.materials if m.legacy_gl.is_gl)
    assert material.legacy_gl.front.shininess == 50.0 and bpy.context.scene.legacy_gl.source.endswith("light.c")


def test_shading_flat_renders_what_gl_flat_draws(tmp_path):
    """--shading flat on light.c against Mesa running light.c changed to glShadeModel(GL_FLAT);
    auto on the changed copy follows its glShadeModel."""
    flat_copy = tmp_path / "light_flat.c"
    flat_copy.write_text(LIGHT.read_text().replace("glShadeModel (GL_SMOOTH)", "glShadeModel (GL_FLAT)"))
    reference = harness.render_reference(flat_copy)
    forced, automatic = tmp_path / "forced.png", tmp_path / "auto.png"
    assert render_command(LIGHT, "-o", forced, "--shading", "flat").returncode == 0
    assert render_command(flat_copy, "-o", automatic).returncode == 0
    _assert_matches(images.read_png(forced), reference)
    _assert_matches(images.read_png(automatic), reference)
    smooth = harness.render_reference(LIGHT)
    assert compare.compare_images(images.read_png(forced), smooth).within_1 < 0.9  # flat really differs


def test_eevee_and_size(tmp_path):
    output = tmp_path / "small.png"
    result = render_command(LIGHT, "-o", output, "--engine", "eevee", "--size", "120x90")
    assert result.returncode == 0, result.stderr
    image = images.read_png(output)
    assert image.shape[:2] == (90, 120)
    assert image[45, 60].max() > 100 and image[2, 2].max() == 0  # the sphere centred, background black


def test_a_script_error_exits_2_with_the_interpreter_s_message(tmp_path):
    broken = tmp_path / "broken.c"
    broken.write_text('#include <GL/glut.h>\nvoid display(void) {\n    glFrobnicate(1);\n}\n'
                      'int main(int argc, char **argv) {\n    glutInit(&argc, argv);\n'
                      '    glutCreateWindow("x");\n    glutDisplayFunc(display);\n    glutMainLoop();\n'
                      '    return 0;\n}\n')
    output = tmp_path / "never.png"
    result = render_command(broken, "-o", output)
    assert result.returncode == 2, result.stderr
    assert "broken.c:3:" in result.stderr and "glFrobnicate" in result.stderr
    assert not output.exists()


@pytest.mark.parametrize("arguments, message", [
    (["missing.c", "-o", "x.png"], "no such file"),
    ([LIGHT, "-o", "x.png", "--clicks", "-1"], "--clicks"),
])
def test_bad_arguments_exit_1_with_a_reason(tmp_path, arguments, message):
    result = render_command(*arguments)
    assert result.returncode == 1 and message in result.stderr


def test_a_malformed_size_is_refused():
    result = render_command(LIGHT, "-o", "x.png", "--size", "big")
    assert result.returncode == 2 and "size" in result.stderr  # argparse's usage error


def test_unmodelled_state_exits_2_at_its_draw_and_approximate_renders_without_it(tmp_path):
    """Blending is refused at the draw it changes (exit 2, the setting call's position first);
    --approximate renders the frame without it, with the warning, as Mesa draws it unblended."""
    from unmodelled_cases import write_program
    program = write_program(tmp_path, "blended")
    case, base = program.case("blending with other factors"), program.case("base")
    output = tmp_path / "blended.png"
    refused = render_command(program.path, "-o", output, "--keys", program.keys(case))
    assert refused.returncode == 2, refused.stderr
    message, hint = refused.stderr.splitlines()[:2]
    assert message.startswith(f"legacygl render: {program.position_of(case, case.refused)}: {case.refused} changes "
                              f"the GL_TRIANGLES drawn at {program.path}:{program.draw_lines['GL_TRIANGLES']}:5")
    assert message.endswith("blending with these factors is not modelled") and "--approximate" in hint
    assert not output.exists()
    approximated = render_command(program.path, "-o", output, "--keys", program.keys(case), "--approximate")
    assert approximated.returncode == 0, approximated.stderr
    assert f"legacygl render: warning: {program.position_of(case, case.refused)}: {case.refused}" in approximated.stderr
    _assert_matches(images.read_png(output), harness.render_reference(program.path, keys=program.keys(base)))


def test_harmless_state_renders_mesa_s_picture_with_its_warnings(tmp_path):
    """glBlendFunc with blending off and glDepthFunc(GL_GREATER) with the depth test off pass:
    the render is Mesa's frame of the same program, and the calls' warnings are on stderr."""
    from unmodelled_cases import write_program
    program = write_program(tmp_path, "harmless")
    for name in ("glBlendFunc with blending off", "glDepthFunc(GL_GREATER) with the depth test off"):
        case = program.case(name)
        output = tmp_path / f"{program.keys(case)}.png"
        result = render_command(program.path, "-o", output, "--keys", program.keys(case))
        assert result.returncode == 0, result.stderr
        call = case.code.split("(")[0]
        assert f"legacygl render: warning: {program.position_of(case, call)}: {call}(" in result.stderr
        _assert_matches(images.read_png(output), harness.render_reference(program.path, keys=program.keys(case)))
