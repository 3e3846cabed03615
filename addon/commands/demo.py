"""``./legacygl demo``: the main job on the bundled example.

Until the Blender side lands, the demo renders examples/light.c through the Mesa
reference and checks the lighting core against Mesa's own lit vertex colours
for a sample of random GL states."""
from __future__ import annotations

import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "examples" / "light.c"


def add_arguments(parser) -> None:
    parser.add_argument("-o", "--output", type=Path, default=ROOT / "out" / "demo",
                        help="folder for the demo's images (default: out/demo)")
    parser.add_argument("--states", type=int, default=500,
                        help="random GL states to check the lighting core on (default: 500)")


def run(args) -> int:
    from ..reference import harness, images
    from ..reference.feedback import MesaReplay
    from ..reference.agreement import compare_random_states

    args.output.mkdir(parents=True, exist_ok=True)
    started = time.perf_counter()
    frame = harness.render_reference(EXAMPLE)
    target = args.output / "light_mesa.png"
    images.write_png(target, frame)
    print(f"Mesa's frame of {EXAMPLE.relative_to(ROOT)}: {target} "
          f"({frame.shape[1]}x{frame.shape[0]}, {time.perf_counter() - started:.2f} s)")

    with MesaReplay() as mesa:
        report = compare_random_states(mesa, np.random.default_rng(2024), args.states)
    print(report.summary())
    return 0
