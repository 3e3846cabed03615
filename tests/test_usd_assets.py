"""Many assets at once: ./legacygl convert over a folder and a list, in parallel processes and on
a Dask LocalCluster on loopback; a failed asset is reported and the others go on."""
from __future__ import annotations

import json
import shutil
import subprocess
import sys

import pytest

from legacy_gl.addon.materials.normalised_json import write_table as write_json
from legacy_gl.addon.usd import pxr_modules
from legacy_gl.addon.usd.scene_usd import read_scene
from legacy_gl.addon.usd.table_usd import read_table
from legacy_gl.addon.usd.validation import validation_errors
from command_line import ROOT
from test_usd import _random_table

USD = pxr_modules.modules()


def _assets(folder):
    folder.mkdir()
    shutil.copy(ROOT / "examples/light.c", folder / "light.c")
    shutil.copy(ROOT / "tests/scenes/twoside.c", folder / "twoside.c")
    (folder / "broken.c").write_text("int main(void) { glBegin(GL_TRIANGLES) }\n")
    write_json(_random_table(6), folder / "table.json")
    (folder / "notes.txt").write_text("not an asset: left alone\n")
    return folder


def _convert(*arguments):
    return subprocess.run([sys.executable, "-m", "legacy_gl.cli", "convert", *map(str, arguments)],
                          capture_output=True, text=True, timeout=600, cwd=ROOT)


def _check_outputs(out, summary):
    by_name = {entry["input"].rsplit("/", 1)[-1]: entry for entry in summary["assets"]}
    assert sorted(by_name) == ["broken.c", "light.c", "table.json", "twoside.c"]
    assert not by_name["broken.c"]["ok"] and "broken.c:1:" in by_name["broken.c"]["error"]
    assert not (out / "broken.usda").exists()
    for name in ("light.c", "twoside.c", "table.json"):
        assert by_name[name]["ok"], by_name[name]["error"]
        assert by_name[name]["seconds"] > 0
        assert validation_errors(USD, by_name[name]["output"]) == []
    assert read_scene(out / "light.usda")[1] == "light.c"
    assert read_table(out / "table.usda").entries == _random_table(6).entries
    return by_name


def test_a_folder_converts_in_parallel_processes_and_a_failure_does_not_stop_the_others(tmp_path):
    folder = _assets(tmp_path / "in")
    done = _convert(folder, "-o", tmp_path / "out", "--jobs", "2")
    assert done.returncode == 2, done.stderr
    assert "converted 3 of 4 assets" in done.stdout and "FAILED" in done.stdout
    summary = json.loads((tmp_path / "out/convert-summary.json").read_text())
    _check_outputs(tmp_path / "out", summary)


@pytest.fixture
def loopback_cluster():
    from distributed import LocalCluster
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=False, protocol="tcp", host="127.0.0.1",
                      dashboard_address=None) as cluster:
        yield cluster


def test_a_list_converts_on_a_dask_cluster_with_each_script_s_error_against_mesa(tmp_path, loopback_cluster, mesa):
    folder = _assets(tmp_path / "in")
    address = loopback_cluster.scheduler_address
    assert address.startswith("tcp://127.0.0.1:")
    listed = [folder / name for name in ("light.c", "broken.c", "table.json", "twoside.c")]
    done = _convert(*listed, "-o", tmp_path / "out", "--scheduler", address, "--check", "--format", "usdc")
    assert done.returncode == 2, done.stderr
    assert f"Dask at {address}" in done.stdout
    summary = json.loads((tmp_path / "out/convert-summary.json").read_text())
    by_name = {entry["input"].rsplit("/", 1)[-1]: entry for entry in summary["assets"]}
    assert [entry["input"] for entry in summary["assets"]] == [str(p) for p in listed]
    for name in ("light.c", "twoside.c"):
        mesa_error = by_name[name]["mesa"]
        assert mesa_error["counts_match"] and mesa_error["max_color_error"] <= 1e-5, mesa_error
        assert mesa_error["max_position_error"] <= 1e-5
        assert (tmp_path / "out" / name.replace(".c", ".usdc")).exists()
    assert by_name["table.json"]["mesa"] is None
    assert not by_name["broken.c"]["ok"]
