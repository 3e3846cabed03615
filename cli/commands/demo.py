"""``./legacygl demo``: examples/light.c rendered by Blender beside Mesa's own frame.

The script is interpreted, built into a Blender scene and rendered (Cycles and
EEVEE, GL-exact shading); Mesa renders the unmodified program. Written to
out/demo/: ``light_mesa.png``, ``light_<engine>.png``, ``light_<engine>_side_by_side.png``
(Blender left, Mesa right) and ``light_<engine>_difference.png`` (|Blender − Mesa| × 32,
silhouette edges in dark blue), with the per-pixel comparison printed. Last, the
lighting core is checked against Mesa's lit vertex colours over random GL states.
"""
from __future__ import annotations

import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "examples" / "light.c"
ENGINES = ("cycles", "eevee")


def add_arguments(parser) -> None:
    parser.add_argument("-o", "--output", type=Path, default=ROOT / "out" / "demo",
                        help="folder for the demo's images (default: out/demo)")
    parser.add_argument("--engines", default=",".join(ENGINES),
                        help="comma-separated render engines (default: cycles,eevee)")
    parser.add_argument("--states", type=int, default=500,
                        help="random GL states to check the lighting core on (default: 500; 0 skips)")


def _engines(text: str) -> list[str]:
    engines = [name.strip() for name in text.split(",") if name.strip()]
    unknown = [name for name in engines if name not in ENGINES]
    if unknown or not engines:
        raise SystemExit(f"legacygl demo: --engines takes {', '.join(ENGINES)}, not {text!r}")
    return engines


def run(args) -> int:
    from ...addon.reference import compare, harness, images

    engines = _engines(args.engines)
    args.output.mkdir(parents=True, exist_ok=True)
    started = time.perf_counter()
    mesa = harness.render_reference(EXAMPLE)
    images.write_png(args.output / "light_mesa.png", mesa)
    print(f"Mesa (llvmpipe) rendered {EXAMPLE.relative_to(ROOT)}: {args.output / 'light_mesa.png'} "
          f"({mesa.shape[1]}x{mesa.shape[0]}, {time.perf_counter() - started:.2f} s)")

    import bpy

    from ...operators import pipeline, scene_builder
    status = 0
    for engine in engines:
        pipeline.empty_file()
        scene = bpy.context.scene
        started = time.perf_counter()
        scene_builder.import_into(scene, EXAMPLE)
        imported = time.perf_counter() - started
        target = args.output / f"light_{engine}.png"
        seconds = pipeline.render_png(scene, engine, target)
        blender = images.read_png(target)[..., :3]
        error = compare.compare_images(blender, mesa)
        images.write_png(args.output / f"light_{engine}_side_by_side.png", np.concatenate([blender, mesa], axis=1))
        images.write_png(args.output / f"light_{engine}_difference.png", error.difference_image())
        print(f"\nBlender {engine}: {target} (import {imported:.2f} s, render {seconds:.2f} s); "
              f"against Mesa:")
        print("  " + error.summary().replace("\n", "\n  "))
        if error.within_1 < 0.999 or error.mean_abs > 0.1:
            print("  FAILS the GL-exact bar (99.9 % within 1 level, mean at most 0.1)")
            status = 1

    if args.states > 0:
        from ...addon.reference.agreement import compare_random_states
        from ...addon.reference.feedback import MesaReplay
        from ...nodes.setup_lighting import light_setups
        with MesaReplay() as replay:
            report = compare_random_states(replay, np.random.default_rng(2024), args.states, backend=light_setups)
        print("\nLighting core against Mesa's lit vertex colours:")
        print(report.summary())
    return status
