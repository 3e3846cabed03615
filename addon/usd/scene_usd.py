"""A converted scene (one frame of a GL program) as a USD stage, and its frame read back.

The stage (``stage_files``): per batch a Mesh (``mesh_prims``: face-varying normals, the baked
GL-exact lighting as displayColor/displayOpacity, our corner data and drawing order), per
lighting setup a Material (``material_prims``), the enabled GL lights and the camera
(``lights_and_camera``), points and lines as thin quads. And the frame itself as validated JSON
(``legacygl:frame``, ``addon/scene/frame_json.py``) with which of its setups were one object
(``legacygl:setupIdentities``): ``read_scene`` gives back the very frame the script gave, from
which the Blender import builds what a script import builds. A file whose materials no longer
match its frame is refused for that, since the rebuild would lose the edit.
"""
from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import numpy as np

from ..gl.enums import GL_FLAT
from ..gl.state import LightingSetup, LightSource
from ..materials.table import SourceLocation, TableError
from ..scene.corner_data import corner_data, front_facing, kept_triangles
from ..scene.description import Frame, describe
from ..scene.draw_order import plan_depths
from ..scene.frame_json import FrameFormatError, frame_from_json, frame_to_json
from . import pxr_modules
from .lights_and_camera import write_camera, write_light
from .material_prims import MaterialRecord, PrimLocation, is_ours, read_material, write_material
from .mesh_prims import write_mesh, write_points_and_lines
from .schema import attribute
from .stage_files import new_stage, open_ours, prim_name, save_atomically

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


def scene_stage(frame: Frame, name: str, usd, provenance: str = "", materials_only: bool = False):
    """The stage of one frame; returns (stage, warnings). ``materials_only``: the same materials
    and lights at the same paths, without geometry and frame (what a read checks against)."""
    description = describe(frame)
    warnings: list[str] = []
    stage, root = new_stage(usd, name, "scene", provenance)
    prim = stage.GetPrimAtPath(root)
    prim.CreateAttribute(attribute("sceneName"), usd.Sdf.ValueTypeNames.String, custom=True).Set(name)
    if not materials_only:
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
    write_camera(usd, stage, root.AppendChild("Camera"), description, depths.clip_range)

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
                    light_prims[index, light] = write_light(usd, stage, light_path, index, light, eye_to_world)
                targets.append(light_prims[index, light].GetPath())
            material.GetPrim().CreateRelationship(attribute("lights"), custom=True).SetTargets(targets)
            materials[setup] = material
        return materials[setup]

    for batch in description.batches:
        kept = kept_triangles(batch, description) if len(batch.triangles) else np.zeros(0, dtype=bool)
        if not kept.any():
            continue
        source = batch.sources[0] if batch.sources and batch.sources[0] else None
        label = f"{name}_{source[1]}" if source else name
        line = int(source[1]) if source else 0
        material = material_for(batch.setup, label, line)
        # Distinct by identity first: hashing a frozen setup walks all its lights and materials.
        for vertex_setup in {id(setup): setup for setup in batch.vertex_setups}.values():
            material_for(vertex_setup, label, line)
        if materials_only:
            continue
        flat = batch.shade_model == GL_FLAT
        corners = corner_data(batch, description, flat=flat, triangle_depths=depths.triangle_depths.get(id(batch)))
        added = corners.triangle_count - int(kept.sum())  # degenerate triangles carrying cut-away vertices
        facing = np.concatenate([front_facing(batch, description)[kept], np.ones(added, dtype=bool)])
        order = np.asarray(batch.draw_order if batch.draw_order is not None else np.zeros(len(kept)))[kept]
        order = np.concatenate([order, np.full(added, -1)])
        mesh_path = geometry.AppendChild(prim_name(usd, label, taken_meshes))
        write_mesh(usd, stage, mesh_path, batch, description, corners, material, facing, order)
    if not materials_only:
        write_points_and_lines(usd, stage, geometry.AppendChild("PointsAndLines"), description, depths)
    return stage, warnings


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
    expected = _records(usd, scene_stage(frame, name, usd, materials_only=True)[0], file)
    for path in sorted(set(written) | set(expected)):
        if written.get(path) != expected.get(path):
            cause = ("is not in the frame the file holds" if path not in expected else
                     "is missing" if path not in written else
                     "has GL parameters other than the frame the file holds (edited after it was written?)")
            raise TableError(PrimLocation(file, 0, 0, path), f"the material {cause}; the scene is rebuilt "
                             "from legacygl:frame, so the edit would be lost")
