"""``./legacygl render SCENE.c -o OUT.png``: import a script into background Blender and render it.

The venv's bpy module is Blender: the script is interpreted, built into an empty
scene, rendered once (Cycles on the CPU or EEVEE) and written as an 8-bit PNG;
``--blend`` also saves the .blend; ``--animate`` imports every event as a Blender frame
(``operators.event_animation``) and renders ``--frame N`` of it (default the last).
``SCENE`` may also be a Wavefront OBJ (``MODEL.obj [--lights LIGHTS.json] [--mtl-ns CHOICE]``):
Blender's OBJ importer reads the geometry, each material slot gets its MTL material as a GL
material (``operators/table_materials.py``), lit by the lights JSON's GL lights and seen by its
camera (``addon/materials/lights_json.py``); a malformed MTL or lights file exits 2.
Exit status 0 on success, 2 on a script error (its message names file, line and
column), among them state that changes the frame and is not modelled (blending, fog,
stipple...: ``--approximate`` renders without it), 1 on any other failure. Every warning of
the interpreter goes to standard error, position first.
"""
from __future__ import annotations

import re
import sys
import time
from pathlib import Path

from ...addon.blender_contract import SHADING_ITEMS
from ...addon.materials.mtl import NS_CHOICES
from .event_arguments import add_event_arguments
from .reporting import print_script_error, print_warnings

SHADINGS = tuple(identifier.lower() for identifier, _, _ in SHADING_ITEMS)
ENGINES = ("cycles", "eevee")


def _size(text: str) -> tuple[int, int]:
    match = re.fullmatch(r"\s*(\d+)\s*[xX]\s*(\d+)\s*", text)
    if not match or int(match[1]) < 1 or int(match[2]) < 1:
        raise ValueError(text)
    return int(match[1]), int(match[2])


_size.__name__ = "size (WxH)"  # argparse names the type in its error message


def add_arguments(parser) -> None:
    parser.add_argument("scene", type=Path, help="the GLUT C program to import, or a Wavefront OBJ")
    parser.add_argument("-o", "--output", type=Path, required=True, help="the PNG to write")
    add_event_arguments(parser)
    parser.add_argument("--shading", choices=SHADINGS, default="auto",
                        help="auto follows the script's glShadeModel (default)")
    parser.add_argument("--engine", choices=ENGINES, default="cycles", help="default: cycles")
    parser.add_argument("--size", type=_size, default=None,
                        help="output size WxH (default: the script's window)")
    parser.add_argument("--blend", type=Path, default=None, help="also save the scene as this .blend")
    parser.add_argument("--animate", action="store_true",
                        help="import every event as a keyframed Blender frame (1 = before the first event)")
    parser.add_argument("--frame", type=int, default=None,
                        help="with --animate: the Blender frame to render (default the last)")
    parser.add_argument("--approximate", action="store_true",
                        help="render without the GL state that changes the frame and is not modelled "
                             "(a warning each) instead of refusing the script")
    parser.add_argument("--lights", type=Path, default=None,
                        help="with an OBJ: the GL lights, light model and camera (JSON; default: GL's light 0, "
                             "a camera framing the model)")
    parser.add_argument("--mtl-ns", choices=NS_CHOICES, default="clamp",
                        help="with an OBJ: how MTL's Ns (0-1000) becomes GL's shininess (0-128); default clamp")


