"""The Blender-free commands around the importer: ``import`` and ``check``."""
from __future__ import annotations

from command_line import ROOT, legacygl
from legacy_gl.addon.reference import harness
from legacy_gl.addon.scene.description import describe
from legacy_gl.addon.script.importer import import_script


def test_import_summarises_each_frame_of_an_event_sequence():
    result = legacygl("import", "examples/movelight.c", "--clicks", "2", "--frames")
    assert result.returncode == 0, result.stderr
    assert [line for line in result.stdout.splitlines() if line.startswith("examples/movelight.c")] == [
        "examples/movelight.c — after reshape:", "examples/movelight.c — after click 1:",
        "examples/movelight.c — after click 2:"]
    # The light turns between frames: the printed eye positions differ.
    positions = [line for line in result.stdout.splitlines() if "GL_LIGHT0" in line]
    assert len(positions) == 3 and len(set(positions)) == 3


def test_import_counts_the_triangles_mesa_draws():
    result = legacygl("import", "examples/light.c")
    assert result.returncode == 0, result.stderr
    mesa_polygons = [p for p in harness.reference_feedback(ROOT / "examples" / "light.c") if p.kind == "POLYGON"]
    ours = sum(len(b.triangles) for b in describe(import_script(ROOT / "examples" / "light.c").frame).batches)
    assert ours == len(mesa_polygons)
    assert f"triangles in all: {ours}" in result.stdout


def test_import_of_a_bad_script_exits_2_with_its_position():
    result = legacygl("import", "tests/scripts/hostile/assertion.c")
    assert result.returncode == 2
    assert result.stderr.startswith("legacygl import: tests/scripts/hostile/assertion.c:6:")
    assert "Traceback" not in result.stderr


def test_check_agrees_with_mesa_on_tent_with_keys():
    result = legacygl("check", "examples/tent.c", "--keys", "ts")
    assert result.returncode == 0, result.stdout + result.stderr
    assert "items predicted {'POLYGON': 4}, Mesa {'POLYGON': 4}" in result.stdout


def test_check_fails_when_the_tolerance_is_below_float_rounding():
    result = legacygl("check", "examples/light.c", "--tolerance", "1e-12")
    assert result.returncode == 1, result.stdout + result.stderr


def test_check_without_a_display_server_is_a_clear_error(monkeypatch, capsys):
    """No Xvfb: exit status 2 and a one-line reason, not a traceback."""
    import argparse

    from legacy_gl.cli.commands import check
    from legacy_gl.addon.reference import xdisplay
    monkeypatch.setattr(xdisplay, "_display", None)
    monkeypatch.setattr(xdisplay, "_server", None)
    monkeypatch.setattr(xdisplay.shutil, "which", lambda name: None)
    args = argparse.Namespace(scene=ROOT / "examples" / "tent.c", keys="", clicks=0, tolerance=1e-5)
    assert check.run(args) == 2
    message = capsys.readouterr().err
    assert message.startswith("legacygl check: the reference could not run the program: Xvfb is not installed")


def test_check_prints_the_imports_warnings_with_their_positions():
    # A check that passes must still say what the import ignored (here: glHint, glClear, glFlush).
    result = legacygl("check", "tests/scenes/fog_linear.c")
    assert result.returncode == 0, result.stdout + result.stderr
    printed = [line for line in result.stderr.splitlines() if line.startswith("legacygl check: warning: ")]
    expected = list(import_script(ROOT / "tests" / "scenes" / "fog_linear.c").warnings())
    assert len(printed) == len(expected) >= 1
    for entry, line in zip(expected, printed):
        where = "tests/scenes/fog_linear.c:" + str(entry.position).rsplit("fog_linear.c:", 1)[1]
        assert line == f"legacygl check: warning: {where}: {entry.text.rstrip()}"
