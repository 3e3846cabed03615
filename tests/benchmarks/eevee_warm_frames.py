"""EEVEE's warm frame, settings alternating frame by frame in one process, and where it goes.

Not collected by pytest (run it directly):

    .venv/bin/python tests/benchmarks/eevee_warm_frames.py [--variants A,B,...] [--rounds 6]
        [--method gouraud_gn] [--size 500x500] [--sizes 100x100,200x200,...] [--perf FILE]

On a shared machine the load drifts over a minute; rendering the variants in turn (A B C A B C
...) after one first frame spreads that drift over all of them alike. Each frame's wall clock
and this process's CPU time (every thread: llvmpipe rasterises on threads of its own) are
recorded; the table gives medians over the rounds and whether every frame of a variant has
the first frame's pixels exactly. Variants are those of ``eevee_settings.py`` that are scene
settings (not preferences); ``--sizes`` times the baseline at each size instead.

``--perf FILE`` runs ``perf record -g`` on this process over the warm frames alone.
"""
from __future__ import annotations

import argparse
import os
import signal
import statistics
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import eevee_settings  # noqa: E402


def main() -> None:
    import bpy
    import numpy as np

    from legacy_gl.addon.reference import images
    from legacy_gl.cli.bench import blender_worker
    from legacy_gl.operators import render_settings
    from legacy_gl.operators.pipeline import blender_stdout_silenced, empty_file

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--variants", default="baseline")
    parser.add_argument("--rounds", type=int, default=6)
    parser.add_argument("--method", default="gouraud_gn")
    parser.add_argument("--size", default="500x500")
    parser.add_argument("--sizes")
    parser.add_argument("--out", default="/tmp/eevee-warm-frames")
    parser.add_argument("--perf")
    arguments = parser.parse_args()

    def size_of(text):
        return tuple(int(v) for v in text.split("x"))

    if arguments.sizes:
        cases = [(f"baseline {text}", "baseline", size_of(text)) for text in arguments.sizes.split(",")]
    else:
        cases = [(name, name, size_of(arguments.size)) for name in arguments.variants.split(",")]
    out = Path(arguments.out)
    out.mkdir(parents=True, exist_ok=True)
    empty_file()
    scene = bpy.context.scene
    script = str(eevee_settings.LIGHT_C)
    description, _, _ = blender_worker.describe_scene({"script": script})
    blender_worker.build(scene, description, script, arguments.method)
    bpy.context.view_layer.update()

    def render(case, frame):
        label, variant, size = case
        render_settings.configure_colour_management(scene)
        render_settings.configure_engine(scene, "eevee")
        world = scene.world
        probe_resolution = world.probe_resolution if world is not None else None
        eevee_settings.variant(variant)[0](scene)
        scene.render.resolution_x, scene.render.resolution_y = size
        png = out / f"{label.replace(' ', '-')}-{frame}.png"
        scene.render.filepath = str(png)
        wall, used = time.perf_counter(), time.process_time()
        with blender_stdout_silenced():
            bpy.ops.render.render(write_still=True, scene=scene.name)
        result = time.perf_counter() - wall, time.process_time() - used
        scene.world = world  # a variant that replaced or changed the world gives it back
        if world is not None:
            world.probe_resolution = probe_resolution
        return result, images.read_image(str(png))

    started = time.perf_counter()
    render(cases[0], "first")
    print(f"first frame {time.perf_counter() - started:.2f} s", flush=True)
    perf = None
    if arguments.perf:
        perf = subprocess.Popen(["perf", "record", "-F", "400", "-g", "-o", arguments.perf, "-p", str(os.getpid())],
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(1.0)
    times = {case[0]: [] for case in cases}
    pixels = {}
    agree = {case[0]: True for case in cases}
    for frame in range(arguments.rounds):
        for case in cases:
            seconds, image = render(case, frame)
            times[case[0]].append(seconds)
            first = pixels.setdefault(case[0], image)
            agree[case[0]] &= bool(np.array_equal(first, image))
    if perf is not None:
        perf.send_signal(signal.SIGINT)
        perf.wait(timeout=60)
    baseline = pixels[cases[0][0]]
    print("\n| variant | warm frame, wall (CPU), median | frames | same pixels as the first variant |")
    print("| --- | --- | --- | --- |")
    for label, values in times.items():
        wall = statistics.median(v[0] for v in values)
        cpu = statistics.median(v[1] for v in values)
        same = (np.array_equal(pixels[label], baseline) if pixels[label].shape == baseline.shape else "other size")
        print(f"| {label} | {wall:.3f} s ({cpu:.3f} s) | {len(values)} | "
              f"{'yes' if same is True else same if same == 'other size' else 'no'}"
              f"{'' if agree[label] else ' (its frames differ among themselves)'} |")
    print(f"load average {os.getloadavg()[0]:.1f}")


if __name__ == "__main__":
    main()
