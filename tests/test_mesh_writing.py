"""The meshes an import writes (``scene_builder._write_mesh``) are whole as Blender checks them.

The mesh writer sets positions, corners, faces and edges from whole arrays and skips
``Mesh.validate`` (seconds at a million triangles): so Blender's own validation must find
nothing to fix in what it writes, its edges must be the sides of its triangles, each corner's
edge the side that starts at it, and the corner data must arrive unchanged. A coordinate that
is not finite is still zeroed, as validate does.
"""
from __future__ import annotations

from pathlib import Path

import bpy
import numpy as np
import pytest

from legacy_gl.addon.blender_contract import LIT_ATTRIBUTE, NORMAL_ATTRIBUTE, POSITION_ATTRIBUTE
from legacy_gl.addon.scene.corner_data import CornerData, corner_data
from legacy_gl.addon.scene.description import describe
from legacy_gl.addon.script.importer import import_script
from legacy_gl.operators import pipeline, scene_builder

ROOT = Path(__file__).resolve().parents[1]
SCENES = [ROOT / "examples" / "light.c", ROOT / "tests" / "scenes" / "clipsphere.c",
          ROOT / "tests" / "scenes" / "primitives.c"]


def _read(collection, key: str, width: int, dtype) -> np.ndarray:
    values = np.zeros(len(collection) * width, dtype=dtype)
    collection.foreach_get(key, values)
    return values.reshape(-1, width) if width > 1 else values


def _corner_values(mesh, name: str, key: str, width: int) -> np.ndarray:
    """An attribute per corner: a point attribute (shared points) read at each corner's point."""
    attribute = mesh.attributes[name]
    values = _read(attribute.data, key, width, np.float32)
    return values[_read(mesh.loops, "vertex_index", 1, np.int32)] if attribute.domain == "POINT" else values


@pytest.mark.parametrize("path", SCENES, ids=lambda p: p.stem)
@pytest.mark.parametrize("flat", [False, True], ids=["gouraud", "flat"])
def test_written_meshes_need_no_validation(path, flat):
    pipeline.empty_file()
    description = describe(import_script(str(path), approximate=True).frame)
    written = 0
    for index, batch in enumerate(description.batches):
        corners = corner_data(batch, description, flat=flat)
        if corners.triangle_count == 0:
            continue
        mesh = bpy.data.meshes.new(f"batch {index}")
        scene_builder._write_mesh(mesh, corners)
        count = corners.triangle_count
        # A point per corner, or (Gouraud, corner_data.shared_points) one per GL vertex used.
        points = 3 * count if corners.corner_points is None else len(np.unique(corners.corner_points))
        assert corners.point_count == points and (flat or corners.corner_points is not None
                                                  or batch.clip_sources is not None)
        assert (len(mesh.vertices), len(mesh.loops), len(mesh.polygons)) == (points, 3 * count, count)
        # Each triangle's sides, and the side from each corner to the next corner of its triangle.
        loops = _read(mesh.loops, "vertex_index", 1, np.int32).reshape(-1, 3)
        sides = np.sort(np.stack([loops, np.roll(loops, -1, axis=1)], axis=2).reshape(-1, 2), axis=1)
        edges = np.sort(_read(mesh.edges, "vertices", 2, np.int32), axis=1)
        assert np.array_equal(np.unique(edges, axis=0), np.unique(sides, axis=0))
        assert len(np.unique(edges, axis=0)) == len(edges)  # each side once
        corner_edges = _read(mesh.loops, "edge_index", 1, np.int32)
        assert np.array_equal(edges[corner_edges], sides)
        assert _read(mesh.edges, "select", 1, bool).all()
        # The corner data arrive as float32, unchanged.
        corner_points = _read(mesh.loops, "vertex_index", 1, np.int32)
        np.testing.assert_array_equal(_read(mesh.vertices, "co", 3, np.float32)[corner_points],
                                      corners.positions.astype(np.float32))
        np.testing.assert_array_equal(_corner_values(mesh, NORMAL_ATTRIBUTE, "vector", 3),
                                      corners.normals.astype(np.float32))
        np.testing.assert_array_equal(_corner_values(mesh, POSITION_ATTRIBUTE, "vector", 3),
                                      corners.lit_positions.astype(np.float32))
        np.testing.assert_array_equal(_corner_values(mesh, LIT_ATTRIBUTE, "color", 4),
                                      corners.lit.astype(np.float32))
        # Blender's own check finds nothing to fix (it returns whether it changed the mesh).
        assert not mesh.validate(verbose=False, clean_customdata=False)
        written += 1
    assert written


def test_a_position_that_is_not_finite_is_zeroed_as_validate_does():
    pipeline.empty_file()
    positions = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0],
                          [np.inf, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, np.nan]])
    colours = np.ones((6, 4))
    corners = CornerData(positions=positions, lit_positions=positions, normals=np.zeros((6, 3)), colors=colours,
                         lit=colours, lit_back=None, triangle_count=2)
    mesh = bpy.data.meshes.new("not finite")
    scene_builder._write_mesh(mesh, corners)
    written = _read(mesh.vertices, "co", 3, np.float32)
    expected = np.where(np.isfinite(positions), positions, 0.0)  # validate zeroes each such coordinate
    np.testing.assert_array_equal(written, expected.astype(np.float32))
    assert not mesh.validate(verbose=False, clean_customdata=False)
