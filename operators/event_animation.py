"""A script's events (keys, clicks) as a Blender animation: frame N + 1 shows the frame after event N.

The first frame is built as a normal import (``scene_builder.build_scene``). Each later frame
is built too (without node groups unless Phong needs them), compared with the first build and
removed again. Its objects must match the first build's in structure (as many objects,
materials and lights, used in the same pattern, same window and projection kind), otherwise
the import stops with a ``ScriptError`` naming the frame and what differs, leaving the file
as it was. What differs is then keyed, constant (GL frames do not blend), at Blender frame
N + 1 on the first build's datablocks: the light empties' transforms and ``legacy_gl_light``
properties, the materials' ``legacy_gl`` properties, the camera (transform, lens, shift,
clipping) and the clear colour.

Geometry cannot be keyed: an object whose mesh differs from every version seen so far (other
positions, normals, colours; lit colours only count where node shading recomputes them, so
with baked colours a changed lighting is a new version) is kept as an object of its own, on the
first build's GL materials, and keyed visible (viewport and render) only on the frames that
draw it. movelight.c's wire cube, drawn at the moving light, is such an object; so is every
object when the eye moves, since draw_order places depths along the view.

The per-vertex colours follow: the geometry-node groups through their drivers, the numpy
method through the frame-change handler in ``nodes.handlers``.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..addon.blender_contract import EYE_OFFSET_PROPERTY, LIT_ATTRIBUTES
from ..addon.scene.description import SceneDescription, describe
from ..addon.script.runtime.interface import ScriptError, SourcePosition
from ..nodes.handlers import keyed_fcurves
from .scene_builder import BuiltScene, DatablockSnapshot, build_scene, install_node_shading

# Properties that identify a datablock rather than describe its GL state.
_IDENTITY_PROPERTIES = {"rna_type", "name", "is_gl", "is_light", "index", "lights", "group_key",
                        "material_per_corner"}
_CAMERA_DATA_PROPERTIES = ("lens", "ortho_scale", "shift_x", "shift_y", "clip_start", "clip_end")
_TOLERANCE = 1e-6


@dataclass
class AnimatedScene:
    built: BuiltScene             # the first frame's build, now animated
    frame_count: int
    keyed_paths: dict = field(default_factory=dict)  # repr(datablock) → the data paths given keys


def interpret_frames(script: str | Path, keys: str = "", clicks: int = 0, approximate: bool = False,
                     warnings: list | None = None) -> list[SceneDescription]:
    """One description per event (and the first frame), as the event loop drew them.
    ``warnings``: a list the import's warnings are appended to."""
    from ..addon.script.importer import import_script
    result = import_script(str(script), keys=keys, clicks=clicks, all_frames=True, approximate=approximate)
    if warnings is not None:
        warnings.extend(result.warnings())
    return [describe(frame) for frame in result.frames]


def _group_values(group, prefix: str) -> dict:
    """data path → value of every animatable GL property in a property group (nested too)."""
    values = {}
    for prop in group.bl_rna.properties:
        name = prop.identifier
        if name in _IDENTITY_PROPERTIES:
            continue
        if prop.type == "POINTER":
            values.update(_group_values(getattr(group, name), f"{prefix}.{name}"))
        elif prop.type in {"FLOAT", "INT", "BOOLEAN", "ENUM"}:
            value = getattr(group, name)
            values[f"{prefix}.{name}"] = tuple(value) if getattr(prop, "is_array", False) else value
    return values


def _transform_values(obj) -> dict:
    location, rotation, scale = obj.matrix_world.decompose()
    return {"location": tuple(location), "rotation_quaternion": tuple(rotation), "scale": tuple(scale)}


def _camera_values(camera) -> dict:
    values = _transform_values(camera)
    values.update({f"data.{name}": getattr(camera.data, name) for name in _CAMERA_DATA_PROPERTIES})
    values[f'["{EYE_OFFSET_PROPERTY}"]'] = float(camera[EYE_OFFSET_PROPERTY])
    return values


def _background(world):
    return next(node for node in world.node_tree.nodes if node.type == "BACKGROUND")


def _world_tree_values(world) -> dict:
    background = _background(world)
    return {f'nodes["{background.name}"].inputs["Color"].default_value':
            tuple(background.inputs["Color"].default_value)}


def _lit_follows(obj) -> bool:
    """Whether node shading re-lights the object's corners from the keyed properties (baked
    colours cannot follow: they count as geometry)."""
    from ..nodes.materials import MODE_PROPERTY
    return any(slot.material is not None and slot.material.legacy_gl.is_gl and MODE_PROPERTY in slot.material
               for slot in obj.material_slots)


