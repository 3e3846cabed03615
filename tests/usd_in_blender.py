"""Run in a bpy process by tests/test_usd_blender.py: Blender's own pxr reads or writes a file.

    python usd_in_blender.py read-table FILE   -> JSON {"version": [...], "bits": {name: [uint32...]}}
    python usd_in_blender.py write-table JSON USD
    python usd_in_blender.py read-scene FILE   -> JSON {"version": [...], "setups": n, "triangles": n}
    python usd_in_blender.py write-scene SCRIPT USD
    python usd_in_blender.py validate FILE     -> JSON {"version": [...], "problems": [...]}
"""
from __future__ import annotations

import json
import sys

import bpy  # noqa: F401 (Blender's build of USD is loaded with it)
import numpy as np

from legacy_gl.addon.materials.normalised_json import read_table as read_json
from legacy_gl.addon.usd.pxr_modules import version
from legacy_gl.addon.usd.scene_usd import read_scene, write_scene
from legacy_gl.addon.usd.table_usd import read_table, write_table
from legacy_gl.addon.usd.validation import validation_errors
from legacy_gl.operators.usd_pxr import blender_usd


def _bits(entry) -> list[int]:
    faces = [entry.front, entry.back_material]
    values = [v for face in faces for colour in ("ambient", "diffuse", "specular", "emission")
              for v in getattr(face, colour)] + [face.shininess for face in faces]
    return np.array(values, dtype=np.float32).view(np.uint32).tolist()


def main(command: str, *paths: str) -> dict:
    usd = blender_usd()
    answer = {"version": list(version(usd)), "pxr": usd.package.__file__}
    if command == "read-table":
        table = read_table(paths[0], usd=usd)
        answer["bits"] = {entry.name: _bits(entry) for entry in table.entries}
        answer["problems"] = [str(p) for p in table.problems]
    elif command == "write-table":
        write_table(read_json(paths[0]), paths[1], usd=usd)
    elif command == "read-scene":
        from legacy_gl.addon.scene.description import describe
        frame, name = read_scene(paths[0], usd=usd)
        description = describe(frame)
        answer.update(name=name, batches=len(description.batches),
                      triangles=sum(len(b.triangles) for b in description.batches))
    elif command == "write-scene":
        from legacy_gl.addon.script.importer import import_script
        write_scene(import_script(paths[0]).frame, paths[1], "scene.c", usd=usd)
    elif command == "validate":
        answer["problems"] = validation_errors(usd, paths[0])
    return answer


if __name__ == "__main__":
    print("RESULT " + json.dumps(main(*sys.argv[1:])))
