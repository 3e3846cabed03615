"""Script → Blender scene → PNG: the steps the operator, the render command and the tests share.

The script is interpreted completely before anything is created in Blender, so a
ScriptError never leaves a half-built scene behind (and the builder cleans up
after any error of its own)."""
from __future__ import annotations

import contextlib
import os
import sys
import time
from pathlib import Path

from ..addon.scene.description import SceneDescription, describe
from . import render_settings
from .scene_builder import BuiltScene, build_scene


def interpret(script: str | Path, keys: str = "", clicks: int = 0) -> SceneDescription:
    """Runs the script's frame through the interpreter (raises ScriptError)."""
    from ..addon.script.importer import import_script
    return describe(import_script(str(script), keys=keys, clicks=clicks).frame)


def import_into(scene, script: str | Path, keys: str = "", clicks: int = 0, shading: str = "AUTO",
                use_nodes: bool | None = None, render_size: tuple[int, int] | None = None) -> BuiltScene:
    description = interpret(script, keys, clicks)
    return build_scene(scene, description, script, shading, use_nodes=use_nodes, render_size=render_size)


def render_png(scene, engine: str, output: str | Path) -> float:
    """Renders the scene's camera to an 8-bit RGB PNG; returns the seconds it took."""
    import bpy

    render_settings.configure_colour_management(scene)
    render_settings.configure_engine(scene, engine)
    output = Path(output).resolve()
    output.parent.mkdir(parents=True, exist_ok=True)
    scene.render.filepath = str(output)
    started = time.perf_counter()
    with _blender_stdout_silenced():
        bpy.ops.render.render(write_still=True, scene=scene.name)
    return time.perf_counter() - started


@contextlib.contextmanager
def _blender_stdout_silenced():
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
