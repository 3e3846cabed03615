"""Apply GL Lighting on a scene made in Blender, Convert to Principled BSDF and Restore (issue 11).
bpy in this process; light.c's restored render against Mesa."""
from __future__ import annotations

import math
from types import SimpleNamespace

import bpy
import numpy as np
import pytest

from command_line import ROOT
from legacy_gl.addon.blender_contract import LIT_ATTRIBUTE
from legacy_gl.addon.gl.state import LightingSetup, LightModel, LightSource, Material
from legacy_gl.addon.lighting.equation import light_vertices
from legacy_gl.addon.reference import compare, harness
from legacy_gl.operators import conversions, pipeline

LIGHT_C = ROOT / "examples" / "light.c"


@pytest.fixture
def scene():
    pipeline.empty_file()
    return bpy.context.scene


def _render(scene, path) -> np.ndarray:
    pipeline.render_png(scene, "cycles", path)
    from PIL import Image
    return np.asarray(Image.open(path).convert("RGB"))


def _link(scene, obj):
    scene.collection.objects.link(obj)
    return obj


def _blender_scene(scene):
    """A UV sphere with a Principled material, a Sun and a Point light, a camera: never GL."""
    bpy.ops.mesh.primitive_uv_sphere_add(segments=32, ring_count=16, radius=1.0, location=(0.2, 0.1, 0.0))
    sphere = bpy.context.active_object
    sphere.data.shade_smooth()
    material = bpy.data.materials.new("Clay")
    if material.node_tree is None:
        material.use_nodes = True
    bsdf = material.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (0.8, 0.35, 0.2, 1.0)
    bsdf.inputs["Roughness"].default_value = 0.5
    bsdf.inputs["Specular IOR Level"].default_value = 0.5
    bsdf.inputs["Specular Tint"].default_value = (1.0, 1.0, 1.0, 1.0)
    sphere.data.materials.append(material)
    sun = _link(scene, bpy.data.objects.new("Sun", bpy.data.lights.new("Sun", "SUN")))
    sun.data.energy = 2.5
    sun.data.color = (1.0, 0.95, 0.9)
    sun.rotation_euler = (math.radians(40), math.radians(-30), 0.0)
    point = _link(scene, bpy.data.objects.new("Point", bpy.data.lights.new("Point", "POINT")))
    point.data.energy = 400.0
    point.data.color = (0.6, 0.7, 1.0)
    point.location = (2.0, -2.5, 1.5)
    camera = _link(scene, bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera")))
    camera.location = (0.0, -6.0, 0.5)
    camera.rotation_euler = (math.radians(90), 0.0, 0.0)
    scene.camera = camera
    scene.render.resolution_x, scene.render.resolution_y = 160, 120
    scene.world = bpy.data.worlds.new("World")
    if scene.world.node_tree is None:  # Blender 5 gives a new world its tree (use_nodes goes in 6)
        scene.world.use_nodes = True
    scene.world.node_tree.nodes["Background"].inputs["Color"].default_value = (0.05, 0.05, 0.05, 1.0)
    for obj in scene.objects:
        obj.select_set(obj == sphere)
    bpy.context.view_layer.objects.active = sphere
    bpy.context.view_layer.update()
    return sphere, material, sun, point, camera


def _expected_lit(sphere, material, sun, point, camera) -> np.ndarray:
    """The core's colours for the GL state the README's rule gives, computed here from it."""
    rgb = np.array((0.8, 0.35, 0.2))
    shininess = 2.0 / 0.25 ** 2 - 2.0    # Roughness 0.5: α = 0.25, s = 2/α² − 2 = 30
    face = Material(ambient=(*rgb, 1.0), diffuse=(*rgb, 1.0), specular=(0.5, 0.5, 0.5, 1.0),
                    emission=(0.0, 0.0, 0.0, 1.0), shininess=shininess)
    eye = np.linalg.inv(np.array(camera.matrix_world))
    sun_colour = np.array(sun.data.color) * 2.5 / math.pi
    sun_towards = eye[:3, :3] @ np.array(sun.matrix_world)[:3, 2]
    point_at = eye @ np.append(np.array(point.location), 1.0)
    lights = [LightSource(diffuse=(*sun_colour, 1.0), specular=(*sun_colour, 1.0),
                          position=(*sun_towards, 0.0), enabled=True),
              LightSource(diffuse=(*point.data.color, 1.0), specular=(*point.data.color, 1.0),
                          position=(*point_at[:3], 1.0), constant_attenuation=0.0,
                          quadratic_attenuation=4 * math.pi ** 2 / 400.0, enabled=True)]
    lights += [LightSource() for _ in range(6)]
    setup = LightingSetup(lighting=True, lights=tuple(lights), front=face, back=face,
                          model=LightModel(ambient=(0.05, 0.05, 0.05, 1.0), local_viewer=True),
                          normalize=True)
    mesh = sphere.data
    world = np.array(sphere.matrix_world)
    co = np.array([v.co for v in mesh.vertices])
    loops = np.array([loop.vertex_index for loop in mesh.loops])
    positions = co[loops] @ world[:3, :3].T + world[:3, 3]
    normals = np.array([n.vector for n in mesh.corner_normals]) @ np.linalg.inv(world[:3, :3])
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    eye_positions = np.concatenate([positions, np.ones((len(positions), 1))], axis=1) @ eye.T
    lit = light_vertices(setup, eye_positions, normals @ eye[:3, :3].T)
    return np.clip(lit.front[:, :3], 0.0, 1.0)


def _lit_corners(obj) -> np.ndarray:
    evaluated = obj.evaluated_get(bpy.context.evaluated_depsgraph_get())
    attribute = evaluated.data.attributes[LIT_ATTRIBUTE]
    values = np.empty(len(evaluated.data.loops) * 4, dtype=np.float32)
    attribute.data.foreach_get("color", values)
    return values.reshape(-1, 4)[:, :3].astype(np.float64)


def test_the_light_rule():
    sun = bpy.data.lights.new("s", "SUN")
    sun.energy, sun.color = math.pi, (1.0, 0.5, 0.25)
    params = conversions.gl_light_parameters(sun)
    assert params["diffuse"] == pytest.approx((1.0, 0.5, 0.25, 1.0)) and params["specular"] == params["diffuse"]
    assert not params["positional"]
    spot = bpy.data.lights.new("p", "SPOT")
    spot.energy, spot.spot_size, spot.spot_blend = 100.0, math.radians(60), 0.4
    params = conversions.gl_light_parameters(spot)
    assert params["positional"]
    assert params["quadratic_attenuation"] == pytest.approx(4 * math.pi ** 2 / 100.0)
    assert params["constant_attenuation"] == 0.0
    # the cutoff where Cycles' smoothstep edge is one half; a hard edge is the cone itself
    cos_half = math.cos(math.radians(30))
    assert math.cos(math.radians(params["spot_cutoff"])) == pytest.approx(cos_half + 0.4 * (1 - cos_half) / 2)
    assert 0.0 < params["spot_exponent"] < 128.0
    spot.spot_blend = 0.0
    params = conversions.gl_light_parameters(spot)
    assert (params["spot_exponent"], params["spot_cutoff"]) == (0.0, pytest.approx(30.0))
    area = bpy.data.lights.new("a", "AREA")
    area.energy = 50.0
    params = conversions.gl_light_parameters(area)
    assert (params["spot_cutoff"], params["spot_exponent"]) == (90.0, 1.0)
    assert params["quadratic_attenuation"] == pytest.approx(math.pi ** 2 / 50.0)


def test_the_roughness_formula_round_trips():
    for shininess in (0.0, 1.0, 10.0, 30.0, 64.0, 128.0):
        roughness = conversions.roughness_from_shininess(shininess)
        assert conversions.shininess_from_roughness(roughness) == pytest.approx(shininess, abs=1e-9)
    assert conversions.roughness_from_shininess(0.0) == 1.0
    assert conversions.shininess_from_roughness(0.1) == 128.0  # smoother than GL's sharpest highlight


@pytest.mark.parametrize("transformed", [False, True])
def test_apply_lights_a_blender_scene_as_the_readme_rule_says(scene, tmp_path, transformed):
    sphere, material, sun, point, camera = _blender_scene(scene)
    if transformed:  # the mesh's own space is not the world's: rotated, non-uniformly scaled
        sphere.rotation_euler, sphere.scale = (0.3, -0.5, 0.9), (1.2, 0.7, 0.9)
        bpy.context.view_layer.update()
    assert bpy.ops.object.legacy_gl_apply() == {"FINISHED"}
    gl = material.legacy_gl
    assert gl.is_gl and [ref.light.name for ref in gl.lights] == ["Point", "Sun"]
    assert sun.legacy_gl_light.is_light and not sun.legacy_gl_light.positional
    assert point.legacy_gl_light.positional
    assert tuple(gl.front.diffuse) == pytest.approx((0.8, 0.35, 0.2, 1.0))
    assert gl.front.shininess == pytest.approx(30.0, abs=1e-4)
    expected = _expected_lit(sphere, material, sun, point, camera)
    lit = _lit_corners(sphere)
    assert np.abs(lit - expected).max() <= 1e-5
    assert expected.max() > 0.5 and expected.min() < 0.1  # lit and unlit sides
    first = _render(scene, tmp_path / "applied.png")
    assert first.std() > 10  # shading, not a flat fill
    point.location = (-2.5, -2.0, -1.0)
    bpy.context.view_layer.update()
    moved_lit = _lit_corners(sphere)
    assert np.abs(moved_lit - _expected_lit(sphere, material, sun, point, camera)).max() <= 1e-5
    moved = _render(scene, tmp_path / "moved.png")
    assert compare.compare_images(first, moved).within_1 < 0.95  # the light moved, the render shows it


@pytest.mark.parametrize("lights, mean, within_2", [(("Sun", "Point"), 0.3, 0.99), (("Area",), 0.3, 0.99)])
def test_apply_renders_what_cycles_renders_with_the_blender_lights(scene, tmp_path, lights, mean, within_2):
    """The light rule's ground: on a diffuse-only Principled (no specular, Roughness 1) lit by
    the lights and the world, Cycles' own path-traced render and the GL material's per-pixel
    render after Apply agree away from silhouettes (measured: 99.8-99.9 % within 2 levels,
    mean 0.19; the rest is Cycles' noise at 256 samples)."""
    sphere, material, sun, point, camera = _blender_scene(scene)
    bsdf = material.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Specular IOR Level"].default_value = 0.0
    bsdf.inputs["Roughness"].default_value = 1.0
    area = _link(scene, bpy.data.objects.new("Area", bpy.data.lights.new("Area", "AREA")))
    area.data.energy, area.data.size = 150.0, 0.01
    area.location, area.rotation_euler = (-2.0, -2.0, -1.0), (math.radians(120), 0.0, math.radians(-45))
    for light in (sun, point, area):
        if light.name not in lights:
            bpy.data.objects.remove(light)
    from legacy_gl.operators import render_settings
    render_settings.configure_colour_management(scene)
    scene.render.engine = "CYCLES"
    cycles = scene.cycles
    cycles.samples, cycles.use_denoising, cycles.use_adaptive_sampling, cycles.max_bounces = 256, False, False, 0
    scene.render.filepath = str(tmp_path / "cycles.png")
    bpy.ops.render.render(write_still=True)
    from PIL import Image
    path_traced = np.asarray(Image.open(tmp_path / "cycles.png").convert("RGB")).astype(float)
    assert bpy.ops.object.legacy_gl_apply(shading="PHONG") == {"FINISHED"}
    gl = _render(scene, tmp_path / "gl.png").astype(float)
    assert gl.std() > 10
    error = compare.compare_images(gl.astype(np.uint8), path_traced.astype(np.uint8))  # edges left out
    assert error.mean_abs <= mean and error.within_2 >= within_2, error.summary()


def test_apply_again_takes_a_new_light_and_keeps_the_material(scene):
    sphere, material, sun, point, camera = _blender_scene(scene)
    bpy.ops.object.legacy_gl_apply()
    before = _gl_values(material.legacy_gl.front)
    spot = _link(scene, bpy.data.objects.new("Spot", bpy.data.lights.new("Spot", "SPOT")))
    spot.location = (0.0, -3.0, 3.0)
    bpy.ops.object.legacy_gl_apply()
    assert [ref.light.name for ref in material.legacy_gl.lights] == ["Point", "Spot", "Sun"]
    assert sorted(obj.legacy_gl_light.index for obj in (sun, point, spot)) == [0, 1, 2]
    assert _gl_values(material.legacy_gl.front) == before


class _Layout:
    def __init__(self):
        self.drawn = []

    def operator(self, idname, **_):
        self.drawn.append(idname)
        return SimpleNamespace()

    def __getattr__(self, name):  # prop, label, row, column, box...: record nothing, chain
        return lambda *args, **kwargs: self


def test_the_buttons_and_menu_entries_are_where_users_look(scene):
    from legacy_gl.operators import panels
    sphere, material, *_ = _blender_scene(scene)
    context = SimpleNamespace(material=material)
    assert panels.MATERIAL_PT_legacy_gl_apply.poll(context) and not panels.MATERIAL_PT_legacy_gl.poll(context)
    layout = _Layout()
    panels.MATERIAL_PT_legacy_gl_apply.draw(SimpleNamespace(layout=layout), context)
    assert layout.drawn == ["object.legacy_gl_apply"]
    bpy.ops.object.legacy_gl_apply()
    for expected in ("material.legacy_gl_to_principled", "material.legacy_gl_restore"):
        layout = _Layout()
        panels.MATERIAL_PT_legacy_gl.draw(SimpleNamespace(layout=layout), context)
        assert layout.drawn == [expected]
        bpy.ops.material.legacy_gl_to_principled()
    layout = _Layout()
    conversions._object_menu(SimpleNamespace(layout=layout), bpy.context)
    assert layout.drawn == ["object.legacy_gl_apply", "material.legacy_gl_to_principled"]
    assert conversions._object_menu in bpy.types.VIEW3D_MT_object.draw._draw_funcs
    assert conversions._material_menu in bpy.types.MATERIAL_MT_context_menu.draw._draw_funcs


def test_apply_then_convert_gives_the_principled_inputs_back(scene):
    sphere, material, *_ = _blender_scene(scene)
    bsdf = material.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Emission Color"].default_value = (0.1, 0.2, 0.3, 1.0)
    bsdf.inputs["Emission Strength"].default_value = 1.0
    before = {name: bsdf.inputs[name].default_value for name in
              ("Base Color", "Roughness", "Specular IOR Level", "Specular Tint", "Emission Color")}
    before = {name: tuple(v) if hasattr(v, "__len__") else v for name, v in before.items()}
    bpy.ops.object.legacy_gl_apply()
    assert bpy.ops.material.legacy_gl_to_principled() == {"FINISHED"}
    converted = conversions.principled_node(material)
    assert converted.name == conversions.PRINCIPLED_NAME
    for name, value in before.items():
        after = converted.inputs[name].default_value
        assert (tuple(after) if hasattr(after, "__len__") else after) == pytest.approx(value, abs=1e-6), name


def _gl_values(owner) -> dict:
    values = {}
    for prop in owner.bl_rna.properties:
        name = prop.identifier
        if name in ("rna_type", "group_key"):
            continue
        value = getattr(owner, name)
        if prop.type == "POINTER":
            values[name] = _gl_values(value) if isinstance(value, bpy.types.PropertyGroup) else value
        elif prop.type == "COLLECTION":
            values[name] = [_gl_values(item) for item in value]
        else:
            values[name] = tuple(value) if getattr(prop, "is_array", False) else value
    return values


@pytest.fixture(scope="module")
def mesa_light():
    return harness.render_reference(LIGHT_C)


def test_gl_to_principled_to_gl_is_bit_exact_on_light_c(scene, tmp_path, mesa_light):
    assert bpy.ops.import_scene.legacy_gl(filepath=str(LIGHT_C)) == {"FINISHED"}
    materials = [m for m in bpy.data.materials if m.legacy_gl.is_gl]
    assert materials
    before = {m.name: _gl_values(m.legacy_gl) for m in materials}
    meshes = [obj for obj in scene.objects if obj.type == "MESH"]
    for obj in scene.objects:
        obj.select_set(obj in meshes)
    bpy.context.view_layer.objects.active = meshes[0]
    assert bpy.ops.material.legacy_gl_to_principled() == {"FINISHED"}
    assert all(conversions.principled_node(m) is not None for m in materials)
    assert {m.name: _gl_values(m.legacy_gl) for m in materials} == before
    principled = _render(scene, tmp_path / "principled.png")
    assert compare.compare_images(mesa_light, principled).within_1 < 0.9  # the approximation is not GL
    assert bpy.ops.object.legacy_gl_apply() == {"FINISHED"}  # on a converted material: its kept values
    assert {m.name: _gl_values(m.legacy_gl) for m in materials} == before
    restored = _render(scene, tmp_path / "restored.png")
    error = compare.compare_images(mesa_light, restored)
    assert error.within_1 >= 0.999 and error.mean_abs <= 0.1, error.summary()


def test_convert_then_the_formula_gives_the_gl_values_back_approximately(scene):
    """The formula alone (what Apply uses on a material that never was GL) inverts Convert to
    float32 rounding, except ambient, which Principled does not have (Apply takes Base Color)."""
    assert bpy.ops.import_scene.legacy_gl(filepath=str(LIGHT_C)) == {"FINISHED"}
    mesh = next(obj for obj in scene.objects if obj.type == "MESH")
    bpy.context.view_layer.objects.active = mesh
    mesh.select_set(True)
    material = mesh.active_material
    bpy.ops.material.legacy_gl_to_principled()
    front = material.legacy_gl.front
    assert front.shininess > 0 and max(front.specular[:3]) > 0  # light.c's highlight
    values = conversions.gl_face_from_material(material)  # as if it never was GL
    for name in ("diffuse", "specular", "emission"):
        assert values[name] == pytest.approx(tuple(getattr(front, name)), abs=1e-6), name
    assert values["shininess"] == pytest.approx(front.shininess, rel=1e-5)
    assert values["ambient"] == pytest.approx((*front.diffuse[:3], 1.0))


def test_restore_operator_and_clean_removal(scene):
    assert bpy.ops.import_scene.legacy_gl(filepath=str(LIGHT_C)) == {"FINISHED"}
    mesh = next(obj for obj in scene.objects if obj.type == "MESH")
    bpy.context.view_layer.objects.active = mesh
    mesh.select_set(True)
    material = mesh.active_material
    before = _gl_values(material.legacy_gl)
    bpy.ops.material.legacy_gl_to_principled(active_only=True)
    assert material.get(conversions.CONVERTED) and not mesh.modifiers
    bpy.ops.material.legacy_gl_restore(active_only=True)
    assert _gl_values(material.legacy_gl) == before and not material.get(conversions.CONVERTED)
    assert material.legacy_gl.group_key
    from legacy_gl.operators import registration
    registration.unregister()
    try:
        for cls in (*conversions.CLASSES,):
            assert getattr(bpy.types, cls.__name__, None) is None
        assert not hasattr(bpy.types.Material, "legacy_gl")
    finally:
        registration.register()


def test_a_blender_light_made_a_gl_light_shows_its_parameters_in_the_light_tab(scene):
    from legacy_gl.operators import panels
    _blender_scene(scene)
    sun = bpy.data.objects["Sun"]
    assert not panels.DATA_PT_legacy_gl_light.poll(SimpleNamespace(object=sun))  # not GL yet
    bpy.ops.object.legacy_gl_apply()
    assert sun.legacy_gl_light.is_light
    assert panels.DATA_PT_legacy_gl_light.poll(SimpleNamespace(object=sun))
    assert not panels.DATA_PT_legacy_gl_light.poll(SimpleNamespace(object=bpy.data.objects["Camera"]))
    drawn = []
    layout = SimpleNamespace(label=lambda text="": drawn.append(text), prop=lambda owner, name: drawn.append(name))
    panels.DATA_PT_legacy_gl_light.draw(SimpleNamespace(layout=layout), SimpleNamespace(object=sun))
    assert drawn[0] == f"GL_LIGHT{sun.legacy_gl_light.index}" and {"diffuse", "specular", "spot_cutoff"} <= set(drawn)
    assert getattr(bpy.types, "DATA_PT_legacy_gl_light", None) is not None  # registered with the add-on
