"""Operators for scenes that were never GL programs, and for handing GL materials on.

* **Apply GL Lighting** (``object.legacy_gl_apply``): the selected objects' materials become
  GL materials and the scene's Blender lights GL lights. A material that already is (or was)
  GL keeps its exact ``legacy_gl`` values and only gets its GL shading back; any other is
  read through :func:`gl_face_from_material` (the inverse of the Principled mapping below).
  Each Blender light object becomes the GL light itself (``Object.legacy_gl_light``, filled
  by :func:`gl_light_parameters`); the drivers read its world matrix as they read an imported light's.
  Blender's own lighting does not reach a GL material (it is emission only).
* **Convert to Principled BSDF** (``material.legacy_gl_to_principled``): a GL material's
  closest Principled BSDF (:func:`principled_inputs`); the exact GL values stay in
  ``Material.legacy_gl``, untouched, beside the approximation.
* **Restore GL Material** (``material.legacy_gl_restore``): the GL shading back from the
  kept values, bit for bit.

The mappings and their sources are in README.md ("In Blender").
"""
from __future__ import annotations

import math

import bpy
import numpy as np
from bpy.props import BoolProperty, EnumProperty

from ..addon.blender_contract import NORMAL_ATTRIBUTE, POSITION_ATTRIBUTE
from ..addon.gl.enums import MAX_LIGHTS
from ..addon.materials.principled_mapping import (  # noqa: F401 (part of this module's interface)
    SHININESS_MAX, roughness_from_shininess, shininess_from_roughness, specular_level_and_tint)
from ..nodes import materials as node_materials

APPLIED_GEOMETRY = "legacy_gl_applied_geometry"  # on a mesh: its gl_position / gl_normal were written here
RESTORE_MODE = "legacy_gl_restore_mode"          # on a converted material: the GL shading it had
RESTORE_METHOD = "legacy_gl_restore_method"
CONVERTED = "legacy_gl_converted"
FROM_BLENDER = "legacy_gl_from_blender"           # on a material Apply made GL by the formula
PRINCIPLED_NAME = "Principled BSDF (from GL)"    # not "GL ...": the GL install leaves it (unlinked)
# Flat shading is left out: GL's flat colour is its provoking vertex's, which the builder's meshes
# carry on every corner of a face and a mesh made in Blender does not.
SHADING_MODES = [("GOURAUD", "GL-exact (per vertex)", "GL's lighting per vertex, interpolated (Gouraud)"),
                 ("PHONG", "Per pixel", "GL's equation per pixel")]


# --- GL material <-> Principled BSDF ---------------------------------------------------------

def principled_inputs(face) -> dict[str, object]:
    """The Principled BSDF inputs for one GL material face (``legacy_gl.front``)."""
    diffuse, emission = tuple(face.diffuse), tuple(face.emission)
    level, tint = specular_level_and_tint(face.specular)
    return {"Base Color": (*diffuse[:3], 1.0), "Alpha": diffuse[3], "Metallic": 0.0,
            "Roughness": roughness_from_shininess(face.shininess),
            "Specular IOR Level": level, "Specular Tint": (*tint, 1.0),
            "Emission Color": (*emission[:3], 1.0), "Emission Strength": 1.0}


def _output_node(tree):
    outputs = [node for node in tree.nodes if node.bl_idname == "ShaderNodeOutputMaterial"]
    active = [node for node in outputs if node.is_active_output]
    return (active or outputs or [None])[0]


def principled_node(material):
    """The Principled BSDF feeding the material's output (or else any in its tree), or None."""
    tree = material.node_tree
    if tree is None:
        return None
    output = _output_node(tree)
    if output is not None and output.inputs["Surface"].is_linked:
        node = output.inputs["Surface"].links[0].from_node
        if node.bl_idname == "ShaderNodeBsdfPrincipled":
            return node
    return next((node for node in tree.nodes if node.bl_idname == "ShaderNodeBsdfPrincipled"), None)


def _value(node, name):
    value = node.inputs[name].default_value
    return tuple(value) if hasattr(value, "__len__") else float(value)