def _render_obj(args) -> int:
    """An OBJ + MTL asset with GL lights (see the module docstring)."""
    from ...addon.materials.lights_json import LightsError, lights_from_json, read_lights
    from ...addon.materials.table import TableError

    if args.shading not in ("auto", "gouraud", "phong"):
        print(f"legacygl render: {args.scene}: --shading {args.shading}: an OBJ is lit per vertex (gouraud) "
              f"or per pixel (phong)", file=sys.stderr)
        return 1
    started = time.perf_counter()
    try:
        setup = read_lights(args.lights) if args.lights is not None else lights_from_json({}, "defaults")
        if args.size is not None:
            from dataclasses import replace
            setup = replace(setup, window=tuple(args.size))
        import bpy

        from ...operators import pipeline, table_materials
        pipeline.empty_file()
        scene = bpy.context.scene
        asset = table_materials.import_obj(scene, args.scene, setup, "PHONG" if args.shading == "phong" else "GOURAUD",
                                           args.mtl_ns)
        for warning in asset.warnings:
            print(f"legacygl render: warning: {warning}", file=sys.stderr)
        imported = time.perf_counter()
        seconds = pipeline.render_png(scene, args.engine, args.output)
        if args.blend is not None:
            args.blend.parent.mkdir(parents=True, exist_ok=True)
            bpy.ops.wm.save_as_mainfile(filepath=str(args.blend.resolve()), check_existing=False)
    except (LightsError, TableError) as error:
        print(f"legacygl render: {error}", file=sys.stderr)
        return 2
    except OSError as error:
        print(f"legacygl render: {error}", file=sys.stderr)
        return 1
    except Exception as error:  # the message is the report; a traceback would bury it
        print(f"legacygl render: {args.scene}: {type(error).__name__}: {error}", file=sys.stderr)
        return 1
    width, height = scene.render.resolution_x, scene.render.resolution_y
    print(f"{args.output} ({width}x{height}, {args.engine}, {len(asset.materials)} GL materials, "
          f"{len(asset.lights.lights)} GL lights): import {imported - started:.2f} s, render {seconds:.2f} s")
    return 0


def run(args) -> int:
    from ...addon.script.runtime.interface import ScriptError

    if args.scene.suffix.lower() == ".obj" and args.scene.is_file():
        if getattr(args, "animate", False) or args.keys or args.clicks:
            print("legacygl render: --animate, --keys and --clicks are for C programs, not OBJ files",
                  file=sys.stderr)
            return 1
        return _render_obj(args)
    if args.lights is not None:
        print("legacygl render: --lights is for OBJ files (a C program sets its own lights)", file=sys.stderr)
        return 1

    if args.clicks < 0:
        print(f"legacygl render: --clicks must be 0 or more, not {args.clicks}", file=sys.stderr)
        return 1
    frame = getattr(args, "frame", None)
    if frame is not None and not getattr(args, "animate", False):
        print("legacygl render: --frame needs --animate", file=sys.stderr)
        return 1
    if not args.scene.is_file():
        print(f"legacygl render: {args.scene}: no such file", file=sys.stderr)
        return 1
    started = time.perf_counter()
    try:
        import bpy

        from ...operators import pipeline, scene_builder
        pipeline.empty_file()
        scene = bpy.context.scene
        if getattr(args, "animate", False):
            from ...operators.event_animation import import_animated
            animation = import_animated(scene, args.scene, args.keys, args.clicks, args.shading.upper(),
                                        render_size=args.size, approximate=args.approximate)
            print_warnings("render", animation.built.warnings)
            frame = animation.frame_count if frame is None else frame
            if not 1 <= frame <= animation.frame_count:
                print(f"legacygl render: --frame {frame}: the animation has frames 1 to {animation.frame_count}",
                      file=sys.stderr)
                return 1
            scene.frame_set(frame)
        else:
            built = scene_builder.import_into(scene, args.scene, args.keys, args.clicks, args.shading.upper(),
                                              render_size=args.size, approximate=args.approximate)
            print_warnings("render", built.warnings)
        imported = time.perf_counter()
        seconds = pipeline.render_png(scene, args.engine, args.output)
        if args.blend is not None:
            args.blend.parent.mkdir(parents=True, exist_ok=True)
            bpy.ops.wm.save_as_mainfile(filepath=str(args.blend.resolve()), check_existing=False)
    except ScriptError as error:
        print_script_error("render", error)
        return 2
    except Exception as error:  # the message is the report; a traceback would bury it
        print(f"legacygl render: {args.scene}: {type(error).__name__}: {error}", file=sys.stderr)
        return 1
    width, height = scene.render.resolution_x, scene.render.resolution_y
    print(f"{args.output} ({width}x{height}, {args.engine}, shading {args.shading}): "
          f"import {imported - started:.2f} s, render {seconds:.2f} s")
    return 0
