"""Renders many scenes in one Blender (bpy) process: EEVEE compiles its shaders once.

Run as ``python -m legacy_gl.cli.batch_render JOBS.json RESULTS.json``. JOBS is a
list of objects, each with ``output`` (PNG path), ``engine`` (cycles | eevee) and
either ``script`` (+ ``keys``, ``clicks``, ``shading``) or ``frame`` (a pickled
``addon.scene.description.Frame``, + ``name``, ``shading``). RESULTS gets, per job,
``output``, ``seconds`` (the render alone), or ``error`` (the message) when it failed.
Other job kinds can be added by a caller through :data:`JOB_KINDS`.

:func:`render_batch` runs such a process from any Python and returns the results.
"""
from __future__ import annotations

import json
import os
import pickle
import subprocess
import sys
import tempfile
import traceback
from pathlib import Path
from typing import Callable


def _build_script_job(scene, job: dict) -> None:
    from ..operators.scene_builder import import_into
    import_into(scene, job["script"], job.get("keys", ""), int(job.get("clicks", 0)),
                job.get("shading", "AUTO"), use_nodes=job.get("use_nodes"),
                render_size=tuple(job["size"]) if job.get("size") else None)


def _build_frame_job(scene, job: dict) -> None:
    from ..addon.scene.description import describe
    from ..operators.scene_builder import build_scene
    with open(job["frame"], "rb") as handle:
        frame = pickle.load(handle)
    build_scene(scene, describe(frame), job.get("name", "frame.c"), job.get("shading", "AUTO"),
                use_nodes=job.get("use_nodes"))


# kind -> function(scene, job) that builds the job's scene into an empty file.
JOB_KINDS: dict[str, Callable] = {"script": _build_script_job, "frame": _build_frame_job}


def _job_kind(job: dict) -> str:
    for kind in JOB_KINDS:
        if kind in job:
            return kind
    raise ValueError(f"job names none of {', '.join(JOB_KINDS)}: {job}")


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
    with open(jobs_path) as handle:
        jobs = json.load(handle)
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