def gl_face_from_material(material) -> dict[str, object]:
    """GL material values for a material that never was GL: the inverse of
    :func:`principled_inputs`. Ambient = diffuse = Base Color (GL's usual
    GL_AMBIENT_AND_DIFFUSE: the world's light reflects off the base colour), alpha from Alpha;
    specular = Specular Tint × Specular IOR Level; shininess from Roughness; emission =
    Emission Color × Emission Strength. Without a Principled BSDF, the viewport settings:
    diffuse_color, specular_color × specular_intensity, roughness. Linked inputs (textures)
    are read at their unlinked values."""
    node = principled_node(material)
    if node is None:
        base = tuple(material.diffuse_color)
        alpha = base[3]
        specular = tuple(float(v) * material.specular_intensity for v in material.specular_color[:3])
        roughness = material.roughness
        emission = (0.0, 0.0, 0.0)
    else:
        base = _value(node, "Base Color")
        alpha = _value(node, "Alpha")
        level = _value(node, "Specular IOR Level")
        specular = tuple(v * level for v in _value(node, "Specular Tint")[:3])
        roughness = _value(node, "Roughness")
        strength = _value(node, "Emission Strength")
        emission = tuple(v * strength for v in _value(node, "Emission Color")[:3])
    return {"ambient": (*base[:3], 1.0), "diffuse": (*base[:3], alpha), "specular": (*specular, 1.0),
            "emission": (*emission, 1.0), "shininess": shininess_from_roughness(roughness)}


# --- Blender light -> GL light -----------------------------------------------------------------

def spot_cone_from_blend(spot_size: float, spot_blend: float) -> tuple[float, float]:
    """GL's (cutoff in degrees, exponent) for Blender's spot cone and soft edge. Cycles'
    edge (measured: it is exactly this) is a smoothstep in cos θ from the cone,
    cos(size/2), over ``blend · (1 − cos(size/2))``; GL's cutoff goes where that edge is
    one half, and the exponent is the least-squares fit of GL's (cos θ)^e inside it to
    Blender's profile over the cone's solid angle (weight sin θ). Blend 0: size/2 and 0."""
    half = min(spot_size / 2.0, math.pi / 2.0)
    cos_half = math.cos(half)
    band = spot_blend * (1.0 - cos_half)
    if band <= 0.0 or half <= 0.0:
        return math.degrees(half), 0.0
    cutoff = math.acos(min(cos_half + band / 2.0, 1.0))
    theta = (np.arange(1024) + 0.5) * (half / 1024)
    cos_theta, weight = np.cos(theta), np.sin(theta)
    t = np.clip((cos_theta - cos_half) / band, 0.0, 1.0)
    target = t * t * (3.0 - 2.0 * t)
    inside, log_cos = theta <= cutoff, np.log(cos_theta)

    def error(exponent: float) -> float:
        gl = np.where(inside, np.exp(exponent * log_cos), 0.0)
        return float(np.sum(weight * (gl - target) ** 2))

    low, high = 0.0, SHININESS_MAX   # golden-section search; the error is unimodal in e
    ratio = (math.sqrt(5.0) - 1.0) / 2.0
    for _ in range(60):
        a, b = high - ratio * (high - low), low + ratio * (high - low)
        if error(a) <= error(b):
            high = b
        else:
            low = a
    return math.degrees(cutoff), (low + high) / 2.0


def gl_light_parameters(light) -> dict[str, object]:
    """GL light parameters for a Blender light (``bpy.types.Light``) so that a white diffuse
    surface gets from GL's n·L term what Cycles renders it (measured: a Sun of strength S
    gives S/π, a Point or Spot of power P at distance d gives P / (4π² d²), an Area light
    P cos θ / (π² d²)). Diffuse = colour × diffuse_factor × k, specular = colour ×
    specular_factor × k; ambient 0 (the world's light is the light model's ambient)."""
    colour = np.array(light.color[:3], dtype=np.float64)
    kind = light.type
    params = {"positional": kind != "SUN", "spot_cutoff": 180.0, "spot_exponent": 0.0,
              "spot_direction": (0.0, 0.0, -1.0), "constant_attenuation": 1.0,
              "linear_attenuation": 0.0, "quadratic_attenuation": 0.0}
    power = float(light.energy)
    if kind == "SUN":
        scale = power / math.pi
    else:
        scale = 1.0 if power > 0.0 else 0.0
        per_distance = {"POINT": 4.0 * math.pi ** 2, "SPOT": 4.0 * math.pi ** 2, "AREA": math.pi ** 2}[kind]
        params.update(constant_attenuation=0.0,
                      quadratic_attenuation=per_distance / power if power > 0.0 else 1.0)
        if kind == "SPOT":
            cutoff, exponent = spot_cone_from_blend(light.spot_size, light.spot_blend)
            params.update(spot_cutoff=cutoff, spot_exponent=exponent)
        elif kind == "AREA":  # a Lambertian emitter facing -Z: intensity ∝ cos θ over the hemisphere
            params.update(spot_cutoff=90.0, spot_exponent=1.0)
    params["ambient"] = (0.0, 0.0, 0.0, 1.0)
    params["diffuse"] = (*(colour * light.diffuse_factor * scale), 1.0)
    params["specular"] = (*(colour * light.specular_factor * scale), 1.0)
    return params


