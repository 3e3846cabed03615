"""``./legacygl import SCENE.c``: interpret a script and summarise what its frame draws.

No Blender and no Mesa: the script is parsed and interpreted (never compiled or
run), and the frame's camera, lights, batches and what the script printed are printed;
every warning goes to standard error. ``--frames`` turns the events into a sequence of
frames (each click or key, one frame). Exit status 0, or 2 on a script error
(file:line:column: cause), among them state that changes the frame and is not modelled
(``--approximate`` imports the frame without it, with a warning).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from ...addon.gl.enums import GL_FLAT
from ...addon.gl.state import FOG_MODE_NAMES
from .event_arguments import add_event_arguments
from .reporting import print_script_error, print_warnings


_BLEND_NAMES = {"ALPHA": "GL_SRC_ALPHA/GL_ONE_MINUS_SRC_ALPHA", "ADD": "GL_ONE/GL_ONE"}


def add_arguments(parser) -> None:
    parser.add_argument("scene", type=Path, help="the GLUT C program to interpret")
    add_event_arguments(parser)
    parser.add_argument("--frames", action="store_true", help="one frame per event, not only the last")
    parser.add_argument("--steps", type=int, default=None, help="step budget (default 50 million)")
    parser.add_argument("--approximate", action="store_true",
                        help="import without the GL state that changes the frame and is not modelled "
                             "(a warning each) instead of refusing the script")


def _light_lines(setup) -> list[str]:
    lines = []
    for index, light in setup.enabled_lights:
        kind = "directional" if light.is_directional else ("spot" if light.is_spot else "positional")
        lines.append(f"    GL_LIGHT{index}: {kind}, eye position {tuple(round(v, 4) for v in light.position)}"
                     f", diffuse {tuple(round(v, 3) for v in light.diffuse)}")
    return lines


def summarise(frame) -> str:
    from ...addon.scene.description import describe
    description = describe(frame)
    width, height = description.window_size
    lines = [f"  window {width}x{height}, viewport {description.viewport}, "
             f"clear colour {tuple(round(v, 3) for v in description.clear_color)}",
             f"  viewing transform: {'gluLookAt' if frame.view is not None else 'none (identity)'}"]
    seen = set()
    for batch in description.batches:
        sources = sorted({f"line {s[1]}" for s in batch.sources if s})
        lines.append(f"  batch: {len(batch.triangles)} triangles, "
                     f"{'lit' if batch.setup.lighting else 'unlit'}, "
                     f"{'flat' if batch.shade_model == GL_FLAT else 'smooth'}, "
                     f"{f'fog {FOG_MODE_NAMES[batch.fog.mode]}, ' if batch.fog is not None else ''}"
                     f"{f'blended {_BLEND_NAMES[batch.blend]}, ' if batch.blend is not None else ''}"
                     f"drawn at {', '.join(sources[:4])}"
                     f"{' ...' if len(sources) > 4 else ''}")
        if batch.setup.lighting and id(batch.setup) not in seen:
            seen.add(id(batch.setup))
            lines += _light_lines(batch.setup)
    if description.unlit_primitives:
        count = sum(p.positions.shape[0] for p in description.unlit_primitives)
        lines.append(f"  points and lines: {len(description.unlit_primitives)} primitives, {count} vertices")
    finite = all(np.isfinite(b.eye_positions).all() for b in description.batches)
    lines.append(f"  triangles in all: {sum(len(b.triangles) for b in description.batches)}"
                 f"{'' if finite else ' (some positions are not finite)'}")
    return "\n".join(lines)


def run(args) -> int:
    from ...addon.script.importer import import_script
    from ...addon.script.runtime.interface import ScriptError
    from ...addon.script.c.program import Limits
    limits = Limits(step_budget=args.steps) if args.steps else None
    try:
        result = import_script(args.scene, keys=args.keys, clicks=args.clicks,
                               all_frames=args.frames, limits=limits, approximate=args.approximate)
    except ScriptError as error:
        print_script_error("import", error)
        return 2
    print_warnings("import", result.warnings())
    for entry in result.log:
        if entry.kind != "warning":
            where = f"{entry.position}: " if entry.position else ""
            print(f"{entry.kind}: {where}{entry.text.rstrip()}")
    for number, frame in enumerate(result.frames):
        label = frame.label or ("the frame" if len(result.frames) == 1 else f"frame {number}")
        print(f"{args.scene} — {label}:")
        print(summarise(frame))
    return 0
