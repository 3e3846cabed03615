"""GL materials from a material table in Blender, and OBJ + MTL assets previewed with GL lights.

* :func:`fill_from_entry`: a Blender material becomes the table entry's GL material (its front
  and back, lighting on or off, the light model and the lights), with the GL shading installed.
* :func:`build_lights_scene`: the camera, the GL light empties and the clear colour of a lights
  JSON (``addon/materials/lights_json.py``).
* :func:`import_obj`: geometry through Blender's own OBJ importer, then every material slot gets
  the GL material of the same name from the OBJ's MTL files. The MTL files are read completely
  first and the import is undone on any failure (``scene_builder.DatablockSnapshot``), so a
  malformed MTL leaves the file as it was.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..addon.blender_contract import COLOR_ATTRIBUTE
from ..addon.materials.lights_json import Camera, LightsSetup, framing_camera
from ..addon.materials.mtl import obj_material_table
from ..addon.materials.table import MaterialTable, SourceLocation, TableEntry
from ..nodes import materials as node_materials
from . import camera as camera_module
from . import gl_lights, render_settings
from .conversions import prepare_geometry
from .scene_builder import DatablockSnapshot, _world_with_colour

TABLE_NAME_PROPERTY = "legacy_gl_table_entry"   # on a material: the table entry it was made from
_DUPLICATE_SUFFIX = re.compile(r"\.\d{3}$")       # Blender's "name.001" for a name already taken


def _fill_face(face, material) -> None:
    face.ambient, face.diffuse = material.ambient, material.diffuse
    face.specular, face.emission = material.specular, material.emission
    face.shininess = material.shininess


def fill_from_entry(material, entry: TableEntry, model, lights, mode: str = "GOURAUD",
                    normalize: bool = True) -> None:
    """``material`` becomes ``entry`` under the light model ``model`` (a ``LightModel``) lit by
    ``lights`` (GL light objects), shaded per vertex (GOURAUD) or per pixel (PHONG)."""
    gl = material.legacy_gl
    gl.is_gl = True
    gl.lighting = entry.lighting
    _fill_face(gl.front, entry.front)
    _fill_face(gl.back, entry.back_material)
    gl.model_ambient = model.ambient
    gl.local_viewer = model.local_viewer
    gl.two_side = model.two_side
    gl.separate_specular = model.separate_specular
    gl.color_material_face = "NONE"
    gl.normalize = normalize
    gl.rescale_normal = False
    gl.shade_model = "SMOOTH"
    gl.front_face = "CCW"          # Blender's and OBJ's front faces wind counter-clockwise
    gl.material_per_corner = False
    gl.lights.clear()
    for obj in lights:
        gl.lights.add().light = obj
    material[TABLE_NAME_PROPERTY] = entry.name
    if material.node_tree is None:
        material.use_nodes = True
    node_materials.install_shading(material, mode)


def write_unlit_colours(obj, colours: list) -> None:
    """The ``gl_color`` corner attribute: each face's slot colour (RGBA), what a material with
    lighting off shows (GL's current colour, glColor, set to the entry's diffuse)."""
    mesh = obj.data
    if not colours:
        return
    slots = np.empty(len(mesh.polygons), dtype=np.int32)
    mesh.polygons.foreach_get("material_index", slots)
    sizes = np.empty(len(mesh.polygons), dtype=np.int32)
    mesh.polygons.foreach_get("loop_total", sizes)
    table = np.asarray(colours, dtype=np.float32)
    per_corner = table[np.repeat(np.clip(slots, 0, len(table) - 1), sizes)]
    existing = mesh.attributes.get(COLOR_ATTRIBUTE)
    if existing is not None:
        mesh.attributes.remove(existing)
    mesh.color_attributes.new(COLOR_ATTRIBUTE, "FLOAT_COLOR", "CORNER").data.foreach_set("color", per_corner.ravel())


@dataclass
class LightsScene:
    camera: object
    lights: list
    world: object
    pixel_aspect: tuple[float, float]


def build_lights_scene(scene, setup: LightsSetup, camera: Camera, name: str, collection) -> LightsScene:
    """The camera, GL light empties and clear colour of ``setup`` in ``collection``; the scene's
    camera, world and output size set."""
    gl = setup.gl_state(camera)
    view = gl.modelview
    eye_to_world = np.linalg.inv(np.asarray(view, dtype=np.float64))
    width, height = setup.window
    camera_object, settings = camera_module.build_camera(f"{name} camera", gl.projection, view,
                                                         (0, 0, width, height), (width, height))
    collection.objects.link(camera_object)
    lights = []
    for index, light in gl_state_lights(gl):
        empty = gl_lights.build_light(f"{name} GL_LIGHT{index}", index, light, eye_to_world)
        collection.objects.link(empty)
        lights.append(empty)
    world = _world_with_colour(f"{name} clear colour", setup.clear_color)
    scene.camera, scene.world = camera_object, world
    render_settings.configure_colour_management(scene)
    render_settings.configure_output(scene, width, height, settings.pixel_aspect)
    return LightsScene(camera_object, lights, world, settings.pixel_aspect)


def gl_state_lights(gl) -> list:
    return [(index, light) for index, light in enumerate(gl.lights) if light.enabled]


# -- OBJ + MTL ----------------------------------------------------------------------------------
def _libraries_and_uses(obj_path: Path) -> tuple[list, list]:
    """Each ``mtllib`` (path relative to the OBJ) and each ``usemtl`` name, where the OBJ says it."""
    libraries, uses = [], []
    for number, line in enumerate(Path(obj_path).read_text(encoding="utf-8", errors="replace").splitlines(), 1):
        words = line.split("#", 1)[0].split()
        if words and words[0] == "mtllib":
            libraries += [(Path(obj_path).parent / name, SourceLocation(str(obj_path), number, line.index(name) + 1))
                          for name in words[1:]]
        elif len(words) >= 2 and words[0] == "usemtl":
            name = line.split("#", 1)[0].split(maxsplit=1)[1].strip()
            uses.append((name, SourceLocation(str(obj_path), number, line.index(name) + 1)))
    return libraries, uses


def read_obj_materials(obj_path: Path, ns_choice: str = "clamp") -> MaterialTable:
    """Every material of the OBJ's MTL files in one table (``mtl.obj_material_table``)."""
    return obj_material_table(Path(obj_path).name, *_libraries_and_uses(obj_path), ns_choice)


