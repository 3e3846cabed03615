"""Mesa's frames timed without process start-up (``timed_frames.c``), and its images of the
shade model each Blender method stands for (GL_FLAT, GL_SMOOTH, the per-fragment reference)."""
from __future__ import annotations

import json
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ...addon.reference import build, harness, images, xdisplay

HERE = Path(__file__).resolve().parent
TIMED_SOURCE = HERE / "timed_frames.c"
TIMED_HEADER = HERE / "timed_frames.h"


@dataclass
class MesaFrames:
    renderer: str
    version: str
    size: tuple[int, int]
    first: float              # seconds, the first display() + glFinish
    frames: list[float]       # seconds, each later display() + glFinish
    image: np.ndarray | None  # uint8 (H, W, 3), the first frame


def _executable(scene: Path, phong: bool) -> Path:
    sources = [scene, TIMED_SOURCE]
    flags = ["-include", str(harness.ONEFRAME_HEADER)]
    headers = [harness.ONEFRAME_HEADER, TIMED_HEADER, *sorted(scene.parent.glob("*.h"))]
    if phong:
        sources.append(harness.PHONG_SOURCE)
        flags += ["-include", str(harness.PHONG_HEADER), "-DGL_GLEXT_PROTOTYPES", "-DBENCH_PHONG"]
        headers.append(harness.PHONG_HEADER)
    flags += ["-include", str(TIMED_HEADER), "-I", str(scene.parent)]
    return build.compile_program(sources, flags, name=scene.stem + ("-timed-phong" if phong else "-timed"),
                                 headers=headers)


def time_frames(scene: Path, keys: str = "", clicks: int = 0, frames: int = 5, shade: str = "",
                size: tuple[int, int] | None = None, lighting: bool = True, phong: bool = False,
                image: bool = True, cull_all: bool = False, timeout: float = 600) -> MesaFrames:
    """Runs ``scene`` once: its first frame (kept as an image when ``image``) and ``frames``
    timed frames. ``shade``: "flat", "smooth" or "" (the program's own glShadeModel);
    ``cull_all``: every polygon culled, so that the frames time the vertices' work alone."""
    scene = Path(scene).resolve()
    executable = _executable(scene, phong)
    env = xdisplay.display_env()
    env.update(LEGACYGL_KEYS=keys, LEGACYGL_CLICKS=str(clicks), BENCH_FRAMES=str(frames), BENCH_SHADE=shade,
               BENCH_SIZE=f"{size[0]}x{size[1]}" if size else "", BENCH_NO_LIGHTING="" if lighting else "1",
               BENCH_CULL_ALL="1" if cull_all else "")
    with tempfile.TemporaryDirectory(prefix="legacygl-bench-") as folder:
        frame_path = Path(folder) / "frame.ppm"
        env["LEGACYGL_OUT"] = str(frame_path) if image else ""
        result = subprocess.run([str(executable)], cwd=scene.parent, env=env, capture_output=True, text=True,
                                timeout=timeout)
        if result.returncode != 0:
            raise RuntimeError(f"{scene.name}: the timed Mesa run failed (status {result.returncode}): "
                               f"{result.stderr.strip()[-2000:]}")
        data = json.loads(result.stdout.strip().splitlines()[-1])
        picture = images.read_ppm(frame_path) if image else None
    return MesaFrames(data["renderer"], data["version"], tuple(data["size"]), data["first"], data["frames"],
                      picture)