def make_gl_light(obj, index: int) -> None:
    """The Blender light object becomes GL_LIGHT<index> (its parameters from its light data)."""
    gl = obj.legacy_gl_light
    gl.is_light, gl.index, gl.enabled = True, index, True
    for name, value in gl_light_parameters(obj.data).items():
        setattr(gl, name, value)


def scene_gl_lights(scene, report=None) -> list:
    """The scene's Blender lights (by name, at most GL's eight) made GL lights 0, 1, …"""
    # An imported GL light is a Blender light too, but its GL values are the script's: left as they are.
    lights = sorted((obj for obj in scene.objects if obj.type == "LIGHT" and not obj.legacy_gl_light.imported),
                    key=lambda obj: obj.name)
    if len(lights) > MAX_LIGHTS and report is not None:
        report({"WARNING"}, f"GL has {MAX_LIGHTS} lights: {', '.join(o.name for o in lights[MAX_LIGHTS:])} "
                            f"left out")
    lights = lights[:MAX_LIGHTS]
    for index, obj in enumerate(lights):
        make_gl_light(obj, index)
    return lights


def world_ambient(scene) -> tuple[float, float, float, float]:
    """The light model's ambient: the world's Background colour × strength (its viewport colour
    without a node tree), the uniform light Blender's world gives; black without a world."""
    world = scene.world
    if world is None:
        return (0.0, 0.0, 0.0, 1.0)
    tree = world.node_tree
    background = None if tree is None else next(
        (node for node in tree.nodes if node.bl_idname == "ShaderNodeBackground"), None)
    if background is None:
        return (*world.color[:3], 1.0)
    strength = float(background.inputs["Strength"].default_value)
    return (*(float(v) * strength for v in background.inputs["Color"].default_value[:3]), 1.0)


# --- geometry -----------------------------------------------------------------------------------

def prepare_geometry(obj) -> None:
    """A mesh the scene builder did not make gets what the GL groups read: world-space corner
    positions (``gl_position``) and unit normals (``gl_normal``), written again on each Apply
    (a moved or edited object needs Apply again)."""
    mesh = obj.data
    if NORMAL_ATTRIBUTE in mesh.attributes and not mesh.get(APPLIED_GEOMETRY):
        return  # the builder's mesh: already in GL's terms
    world = np.array(obj.matrix_world, dtype=np.float64)
    vertices = np.empty(len(mesh.vertices) * 3, dtype=np.float32)
    mesh.vertices.foreach_get("co", vertices)
    loop_vertices = np.empty(len(mesh.loops), dtype=np.int32)
    mesh.loops.foreach_get("vertex_index", loop_vertices)
    local = vertices.reshape(-1, 3).astype(np.float64)[loop_vertices]
    positions = local @ world[:3, :3].T + world[:3, 3]
    normals = np.empty(len(mesh.loops) * 3, dtype=np.float32)
    mesh.corner_normals.foreach_get("vector", normals)
    normals = normals.reshape(-1, 3).astype(np.float64) @ np.linalg.inv(world[:3, :3])
    length = np.linalg.norm(normals, axis=1, keepdims=True)
    normals = np.where(length > 0, normals / np.where(length > 0, length, 1.0), 0.0)
    for name, values in ((POSITION_ATTRIBUTE, positions), (NORMAL_ATTRIBUTE, normals)):
        attribute = mesh.attributes.get(name)
        if attribute is not None:
            mesh.attributes.remove(attribute)
        mesh.attributes.new(name, "FLOAT_VECTOR", "CORNER").data.foreach_set(
            "vector", values.astype(np.float32).ravel())
    mesh[APPLIED_GEOMETRY] = True
    mesh.update()


