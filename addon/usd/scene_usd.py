"""A converted scene (one frame of a GL program) as a USD stage, and its frame read back.

What other tools draw: one Mesh per batch (every triangle owns its corners, as GL rasterises
them) with face-varying normals and the baked GL-exact lighting as face-varying
``primvars:displayColor``/``displayOpacity`` (the side GL shows from its camera, flat or
Gouraud as the script's glShadeModel says), UsdLux lights, the camera, and per setup a
Material (``material_prims``). What a GL-exact rebuild needs, as ours: the per-corner data
(``primvars:legacygl:*``: where each corner is lit, its current colour, lit front and back
colour, 1/w, clipped corners' sources and weights, per-corner materials), the drawing order
(``legacygl:drawOrder`` per face) and batch state, each light's exact parameters, and the
frame itself as validated JSON (``legacygl:frame``, ``addon/scene/frame_json.py``), from
which the Blender import rebuilds the very description the script gave.
"""
from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import numpy as np

from ..gl.enums import GL_CW, GL_FLAT, GL_FRONT, GL_FRONT_AND_BACK
from ..gl.state import LightingSetup, LightSource
from ..materials.table import SourceLocation, TableError
from ..scene.camera_plan import camera_settings
from ..scene.corner_data import corner_data, front_facing, kept_triangles
from ..scene.description import Frame, SceneDescription, describe
from ..scene.draw_order import plan_depths
from ..scene.frame_json import FrameFormatError, frame_from_json, frame_to_json
from ..scene.light_plan import light_placement
from ..scene.line_geometry import line_and_point_corners
from . import pxr_modules
from .material_prims import MaterialRecord, PrimLocation, is_ours, read_material, write_material
from .schema import LIGHT_ATTRIBUTES, LIGHT_FIELDS, attribute
from .stage_files import new_stage, open_ours, prim_name, save_atomically

_FOCAL_LENGTH = 50.0      # a perspective camera's focal length; only its ratio to the aperture matters
_APERTURE_UNIT = 0.1      # USD's apertures (orthographic) are in tenths of a scene unit


def _matrix(usd, column_major: np.ndarray):
    """Our (4, 4) matrices act on column vectors; Gf's on row vectors."""
    return usd.Gf.Matrix4d(np.asarray(column_major, dtype=np.float64).T.tolist())


def _set_transform(usd, xformable, matrix: np.ndarray) -> None:
    xformable.AddTransformOp().Set(_matrix(usd, matrix))


def setup_identities(frame: Frame) -> list[int]:
    """Which setups of the frame's primitives are one object (describe() groups batches by setup
    identity, which JSON does not keep): each setup's number, first seen first, primitive by primitive."""
    numbers: dict[int, int] = {}
    return [numbers.setdefault(id(setup), len(numbers)) for p in frame.primitives for setup in p.setups]


def with_identities(frame: Frame, identities: list[int] | None) -> Frame:
    """The frame with the setups ``identities`` numbers alike made one object again (None: equal
    setups made one)."""
    flat = [setup for p in frame.primitives for setup in p.setups]
    if identities is None or len(identities) != len(flat):
        identities = None
    shared: dict = {}
    chosen = iter([shared.setdefault(setup if identities is None else identities[i], setup)
                   for i, setup in enumerate(flat)])
    return replace(frame, primitives=[replace(p, setups=[next(chosen) for _ in p.setups]) for p in frame.primitives])


def _rotation_with_minus_z(direction: np.ndarray) -> np.ndarray:
    """A rotation whose -Z axis is ``direction`` (a UsdLux light shines along its -Z)."""
    z = -direction / np.linalg.norm(direction)
    helper = np.array((1.0, 0.0, 0.0)) if abs(z[0]) < 0.9 else np.array((0.0, 1.0, 0.0))
    x = np.cross(helper, z)
    x /= np.linalg.norm(x)
    return np.stack([x, np.cross(z, x), z], axis=1)


