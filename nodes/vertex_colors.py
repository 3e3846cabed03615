"""Per-vertex colours by the numpy core: ``equation.light_vertices`` writes ``gl_lit``.

The alternative to the geometry-nodes group (``equation_group.vertex_group``): it
reads the mesh's corner attributes, lights them in float64 in the camera's eye
space with the setup rebuilt from the Blender data, and writes ``gl_lit`` (and
``gl_lit_back`` with two-sided lighting). The separate specular colour is added to
the primary after both are clamped; the renderer's interpolation of the sum equals
GL's sum of the interpolated colours, and the output clamps it.

The mesh is in world space (its object's transform is identity), as the scene builder
writes it. Where its lighting inputs are on points (corners of one GL vertex sharing a point),
they are read at each corner's point and the lit colours go back onto the points. Flat shading reads the provoking vertex's position from a ``gl_position``
corner attribute where the mesh has one. Corners made by user clip planes mix the lit
colours of the corners ``gl_clip_source_0..2`` by ``gl_clip_weights`` (corner_data.py).
"""
from __future__ import annotations

from dataclasses import replace
from types import SimpleNamespace

import bpy
import numpy as np

from ..addon.blender_contract import (CLIP_SOURCE_ATTRIBUTES, CLIP_WEIGHTS_ATTRIBUTE, COLOR_ATTRIBUTE,
                                      INVERSE_W_ATTRIBUTE, LIT_ATTRIBUTE, LIT_ATTRIBUTES, LIT_BACK_ATTRIBUTE,
                                      MATERIAL_SIDES,
                                      NORMAL_ATTRIBUTE, OVER_W_SUFFIX, POSITION_ATTRIBUTE, corner_material_attribute)
from ..addon.gl.state import Material
from ..addon.lighting.equation import light_vertices
from ..addon.scene.corner_data import with_secondary
from ..addon.scene.corner_materials import COLOUR_TERMS
from .blender_setup import eye_from_world, lighting_setup


class MeshAttributeError(ValueError):
    pass


def _corner_points(mesh: bpy.types.Mesh) -> np.ndarray:
    points = np.empty(len(mesh.loops), dtype=np.int32)
    layer = mesh.attributes.get(".corner_vert")
    if layer is not None:  # the attribute reads at memory speed; MeshLoop.vertex_index item by item
        layer.data.foreach_get("value", points)
    else:
        mesh.loops.foreach_get("vertex_index", points)
    return points


def _corner_attribute(mesh: bpy.types.Mesh, name: str, width: int, field: str,
                      corners: np.ndarray | None = None, points: np.ndarray | None = None) -> np.ndarray | None:
    """Per corner: a corner attribute as it is, a point attribute (corners of one GL vertex
    sharing a point, corner_data.shared_points) as each corner's point's value; with
    ``corners`` (indices) at those corners only (``points``: the mesh's corner → point map,
    read once by the caller)."""
    attribute = mesh.attributes.get(name)
    if attribute is None:
        return None
    if attribute.domain not in ("CORNER", "POINT"):
        raise MeshAttributeError(f"mesh {mesh.name!r}: attribute {name!r} must be on face corners or points, "
                                 f"not {attribute.domain}")
    values = np.empty(len(attribute.data) * width, dtype=np.float32)
    attribute.data.foreach_get(field, values)
    values = values.reshape(-1, width)
    if attribute.domain == "POINT":
        points = _corner_points(mesh) if points is None else points
        picked = points if corners is None else points[corners]
    else:
        picked = corners
    return (values if picked is None else values[picked]).astype(np.float64)


def lighting_domain(mesh: bpy.types.Mesh) -> str:
    """Where the lit colours go: POINT where every GL input of the mesh is on points (the
    builder's shared points), so each point is lit once; else CORNER (an input written per
    corner later, say a table's face colours, makes the corners of a point differ)."""
    normal = mesh.attributes.get(NORMAL_ATTRIBUTE)
    if normal is None or normal.domain != "POINT":
        return "CORNER"
    inputs = [attribute for attribute in mesh.attributes
              if attribute.name.startswith("gl_") and attribute.name not in LIT_ATTRIBUTES]
    return "POINT" if all(attribute.domain == "POINT" for attribute in inputs) else "CORNER"


def corner_mask(obj: bpy.types.Object, material: bpy.types.Material) -> np.ndarray:
    """The corners of the faces that use ``material``."""
    mesh = obj.data
    slots = [i for i, slot in enumerate(obj.material_slots) if slot.material == material]
    layer = mesh.attributes.get("material_index")
    if layer is None:  # no face has another slot than the first
        return np.full(len(mesh.loops), 0 in slots)
    indices = np.empty(len(mesh.polygons), dtype=np.int32)
    layer.data.foreach_get("value", indices)
    chosen = np.isin(indices, slots)
    if chosen.all():   # (MeshPolygon.loop_total reads item by item: only where faces differ)
        return np.ones(len(mesh.loops), dtype=bool)
    totals = np.empty(len(mesh.polygons), dtype=np.int32)
    mesh.polygons.foreach_get("loop_total", totals)
    return np.repeat(chosen, totals)


