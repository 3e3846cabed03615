"""The Wavefront MTL reader: the mapping, the illum models, the Ns choices, refusals and warnings."""
import math
import subprocess
import sys

import numpy as np
import pytest

from legacy_gl.addon.materials.mtl import NS_CHOICES, read_mtl, roughness_from_ns, shininess_from_roughness
from legacy_gl.addon.materials.normalised_json import read_table
from legacy_gl.addon.materials.table import TableError

F32 = np.float32


def _read(tmp_path, text, **options):
    path = tmp_path / "m.mtl"
    path.write_text(text)
    return read_mtl(path, **options)


def test_colours_alpha_and_shininess_map_onto_gl(tmp_path):
    table = _read(tmp_path, "# a comment\nnewmtl brass plate\nKa 0.1 0.2 0.3\nKd 0.5\nKs 0.9 0.8 0.7 # tail\n"
                            "Ke 0 0.1 0\nNs 40\nd 0.25\nillum 2\n")
    [entry] = table.entries
    assert entry.name == "brass plate" and entry.lighting
    front = entry.front
    assert front.ambient == (F32(0.1), F32(0.2), F32(0.3), 0.25)
    assert front.diffuse == (0.5, 0.5, 0.5, 0.25)          # one value stands for r, g and b
    assert front.specular == (F32(0.9), F32(0.8), F32(0.7), 0.25)
    assert front.emission == (0.0, F32(0.1), 0.0, 0.25)
    assert front.shininess == 40.0 and entry.extras == ()
    assert entry.source.line == 2
    assert any("alpha 0.25" in str(w) for w in table.warnings)


def test_tr_is_one_minus_d_and_absent_statements_keep_gl_defaults(tmp_path):
    [entry] = _read(tmp_path, "newmtl glass\nTr 0.75\n").entries
    assert entry.front.diffuse == (F32(0.8), F32(0.8), F32(0.8), 0.25)
    assert entry.front.ambient[:3] == (F32(0.2),) * 3 and entry.front.specular[:3] == (0.0,) * 3
    assert entry.front.shininess == 0.0


def test_illum_models(tmp_path):
    table = _read(tmp_path, "newmtl flat\nKd 1 0 0\nillum 0\nnewmtl matte\nKs 1 1 1\nillum 1\n"
                            "newmtl mirror\nKs 1 1 1\nillum 3\n")
    flat, matte, mirror = table.entries
    assert not flat.lighting and flat.front.diffuse == (1.0, 0.0, 0.0, 1.0)
    assert matte.lighting and matte.front.specular == (0.0, 0.0, 0.0, 1.0) and matte.extra("mtl_Ks") == "1 1 1"
    assert mirror.front.specular == (1.0, 1.0, 1.0, 1.0) and mirror.extra("mtl_illum") == 3
    [warning] = table.warnings
    assert warning.where.line == 9 and "illum 3" in warning.cause


@pytest.mark.parametrize("choice, ns, expected, warns", [
    ("clamp", 96.0, 96.0, False), ("clamp", 500.0, 128.0, True),
    ("scale", 500.0, 64.0, False), ("scale", 1000.0, 128.0, False),
    ("assimp", 20.0, 80.0, False), ("assimp", 96.0, 128.0, True),
    ("passthrough", 128.0, 128.0, False),
    ("blender-roughness", 250.0, 2.0 / 0.5 ** 4 - 2.0, False), ("blender-roughness", 0.0, 0.0, False),
])
def test_each_ns_choice_computes_what_it_says(tmp_path, choice, ns, expected, warns):
    table = _read(tmp_path, f"newmtl m\nNs {ns}\n", ns_choice=choice)
    [entry] = table.entries
    assert entry.front.shininess == F32(expected)
    assert bool(table.warnings) == warns
    assert entry.extra("mtl_Ns") == (None if expected == ns else ns)


def test_passthrough_refuses_ns_above_128_with_its_position(tmp_path):
    with pytest.raises(TableError) as caught:
        _read(tmp_path, "newmtl m\n  Ns 200\n", ns_choice="passthrough")
    assert str(caught.value).startswith(f"{tmp_path / 'm.mtl'}:2:3: Ns 200 is above GL's 128")


def test_blender_roughness_round_trip_is_monotonic_and_in_range():
    values = [shininess_from_roughness(roughness_from_ns(ns)) for ns in np.linspace(0, 1000, 101)]
    assert all(0.0 <= v <= 128.0 for v in values) and values == sorted(values)
    assert math.isclose(roughness_from_ns(360.0), 0.4)


@pytest.mark.parametrize("text, column, cause", [
    ("newmtl m\nmap_Kd wood.png\n", 1, "textures are not modelled"),
    ("newmtl m\nbump b.png\n", 1, "textures are not modelled"),
    ("newmtl m\nd -halo 0.5\n", 3, "d -halo"),
    ("newmtl m\nKd spectral x.rfl\n", 4, "only RGB"),
    ("newmtl m\nKd 1 0\n", 1, "takes r [g b]"),
    ("newmtl m\nKd 1 x 0\n", 6, "'x' is not a number"),
    ("newmtl m\nKs nan nan nan\n", 4, "not a finite number"),
    ("newmtl m\nd 1.5\n", 3, "outside 0–1"),
    ("newmtl m\nillum 11\n", 7, "0 to 10"),
    ("newmtl m\nNs -1\n", 1, "negative"),
    ("newmtl m\nfrobnicate 1\n", 1, "not an MTL statement"),
    ("Kd 1 1 1\n", 1, "before the first newmtl"),
    ("newmtl m\nnewmtl m\n", 8, "a second material"),
])
def test_malformed_or_unmodelled_statements_refuse_the_file_at_their_position(tmp_path, text, column, cause):
    with pytest.raises(TableError) as caught:
        _read(tmp_path, text)
    line = 1 if text.startswith("Kd") else 2
    assert (caught.value.where.line, caught.value.where.column) == (line, column)
    assert cause in caught.value.cause


def test_harmless_statements_are_set_aside_with_a_warning(tmp_path):
    table = _read(tmp_path, "newmtl m\nNi 1.45\nTf 1 1 1\nsharpness 60\nPr 0.5\nKd 0.3 0.3 0.3\n")
    assert [w.where.line for w in table.warnings] == [2, 3, 4, 5]
    assert table.entries[0].front.diffuse[:3] == (F32(0.3),) * 3


def test_unknown_ns_choice_is_a_programming_error(tmp_path):
    with pytest.raises(ValueError, match="unknown Ns choice"):
        _read(tmp_path, "newmtl m\n", ns_choice="guess")
    assert "clamp" in NS_CHOICES


def test_convert_writes_an_mtl_as_normalised_json_and_refuses_a_texture(tmp_path):
    source = tmp_path / "m.mtl"
    source.write_text("newmtl red\nKd 1 0 0\nNs 900\n")
    output = tmp_path / "m.json"
    run = subprocess.run([sys.executable, "-m", "legacy_gl.cli", "convert", str(source), "-o", str(output)],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert "warning" in run.stderr and "clamped at 128" in run.stderr
    [entry] = read_table(output).entries
    assert entry.front.shininess == 128.0 and entry.extra("mtl_Ns") == 900.0
    source.write_text("newmtl red\nmap_Kd red.png\n")
    refused = subprocess.run([sys.executable, "-m", "legacy_gl.cli", "convert", str(source), "-o",
                              str(tmp_path / "n.json")], capture_output=True, text=True)
    assert refused.returncode == 2 and f"{source}:2:1:" in refused.stderr
    assert not (tmp_path / "n.json").exists()
