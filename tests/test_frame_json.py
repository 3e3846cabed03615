"""Frames as JSON for the batch runner: lossless for real frames, and a malformed file is refused in words."""
from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from command_line import ROOT
from legacy_gl.addon.scene.frame_json import FrameFormatError, frame_from_json, frame_to_json
from legacy_gl.addon.script.importer import import_script
from legacy_gl.cli.batch_render import JobError, validate_jobs

SCENES = [ROOT / "examples" / "light.c", ROOT / "examples" / "tent.c", *sorted((ROOT / "tests" / "scenes").glob("*.c"))]


def _assert_same(a, b, path="frame"):
    if isinstance(a, np.ndarray):
        assert isinstance(b, np.ndarray) and a.dtype == b.dtype and a.shape == b.shape, path
        assert np.array_equal(a, b, equal_nan=a.dtype.kind == "f"), path
    elif hasattr(a, "__dataclass_fields__"):
        assert type(a) is type(b), path
        for name in a.__dataclass_fields__:
            _assert_same(getattr(a, name), getattr(b, name), f"{path}.{name}")
    elif isinstance(a, (list, tuple)):
        assert type(a) is type(b) and len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b)):
            _assert_same(x, y, f"{path}[{i}]")
    else:
        assert a == b or (a != a and b != b), f"{path}: {a!r} != {b!r}"


@pytest.mark.parametrize("scene", SCENES, ids=lambda path: path.stem)
def test_frames_survive_the_round_trip_exactly(scene):
    frame = import_script(str(scene), keys="ts" if scene.stem == "tent" else "").frame
    text = json.dumps(frame_to_json(frame), allow_nan=False)  # strict JSON: no NaN/Infinity tokens
    _assert_same(frame, frame_from_json(json.loads(text)))


def test_non_finite_values_travel_as_words():
    frame = import_script(str(ROOT / "examples" / "light.c")).frame
    frame.primitives[0].positions[0, 0] = np.inf
    frame.primitives[0].normals[0, 1] = np.nan
    back = frame_from_json(json.loads(json.dumps(frame_to_json(frame), allow_nan=False)))
    assert back.primitives[0].positions[0, 0] == np.inf and np.isnan(back.primitives[0].normals[0, 1])


@pytest.mark.parametrize("damage, where", [
    (lambda d: d.update(format="pickle"), "not a legacy_gl frame"),
    (lambda d: d["frame"].update(window_size=[1, "x"]), "window_size[1]: expected an integer"),
    (lambda d: d["frame"]["primitives"][0].update(mode=True), "primitives[0].mode: expected an integer"),
    (lambda d: d["frame"]["primitives"][0]["positions"].update(shape=[3, 4]), "primitives[0].positions: expected 12"),
    (lambda d: d["frame"]["primitives"][0]["positions"].update(dtype="object"), "unknown dtype"),
    (lambda d: d["frame"]["primitives"][0].update(__reduce__=[]), "Primitive has no field '__reduce__'"),
    (lambda d: d["frame"]["primitives"][0]["setups"][0]["front"].update(shininess="lots"), "expected a number"),
    (lambda d: d["frame"].pop("viewport"), "Frame needs the field 'viewport'"),
])
def test_a_damaged_frame_is_refused_naming_the_field(damage, where):
    data = json.loads(json.dumps(frame_to_json(import_script(str(ROOT / "examples" / "light.c")).frame)))
    damage(data)
    with pytest.raises(FrameFormatError, match=where.replace("[", r"\[").replace("]", r"\]")):
        frame_from_json(data)


@pytest.mark.parametrize("jobs, message", [
    ({"output": "a.png"}, "a list of jobs"),
    ([{"engine": "cycles", "script": "a.c"}], "job 0: has no 'output'"),
    ([{"output": "a.png", "engine": "workbench", "script": "a.c"}], "job 0: 'engine' must be one of"),
    ([{"output": "a.png", "engine": "cycles"}], "job 0: names none of the job kinds"),
    ([{"output": "a.png", "engine": "eevee", "script": "a.c", "clicks": -1}], "job 0: 'clicks' must be a count"),
    ([{"output": "a.png", "engine": "eevee", "frame": "f.json", "size": [0, 4]}], "job 0: 'size' must be"),
])
def test_malformed_jobs_are_refused_before_anything_renders(jobs, message):
    with pytest.raises(JobError, match=message):
        validate_jobs(jobs)


def test_the_batch_process_exits_2_on_a_malformed_job_file(tmp_path):
    jobs = tmp_path / "jobs.json"
    jobs.write_text('[{"output": "a.png", "engine": "cycles", "script": 3}]')
    completed = subprocess.run([sys.executable, "-m", "legacy_gl.cli.batch_render", str(jobs),
                                str(tmp_path / "results.json")], capture_output=True, text=True, timeout=120)
    assert completed.returncode == 2
    assert "job 0: 'script' must be a path" in completed.stderr
    assert not (tmp_path / "results.json").exists()