def _ensure_color_attribute(mesh: bpy.types.Mesh, name: str, domain: str = "CORNER"):
    attribute = mesh.attributes.get(name)
    if attribute is not None and (attribute.domain != domain or attribute.data_type != "FLOAT_COLOR"):
        mesh.attributes.remove(attribute)
        attribute = None
    if attribute is None:
        attribute = mesh.attributes.new(name, "FLOAT_COLOR", domain)
    return attribute


def _corner_materials(mesh: bpy.types.Mesh, mask: np.ndarray) -> np.ndarray:
    """(C, 28) each corner's front and back material (RGB terms, alpha, shininess) from the
    ``gl_front_*`` / ``gl_back_*`` attributes (addon/scene/corner_materials.py)."""
    columns = []
    for side in MATERIAL_SIDES:
        for term in COLOUR_TERMS:
            name = corner_material_attribute(side, term)
            values = _corner_attribute(mesh, name, 3, "vector")
            if values is None:
                raise MeshAttributeError(f"mesh {mesh.name!r}: no {name!r} corner attribute "
                                         f"for its per-corner material")
            columns.append(values[mask])
        for value in ("alpha", "shininess"):
            name = corner_material_attribute(side, value)
            values = _corner_attribute(mesh, name, 1, "value")
            if values is None:
                raise MeshAttributeError(f"mesh {mesh.name!r}: no {name!r} corner attribute "
                                         f"for its per-corner material")
            columns.append(values[mask])
    return np.concatenate(columns, axis=1)


def _material_from_row(row: np.ndarray, offset: int) -> Material:
    terms = {term: tuple(row[offset + 3 * i: offset + 3 * i + 3]) for i, term in enumerate(COLOUR_TERMS)}
    alpha, shininess = row[offset + 12], row[offset + 13]
    return Material(ambient=terms["ambient"] + (1.0,), diffuse=terms["diffuse"] + (float(alpha),),
                    specular=terms["specular"] + (1.0,), emission=terms["emission"] + (1.0,),
                    shininess=float(shininess))


def _light(setup, mesh, mask, eye_positions, eye_normals, colors, dtype, per_corner: bool):
    """``light_vertices`` for the corners; with a per-corner material, once per distinct material."""
    if not per_corner:
        return _light_in_blocks(setup, eye_positions, eye_normals, colors, dtype)
    materials = _corner_materials(mesh, mask)
    distinct, which = np.unique(materials, axis=0, return_inverse=True)
    which = which.reshape(-1)
    parts = {}
    for index, row in enumerate(distinct):
        rows = np.flatnonzero(which == index)
        corner_setup = replace(setup, front=_material_from_row(row, 0), back=_material_from_row(row, 14))
        parts[index] = (rows, light_vertices(corner_setup, eye_positions[rows], eye_normals[rows], colors[rows],
                                             dtype=dtype))
    return _merged(parts, len(materials))


LIGHTING_BLOCK = 1 << 16  # rows lit at a time: each light's temporaries stay in the caches


def _light_in_blocks(setup, eye_positions, eye_normals, colors, dtype):
    """``light_vertices`` over blocks of rows (each row is lit on its own, so the result is the
    same; a million rows at once spend most of their time moving temporaries through memory)."""
    count = len(eye_positions)
    if count <= LIGHTING_BLOCK:
        return light_vertices(setup, eye_positions, eye_normals, colors, dtype=dtype)
    parts = {index: (np.arange(start, min(start + LIGHTING_BLOCK, count)),
                     light_vertices(setup, eye_positions[start:start + LIGHTING_BLOCK],
                                    eye_normals[start:start + LIGHTING_BLOCK],
                                    colors[start:start + LIGHTING_BLOCK], dtype=dtype))
             for index, start in enumerate(range(0, count, LIGHTING_BLOCK))}
    return _merged(parts, count)


def _merged(parts: dict, count: int):
    """The per-material parts ({index: (rows, LitColors)}) as one result with LitColors' fields."""
    fields = {}
    for name in ("front", "front_secondary", "back", "back_secondary"):
        first = next(iter(parts.values()))[1]
        if getattr(first, name) is None:
            fields[name] = None
            continue
        merged = np.zeros((count, getattr(first, name).shape[1]))
        for rows, lit in parts.values():
            merged[rows] = getattr(lit, name)
        fields[name] = merged
    return SimpleNamespace(**fields)


