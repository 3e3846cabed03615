"""Renders many scenes in one Blender (bpy) process: EEVEE compiles its shaders once.

Run as ``python -m legacy_gl.cli.batch_render JOBS.json RESULTS.json``. JOBS is a
list of objects, each with ``output`` (PNG path), ``engine`` (cycles | eevee) and
either ``script`` (+ ``keys``, ``clicks``, ``shading``) or ``frame`` (a JSON file of an
``addon.scene.description.Frame``, written by ``addon.scene.frame_json``, + ``name``,
``shading``). Job files are untrusted input: every job is checked before anything
renders, and a malformed one stops the process with exit status 2 and a reason. RESULTS gets, per job,
``output``, ``seconds`` (the render alone), or ``error`` (the message) when it failed.
Other job kinds can be added by a caller through :data:`JOB_KINDS`.

:func:`render_batch` runs such a process from any Python and returns the results.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import traceback
from pathlib import Path
from typing import Callable

from ..addon.blender_contract import SHADING_ITEMS
from ..operators import render_settings


def _build_script_job(scene, job: dict) -> None:
    from ..operators.scene_builder import import_into
    import_into(scene, job["script"], job.get("keys", ""), int(job.get("clicks", 0)),
                job.get("shading", "AUTO"), use_nodes=job.get("use_nodes"),
                render_size=tuple(job["size"]) if job.get("size") else None)


def _build_frame_job(scene, job: dict) -> None:
    from ..addon.scene.description import describe
    from ..addon.scene.frame_json import frame_from_json
    from ..operators.scene_builder import build_scene
    with open(job["frame"]) as handle:
        frame = frame_from_json(json.load(handle))
    build_scene(scene, describe(frame), job.get("name", "frame.c"), job.get("shading", "AUTO"),
                use_nodes=job.get("use_nodes"))


# kind -> function(scene, job) that builds the job's scene into an empty file.
JOB_KINDS: dict[str, Callable] = {"script": _build_script_job, "frame": _build_frame_job}


ENGINES = tuple(render_settings.ENGINES)
SHADINGS = tuple(identifier for identifier, _, _ in SHADING_ITEMS)


class JobError(ValueError):
    pass


def _job_kind(job: dict) -> str:
    for kind in JOB_KINDS:
        if kind in job:
            return kind
    raise JobError(f"names none of the job kinds {', '.join(JOB_KINDS)}")


def _check(job: dict, name: str, valid, expected: str, required: bool = False) -> None:
    if name not in job:
        if required:
            raise JobError(f"has no {name!r}")
        return
    if not valid(job[name]):
        raise JobError(f"{name!r} must be {expected}, not {job[name]!r:.60}")


def _is_text(value) -> bool:
    return isinstance(value, str)


def _is_count(value) -> bool:
    return isinstance(value, int) and not isinstance(value, bool) and value >= 0


def validate_jobs(jobs) -> None:
    """Raises JobError naming the first malformed job and what is wrong with it."""
    if not isinstance(jobs, list):
        raise JobError("the job file must hold a list of jobs")
    for index, job in enumerate(jobs):
        try:
            if not isinstance(job, dict):
                raise JobError("is not an object")
            _check(job, "output", _is_text, "a path", required=True)
            _check(job, "engine", lambda v: v in ENGINES, f"one of {', '.join(ENGINES)}", required=True)
            kind = _job_kind(job)
            _check(job, kind, _is_text, "a path")
            _check(job, "keys", _is_text, "text")
            _check(job, "name", _is_text, "text")
            _check(job, "clicks", _is_count, "a count")
            _check(job, "shading", lambda v: v in SHADINGS, f"one of {', '.join(SHADINGS)}")
            _check(job, "use_nodes", lambda v: v is None or isinstance(v, bool), "true, false or null")
            _check(job, "size", lambda v: isinstance(v, list) and len(v) == 2 and all(_is_count(n) and n > 0
                                                                                     for n in v), "[width, height]")
        except JobError as error:
            raise JobError(f"job {index}: {error}") from None


def run_jobs(jobs: list[dict]) -> list[dict]:
    import bpy
    from ..operators.pipeline import empty_file, render_png

    results = []
    for job in jobs:
        result = {"output": job["output"]}
        try:
            empty_file()
            scene = bpy.context.scene
            JOB_KINDS[_job_kind(job)](scene, job)
            result["seconds"] = render_png(scene, job["engine"], job["output"])
        except Exception as error:  # one bad job must not lose the others' renders
            result["error"] = f"{type(error).__name__}: {error}"
            result["traceback"] = traceback.format_exc()
        results.append(result)
    return results


def main(argv: list[str]) -> int:
    jobs_path, results_path = argv
    try:
        with open(jobs_path) as handle:
            jobs = json.load(handle)
        validate_jobs(jobs)
    except (OSError, ValueError) as error:  # json's errors and JobError are ValueErrors
        print(f"legacygl batch: {jobs_path}: {error}", file=sys.stderr)
        return 2
    results = run_jobs(jobs)
    with open(results_path, "w") as handle:
        json.dump(results, handle, indent=1)
    return 0


def render_batch(jobs: list[dict], module: str = "legacy_gl.cli.batch_render",
                 python_path: tuple[str, ...] = (), timeout: float = 900) -> list[dict]:
    """Runs ``module``'s main on ``jobs`` in a fresh Python process (bpy); returns its results.
    ``python_path``: folders the process needs to import ``module`` from."""
    with tempfile.TemporaryDirectory(prefix="legacygl-batch-") as folder:
        jobs_path, results_path = Path(folder, "jobs.json"), Path(folder, "results.json")
        jobs_path.write_text(json.dumps(jobs))
        env = dict(os.environ)
        env["PYTHONPATH"] = os.pathsep.join(filter(None, [*map(str, python_path), env.get("PYTHONPATH")]))
        completed = subprocess.run([sys.executable, "-m", module, str(jobs_path), str(results_path)],
                                   capture_output=True, text=True, timeout=timeout, env=env)
        if completed.returncode != 0 or not results_path.exists():
            raise RuntimeError(f"the Blender batch process failed (status {completed.returncode}):\n"
                               f"{completed.stderr[-4000:]}")
        return json.loads(results_path.read_text())


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