# --- the conversions --------------------------------------------------------------------------

def restore_gl(material, mode: str | None = None) -> None:
    """GL shading back on a GL material from its kept ``legacy_gl`` values (unchanged)."""
    mode = mode or material.get(RESTORE_MODE) or material.get(node_materials.MODE_PROPERTY) or "GOURAUD"
    method = material.get(RESTORE_METHOD) or material.get(node_materials.METHOD_PROPERTY)
    node_materials.install_shading(material, mode, method)
    for name in (RESTORE_MODE, RESTORE_METHOD, CONVERTED):
        if name in material:
            del material[name]


def apply_formula(material, lights, scene, mode: str) -> None:
    """A material that never was GL becomes one by :func:`gl_face_from_material`."""
    values = gl_face_from_material(material)
    gl = material.legacy_gl
    gl.is_gl = True
    gl.lighting = True
    for face in (gl.front, gl.back):
        for name, value in values.items():
            setattr(face, name, value)
    gl.model_ambient = world_ambient(scene)
    gl.local_viewer = True       # Blender's highlights use the true direction to the camera
    gl.two_side = False
    gl.separate_specular = False
    gl.color_material_face = "NONE"
    gl.normalize = True
    gl.rescale_normal = False
    gl.shade_model = "SMOOTH"
    gl.front_face = "CCW"        # Blender's front faces wind counter-clockwise, as GL's default
    gl.material_per_corner = False
    _use_lights(material, lights)
    material[FROM_BLENDER] = True
    if material.node_tree is None:
        material.use_nodes = True
    node_materials.install_shading(material, mode)


def _use_lights(material, lights) -> None:
    gl = material.legacy_gl
    gl.lights.clear()
    for obj in lights:
        gl.lights.add().light = obj


def convert_to_principled(material) -> None:
    """The GL shading off, the closest Principled BSDF on; ``legacy_gl`` stays as it was."""
    if not material.legacy_gl.is_gl:
        raise ValueError(f"material {material.name!r} is not a GL material")
    if not material.get(CONVERTED):
        material[RESTORE_MODE] = material.get(node_materials.MODE_PROPERTY) or (
            "FLAT" if material.legacy_gl.shade_model == "FLAT" else "GOURAUD")
        method = material.get(node_materials.METHOD_PROPERTY)
        if method:
            material[RESTORE_METHOD] = method
    node_materials.remove_shading(material)
    if material.node_tree is None:
        material.use_nodes = True
    tree = material.node_tree
    for node in list(tree.nodes):
        if node.bl_idname == "ShaderNodeOutputMaterial":
            tree.nodes.remove(node)
    bsdf = tree.nodes.get(PRINCIPLED_NAME) or tree.nodes.new("ShaderNodeBsdfPrincipled")
    bsdf.name = bsdf.label = PRINCIPLED_NAME
    for name, value in principled_inputs(material.legacy_gl.front).items():
        bsdf.inputs[name].default_value = value
    output = tree.nodes.new("ShaderNodeOutputMaterial")
    output.location = (bsdf.location[0] + 400, bsdf.location[1])
    output.is_active_output = True
    tree.links.new(bsdf.outputs["BSDF"], output.inputs["Surface"])
    material.diffuse_color = tuple(material.legacy_gl.front.diffuse)
    material[CONVERTED] = True


# --- operators -----------------------------------------------------------------------------

def _selected_meshes(context) -> list:
    objects = list(getattr(context, "selected_objects", None) or [])
    active = getattr(context, "active_object", None)
    if active is not None and active not in objects and active.select_get():
        objects.append(active)
    return [obj for obj in objects if obj.type == "MESH"]


def _materials_of(objects) -> list:
    found = []
    for obj in objects:
        for slot in obj.material_slots:
            if slot.material is not None and slot.material not in found:
                found.append(slot.material)
    return found


