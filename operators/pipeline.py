"""A Blender process around script → Blender scene → PNG: the render command, the batch
renderer and the tests start from an empty file with the add-on registered (``empty_file``),
import (``scene_builder.import_into``, ``event_animation.import_animated``) and render the
scene's camera to a PNG (``render_png``).

The top of ``operators/``: it registers the add-on (``registration``), so nothing the
registration reaches (the operator, the builder, ``nodes/``) imports this module."""
from __future__ import annotations

import contextlib
import os
import sys
import time
from pathlib import Path

from . import render_settings


def render_png(scene, engine: str, output: str | Path) -> float:
    """Renders the scene's camera to an 8-bit RGB PNG; returns the seconds it took."""
    import bpy

    render_settings.configure_colour_management(scene)
    render_settings.configure_engine(scene, engine)
    output = Path(output).resolve()
    output.parent.mkdir(parents=True, exist_ok=True)
    scene.render.filepath = str(output)
    started = time.perf_counter()
    with blender_stdout_silenced():
        bpy.ops.render.render(write_still=True, scene=scene.name)
    return time.perf_counter() - started


@contextlib.contextmanager
def blender_stdout_silenced():
    """Blender prints its render progress ("Saved: ...") to the process's standard output;
    the commands print their own summary. Its errors go to standard error, left alone."""
    sys.stdout.flush()
    saved = os.dup(1)
    try:
        with open(os.devnull, "w") as null:
            os.dup2(null.fileno(), 1)
        yield
    finally:
        os.dup2(saved, 1)
        os.close(saved)


def empty_file() -> None:
    """A new, empty .blend in memory with the add-on's properties registered."""
    import bpy
    bpy.ops.wm.read_factory_settings(use_empty=True)
    ensure_registered()


def ensure_registered() -> None:
    import bpy
    if not hasattr(bpy.types.Material, "legacy_gl"):
        from . import registration
        registration.register()
