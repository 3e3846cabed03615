"""A batch's triangles, and the frame's points and lines, as UsdGeom Meshes.

Every triangle owns its three corners (as GL rasterises them); face-varying normals and the
baked GL-exact lighting as ``primvars:displayColor``/``displayOpacity`` (the side GL shows from
its camera) for any viewer; the corner data a GL-exact rebuild reads as ``primvars:legacygl:*``
and the drawing order as ``legacygl:drawOrder`` (per face). Points and lines are the thin quads
the Blender build draws (``line_geometry``).
"""
from __future__ import annotations

import numpy as np

from ..gl.enums import GL_CW, GL_FLAT, GL_FRONT, GL_FRONT_AND_BACK
from ..scene.description import SceneDescription
from ..scene.line_geometry import line_and_point_corners
from .prim_values import face_varying, vt_array
from .schema import attribute


def write_mesh(usd, stage, path, batch, description, corners, material, facing_front: np.ndarray,
                draw_order: np.ndarray):
    mesh = usd.UsdGeom.Mesh.Define(stage, path)
    prim = mesh.GetPrim()
    count = corners.triangle_count
    points = corners.positions.astype(np.float32)
    mesh.CreatePointsAttr(vt_array(usd, "Vec3fArray", points))
    mesh.CreateFaceVertexCountsAttr(vt_array(usd, "IntArray", np.full(count, 3, dtype=np.int32)))
    mesh.CreateFaceVertexIndicesAttr(vt_array(usd, "IntArray", np.arange(3 * count, dtype=np.int32)))
    mesh.CreateExtentAttr(usd.Vt.Vec3fArray([usd.Gf.Vec3f(*map(float, points.min(axis=0))),
                                             usd.Gf.Vec3f(*map(float, points.max(axis=0)))]))
    mesh.CreateSubdivisionSchemeAttr(usd.UsdGeom.Tokens.none)
    mesh.CreateDoubleSidedAttr(True)   # GL draws both faces of what it does not cull (culled faces are left out)
    mesh.CreateOrientationAttr(usd.UsdGeom.Tokens.leftHanded if batch.front_face == GL_CW
                               else usd.UsdGeom.Tokens.rightHanded)
    mesh.CreateNormalsAttr(vt_array(usd, "Vec3fArray", corners.normals.astype(np.float32)))
    mesh.SetNormalsInterpolation(usd.UsdGeom.Tokens.faceVarying)
    # The side GL shows from its camera: the back colour on back-facing triangles (two-sided).
    shown = corners.lit
    if corners.lit_back is not None:
        shown = np.where(np.repeat(facing_front, 3)[:, None], corners.lit, corners.lit_back)
    shown = np.clip(shown, 0.0, 1.0)
    types = usd.Sdf.ValueTypeNames
    face_varying(usd, prim, "displayColor", types.Color3fArray, vt_array(usd, "Vec3fArray", shown[:, :3].astype(np.float32)))
    face_varying(usd, prim, "displayOpacity", types.FloatArray, vt_array(usd, "FloatArray", shown[:, 3].astype(np.float32)))
    # Ours, exact (double where the importer computes in float64).
    face_varying(usd, prim, "legacygl:litPosition", types.Double3Array, vt_array(usd, "Vec3dArray", corners.lit_positions))
    face_varying(usd, prim, "legacygl:color", types.Double4Array, vt_array(usd, "Vec4dArray", corners.colors))
    face_varying(usd, prim, "legacygl:lit", types.Double4Array, vt_array(usd, "Vec4dArray", corners.lit))
    if corners.lit_back is not None:
        face_varying(usd, prim, "legacygl:litBack", types.Double4Array, vt_array(usd, "Vec4dArray", corners.lit_back))
    if corners.inverse_w is not None:
        face_varying(usd, prim, "legacygl:inverseW", types.DoubleArray, vt_array(usd, "DoubleArray", corners.inverse_w))
    if corners.clip_sources is not None:
        face_varying(usd, prim, "legacygl:clipSources", types.Int3Array,
                      vt_array(usd, "Vec3iArray", corners.clip_sources.astype(np.int32)))
        face_varying(usd, prim, "legacygl:clipWeights", types.Double3Array, vt_array(usd, "Vec3dArray", corners.clip_weights))
    for name, values in (corners.materials or {}).items():
        values = np.asarray(values, dtype=np.float64)
        kind = {1: "DoubleArray", 4: "Vec4dArray"}[1 if values.ndim == 1 else values.shape[1]]
        type_name = types.DoubleArray if values.ndim == 1 else types.Double4Array
        face_varying(usd, prim, f"legacygl:material:{name}", type_name, vt_array(usd, kind, values))
    usd.UsdGeom.PrimvarsAPI(prim).CreatePrimvar("legacygl:drawOrder", types.IntArray,
                                                usd.UsdGeom.Tokens.uniform).Set(
        vt_array(usd, "IntArray", draw_order.astype(np.int32)))
    for name, type_name, value in (
            ("shadeModel", types.Token, "flat" if batch.shade_model == GL_FLAT else "smooth"),
            ("frontFace", types.Token, "cw" if batch.front_face == GL_CW else "ccw"),
            ("cullFace", types.Token, {None: "none", GL_FRONT: "front", GL_FRONT_AND_BACK: "front_and_back"}.get(
                batch.cull_face, "back")),
            ("depthTest", types.Bool, bool(batch.depth_test)),
            ("drawnAt", types.StringArray, [":".join(map(str, s)) for s in batch.sources if s])):
        prim.CreateAttribute(attribute(name), type_name, custom=True).Set(value)
    usd.UsdShade.MaterialBindingAPI.Apply(prim).Bind(material)
    return mesh