def _write_light(usd, stage, path, index: int, light: LightSource, eye_to_world: np.ndarray):
    placement, positional = light_placement(light, eye_to_world)
    colour = np.clip(np.asarray(light.diffuse[:3], dtype=np.float64), 0.0, None)
    brightest = float(colour.max())
    if positional:
        lux = usd.UsdLux.SphereLight.Define(stage, path)
        lux.CreateTreatAsPointAttr(True)
        if light.is_spot:
            direction = eye_to_world[:3, :3] @ np.asarray(light.spot_direction, dtype=np.float64)
            if np.linalg.norm(direction) > 0.0:
                placement[:3, :3] = _rotation_with_minus_z(direction)
            shaping = usd.UsdLux.ShapingAPI.Apply(lux.GetPrim())
            shaping.CreateShapingConeAngleAttr(float(light.spot_cutoff))
    else:
        lux = usd.UsdLux.DistantLight.Define(stage, path)
    lux.CreateColorAttr(usd.Gf.Vec3f(*(colour / brightest if brightest > 0 else (1.0, 1.0, 1.0))))
    lux.CreateIntensityAttr(brightest)
    _set_transform(usd, lux, placement)
    prim = lux.GetPrim()
    for name, type_name in LIGHT_ATTRIBUTES.items():
        value = index if name == "index" else getattr(light, LIGHT_FIELDS[name])
        sdf_type = getattr(usd.Sdf.ValueTypeNames, type_name[0].upper() + type_name[1:])
        if isinstance(value, tuple):
            value = getattr(usd.Gf, f"Vec{len(value)}d")(*value)
        prim.CreateAttribute(attribute(name), sdf_type, custom=True).Set(value)
    return prim


def _write_camera(usd, stage, path, description: SceneDescription, clip_range):
    settings = camera_settings(description.projection, description.viewport, description.window_size, clip_range)
    camera = usd.UsdGeom.Camera.Define(stage, path)
    width, height = description.window_size
    aspect = (height * settings.pixel_aspect[1]) / (width * settings.pixel_aspect[0])
    if settings.perspective:
        camera.CreateProjectionAttr(usd.UsdGeom.Tokens.perspective)
        camera.CreateFocalLengthAttr(_FOCAL_LENGTH)
        horizontal = _FOCAL_LENGTH / settings.lens_over_sensor
    else:
        camera.CreateProjectionAttr(usd.UsdGeom.Tokens.orthographic)
        horizontal = settings.ortho_scale / _APERTURE_UNIT
    camera.CreateHorizontalApertureAttr(horizontal)
    camera.CreateVerticalApertureAttr(horizontal * aspect)
    camera.CreateHorizontalApertureOffsetAttr(settings.shift_x * horizontal)
    camera.CreateVerticalApertureOffsetAttr(settings.shift_y * horizontal)
    camera.CreateClippingRangeAttr(usd.Gf.Vec2f(settings.clip_start, settings.clip_end))
    standoff = np.eye(4)
    standoff[2, 3] = settings.eye_offset
    _set_transform(usd, camera, description.eye_to_world @ standoff)
    return camera


def _face_varying(usd, mesh_prim, name: str, type_name, values):
    primvar = usd.UsdGeom.PrimvarsAPI(mesh_prim).CreatePrimvar(name, type_name, usd.UsdGeom.Tokens.faceVarying)
    primvar.Set(values)
    return primvar


def _vt(usd, kind: str, array: np.ndarray):
    return getattr(usd.Vt, kind).FromNumpy(np.ascontiguousarray(array))