def _mesh_arrays(obj, lit_follows: bool) -> dict:
    """Every per-vertex and per-corner array of the object's mesh that is not a lit colour
    (all of them for an object whose colours are baked: without a GL material, or built
    without node shading)."""
    mesh = obj.data
    positions = np.empty(3 * len(mesh.vertices), dtype=np.float32)
    mesh.vertices.foreach_get("co", positions)
    arrays = {"positions": positions}
    for attribute in mesh.attributes:
        # The lighting's results may change from frame to frame (they are recomputed from the
        # keyframed properties); every other attribute may not.
        if attribute.name.startswith(".") or (lit_follows and attribute.name in LIT_ATTRIBUTES):
            continue
        field_name = {"FLOAT_COLOR": "color", "BYTE_COLOR": "color", "FLOAT_VECTOR": "vector",
                      "FLOAT": "value"}.get(attribute.data_type)
        if field_name is None or attribute.domain not in {"CORNER", "POINT"}:
            continue
        width = {"color": 4, "vector": 3, "value": 1}[field_name]
        values = np.empty(width * len(attribute.data), dtype=np.float32)
        attribute.data.foreach_get(field_name, values)
        arrays[attribute.name] = values
    return arrays


def _same_geometry(arrays_a: dict, arrays_b: dict) -> bool:
    return set(arrays_a) == set(arrays_b) and all(
        values.shape == arrays_b[key].shape and np.allclose(values, arrays_b[key], rtol=0.0, atol=_TOLERANCE)
        for key, values in arrays_a.items())


def _differs(a, b) -> bool:
    if isinstance(a, (tuple, float)) or isinstance(b, (tuple, float)):
        return not np.allclose(np.atleast_1d(np.asarray(a, dtype=np.float64)),
                               np.atleast_1d(np.asarray(b, dtype=np.float64)), rtol=0.0, atol=_TOLERANCE)
    return a != b


def _structure_error(script: Path, number: int, label: str, what: str) -> ScriptError:
    described = f" ({label})" if label else ""
    return ScriptError(f"frame {number}{described} cannot be animated on frame 0's scene: {what}; "
                       f"import that frame on its own instead", SourcePosition(str(script), 1, 1))


def _compare_structure(first: BuiltScene, later: BuiltScene) -> str | None:
    """Why ``later`` cannot be shown by keyframing ``first``'s datablocks, or None."""
    if len(first.objects) != len(later.objects):
        return f"it draws {len(later.objects)} objects where frame 0 draws {len(first.objects)}"
    if len(first.materials) != len(later.materials) or len(first.lights) != len(later.lights):
        return (f"it uses {len(later.materials)} materials and {len(later.lights)} GL lights where "
                f"frame 0 uses {len(first.materials)} and {len(first.lights)}")
    if tuple(first.window_size) != tuple(later.window_size):
        return f"its window is {later.window_size}, frame 0's {first.window_size}"
    if first.camera.data.type != later.camera.data.type:
        return "its projection changes between perspective and orthographic"
    for a, b in zip(first.objects, later.objects):
        name = a.name
        slots_a = [first.materials.index(s.material) if s.material in first.materials else s.material.name
                   for s in a.material_slots]
        slots_b = [later.materials.index(s.material) if s.material in later.materials else s.material.name
                   for s in b.material_slots]
        if [s for s in slots_a if isinstance(s, int)] != [s for s in slots_b if isinstance(s, int)]:
            return f"object {name!r} changes GL material"
    for a, b in zip(first.materials, later.materials):
        lights_a = [first.lights.index(ref.light) for ref in a.legacy_gl.lights]
        lights_b = [later.lights.index(ref.light) for ref in b.legacy_gl.lights]
        if lights_a != lights_b or a.legacy_gl.material_per_corner != b.legacy_gl.material_per_corner:
            return f"material {a.name!r} is lit by other GL lights"
        if a.legacy_gl.shade_model != b.legacy_gl.shade_model:
            return f"material {a.name!r} changes shade model"
    for a, b in zip(first.lights, later.lights):
        if a.legacy_gl_light.index != b.legacy_gl_light.index:
            return f"GL light {a.name!r} becomes GL_LIGHT{b.legacy_gl_light.index}"
    return None


