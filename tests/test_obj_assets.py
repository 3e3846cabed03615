"""OBJ + MTL with GL lights against Mesa: ./legacygl render asset.obj --lights asset_lights.json
(Blender's OBJ importer, the MTL's materials as GL materials) in Cycles and EEVEE, against Mesa
running asset.c, which draws the same triangles with the same materials and lights."""
from __future__ import annotations

import importlib.util
import subprocess
import sys
from pathlib import Path

import pytest

from legacy_gl.addon.reference import compare, harness, images

ROOT = Path(__file__).resolve().parents[1]
ASSET = ROOT / "tests" / "materials"
WITHIN_1_BAR, MEAN_BAR = 0.999, 0.1
PHONG_WITHIN_2_BAR, PHONG_MEAN_BAR = 0.995, 0.5


def _render(tmp_path, engine: str, *extra: str) -> Path:
    output = tmp_path / f"asset-{engine}{'-'.join(('',) + extra)}.png"
    run = subprocess.run([sys.executable, "-m", "legacy_gl.cli", "render", str(ASSET / "asset.obj"), "--lights",
                          str(ASSET / "asset_lights.json"), "--engine", engine, "-o", str(output), *extra],
                         capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr[-3000:]
    assert "asset.mtl:7:1: Ns 200 gives shininess 200, above GL's 128: clamped at 128" in run.stderr
    return output


def test_the_c_program_draws_what_the_obj_holds(tmp_path):
    """asset.c and asset.obj are written together from the same triangles (make_asset.py)."""
    spec = importlib.util.spec_from_file_location("make_asset", ASSET / "make_asset.py")
    make_asset = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(make_asset)
    make_asset.main(tmp_path)
    for name in ("asset.obj", "asset.c"):
        assert (tmp_path / name).read_text() == (ASSET / name).read_text(), name


@pytest.fixture(scope="module")
def mesa_frame():
    return harness.render_reference(ASSET / "asset.c")


@pytest.mark.parametrize("engine", ["cycles", "eevee"])
def test_the_obj_with_gl_lights_matches_mesa(tmp_path, mesa_frame, engine):
    image = images.read_png(_render(tmp_path, engine))
    error = compare.compare_images(image, mesa_frame)
    print(f"\nasset.obj {engine}: within 1 {error.within_1 * 100:.4f} %, mean {error.mean_abs:.4f}")
    assert error.within_1 >= WITHIN_1_BAR and error.mean_abs <= MEAN_BAR, error.summary()


def test_per_pixel_matches_mesas_per_fragment_reference(tmp_path):
    image = images.read_png(_render(tmp_path, "cycles", "--shading", "phong"))
    error = compare.compare_images(image, harness.render_reference(ASSET / "asset.c", phong=True))
    print(f"\nasset.obj phong cycles: within 2 {error.within_2 * 100:.4f} %, mean {error.mean_abs:.4f}")
    assert error.within_2 >= PHONG_WITHIN_2_BAR and error.mean_abs <= PHONG_MEAN_BAR, error.summary()


def test_another_ns_choice_changes_the_frame(tmp_path, mesa_frame):
    """The comparison can fail: Ns 200 scaled (25.6) instead of clamped (128) is another highlight."""
    output = tmp_path / "scaled.png"
    run = subprocess.run([sys.executable, "-m", "legacy_gl.cli", "render", str(ASSET / "asset.obj"), "--lights",
                          str(ASSET / "asset_lights.json"), "--mtl-ns", "scale", "-o", str(output)],
                         capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr[-3000:]
    assert compare.compare_images(images.read_png(output), mesa_frame).within_1 < WITHIN_1_BAR


def test_a_malformed_mtl_exits_2_with_its_position_and_writes_nothing(tmp_path):
    (tmp_path / "asset.obj").write_text((ASSET / "asset.obj").read_text())
    (tmp_path / "asset.mtl").write_text("newmtl red_plastic\nKd 1 0 0\nmap_Kd wood.png\n")
    output = tmp_path / "out.png"
    run = subprocess.run([sys.executable, "-m", "legacy_gl.cli", "render", str(tmp_path / "asset.obj"),
                          "-o", str(output)], capture_output=True, text=True, timeout=600)
    assert run.returncode == 2
    assert f"{tmp_path / 'asset.mtl'}:3:1: map_Kd: textures are not modelled" in run.stderr
    assert not output.exists()