def _write_mesh(usd, stage, path, batch, description, corners, material, facing_front: np.ndarray,
                draw_order: np.ndarray):
    mesh = usd.UsdGeom.Mesh.Define(stage, path)
    prim = mesh.GetPrim()
    count = corners.triangle_count
    points = corners.positions.astype(np.float32)
    mesh.CreatePointsAttr(_vt(usd, "Vec3fArray", points))
    mesh.CreateFaceVertexCountsAttr(_vt(usd, "IntArray", np.full(count, 3, dtype=np.int32)))
    mesh.CreateFaceVertexIndicesAttr(_vt(usd, "IntArray", np.arange(3 * count, dtype=np.int32)))
    mesh.CreateExtentAttr(usd.Vt.Vec3fArray([usd.Gf.Vec3f(*map(float, points.min(axis=0))),
                                             usd.Gf.Vec3f(*map(float, points.max(axis=0)))]))
    mesh.CreateSubdivisionSchemeAttr(usd.UsdGeom.Tokens.none)
    mesh.CreateDoubleSidedAttr(True)   # GL draws both faces of what it does not cull (culled faces are left out)
    mesh.CreateOrientationAttr(usd.UsdGeom.Tokens.leftHanded if batch.front_face == GL_CW
                               else usd.UsdGeom.Tokens.rightHanded)
    mesh.CreateNormalsAttr(_vt(usd, "Vec3fArray", corners.normals.astype(np.float32)))
    mesh.SetNormalsInterpolation(usd.UsdGeom.Tokens.faceVarying)
    # The side GL shows from its camera: the back colour on back-facing triangles (two-sided).
    shown = corners.lit
    if corners.lit_back is not None:
        shown = np.where(np.repeat(facing_front, 3)[:, None], corners.lit, corners.lit_back)
    shown = np.clip(shown, 0.0, 1.0)
    types = usd.Sdf.ValueTypeNames
    _face_varying(usd, prim, "displayColor", types.Color3fArray, _vt(usd, "Vec3fArray", shown[:, :3].astype(np.float32)))
    _face_varying(usd, prim, "displayOpacity", types.FloatArray, _vt(usd, "FloatArray", shown[:, 3].astype(np.float32)))
    # Ours, exact (double where the importer computes in float64).
    _face_varying(usd, prim, "legacygl:litPosition", types.Double3Array, _vt(usd, "Vec3dArray", corners.lit_positions))
    _face_varying(usd, prim, "legacygl:color", types.Double4Array, _vt(usd, "Vec4dArray", corners.colors))
    _face_varying(usd, prim, "legacygl:lit", types.Double4Array, _vt(usd, "Vec4dArray", corners.lit))
    if corners.lit_back is not None:
        _face_varying(usd, prim, "legacygl:litBack", types.Double4Array, _vt(usd, "Vec4dArray", corners.lit_back))
    if corners.inverse_w is not None:
        _face_varying(usd, prim, "legacygl:inverseW", types.DoubleArray, _vt(usd, "DoubleArray", corners.inverse_w))
    if corners.clip_sources is not None:
        _face_varying(usd, prim, "legacygl:clipSources", types.Int3Array,
                      _vt(usd, "Vec3iArray", corners.clip_sources.astype(np.int32)))
        _face_varying(usd, prim, "legacygl:clipWeights", types.Double3Array, _vt(usd, "Vec3dArray", corners.clip_weights))
    for name, values in (corners.materials or {}).items():
        values = np.asarray(values, dtype=np.float64)
        kind = {1: "DoubleArray", 4: "Vec4dArray"}[1 if values.ndim == 1 else values.shape[1]]
        type_name = types.DoubleArray if values.ndim == 1 else types.Double4Array
        _face_varying(usd, prim, f"legacygl:material:{name}", type_name, _vt(usd, kind, values))
    usd.UsdGeom.PrimvarsAPI(prim).CreatePrimvar("legacygl:drawOrder", types.IntArray,
                                                usd.UsdGeom.Tokens.uniform).Set(
        _vt(usd, "IntArray", draw_order.astype(np.int32)))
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