def _frame_values(built: BuiltScene) -> dict:
    """For each of the build's datablocks (by position), data path → value."""
    values = {}
    for position, light in enumerate(built.lights):
        values[("light", position)] = {**_transform_values(light),
                                       **_group_values(light.legacy_gl_light, "legacy_gl_light")}
    for position, material in enumerate(built.materials):
        values[("material", position)] = _group_values(material.legacy_gl, "legacy_gl")
    values[("camera", 0)] = _camera_values(built.camera)
    values[("world", 0)] = {"color": tuple(built.world.color)}
    values[("world tree", 0)] = _world_tree_values(built.world)
    return values


def _owners(built: BuiltScene) -> dict:
    owners = {("light", i): light for i, light in enumerate(built.lights)}
    owners.update({("material", i): material for i, material in enumerate(built.materials)})
    owners[("camera", 0)], owners[("camera data", 0)] = built.camera, built.camera.data
    owners[("world", 0)], owners[("world tree", 0)] = built.world, built.world.node_tree
    return owners


def _set_path(owner, path: str, value) -> None:
    holder, _, name = path.rpartition(".") if not path.startswith("[") else ("", "", path)
    if name.startswith("["):
        owner[name[2:-2]] = value
        return
    target = owner.path_resolve(holder) if holder else owner
    setattr(target, name, value)


def _insert_keys(owners: dict, per_frame: list[dict]) -> dict:
    """Constant keys at Blender frames 1..F on every path whose value changes between frames."""
    keyed = {}
    for owner_key, owner in owners.items():
        first = per_frame[0][owner_key]
        changing = [path for path, value in first.items()
                    if any(_differs(value, frame[owner_key][path]) for frame in per_frame[1:])]
        if not changing:
            continue
        if "rotation_quaternion" in changing:
            owner.rotation_mode = "QUATERNION"
        keyed[repr(owner)] = changing  # e.g. bpy.data.cameras['scene.c camera']: objects and data share names
        for number, frame in enumerate(per_frame):
            for path in changing:
                _set_path(owner, path, frame[owner_key][path])
                owner.keyframe_insert(path, frame=number + 1)
        _set_constant(owner)
        for path in changing:  # leave frame 1's value set (the scene shows frame 1)
            _set_path(owner, path, first[path])
    return keyed


def _set_constant(owner) -> None:
    animation = owner.animation_data
    if animation is None or animation.action is None:
        return
    for curve in keyed_fcurves(animation.action):
        for point in curve.keyframe_points:
            point.interpolation = "CONSTANT"


def _split_camera_paths(per_frame: list[dict]) -> list[dict]:
    """Camera data paths are keyed on the camera data (an ID of its own)."""
    for frame in per_frame:
        camera = frame.pop(("camera", 0))
        frame[("camera", 0)] = {p: v for p, v in camera.items() if not p.startswith("data.")}
        frame[("camera data", 0)] = {p[len("data."):]: v for p, v in camera.items() if p.startswith("data.")}
    return per_frame


class _ObjectVersions:
    """Per object of the first build, the distinct geometries the frames draw there, and which
    version each frame shows (geometry cannot be keyframed: a changed one is kept as an object
    of its own, visible only on its frames)."""

    def __init__(self, first: BuiltScene):
        self.first = first
        self.follows = [_lit_follows(obj) for obj in first.objects]  # later builds have no node shading
        self.versions = [[(_mesh_arrays(obj, follows), obj)] for obj, follows in zip(first.objects, self.follows)]
        self.shown = [[obj] for obj in first.objects]  # per object: the version shown on each frame

    def add_frame(self, number: int, later: BuiltScene, snapshot: DatablockSnapshot) -> None:
        for position, obj in enumerate(later.objects):
            arrays = _mesh_arrays(obj, self.follows[position])
            shown = next((kept for geometry, kept in self.versions[position] if _same_geometry(geometry, arrays)),
                         None)
            if shown is None:
                shown = self._keep(number, position, obj, later, snapshot)
                self.versions[position].append((arrays, shown))
            self.shown[position].append(shown)

    def _keep(self, number: int, position: int, obj, later: BuiltScene, snapshot: DatablockSnapshot):
        """Moves ``obj`` into the first build (spared by ``snapshot``), on the first build's GL materials."""
        original = self.first.objects[position]
        obj.name = f"{original.name} frame {number}"
        obj.data.name = obj.name
        self.first.collection.objects.link(obj)
        snapshot.spare("objects", obj)
        snapshot.spare("meshes", obj.data)
        for index, material in enumerate(obj.data.materials):
            if material in later.materials:  # a GL material: its keyed twin lights this copy too
                obj.data.materials[index] = self.first.materials[later.materials.index(material)]
            elif material is not None:       # baked colours (points and lines): its own
                snapshot.spare("materials", material)
        return obj

    @property
    def extra_objects(self) -> list:
        return [kept for versions in self.versions for _arrays, kept in versions[1:]]

    def key_visibility(self) -> None:
        """Each version visible (viewport and render) exactly on the frames that draw it."""
        for versions, shown in zip(self.versions, self.shown):
            if len(versions) == 1:
                continue
            for _arrays, obj in versions:
                for number, frame_object in enumerate(shown):
                    obj.hide_render = obj.hide_viewport = frame_object is not obj
                    obj.keyframe_insert("hide_render", frame=number + 1)
                    obj.keyframe_insert("hide_viewport", frame=number + 1)
                _set_constant(obj)
                obj.hide_render = obj.hide_viewport = shown[0] is not obj