def corner_colors(obj: bpy.types.Object, material: bpy.types.Material, camera: bpy.types.Object,
                  dtype=np.float64) -> tuple[np.ndarray, np.ndarray | None, np.ndarray]:
    """(front RGBA, back RGBA or None, corners) for the corners of ``material``'s faces
    (``corners``: their indices; where the mesh lights points, one corner per point, as the
    corners of a point agree, so that each point is lit once)."""
    mesh = obj.data
    points = _corner_points(mesh)
    mask = np.flatnonzero(corner_mask(obj, material))
    if lighting_domain(mesh) == "POINT":
        _, first = np.unique(points[mask], return_index=True)
        mask = mask[np.sort(first)]
    normals = _corner_attribute(mesh, NORMAL_ATTRIBUTE, 3, "vector", mask, points)
    if normals is None:
        raise MeshAttributeError(f"mesh {mesh.name!r}: no {NORMAL_ATTRIBUTE!r} corner attribute to light")
    colors = _corner_attribute(mesh, COLOR_ATTRIBUTE, 4, "color", mask, points)
    if colors is None:
        colors = np.ones((len(mask), 4))
    positions = _corner_attribute(mesh, POSITION_ATTRIBUTE, 3, "vector", mask, points)
    if positions is None:
        vertices = np.empty(len(mesh.vertices) * 3, dtype=np.float32)
        mesh.vertices.foreach_get("co", vertices)
        positions = vertices.reshape(-1, 3).astype(np.float64)[points[mask]]
    setup, _ = lighting_setup(material, camera)
    if not setup.lighting:
        return np.clip(colors, 0.0, 1.0), None, mask
    eye = eye_from_world(camera)
    eye_positions = np.concatenate([positions, np.ones((len(mask), 1))], axis=1) @ eye.T
    eye_normals = normals @ eye[:3, :3].T
    if setup.normalize:
        length = np.linalg.norm(eye_normals, axis=1, keepdims=True)
        eye_normals = np.where(length > 0, eye_normals / np.where(length > 0, length, 1), 0)
    lit = _light(setup, mesh, mask, eye_positions, eye_normals, colors, dtype,
                 per_corner=material.legacy_gl.material_per_corner)
    front = with_secondary(lit.front, lit.front_secondary)
    back = None if lit.back is None else with_secondary(lit.back, lit.back_secondary)
    mixing = _clip_mixing(mesh)
    if mixing is not None:
        front = _mixed(front, mask, *mixing)
        back = None if back is None else _mixed(back, mask, *mixing)
    return front, back, mask


def _clip_mixing(mesh: bpy.types.Mesh) -> tuple[np.ndarray, np.ndarray] | None:
    """(C, 3) source corners and (C, 3) weights of a mesh holding clipped corners, or None."""
    weights = _corner_attribute(mesh, CLIP_WEIGHTS_ATTRIBUTE, 3, "vector")
    if weights is None:
        return None
    sources = np.empty((len(mesh.loops), 3), dtype=np.int32)
    for k, name in enumerate(CLIP_SOURCE_ATTRIBUTES):
        attribute = mesh.attributes.get(name)
        if attribute is None or attribute.domain != "CORNER":
            raise MeshAttributeError(f"mesh {mesh.name!r}: no {name!r} corner attribute for its clipped corners")
        column = np.empty(len(mesh.loops), dtype=np.int32)
        attribute.data.foreach_get("value", column)
        sources[:, k] = column
    return sources, weights


def _mixed(values: np.ndarray, corners: np.ndarray, sources: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """The lit corners' colours mixed from their source corners' (sources among the lit ones;
    ``sources`` and ``weights`` are per corner of the mesh)."""
    full = np.zeros((len(sources), values.shape[1]))
    full[corners] = values
    return np.einsum("cj,cjk->ck", weights[corners], full[sources[corners]])


def write_corner_colors(obj: bpy.types.Object, material: bpy.types.Material, camera: bpy.types.Object) -> None:
    """Light ``material``'s corners of ``obj`` and store them in gl_lit (and gl_lit_back)."""
    mesh = obj.data
    front, back, mask = corner_colors(obj, material, camera)
    outputs = [(LIT_ATTRIBUTE, front), (LIT_BACK_ATTRIBUTE, back)]
    inverse_w = _corner_attribute(mesh, INVERSE_W_ATTRIBUTE, 1, "value")
    if inverse_w is not None:  # vertices of w != 1: GL's interpolation needs colour / w too
        outputs += [(name + OVER_W_SUFFIX, None if values is None else values * inverse_w[mask])
                    for name, values in outputs]
    domain = lighting_domain(mesh)
    # On points, each lit corner's colour goes to its point (one corner per point was lit).
    targets = _corner_points(mesh)[mask] if domain == "POINT" else mask
    for name, values in outputs:
        if values is None:
            continue
        attribute = _ensure_color_attribute(mesh, name, domain)
        stored = np.empty(len(attribute.data) * 4, dtype=np.float32)
        attribute.data.foreach_get("color", stored)
        stored = stored.reshape(-1, 4)
        stored[targets] = values
        attribute.data.foreach_set("color", stored.ravel())
    mesh.update()