def scene_stage(frame: Frame, name: str, usd, provenance: str = ""):
    """The stage of one frame; returns (stage, warnings)."""
    description = describe(frame)
    warnings: list[str] = []
    stage, root = new_stage(usd, name, "scene", provenance)
    prim = stage.GetPrimAtPath(root)
    prim.CreateAttribute(attribute("sceneName"), usd.Sdf.ValueTypeNames.String, custom=True).Set(name)
    prim.CreateAttribute(attribute("frame"), usd.Sdf.ValueTypeNames.String, custom=True).Set(
        json.dumps(frame_to_json(frame), separators=(",", ":")))
    prim.CreateAttribute(attribute("setupIdentities"), usd.Sdf.ValueTypeNames.IntArray, custom=True).Set(
        setup_identities(frame))
    prim.CreateAttribute(attribute("windowSize"), usd.Sdf.ValueTypeNames.Int2, custom=True).Set(
        usd.Gf.Vec2i(*description.window_size))
    prim.CreateAttribute(attribute("viewport"), usd.Sdf.ValueTypeNames.Int4, custom=True).Set(
        usd.Gf.Vec4i(*description.viewport))
    prim.CreateAttribute(attribute("clearColor"), usd.Sdf.ValueTypeNames.Double4, custom=True).Set(
        usd.Gf.Vec4d(*description.clear_color))
    eye_to_world = description.eye_to_world
    depths = plan_depths(description)
    _write_camera(usd, stage, root.AppendChild("Camera"), description, depths.clip_range)

    lights_scope = usd.UsdGeom.Scope.Define(stage, root.AppendChild("Lights")).GetPath()
    materials_scope = usd.UsdGeom.Scope.Define(stage, root.AppendChild("Materials")).GetPath()
    geometry = usd.UsdGeom.Xform.Define(stage, root.AppendChild("Geometry")).GetPath()
    light_prims: dict[tuple[int, LightSource], object] = {}
    materials: dict[LightingSetup, object] = {}
    taken_lights: set[str] = set()
    taken_materials: set[str] = set()
    taken_meshes: set[str] = set()

    def material_for(setup: LightingSetup, label: str, line: int):
        if setup not in materials:
            path = materials_scope.AppendChild(prim_name(usd, f"{label}_material", taken_materials))
            record = MaterialRecord(path.name, setup, source=SourceLocation(name, line))
            material = write_material(usd, stage, str(path), record)
            targets = []
            for index, light in setup.enabled_lights:
                if (index, light) not in light_prims:
                    light_path = lights_scope.AppendChild(prim_name(usd, f"GL_LIGHT{index}", taken_lights))
                    light_prims[index, light] = _write_light(usd, stage, light_path, index, light, eye_to_world)
                targets.append(light_prims[index, light].GetPath())
            material.GetPrim().CreateRelationship(attribute("lights"), custom=True).SetTargets(targets)
            materials[setup] = material
        return materials[setup]

    for batch in description.batches:
        flat = batch.shade_model == GL_FLAT
        corners = corner_data(batch, description, flat=flat, triangle_depths=depths.triangle_depths.get(id(batch)))
        if corners.triangle_count == 0:
            continue
        kept = kept_triangles(batch, description)
        added = corners.triangle_count - int(kept.sum())  # degenerate triangles carrying cut-away vertices
        facing = np.concatenate([front_facing(batch, description)[kept], np.ones(added, dtype=bool)])
        order = np.asarray(batch.draw_order if batch.draw_order is not None else np.zeros(len(kept)))[kept]
        order = np.concatenate([order, np.full(added, -1)])
        source = batch.sources[0] if batch.sources and batch.sources[0] else None
        label = f"{name}_{source[1]}" if source else name
        line = int(source[1]) if source else 0
        material = material_for(batch.setup, label, line)
        for vertex_setup in dict.fromkeys(batch.vertex_setups):
            material_for(vertex_setup, label, line)
        mesh_path = geometry.AppendChild(prim_name(usd, label, taken_meshes))
        _write_mesh(usd, stage, mesh_path, batch, description, corners, material, facing, order)
    _write_points_and_lines(usd, stage, geometry.AppendChild("PointsAndLines"), description, depths)
    return stage, warnings


