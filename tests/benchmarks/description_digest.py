"""A fingerprint of what the bpy-free pipeline makes of the examples and test scenes, so that a
speed-up can be shown to change nothing (run by hand before and after, then diff):

    .venv/bin/python tests/benchmarks/description_digest.py > before.txt

One line per scene and stage: a SHA-256 over every array (dtype, shape and bytes) and every
setup (by value) of the triangulation of each mode for 0 to 13 vertices, of ``describe``'s
batches (as drawn and as feedback reports them), of the depth plan, and of ``corner_data``
under flat, Gouraud and Phong."""
from __future__ import annotations

import hashlib
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
# (scene, keys, clicks): the examples with the events their tests replay, then our scenes.
SCENES = [(ROOT / "examples" / "light.c", "", 0), (ROOT / "examples" / "movelight.c", "", 3),
          (ROOT / "examples" / "tent.c", "", 0),
          *((path, "", 0) for path in sorted((ROOT / "tests" / "scenes").glob("*.c")))]


class Digest:
    def __init__(self):
        self.hash = hashlib.sha256()

    def add(self, value) -> None:
        if value is None:
            self.hash.update(b"None")
        elif isinstance(value, np.ndarray):
            self.hash.update(f"{value.dtype}{value.shape}".encode())
            self.hash.update(np.ascontiguousarray(value).tobytes())
        elif isinstance(value, dict):
            for key in sorted(value):
                self.add(key)
                self.add(value[key])
        elif isinstance(value, (list, tuple)):
            self.hash.update(f"[{len(value)}".encode())
            for item in value:
                self.add(item)
        else:
            self.hash.update(repr(value).encode())

    def hex(self) -> str:
        return self.hash.hexdigest()[:16]


def batch_digest(batch) -> str:
    digest = Digest()
    for name in ("shade_model", "front_face", "cull_face", "projection", "eye_positions", "eye_normals", "colors",
                 "triangles", "provoking", "depth_test", "draw_order", "sources", "clip_sources", "clip_weights",
                 "clip_weight_slack"):
        digest.add(getattr(batch, name))
    digest.add(batch.setup)
    for setups in (batch.vertex_setups, batch.block_setups):
        add_setups(digest, setups)
    return digest.hex()


def add_setups(digest: Digest, setups: list) -> None:
    """The distinct setups by value, in order of first use, and each vertex's (by identity)."""
    number: dict[int, int] = {}
    for setup in setups:
        if id(setup) not in number:
            number[id(setup)] = len(number)
            digest.add(setup)
    digest.add(np.fromiter((number[id(setup)] for setup in setups), dtype=np.int64, count=len(setups)))


def corner_digest(corners) -> str:
    digest = Digest()
    for name in ("positions", "lit_positions", "normals", "colors", "lit", "lit_back", "triangle_count",
                 "inverse_w", "materials", "clip_sources", "clip_weights"):
        digest.add(getattr(corners, name))
    return digest.hex()


def main() -> None:
    from legacy_gl.addon.scene import triangulate
    from legacy_gl.addon.scene.corner_data import corner_data
    from legacy_gl.addon.scene.description import describe
    from legacy_gl.addon.scene.draw_order import plan_depths
    from legacy_gl.addon.script.importer import import_script

    digest = Digest()
    for mode in range(10):
        for count in range(14):
            digest.add(triangulate.triangulate(mode, count))
            digest.add(triangulate.rasterised_triangles(mode, count))
            digest.add(triangulate.line_segments(mode, count))
    print(f"triangulate {digest.hex()}")
    chosen = sys.argv[1:]  # scene names (all when none), or further .c files
    extra = [(Path(name), "", 0) for name in chosen if name.endswith(".c")]
    for path, keys, clicks in SCENES + extra:
        if chosen and path.stem not in chosen and (path, "", 0) not in extra:
            continue
        frame = import_script(str(path), keys=keys, clicks=clicks, approximate=True).frame
        for label, split in (("drawn", triangulate.rasterised_triangles), ("feedback", triangulate.triangulate)):
            description = describe(frame, split=split)
            batches = " ".join(batch_digest(batch) for batch in description.batches)
            unlit = Digest()
            unlit.add([(p.mode, p.positions, p.normals, p.colors, p.setup_index) for p in description.unlit_primitives])
            unlit.add(description.unlit_draw_order)
            print(f"{path.stem} describe/{label} {batches} unlit {unlit.hex()}")
        description = describe(frame)
        depths = plan_depths(description)
        plan = Digest()
        plan.add(depths.clip_range)
        plan.add([depths.triangle_depths.get(id(batch)) for batch in description.batches])
        print(f"{path.stem} depths {plan.hex()}")
        for mode, flat, per_fragment in (("flat", True, False), ("gouraud", False, False), ("phong", False, True)):
            parts = [corner_digest(corner_data(batch, description, flat=flat,
                                               triangle_depths=depths.triangle_depths.get(id(batch)),
                                               per_fragment=per_fragment))
                     for batch in description.batches]
            print(f"{path.stem} corners/{mode} {' '.join(parts)}")


if __name__ == "__main__":
    main()