def _reinstall_node_shading(materials) -> None:
    """The copies kept for changed geometry share GL materials: give them those materials'
    node shading (the geometry-nodes modifier, or numpy colours) as well."""
    from ..nodes.materials import MODE_PROPERTY
    for material in materials:
        if MODE_PROPERTY in material:
            install_node_shading(material, material[MODE_PROPERTY])


def _scene_settings(scene) -> list:
    """The scene's own settings a build changes (build_scene sets them once it succeeded), to put
    back when a later frame is refused."""
    structs = (scene.legacy_gl, scene.render, scene.render.image_settings, scene.view_settings,
               scene.display_settings, scene.sequencer_colorspace_settings)
    return [(struct, prop.identifier, getattr(struct, prop.identifier)) for struct in structs
            for prop in struct.bl_rna.properties
            if not prop.is_readonly and prop.type in {"BOOLEAN", "INT", "FLOAT", "STRING", "ENUM"}
            and not getattr(prop, "is_array", False)]


def _restore_settings(settings: list) -> None:
    for struct, name, value in settings:
        try:
            setattr(struct, name, value)
        except (TypeError, ValueError, AttributeError):  # a value only valid with another setting
            pass


def build_animation(scene, descriptions: list[SceneDescription], script: str | Path, shading: str = "AUTO",
                    use_nodes: bool | None = None, render_size: tuple[int, int] | None = None) -> AnimatedScene:
    """Builds ``descriptions[0]`` and keys the later frames onto it at Blender frames 2, 3, ...
    (raises ScriptError, leaving the file as it was, when a frame's objects differ in structure)."""
    script = Path(script)
    if not descriptions:
        raise ScriptError("the script drew no frame", SourcePosition(str(script), 1, 1))
    outer, settings = DatablockSnapshot(scene), _scene_settings(scene)
    try:
        first = build_scene(scene, descriptions[0], script, shading, use_nodes=use_nodes, render_size=render_size)
        per_frame = [_frame_values(first)]
        versions = _ObjectVersions(first)
        # The later frames are only compared and read: no node groups unless Phong needs them.
        compare_with_nodes = shading.upper() == "PHONG"
        for number, description in enumerate(descriptions[1:], start=1):
            snapshot = DatablockSnapshot(scene)
            later = build_scene(scene, description, script, shading, use_nodes=compare_with_nodes,
                                render_size=render_size)
            problem = _compare_structure(first, later)
            if problem is None:
                per_frame.append(_frame_values(later))
                versions.add_frame(number, later, snapshot)
            snapshot.restore()
            if problem is not None:
                raise _structure_error(script, number, description.label, problem)
        keyed = _insert_keys(_owners(first), _split_camera_paths(per_frame))
        versions.key_visibility()
        if versions.extra_objects:
            _reinstall_node_shading(first.materials)
        first.objects.extend(versions.extra_objects)
        scene.camera, scene.world = first.camera, first.world
    except BaseException:
        outer.restore()
        _restore_settings(settings)
        raise
    scene.frame_start, scene.frame_end = 1, len(descriptions)
    scene.frame_set(1)
    scene.legacy_gl.frame_label = descriptions[0].label
    return AnimatedScene(built=first, frame_count=len(descriptions), keyed_paths=keyed)


def import_animated(scene, script: str | Path, keys: str = "", clicks: int = 0, shading: str = "AUTO",
                    use_nodes: bool | None = None, render_size: tuple[int, int] | None = None,
                    approximate: bool = False) -> AnimatedScene:
    """The script's frames (the first, then one after each event) as an animation in ``scene``;
    the import's warnings are ``.built.warnings``."""
    warnings: list = []
    descriptions = interpret_frames(script, keys, clicks, approximate=approximate, warnings=warnings)
    animation = build_animation(scene, descriptions, script, shading, use_nodes=use_nodes,
                                render_size=render_size)
    animation.built.warnings = warnings
    return animation
