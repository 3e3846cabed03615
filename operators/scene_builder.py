"""Builds one imported frame into a Blender scene, in a collection of its own
(``import_into``: a script interpreted, then built).

The script is interpreted completely before anything is created in Blender, so a
ScriptError never leaves a half-built scene behind. The datablocks that exist
before the build are noted; if anything fails, every datablock created since is
removed and the scene's camera and world are put back, so a failed import leaves
the file as it was. Nothing that existed before is modified except the scene's
camera, world, render and colour settings.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..addon.blender_contract import (CLEAR_COLOR_PROPERTY, CLIP_SOURCE_ATTRIBUTES, CLIP_WEIGHTS_ATTRIBUTE,
                                      COLOR_ATTRIBUTE, FOG_COORDINATE_ATTRIBUTE, INVERSE_W_ATTRIBUTE, LIT_ATTRIBUTE,
                                      LIT_BACK_ATTRIBUTE,
                                      NORMAL_ATTRIBUTE, OVER_W_SUFFIX, POSITION_ATTRIBUTE, SHADING_ITEMS)
from ..addon.gl.enums import GL_FLAT
from ..addon.scene.corner_data import CornerData, corner_data
from ..addon.scene.description import Batch, SceneDescription, describe
from ..addon.scene.draw_order import DepthPlan, plan_depths
from ..addon.scene.line_geometry import (line_and_point_corners, line_and_point_fog_coordinates,
                                         line_and_point_inverse_w, per_fragment_line_corners)
from . import camera as camera_module
from ..nodes.fog_stage import set_material_fog
from . import gl_lights, gl_materials, light_model, render_settings

SHADING_OPTIONS = tuple(identifier for identifier, _, _ in SHADING_ITEMS)  # AUTO follows glShadeModel


@dataclass
class BuiltScene:
    collection: object
    camera: object
    world: object
    objects: list = field(default_factory=list)
    materials: list = field(default_factory=list)
    lights: list = field(default_factory=list)
    pixel_aspect: tuple[float, float] = (1.0, 1.0)
    window_size: tuple[int, int] = (0, 0)
    warnings: list = field(default_factory=list)  # the interpreter's warnings (LogEntry), in order


# The ID collections an import (or the node groups it installs) may add to.
_DATA_COLLECTIONS = ("objects", "meshes", "materials", "cameras", "worlds", "collections",
                     "node_groups", "images", "texts", "lights", "actions")


class DatablockSnapshot:
    """The datablocks that existed before the build, so that anything new can be removed."""

    def __init__(self, scene):
        import bpy
        self.scene = scene
        self.before = {name: {id_block.as_pointer() for id_block in getattr(bpy.data, name)}
                       for name in _DATA_COLLECTIONS}
        self.camera, self.world = scene.camera, scene.world
        self.light_model = light_model.saved(scene)

    def spare(self, collection: str, id_block) -> None:
        """Counts ``id_block`` (of ``bpy.data.<collection>``) as existing before: restore keeps it."""
        self.before[collection].add(id_block.as_pointer())

    def restore(self) -> None:
        import bpy
        self.scene.camera, self.scene.world = self.camera, self.world
        light_model.restore(self.scene, self.light_model)
        for name in _DATA_COLLECTIONS:
            data = getattr(bpy.data, name)
            new = [id_block for id_block in data if id_block.as_pointer() not in self.before[name]]
            if new:
                bpy.data.batch_remove(new)


def batch_mode(batch: Batch, shading: str) -> str:
    """The per-material mode: ``auto`` follows glShadeModel."""
    if shading == "AUTO":
        return "FLAT" if batch.shade_model == GL_FLAT else "GOURAUD"
    return shading


def _source_label(batch: Batch, script_name: str) -> str:
    for source in batch.sources:
        if source and len(source) > 1 and source[1] is not None:
            return f"{script_name}:{source[1]}"
    return script_name


def _select_every_edge(mesh) -> None:
    """Every vertex and face of a new mesh is selected; so are its edges (as Mesh.validate left
    them, mostly: bpy 5.0.1's calc_edges made ".select_edge" an INT32_2D layer whose values,
    read as selection, varied from run to run)."""
    selection = mesh.attributes.get(".select_edge")
    if selection is not None:
        mesh.attributes.remove(selection)
    mesh.attributes.new(".select_edge", "BOOLEAN", "EDGE").data.foreach_set(
        "value", np.ones(len(mesh.edges), dtype=bool))


def _write_topology(mesh, corner_points: np.ndarray) -> None:
    """Triangles of shared points: corners and faces from whole arrays; the edges (each side
    once, triangles sharing a side share its edge) found by Blender's calc_edges, which at a
    million triangles takes a third of numpy's unique over the sides."""
    count = len(corner_points) // 3
    mesh.loops.add(3 * count)
    mesh.attributes[".corner_vert"].data.foreach_set("value", corner_points.astype(np.int32))
    mesh.polygons.add(count)
    mesh.polygons.foreach_set("loop_start", np.arange(0, 3 * count, 3, dtype=np.int32))
    mesh.update(calc_edges=True)


