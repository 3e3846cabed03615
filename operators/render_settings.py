"""Render settings under which Blender writes GL's values into the PNG unchanged.

GL writes each clamped channel ×255, rounded; Blender does the same when the
view transform is Raw (no tone mapping, no display curve), the look None,
exposure 0, gamma 1 and dither 0. Shading is emission only, so one sample at
the pixel centre (a box filter 0.01 pixels wide) is the whole answer: Cycles
needs no bounces, no denoising and no adaptive sampling; EEVEE one TAA sample.

EEVEE bakes the world into a sphere light probe at the start of every render (each F12
render is a fresh EEVEE instance), at the world's ``probe_resolution``. Nothing we draw reads
that probe: the materials are emission only and the background is the world's shader drawn
per pixel. On llvmpipe the bake at Blender's default resolution (1024) was most of a warm
frame (light.c at 500×500: 1.37 s, 0.35 s at 128; the same pixels), so EEVEE renders use the
smallest resolution (``tests/benchmarks/eevee_warm_frames.py`` measures it).
"""
from __future__ import annotations

ENGINES = {"cycles": "CYCLES", "eevee": "BLENDER_EEVEE"}
CENTRE_FILTER_WIDTH = 0.01  # pixels: samples land on the pixel centre, as GL rasterises
WORLD_PROBE_RESOLUTION = "128"  # the smallest: the world's probe lights nothing we draw


def configure_colour_management(scene) -> None:
    scene.display_settings.display_device = "sRGB"
    view = scene.view_settings
    view.view_transform = "Raw"
    view.look = "None"
    view.exposure = 0.0
    view.gamma = 1.0
    view.use_curve_mapping = False
    scene.sequencer_colorspace_settings.name = "Non-Color"


def configure_output(scene, width: int, height: int, pixel_aspect=(1.0, 1.0)) -> None:
    render = scene.render
    render.resolution_x, render.resolution_y = width, height
    render.resolution_percentage = 100
    render.pixel_aspect_x, render.pixel_aspect_y = pixel_aspect
    render.use_border = False
    render.dither_intensity = 0.0
    render.film_transparent = False
    render.use_compositing = False
    render.use_sequencer = False
    render.image_settings.file_format = "PNG"
    render.image_settings.color_mode = "RGB"
    render.image_settings.color_depth = "8"
    render.image_settings.compression = 15


def configure_engine(scene, engine: str) -> None:
    """``engine``: "cycles" or "eevee"."""
    if engine not in ENGINES:
        raise ValueError(f"unknown engine {engine!r}: choose one of {', '.join(ENGINES)}")
    render = scene.render
    render.engine = ENGINES[engine]
    if engine == "cycles":
        cycles = scene.cycles
        cycles.device = "CPU"
        cycles.samples = 1
        cycles.use_adaptive_sampling = False
        cycles.use_denoising = False
        cycles.pixel_filter_type = "BOX"
        cycles.filter_width = CENTRE_FILTER_WIDTH
        cycles.max_bounces = 0
        cycles.use_light_tree = False
        cycles.seed = 0
    else:
        eevee = scene.eevee
        eevee.taa_render_samples = 1
        eevee.use_shadows = False
        eevee.use_raytracing = False
        render.filter_size = CENTRE_FILTER_WIDTH
        render.motion_blur_shutter = 0.0
        render.use_motion_blur = False
        configure_world_probe(scene, WORLD_PROBE_RESOLUTION)


def configure_world_probe(scene, resolution: str) -> None:
    """The resolution EEVEE bakes the scene's world at (a world from a library, which cannot be
    edited, is left as it is)."""
    world = scene.world
    if world is not None and world.is_editable:
        world.probe_resolution = resolution


def default_world_probe_resolution() -> str:
    """Blender's own default, for renders whose materials do read the world's light."""
    import bpy
    return bpy.types.World.bl_rna.properties["probe_resolution"].default