def _write_points_and_lines(usd, stage, path, description: SceneDescription, depths) -> None:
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
    mesh.CreatePointsAttr(_vt(usd, "Vec3fArray", points))
    mesh.CreateFaceVertexCountsAttr(_vt(usd, "IntArray", np.full(count, 3, dtype=np.int32)))
    mesh.CreateFaceVertexIndicesAttr(_vt(usd, "IntArray", np.arange(3 * count, dtype=np.int32)))
    mesh.CreateExtentAttr(usd.Vt.Vec3fArray([usd.Gf.Vec3f(*map(float, points.min(axis=0))),
                                             usd.Gf.Vec3f(*map(float, points.max(axis=0)))]))
    mesh.CreateSubdivisionSchemeAttr(usd.UsdGeom.Tokens.none)
    mesh.CreateDoubleSidedAttr(True)
    types = usd.Sdf.ValueTypeNames
    _face_varying(usd, mesh.GetPrim(), "displayColor", types.Color3fArray,
                  _vt(usd, "Vec3fArray", shown[:, :3].astype(np.float32)))
    _face_varying(usd, mesh.GetPrim(), "displayOpacity", types.FloatArray,
                  _vt(usd, "FloatArray", shown[:, 3].astype(np.float32)))
    mesh.GetPrim().CreateAttribute(attribute("drawn"), types.Token, custom=True).Set("pointsAndLines")


def write_scene(frame: Frame, path: Path, name: str, usd=None, provenance: str = "") -> list[str]:
    """Writes the frame's stage to ``path`` atomically; returns the warnings."""
    usd = usd or pxr_modules.modules()
    stage, warnings = scene_stage(frame, name, usd, provenance)
    save_atomically(stage, path)
    return warnings


def read_scene(path: Path, usd=None) -> tuple[Frame, str]:
    """The frame a scene file was written from and the script's name (TableError when the file
    is not one of ours)."""
    usd = usd or pxr_modules.modules()
    stage, _ = open_ours(usd, path, content="scene")
    root = stage.GetDefaultPrim()
    where = SourceLocation(str(path))
    attr = root.GetAttribute(attribute("frame"))
    if not attr or not attr.HasAuthoredValue() or not isinstance(attr.Get(), str):
        raise TableError(where, f"the default prim has no string {attribute('frame')}")
    try:
        frame = frame_from_json(json.loads(attr.Get()))
    except (json.JSONDecodeError, FrameFormatError, RecursionError) as error:
        raise TableError(where, f"{attribute('frame')}: {error}") from None
    identities = root.GetAttribute(attribute("setupIdentities"))
    frame = with_identities(frame, list(identities.Get()) if identities and identities.HasAuthoredValue() else None)
    name_attr = root.GetAttribute(attribute("sceneName"))
    name = str(name_attr.Get()) if name_attr and name_attr.HasAuthoredValue() else root.GetName()
    _check_materials_match_frame(usd, stage, frame, name, str(path))
    return frame, name


def _records(usd, stage, file: str) -> dict[str, MaterialRecord]:
    found = {}
    for prim in stage.Traverse():
        material = usd.UsdShade.Material(prim)
        if material and is_ours(usd, material):
            found[str(prim.GetPath())] = read_material(usd, material, file)
    return found


def _check_materials_match_frame(usd, stage, frame: Frame, name: str, file: str) -> None:
    """Everything rebuilt from a scene file comes from its frame; a material whose GL parameters
    were changed after writing would silently be lost, so it is refused (TableError)."""
    written = _records(usd, stage, file)
    expected = _records(usd, scene_stage(frame, name, usd)[0], file)
    for path in sorted(set(written) | set(expected)):
        if written.get(path) != expected.get(path):
            cause = ("is not in the frame the file holds" if path not in expected else
                     "is missing" if path not in written else
                     "has GL parameters other than the frame the file holds (edited after it was written?)")
            raise TableError(PrimLocation(file, 0, 0, path), f"the material {cause}; the scene is rebuilt "
                             "from legacygl:frame, so the edit would be lost")