def _write_mesh(mesh, corners: CornerData) -> None:
    # Whole arrays through the mesh's attributes: "position" and ".corner_vert" take them at
    # memory speed, where MeshVertex.co and MeshLoop.vertex_index go item by item.
    count = corners.triangle_count
    shared = corners.corner_points is not None
    # Shared points carry the data on the POINT domain: ``one`` takes a corner array to the points
    # (any corner of a point will do: they carry the same values, corner_data.shared_points).
    domain = "POINT" if shared else "CORNER"
    one = corners.point_values  # a field on the mesh's points (its corners where none are shared)
    positions = one("positions").astype(np.float32)
    mesh.vertices.add(len(positions))
    mesh.attributes["position"].data.foreach_set("vector", positions.ravel())
    if shared:
        _write_topology(mesh, corners.corner_points)
    else:
        mesh.loops.add(3 * count)
        mesh.attributes[".corner_vert"].data.foreach_set("value", np.arange(3 * count, dtype=np.int32))
        mesh.polygons.add(count)
        mesh.polygons.foreach_set("loop_start", np.arange(0, 3 * count, 3, dtype=np.int32))
        # The edges, written rather than found (calc_edges hashes every corner pair): triangle t
        # has corners 3t, 3t+1, 3t+2, and corner k's edge runs to the next corner of its triangle.
        first = np.arange(0, 3 * count, 3, dtype=np.int32)
        mesh.edges.add(3 * count)
        mesh.attributes[".edge_verts"].data.foreach_set(
            "value", np.stack([first, first + 1, first + 1, first + 2, first, first + 2], axis=1).ravel())
        mesh.attributes[".corner_edge"].data.foreach_set("value", np.arange(3 * count, dtype=np.int32))
    mesh.update()
    _select_every_edge(mesh)
    inverse_w = one("inverse_w")
    vectors = {NORMAL_ATTRIBUTE: one("normals"), POSITION_ATTRIBUTE: one("lit_positions")}
    if inverse_w is not None:  # Phong interpolates these as GL does its varyings (see below)
        vectors.update({name + OVER_W_SUFFIX: values * inverse_w[:, None]
                        for name, values in list(vectors.items())})
    for name, values in vectors.items():
        mesh.attributes.new(name, "FLOAT_VECTOR", domain).data.foreach_set(
            "vector", values.astype(np.float32).ravel())
    colours = {COLOR_ATTRIBUTE: one("colors"), LIT_ATTRIBUTE: one("lit")}
    if corners.two_sided:
        colours[LIT_BACK_ATTRIBUTE] = one("lit_back")
    if inverse_w is not None:
        # GL's interpolation weights carry 1/w: interpolate colour/w and 1/w, then divide.
        mesh.attributes.new(INVERSE_W_ATTRIBUTE, "FLOAT", domain).data.foreach_set(
            "value", inverse_w.astype(np.float32))
        for name in list(colours):
            colours[name + OVER_W_SUFFIX] = colours[name] * inverse_w[:, None]
    for name, values in colours.items():
        mesh.color_attributes.new(name, "FLOAT_COLOR", domain).data.foreach_set(
            "color", values.astype(np.float32).ravel())
    if corners.fog_coordinates is not None:  # a varying: over 1/w like the others where w != 1
        fog = {FOG_COORDINATE_ATTRIBUTE: one("fog_coordinates")}
        if inverse_w is not None:
            fog[FOG_COORDINATE_ATTRIBUTE + OVER_W_SUFFIX] = fog[FOG_COORDINATE_ATTRIBUTE] * inverse_w
        for name, values in fog.items():
            mesh.attributes.new(name, "FLOAT", domain).data.foreach_set("value", values.astype(np.float32))
    for name, values in (corners.materials or {}).items():
        vector = values.ndim == 2
        mesh.attributes.new(name, "FLOAT_VECTOR" if vector else "FLOAT", domain).data.foreach_set(
            "vector" if vector else "value", corners.to_points(values).astype(np.float32).ravel())
    if corners.clip_sources is not None:  # clipped corners mix the lighting of these corners
        for k, name in enumerate(CLIP_SOURCE_ATTRIBUTES):
            mesh.attributes.new(name, "INT", "CORNER").data.foreach_set(
                "value", corners.clip_sources[:, k].astype(np.int32))
        mesh.attributes.new(CLIP_WEIGHTS_ATTRIBUTE, "FLOAT_VECTOR", "CORNER").data.foreach_set(
            "vector", corners.clip_weights.astype(np.float32).ravel())
    # Every face is a triangle of three distinct points and every edge one of a triangle's sides
    # (once), so Mesh.validate finds nothing to fix but non-finite coordinates (which it zeroes;
    # tests/test_mesh_writing.py; corner_data shares no points there); it costs seconds at a
    # million triangles, so it runs only where it has something to do.
    if not np.isfinite(positions).all():
        mesh.validate(clean_customdata=False)