def _target_materials(context, active_only: bool) -> list:
    if active_only:
        material = getattr(context, "material", None)
        if material is None and context.object is not None:
            material = context.object.active_material
        return [] if material is None else [material]
    return _materials_of(_selected_meshes(context))


class OBJECT_OT_legacy_gl_apply(bpy.types.Operator):
    """The selected objects' materials become GL materials (their base colour, specular, roughness and
    emission; a converted GL material gets its exact GL values back) and the scene's lights GL lights"""
    bl_idname = "object.legacy_gl_apply"
    bl_label = "Apply GL Lighting"
    bl_options = {"REGISTER", "UNDO"}

    shading: EnumProperty(name="Shading", items=SHADING_MODES, default="GOURAUD")

    @classmethod
    def poll(cls, context):
        return context.scene is not None and bool(_selected_meshes(context))

    def execute(self, context):
        scene = context.scene
        if scene.camera is None:
            self.report({"ERROR"}, "GL lights in eye space: the scene needs a camera")
            return {"CANCELLED"}
        lights = scene_gl_lights(scene, self.report)
        objects = _selected_meshes(context)
        for obj in objects:
            if not obj.material_slots:
                obj.data.materials.append(bpy.data.materials.new(f"GL {obj.name}"))
            prepare_geometry(obj)
        restored = applied = 0
        for material in _materials_of(objects):
            if material.legacy_gl.is_gl:
                if material.get(FROM_BLENDER):  # made from Blender's scene: its lights as they are now
                    _use_lights(material, lights)
                restore_gl(material)
                restored += 1
            else:
                apply_formula(material, lights, scene, self.shading)
                applied += 1
        self.report({"INFO"}, f"{applied} material(s) made GL, {restored} restored, {len(lights)} GL light(s)")
        return {"FINISHED"}


class MATERIAL_OT_legacy_gl_to_principled(bpy.types.Operator):
    """Replace the GL shading with its closest Principled BSDF, for a modern pipeline; the exact GL
    values stay on the material (Restore GL Material brings them back)"""
    bl_idname = "material.legacy_gl_to_principled"
    bl_label = "Convert to Principled BSDF"
    bl_options = {"REGISTER", "UNDO"}

    active_only: BoolProperty(name="Active material only", default=False,
                              description="only the active material, not every material of the selected objects")

    @classmethod
    def poll(cls, context):
        return True

    def execute(self, context):
        materials = [m for m in _target_materials(context, self.active_only) if m.legacy_gl.is_gl]
        if not materials:
            self.report({"WARNING"}, "no GL material to convert")
            return {"CANCELLED"}
        for material in materials:
            convert_to_principled(material)
        self.report({"INFO"}, f"{len(materials)} material(s) converted to Principled BSDF")
        return {"FINISHED"}


class MATERIAL_OT_legacy_gl_restore(bpy.types.Operator):
    """Put a converted material's GL shading back, from its kept GL values (bit for bit)"""
    bl_idname = "material.legacy_gl_restore"
    bl_label = "Restore GL Material"
    bl_options = {"REGISTER", "UNDO"}

    active_only: BoolProperty(name="Active material only", default=False)

    def execute(self, context):
        materials = [m for m in _target_materials(context, self.active_only) if m.legacy_gl.is_gl]
        if not materials:
            self.report({"WARNING"}, "no GL material to restore")
            return {"CANCELLED"}
        for material in materials:
            restore_gl(material)
        return {"FINISHED"}


def _object_menu(self, context):
    self.layout.separator()
    self.layout.operator(OBJECT_OT_legacy_gl_apply.bl_idname)
    self.layout.operator(MATERIAL_OT_legacy_gl_to_principled.bl_idname)


def _material_menu(self, context):
    self.layout.separator()
    self.layout.operator(MATERIAL_OT_legacy_gl_to_principled.bl_idname).active_only = True
    self.layout.operator(MATERIAL_OT_legacy_gl_restore.bl_idname).active_only = True


CLASSES = (OBJECT_OT_legacy_gl_apply, MATERIAL_OT_legacy_gl_to_principled, MATERIAL_OT_legacy_gl_restore)
MENUS = (("VIEW3D_MT_object", _object_menu), ("MATERIAL_MT_context_menu", _material_menu))
