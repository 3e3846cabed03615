"""``./legacygl bench --quick``: the report's tables and the plots are written and parse.

No timing is asserted; the errors are, as they are measured against Mesa in the same run."""
from __future__ import annotations

import json
import platform
import re
import subprocess

import numpy
import pytest
from PIL import Image

from command_line import ROOT, legacygl
from legacy_gl.cli.bench import report

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def markdown_tables(text: str) -> dict[tuple[str, ...], list[list[str]]]:
    """Every table of the markdown text: header cells -> rows of cells."""
    tables, lines = {}, text.splitlines()
    for index, line in enumerate(lines[:-1]):
        if line.startswith("| ") and re.fullmatch(r"\|( --- \|)+", lines[index + 1]):
            header = tuple(cell.strip() for cell in line.strip("|").split("|"))
            rows = []
            for body in lines[index + 2:]:
                if not body.startswith("|"):
                    break
                rows.append([cell.strip() for cell in body.strip().strip("|").split("|")])
            tables[header] = rows
    return tables


@pytest.fixture(scope="module")
def quick_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("bench")
    finished = legacygl("bench", "--quick", "--out", str(out), timeout=600)
    assert finished.returncode == 0, finished.stderr[-3000:]
    return out


def test_the_report_has_its_tables_with_their_columns(quick_run):
    text = (quick_run / "REPORT.md").read_text()
    tables = markdown_tables(text)
    for columns in (report.SUMMARY_COLUMNS, report.TARGET_COLUMNS, report.LIVE_COLUMNS, report.IMPORT_COLUMNS,
                    report.GROWTH_COLUMNS, report.MESA_COLUMNS, report.LIGHTING_COLUMNS, report.RENDER_COLUMNS):
        assert columns in tables, f"no table with the columns {columns}"
        assert tables[columns], f"the table {columns} has no rows"
        assert all(len(row) == len(columns) for row in tables[columns]), columns
    summary = tables[report.SUMMARY_COLUMNS]
    assert {(row[0], row[1]) for row in summary} == {("flat", "cycles"), ("gouraud_gn", "cycles")}
    assert len(tables[report.RENDER_COLUMNS]) == 2  # one scene, two methods, one resolution
    assert len(tables[report.TARGET_COLUMNS]) == 5
    assert {row[2] for row in tables[report.TARGET_COLUMNS]} <= {"met", "missed", "not measured"}
    assert {row[2] for row in tables[report.LIVE_COLUMNS]} == {"GEOMETRY_NODES", "NUMPY"}


def test_the_errors_are_measured_against_mesa(quick_run):
    rows = markdown_tables((quick_run / "REPORT.md").read_text())[report.RENDER_COLUMNS]
    for row in rows:
        within_1 = float(row[8].rstrip(" %"))
        mean = float(row[9])
        # GL-exact methods against Mesa's own shade model (the parity thresholds).
        assert within_1 >= 99.9 and mean <= 0.1, row
    results = json.loads((quick_run / "results.json").read_text())
    assert all(render["mesa"] in results["mesa"] for render in results["renders"])


def test_the_report_states_the_machine_and_versions(quick_run):
    text = (quick_run / "REPORT.md").read_text()
    assert f"Python {platform.python_version()}" in text
    assert f"numpy {numpy.__version__}" in text
    assert "bpy 5.0.1" in text
    assert re.search(r"Mesa `[^`]*Mesa \d+\.\d+", text) and "llvmpipe" in text
    assert re.search(r"\d+ cores \(\d+ usable\), [\d.]+ GiB memory", text)


def test_the_plots_are_pngs(quick_run):
    for name in ("time_vs_error.png", "cost_growth.png"):
        path = quick_run / name
        assert path.read_bytes()[:8] == PNG_SIGNATURE, name
        with Image.open(path) as image:
            image.verify()
        with Image.open(path) as image:
            assert image.width >= 400 and image.height >= 300, (name, image.size)
        assert f"]({name})" in (quick_run / "REPORT.md").read_text()


def test_the_launcher_gives_bench_the_mesa_and_bpy_packages():
    needs = subprocess.run(["/bin/bash", "-c", f'source "{ROOT / "legacygl"}"; needs_for_command bench'],
                           capture_output=True, text=True, timeout=60)
    assert needs.returncode == 0, needs.stderr
    assert needs.stdout.split() == ["mesa", "bpy"]


def test_mesas_vertex_work_frames_rasterise_nothing(tmp_path):
    # The lighting time is lit less unlit with every polygon culled; that is only vertex work if
    # the culled frame really draws nothing, even where the program enables and disables culling.
    from legacy_gl.cli.bench.mesa_timing import time_frames
    from legacy_gl.cli.bench.scenes import generated_scene
    scene = generated_scene(tmp_path, 1000, 2, "spot+attenuation", window=(64, 64))
    drawn = time_frames(scene.path, frames=1).image
    culled = time_frames(scene.path, frames=1, cull_all=True).image
    background = culled[0, 0]
    assert (culled == background).all()
    assert (drawn != background).any(axis=-1).mean() > 0.2
    # culling.c culls, then disables culling, per box; only its wire shapes (lines) may remain.
    program = ROOT / "tests" / "scenes" / "culling.c"
    drawn, culled = (time_frames(program, frames=1, cull_all=cull).image for cull in (False, True))
    covered = [(image != image[0, 0]).any(axis=-1).mean() for image in (drawn, culled)]
    assert covered[1] < 0.5 * covered[0], covered