@dataclass
class _BuildContext:
    """What the objects of one build share: the lights and materials made so far."""
    script_name: str
    collection: object
    eye_to_world: np.ndarray
    built: BuiltScene
    modes: dict
    light_objects: dict = field(default_factory=dict)
    materials: dict = field(default_factory=dict)


def _add_lit_object(label: str, setup, mode: str, front_face: int, corners: CornerData,
                    context: _BuildContext, fog=None, blend=None) -> None:
    """A mesh object of ``corners`` with the material of ``setup`` (shared where equal)."""
    import bpy
    lights_by_index = {}
    for index, light in setup.enabled_lights:
        key = (index, light)
        if key not in context.light_objects:
            light_object = gl_lights.build_light(f"{context.script_name} GL_LIGHT{index}", index, light,
                                                 context.eye_to_world)
            context.collection.objects.link(light_object)
            context.light_objects[key] = light_object
            context.built.lights.append(light_object)
        lights_by_index[index] = context.light_objects[key]
    rational = corners.inverse_w is not None
    per_corner = corners.materials is not None
    material_key = (setup, mode, front_face, corners.two_sided, rational, per_corner, fog, blend)
    if material_key not in context.materials:
        material = gl_materials.build_material(
            f"{label} GL material", setup, mode, front_face, lights_by_index,
            two_sided=corners.two_sided, rational=rational, fog=fog, blend=blend)
        material.legacy_gl.material_per_corner = per_corner
        context.materials[material_key] = material
        context.modes[material.name] = mode
        context.built.materials.append(material)
    mesh = bpy.data.meshes.new(label)
    _write_mesh(mesh, corners)
    mesh.materials.append(context.materials[material_key])
    obj = bpy.data.objects.new(label, mesh)
    context.collection.objects.link(obj)
    context.built.objects.append(obj)