def _mtl_name(material_name: str, names: set[str]) -> str | None:
    if material_name in names:
        return material_name
    plain = _DUPLICATE_SUFFIX.sub("", material_name)
    return plain if plain in names else None


def _world_bounds(objects) -> tuple[np.ndarray, np.ndarray]:
    points = []
    for obj in objects:
        corners = np.array([list(obj.matrix_world @ _vector(corner)) for corner in obj.bound_box])
        points.append(corners)
    stacked = np.concatenate(points) if points else np.zeros((1, 3))
    return stacked.min(axis=0), stacked.max(axis=0)


def _vector(values):
    from mathutils import Vector
    return Vector(values)


@dataclass
class ImportedAsset:
    objects: list
    materials: list
    lights: LightsScene
    table: MaterialTable
    warnings: list = field(default_factory=list)


def import_obj(scene, obj_path: Path, setup: LightsSetup, mode: str = "GOURAUD",
               ns_choice: str = "clamp") -> ImportedAsset:
    """The OBJ in ``scene`` with GL materials from its MTL files and the lights of ``setup``.

    OBJ coordinates are kept as Blender's world coordinates (no axis conversion), so the lights
    JSON's camera and world-space lights mean the same as in a GL program drawing the OBJ's
    numbers. Raises ``TableError`` (MTL), ``ValueError`` (a slot whose material no MTL defines);
    the file is then as it was."""
    import bpy

    obj_path = Path(obj_path)
    table = read_obj_materials(obj_path, ns_choice)   # everything read before bpy.data changes
    names = set(table.names())
    snapshot = DatablockSnapshot(scene)
    try:
        collection = bpy.data.collections.new(obj_path.name)
        scene.collection.children.link(collection)
        before = {obj.as_pointer() for obj in bpy.data.objects}
        result = bpy.ops.wm.obj_import(filepath=str(obj_path.resolve()), forward_axis="Y", up_axis="Z",
                                       use_split_objects=True, use_split_groups=False)
        if "FINISHED" not in result:
            raise RuntimeError(f"Blender's OBJ importer did not finish: {result}")
        objects = [obj for obj in bpy.data.objects if obj.as_pointer() not in before and obj.type == "MESH"]
        for obj in objects:
            for owner in list(obj.users_collection):
                owner.objects.unlink(obj)
            collection.objects.link(obj)
        camera = setup.camera or framing_camera(*_world_bounds(objects))
        lights = build_lights_scene(scene, setup, camera, obj_path.name, collection)
        default = TableEntry("GL default", _default_material())
        made: dict[int, tuple] = {}   # material pointer -> (material, entry)
        for obj in objects:
            if not obj.material_slots:
                obj.data.materials.append(bpy.data.materials.new(f"{obj.name} GL default"))
            colours = []
            for slot in obj.material_slots:
                material = slot.material
                if material is None:
                    material = slot.material = bpy.data.materials.new(f"{obj.name} GL default")
                name = material.get(TABLE_NAME_PROPERTY) or _mtl_name(material.name, names)
                if name is None and material.name.endswith("GL default"):
                    entry = default
                elif name is None:
                    raise ValueError(f"{obj_path}: usemtl {material.name}: no MTL of the OBJ defines it")
                else:
                    entry = table.entry(name)
                colours.append(entry.front.diffuse)
                made.setdefault(material.as_pointer(), (material, entry))
            write_unlit_colours(obj, colours)
            prepare_geometry(obj)
        for material, entry in made.values():
            fill_from_entry(material, entry, setup.model, lights.lights, mode, setup.normalize)
    except BaseException:
        snapshot.restore()
        raise
    return ImportedAsset(objects, [material for material, _ in made.values()], lights, table, list(table.warnings))


def _default_material():
    from ..addon.gl.state import Material
    return Material()
