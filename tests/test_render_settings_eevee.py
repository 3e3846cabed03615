"""EEVEE's speed settings change no pixel: our renders with them equal the renders with
Blender's own values for the same settings, pixel for pixel (the Mesa comparisons are
``test_blender_parity.py``'s).

``configure_engine`` bakes the world's sphere probe at the smallest resolution (EEVEE bakes it
on every render; at Blender's 1024 that was most of a warm frame on llvmpipe). Nothing we draw
reads the probe: emission-only materials and the world's shader drawn as the background."""
from __future__ import annotations

from pathlib import Path

import bpy
import numpy as np
import pytest

from legacy_gl.addon.reference import images
from legacy_gl.operators import render_settings, scene_builder
from legacy_gl.operators.pipeline import blender_stdout_silenced, empty_file

ROOT = Path(__file__).resolve().parents[1]
SIZE = (96, 96)
# Clear colours that are not black (a black world's probe is black at any resolution), both
# shading kinds, blending and fog.
CASES = (("twoside.c", "PHONG"), ("spotlights.c", "GOURAUD"), ("blend_alpha.c", "GOURAUD"),
         ("fog_linear.c", "GOURAUD"))


def _render(scene, path: Path, world_probe: str | None) -> np.ndarray:
    render_settings.configure_colour_management(scene)
    render_settings.configure_engine(scene, "eevee")
    if world_probe is not None:
        render_settings.configure_world_probe(scene, world_probe)
    scene.render.filepath = str(path)
    with blender_stdout_silenced():
        bpy.ops.render.render(write_still=True, scene=scene.name)
    return images.read_image(str(path))


@pytest.mark.parametrize("script,shading", CASES, ids=[f"{name[:-2]}-{shading.lower()}" for name, shading in CASES])
def test_world_probe_resolution_changes_no_pixel(tmp_path, script, shading):
    empty_file()
    scene = bpy.context.scene
    scene_builder.import_into(scene, ROOT / "tests" / "scenes" / script, shading=shading, render_size=SIZE)
    assert scene.world is not None and any(c > 0 for c in scene.world.color)
    # The imported world bakes small already, for a render from Blender's own F12 too.
    assert scene.world.probe_resolution == render_settings.WORLD_PROBE_RESOLUTION
    ours = _render(scene, tmp_path / "ours.png", None)
    assert scene.world.probe_resolution == render_settings.WORLD_PROBE_RESOLUTION
    blenders = _render(scene, tmp_path / "blender-default.png", render_settings.default_world_probe_resolution())
    assert scene.world.probe_resolution != render_settings.WORLD_PROBE_RESOLUTION
    assert ours.shape == blenders.shape
    differing = int(np.count_nonzero(np.any(ours != blenders, axis=-1)))
    assert differing == 0, f"{differing} pixels differ"


def test_a_material_that_reads_the_world_probe_does_see_its_resolution(tmp_path):
    """The control: the same comparison tells the resolutions apart where something reads the
    probe (twoside.c's materials as Principled BSDF, lit by the grey world)."""
    from legacy_gl.operators.conversions import convert_to_principled
    empty_file()
    scene = bpy.context.scene
    built = scene_builder.import_into(scene, ROOT / "tests" / "scenes" / "twoside.c", shading="GOURAUD",
                                      render_size=SIZE)
    for material in built.materials:
        convert_to_principled(material)
    ours = _render(scene, tmp_path / "ours.png", None)
    blenders = _render(scene, tmp_path / "blender-default.png", render_settings.default_world_probe_resolution())
    assert np.count_nonzero(np.any(ours != blenders, axis=-1)) > 0


def test_principled_renders_keep_blenders_world_probe():
    """The bench's Principled method is lit by the world's probe: it keeps Blender's default."""
    from legacy_gl.cli.bench import principled
    empty_file()
    scene = bpy.context.scene
    scene.world = bpy.data.worlds.new("world")
    render_settings.configure_engine(scene, "eevee")
    assert scene.world.probe_resolution == render_settings.WORLD_PROBE_RESOLUTION
    principled.configure_samples(scene, "eevee")
    assert scene.world.probe_resolution == render_settings.default_world_probe_resolution() == "1024"