def _lines_and_points(description: SceneDescription, script_name: str, depths: DepthPlan, skip=frozenset(),
                      smooth: bool = False) -> list:
    """The objects holding every point and line of the frame (thin quads, baked colours), one per
    fog they were drawn with (the fog stage needs one set of parameters per material); ``skip``:
    ids of primitives built otherwise (lines lit per fragment); ``smooth``: ignore flat shading
    (Phong mode interpolates every line's colours)."""
    import bpy
    groups: dict = {}  # fog (or None) -> ([positions], [colours], [fog coordinates], [1 / w or None])
    for primitive in description.unlit_primitives:
        if id(primitive) in skip:
            continue
        depth = depths.unlit_depths.get(id(primitive))
        corners = line_and_point_corners(primitive, description, depth, smooth=smooth)
        if corners is None:
            continue
        positions, colours, coordinates, weights = groups.setdefault(primitive.fog, ([], [], [], []))
        positions.append(corners[0])
        colours.append(corners[1])
        if primitive.fog is not None:
            coordinates.append(line_and_point_fog_coordinates(primitive, description, depth))
        weights.append(line_and_point_inverse_w(primitive, description, depth))
    objects = []
    for index, (fog, (positions, colours, coordinates, weights)) in enumerate(groups.items()):
        # Flattened ones (drawing order) interpolate over 1 / clip w, as GL does; the others need no weight.
        inverse_w = None if all(w is None for w in weights) else np.concatenate(
            [np.ones(len(p)) if w is None else w for p, w in zip(positions, weights)])
        positions, colours = np.concatenate(positions), np.concatenate(colours)
        zero = np.zeros_like(positions)
        corners = CornerData(positions=positions, lit_positions=positions, normals=zero, colors=colours,
                             lit=colours, lit_back=None, triangle_count=len(positions) // 3, inverse_w=inverse_w,
                             fog_coordinates=np.concatenate(coordinates) if fog is not None else None)
        name = f"{script_name} points and lines" + ("" if fog is None else f" (fog {index})")
        mesh = bpy.data.meshes.new(name)
        _write_mesh(mesh, corners)
        material = bpy.data.materials.new(name)
        if material.node_tree is None:
            material.use_nodes = True
        set_material_fog(material, fog)
        gl_materials.install_baked_shading(material, two_sided=False, front_face=0, rational=inverse_w is not None)
        mesh.materials.append(material)
        objects.append(bpy.data.objects.new(name, mesh))
    return objects


def install_node_shading(material, mode: str) -> None:
    """The generated node groups (``nodes.materials``) for ``material``."""
    from ..nodes.materials import install_shading
    install_shading(material, mode)


def clear_colour_levels(colour) -> tuple[float, float, float]:
    """The clear colour as it reaches GL's 8-bit window: each channel clamped, ×255 and
    rounded, given back as the centre of that level (level / 255). EEVEE keeps the
    background in half floats, which would round a value on a level's edge (0.1 → 25.5)
    down; the level's centre survives any engine's rounding."""
    return tuple(float(np.floor(min(max(float(c), 0.0), 1.0) * 255.0 + 0.5)) / 255.0 for c in colour[:3])


def _world_with_colour(name: str, colour) -> object:
    import bpy
    world = bpy.data.worlds.new(name)
    if world.node_tree is None:
        world.use_nodes = True
    shown = clear_colour_levels(colour)
    background = next(node for node in world.node_tree.nodes if node.type == "BACKGROUND")
    background.inputs["Color"].default_value = (*shown, 1.0)
    background.inputs["Strength"].default_value = 1.0
    world.color = shown
    # One colour everywhere: EEVEE's smallest sphere probe holds it as well as any, and baking it
    # is most of a warm frame at Blender's default size.
    world.probe_resolution = render_settings.WORLD_PROBE_RESOLUTION
    world[CLEAR_COLOR_PROPERTY] = [float(c) for c in colour]
    return world


def _scaled_window(description: SceneDescription, render_size):
    if render_size is None or tuple(render_size) == tuple(description.window_size):
        return tuple(description.window_size), tuple(description.viewport)
    sx = render_size[0] / description.window_size[0]
    sy = render_size[1] / description.window_size[1]
    x, y, width, height = description.viewport
    return tuple(render_size), (x * sx, y * sy, width * sx, height * sy)