def write_points_and_lines(usd, stage, path, description: SceneDescription, depths) -> None:
    """Points and lines as the thin quads the Blender build draws (one pixel across, from GL's
    camera; ``line_geometry``), coloured by displayColor as GL lit (or did not light) them."""
    positions, colours = [], []
    for primitive in description.unlit_primitives:
        corners = line_and_point_corners(primitive, description, depths.unlit_depths.get(id(primitive)))
        if corners is not None:
            positions.append(corners[0])
            colours.append(corners[1])
    if not positions:
        return
    points = np.concatenate(positions).astype(np.float32)
    shown = np.clip(np.concatenate(colours), 0.0, 1.0)
    mesh = usd.UsdGeom.Mesh.Define(stage, path)
    count = len(points) // 3
    mesh.CreatePointsAttr(vt_array(usd, "Vec3fArray", points))
    mesh.CreateFaceVertexCountsAttr(vt_array(usd, "IntArray", np.full(count, 3, dtype=np.int32)))
    mesh.CreateFaceVertexIndicesAttr(vt_array(usd, "IntArray", np.arange(3 * count, dtype=np.int32)))
    mesh.CreateExtentAttr(usd.Vt.Vec3fArray([usd.Gf.Vec3f(*map(float, points.min(axis=0))),
                                             usd.Gf.Vec3f(*map(float, points.max(axis=0)))]))
    mesh.CreateSubdivisionSchemeAttr(usd.UsdGeom.Tokens.none)
    mesh.CreateDoubleSidedAttr(True)
    types = usd.Sdf.ValueTypeNames
    face_varying(usd, mesh.GetPrim(), "displayColor", types.Color3fArray,
                  vt_array(usd, "Vec3fArray", shown[:, :3].astype(np.float32)))
    face_varying(usd, mesh.GetPrim(), "displayOpacity", types.FloatArray,
                  vt_array(usd, "FloatArray", shown[:, 3].astype(np.float32)))
    mesh.GetPrim().CreateAttribute(attribute("drawn"), types.Token, custom=True).Set("pointsAndLines")