def build_scene(scene, description: SceneDescription, script: str | Path, shading: str = "AUTO",
                use_nodes: bool | None = None, render_size: tuple[int, int] | None = None) -> BuiltScene:
    """Adds ``description`` to ``scene`` under a new collection named after the script.

    ``shading``: AUTO, FLAT, GOURAUD or PHONG. ``use_nodes``: the generated node groups
    (None or True, the default), or with False the baked numpy colours. ``render_size``: pixels of the
    output (default the script's window), showing the same view, scaled."""
    import bpy

    shading = shading.upper()
    if shading not in SHADING_OPTIONS:
        raise ValueError(f"unknown shading {shading!r}: choose one of {', '.join(SHADING_OPTIONS)}")
    if use_nodes is None:
        use_nodes = True
    if shading == "PHONG" and not use_nodes:
        raise RuntimeError("Phong shading needs the generated node groups (legacy_gl.nodes.materials)")
    script_name = Path(script).name
    snapshot = DatablockSnapshot(scene)
    try:
        collection = bpy.data.collections.new(script_name)
        eye_to_world = description.eye_to_world
        window_size, viewport = _scaled_window(description, render_size)
        depths = plan_depths(description)
        camera, settings = camera_module.build_camera(f"{script_name} camera", description.projection,
                                                      description.view, viewport, window_size,
                                                      depths.clip_range)
        collection.objects.link(camera)
        world = _world_with_colour(f"{script_name} clear colour", description.clear_color)

        modes: dict[str, str] = {}
        built = BuiltScene(collection=collection, camera=camera, world=world,
                           pixel_aspect=settings.pixel_aspect, window_size=window_size)
        context = _BuildContext(script_name, collection, eye_to_world, built, modes)
        blends = any(batch.blend is not None for batch in description.batches)
        for batch in description.batches:
            mode = batch_mode(batch, shading)
            corners = corner_data(batch, description, flat=mode == "FLAT",
                                  triangle_depths=depths.triangle_depths.get(id(batch)),
                                  per_fragment=mode == "PHONG")
            if corners.triangle_count == 0:
                continue
            _add_lit_object(_source_label(batch, script_name), batch.setup, mode, batch.front_face, corners, context,
                            fog=batch.fog, blend=batch.blend or ("OPAQUE_LEVELS" if blends else None))
        per_fragment_lines = set()
        if shading == "PHONG":
            # Lit lines are lit per fragment too (points have one vertex: nothing to interpolate).
            for primitive in description.unlit_primitives:
                corners = per_fragment_line_corners(primitive, description, depths.unlit_depths.get(id(primitive)))
                if corners is None:
                    continue
                per_fragment_lines.add(id(primitive))
                label = f"{script_name}:{primitive.position[1]}" if primitive.position else script_name
                _add_lit_object(label, primitive.setups[primitive.setup_index[0]], "PHONG", primitive.front_face,
                                corners, context, fog=primitive.fog)
        for lines in _lines_and_points(description, script_name, depths, skip=per_fragment_lines,
                                       smooth=shading == "PHONG"):
            collection.objects.link(lines)
            built.objects.append(lines)
        scene.collection.children.link(collection)
        light_model.adopt_import(scene, built.objects, built.materials)
        # The node groups read the scene camera and the materials' users: install them last.
        scene.camera = camera
        scene.world = world
        if use_nodes:
            for material in built.materials:
                install_node_shading(material, modes[material.name])
    except BaseException:
        snapshot.restore()
        raise
    scene.legacy_gl.source = str(script)
    scene.legacy_gl.frame_label = description.label
    scene.legacy_gl.shading = shading
    render_settings.configure_colour_management(scene)
    render_settings.configure_output(scene, *window_size, settings.pixel_aspect)
    return built


def interpret(script: str | Path, keys: str = "", clicks: int = 0, approximate: bool = False,
              warnings: list | None = None) -> SceneDescription:
    """Runs the script's frame through the interpreter (raises ScriptError; NotModelledError for
    state that changes the frame and is not modelled, unless ``approximate``). ``warnings``: a
    list the import's warnings (LogEntry) are appended to."""
    from ..addon.script.importer import import_script
    result = import_script(str(script), keys=keys, clicks=clicks, approximate=approximate)
    if warnings is not None:
        warnings.extend(result.warnings())
    return describe(result.frame)


def import_into(scene, script: str | Path, keys: str = "", clicks: int = 0, shading: str = "AUTO",
                use_nodes: bool | None = None, render_size: tuple[int, int] | None = None,
                approximate: bool = False) -> BuiltScene:
    """Interprets the script and builds its frame; ``approximate``: draw without the unmodelled
    state instead of refusing it. The warnings are ``BuiltScene.warnings``."""
    warnings: list = []
    description = interpret(script, keys, clicks, approximate=approximate, warnings=warnings)
    built = build_scene(scene, description, script, shading, use_nodes=use_nodes, render_size=render_size)
    built.warnings = warnings
    return built
