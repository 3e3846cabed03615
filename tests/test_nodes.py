"""The generated node groups against the numpy lighting core (bpy, background).

Per vertex: the geometry-nodes group's gl_lit, read back from the evaluated mesh, and
the numpy path's gl_lit, against ``equation.light_vertices`` run on a setup built here
independently from the same random parameters. Per pixel: a 32×32 Cycles render of
the shader group against the same equation at every pixel centre.
"""
from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

import bpy  # noqa: E402
import mathutils  # noqa: E402

from legacy_gl.addon.gl.enums import GL_AMBIENT_AND_DIFFUSE, GL_BACK, GL_DIFFUSE, GL_EMISSION, GL_FRONT, GL_FRONT_AND_BACK, GL_SPECULAR, GL_AMBIENT  # noqa: E402
from legacy_gl.addon.gl.state import LightingSetup, LightModel, LightSource, Material  # noqa: E402
from legacy_gl.addon.lighting.equation import light_vertices  # noqa: E402
from legacy_gl.addon.lighting.key import lighting_key  # noqa: E402
from legacy_gl.nodes import materials  # noqa: E402
from legacy_gl.addon.blender_contract import LIT_ATTRIBUTE, LIT_BACK_ATTRIBUTE  # noqa: E402
from legacy_gl.nodes.equation_group import shader_group  # noqa: E402

from test_lighting_key import TOGGLES, base_setup, light_c_setup  # noqa: E402

_FACE_NAMES = {GL_FRONT: "FRONT", GL_BACK: "BACK", GL_FRONT_AND_BACK: "FRONT_AND_BACK"}
_MODE_NAMES = {GL_AMBIENT: "AMBIENT", GL_DIFFUSE: "DIFFUSE", GL_SPECULAR: "SPECULAR", GL_EMISSION: "EMISSION",
               GL_AMBIENT_AND_DIFFUSE: "AMBIENT_AND_DIFFUSE"}


def register_update_handlers():
    """Registers the update handlers for one test; the returned call puts back the state before,
    so that a later test (or the add-on's own registration) still finds them where it left them."""
    from legacy_gl.nodes import handlers
    was_registered = handlers.on_depsgraph_update in bpy.app.handlers.depsgraph_update_post
    handlers.register()
    return (lambda: None) if was_registered else handlers.unregister


@pytest.fixture(scope="module", autouse=True)
def registered():
    # The whole add-on, as Blender registers it (registering only the properties would
    # make pipeline.ensure_registered skip the operators for later test modules).
    from legacy_gl.operators import pipeline
    pipeline.ensure_registered()
    yield


@pytest.fixture
def scene():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    return scene


# -- building a test scene ------------------------------------------------------------------
def look_at(eye, target, up=(0.0, 1.0, 0.0)) -> np.ndarray:
    """world_from_camera for a camera at ``eye`` looking at ``target`` (camera looks down -Z)."""
    eye, target, up = (np.asarray(v, dtype=np.float64) for v in (eye, target, up))
    back = eye - target
    back /= np.linalg.norm(back)
    right = np.cross(up, back)
    right /= np.linalg.norm(right)
    matrix = np.eye(4)
    matrix[:3, 0], matrix[:3, 1], matrix[:3, 2], matrix[:3, 3] = right, np.cross(back, right), back, eye
    return matrix


def add_camera(scene, world_from_camera: np.ndarray, ortho_scale: float | None = None):
    data = bpy.data.cameras.new("cam")
    if ortho_scale is not None:
        data.type = "ORTHO"
        data.ortho_scale = ortho_scale
    camera = bpy.data.objects.new("cam", data)
    scene.collection.objects.link(camera)
    camera.matrix_world = mathutils.Matrix(world_from_camera.tolist())
    scene.camera = camera
    return camera


def add_light(scene, index: int, light: LightSource, world_from_light: np.ndarray, local_spot):
    obj = bpy.data.objects.new(f"GL_LIGHT{index}", None)
    scene.collection.objects.link(obj)
    obj.matrix_world = mathutils.Matrix(world_from_light.tolist())
    props = obj.legacy_gl_light
    props.is_light, props.index, props.enabled = True, index, light.enabled
    props.ambient, props.diffuse, props.specular = light.ambient, light.diffuse, light.specular
    props.positional = light.position[3] != 0
    props.spot_direction = local_spot
    props.spot_exponent, props.spot_cutoff = light.spot_exponent, light.spot_cutoff
    props.constant_attenuation = light.constant_attenuation
    props.linear_attenuation = light.linear_attenuation
    props.quadratic_attenuation = light.quadratic_attenuation
    return obj


def fill_material(material, setup: LightingSetup, lights) -> None:
    gl = material.legacy_gl
    gl.is_gl, gl.lighting = True, setup.lighting
    for face, values in ((gl.front, setup.front), (gl.back, setup.back)):
        face.ambient, face.diffuse, face.specular = values.ambient, values.diffuse, values.specular
        face.emission, face.shininess = values.emission, values.shininess
    gl.model_ambient = setup.model.ambient
    gl.local_viewer, gl.two_side = setup.model.local_viewer, setup.model.two_side
    gl.separate_specular = setup.model.separate_specular
    gl.normalize = setup.normalize
    if setup.color_material is None:
        gl.color_material_face = "NONE"
    else:
        gl.color_material_face = _FACE_NAMES[setup.color_material[0]]
        gl.color_material_mode = _MODE_NAMES[setup.color_material[1]]
    gl.lights.clear()
    for obj in lights:
        gl.lights.add().light = obj


def triangle_mesh(scene, material, positions, normals, colors):
    """Separate triangles: corner i of triangle t is row 3t+i of the arrays."""
    count = len(positions) // 3
    mesh = bpy.data.meshes.new("gl_mesh")
    mesh.from_pydata([tuple(p) for p in positions], [], [(3 * t, 3 * t + 1, 3 * t + 2) for t in range(count)])
    mesh.attributes.new("gl_normal", "FLOAT_VECTOR", "CORNER").data.foreach_set("vector", np.ravel(normals).astype(np.float32))
    mesh.attributes.new("gl_color", "FLOAT_COLOR", "CORNER").data.foreach_set("color", np.ravel(colors).astype(np.float32))
    mesh.materials.append(material)
    obj = bpy.data.objects.new("gl_object", mesh)
    scene.collection.objects.link(obj)
    return obj


class RandomScene:
    """A random GL setup placed in Blender, and the same setup in eye space for the core."""

    def __init__(self, scene, rng, setup: LightingSetup, corners: int = 60):
        self.world_from_camera = look_at(rng.uniform(-4, 4, 3) + (0, 0, 6), rng.uniform(-0.5, 0.5, 3))
        self.camera = add_camera(scene, self.world_from_camera)
        eye_from_world = np.linalg.inv(self.world_from_camera)
        self.eye_from_world = eye_from_world
        self.placements: dict[int, tuple[np.ndarray, tuple]] = {}
        self.objects: dict[int, bpy.types.Object] = {}
        self.setup = setup
        objects = []
        for index, light in enumerate(setup.lights):
            if not light.enabled:
                continue
            world_from_light = np.eye(4)
            world_from_light[:3, :3] = _rotation(rng.uniform(-math.pi, math.pi, 3))
            world_from_light[:3, 3] = rng.uniform(-3, 3, 3)
            local_spot = tuple(rng.normal(size=3))
            self.objects[index] = add_light(scene, index, light, world_from_light, local_spot)
            objects.append(self.objects[index])
            self.place_light(index, world_from_light, local_spot)
        self.material = bpy.data.materials.new("gl")
        fill_material(self.material, setup, objects)
        self.lights = objects
        self.positions = rng.uniform(-1.5, 1.5, (corners, 3))
        self.normals = rng.normal(size=(corners, 3)) * rng.uniform(0.5, 1.5, (corners, 1))
        self.colors = rng.uniform(0, 1, (corners, 4))
        self.object = triangle_mesh(scene, self.material, self.positions, self.normals, self.colors)

    def place_light(self, index: int, world_from_light: np.ndarray, local_spot=None) -> None:
        """Move light ``index`` in Blender, and where the core expects it (in eye space)."""
        local_spot = self.placements[index][1] if local_spot is None else local_spot
        self.placements[index] = (world_from_light, local_spot)
        self.objects[index].matrix_world = mathutils.Matrix(world_from_light.tolist())
        light = self.setup.lights[index]
        eye = self.eye_from_world
        position = (eye @ world_from_light[:, 3] if light.position[3] != 0
                    else np.append(eye[:3, :3] @ world_from_light[:3, 2], 0.0))
        spot = eye[:3, :3] @ world_from_light[:3, :3] @ np.asarray(local_spot)
        lights = list(self.setup.lights)
        lights[index] = replace(light, position=tuple(position), spot_direction=tuple(spot))
        self.setup = replace(self.setup, lights=tuple(lights))

    def expected(self):
        """(front, back) RGBA per corner from the core, secondary added after clamping."""
        if not self.setup.lighting:
            return np.clip(self.colors, 0, 1), None
        eye = np.concatenate([self.positions, np.ones((len(self.positions), 1))], axis=1) @ self.eye_from_world.T
        normals = self.normals @ self.eye_from_world[:3, :3].T
        if self.setup.normalize:
            normals = normals / np.linalg.norm(normals, axis=1, keepdims=True)
        lit = light_vertices(self.setup, eye, normals, self.colors)
        add = lambda p, s: p if s is None else np.concatenate([p[:, :3] + s, p[:, 3:]], axis=1)
        front = add(lit.front, lit.front_secondary)
        back = None if lit.back is None else add(lit.back, lit.back_secondary)
        return front, back


def _rotation(angles) -> np.ndarray:
    x, y, z = angles
    rx = np.array([[1, 0, 0], [0, math.cos(x), -math.sin(x)], [0, math.sin(x), math.cos(x)]])
    ry = np.array([[math.cos(y), 0, math.sin(y)], [0, 1, 0], [-math.sin(y), 0, math.cos(y)]])
    rz = np.array([[math.cos(z), -math.sin(z), 0], [math.sin(z), math.cos(z), 0], [0, 0, 1]])
    return rz @ ry @ rx


def random_setup(rng, two_side=None) -> LightingSetup:
    def color(p_zero=0.25):
        return (0.0, 0.0, 0.0, 1.0) if rng.random() < p_zero else tuple(rng.uniform(0, 1, 4))

    def material():
        return Material(ambient=color(), diffuse=color(0.1), specular=color(), emission=color(0.5),
                        shininess=float(rng.choice([0.0, rng.uniform(1, 100)])))

    lights = []
    for _ in range(8):
        positional = rng.random() < 0.5
        lights.append(LightSource(
            ambient=color(0.5), diffuse=color(0.1), specular=color(0.3),
            position=(0.0, 0.0, 1.0, 1.0 if positional else 0.0),
            spot_cutoff=float(rng.choice([180.0, rng.uniform(20, 90)])), spot_exponent=float(rng.uniform(0, 20)),
            constant_attenuation=float(rng.choice([1.0, rng.uniform(0.5, 2)])),
            linear_attenuation=float(rng.choice([0.0, rng.uniform(0, 0.5)])),
            quadratic_attenuation=float(rng.choice([0.0, rng.uniform(0, 0.2)])),
            enabled=rng.random() < 0.3))
    faces = [None, (GL_FRONT, GL_AMBIENT_AND_DIFFUSE), (GL_FRONT_AND_BACK, GL_DIFFUSE), (GL_BACK, GL_SPECULAR),
             (GL_FRONT, GL_EMISSION)]
    return LightingSetup(lighting=rng.random() < 0.95, lights=tuple(lights), front=material(), back=material(),
                         model=LightModel(ambient=color(), local_viewer=bool(rng.integers(0, 2)),
                                          two_side=bool(rng.integers(0, 2)) if two_side is None else two_side,
                                          separate_specular=bool(rng.integers(0, 2))),
                         color_material=faces[rng.integers(0, len(faces))], normalize=bool(rng.integers(0, 2)))


def evaluated_corner_colors(obj, name: str) -> np.ndarray:
    depsgraph = bpy.context.evaluated_depsgraph_get()
    mesh = obj.evaluated_get(depsgraph).data
    attribute = mesh.attributes[name]
    assert attribute.domain == "CORNER"
    values = np.empty(len(mesh.loops) * 4, dtype=np.float32)
    attribute.data.foreach_get("color", values)
    return values.reshape(-1, 4).astype(np.float64)


def original_corner_colors(obj, name: str) -> np.ndarray:
    attribute = obj.data.attributes[name]
    values = np.empty(len(obj.data.loops) * 4, dtype=np.float32)
    attribute.data.foreach_get("color", values)
    return values.reshape(-1, 4).astype(np.float64)


TOLERANCE = 2e-4  # float32 node evaluation against the float64 core, colours in [0, 2]


def graph_signature(group) -> tuple:
    nodes = sorted((node.bl_idname, getattr(node, "operation", ""), getattr(node, "data_type", ""))
                   for node in group.nodes)
    return tuple(nodes), tuple(item.name for item in group.interface.items_tree)


# -- node counts and specialisation ----------------------------------------------------------
def test_light_c_group_is_a_quarter_of_the_all_on_group(scene):
    key = lighting_key(light_c_setup())
    for per_vertex in (False, True):
        from legacy_gl.nodes.equation_group import vertex_group
        group = vertex_group(key) if per_vertex else shader_group(key)
        all_on = materials.all_on_group(per_vertex=per_vertex)
        counted, total = materials.node_count(group), materials.node_count(all_on)
        print(f"{'per-vertex' if per_vertex else 'per-pixel'}: light.c group {group.name!r}: {counted} nodes; "
              f"all-on group: {total} nodes")
        assert 0 < counted <= total / 4


def test_a_clipped_vertex_group_adds_only_the_mix(scene):
    """Meshes cut by user clip planes get their own variant of a key's per-vertex group (the
    equation once, then the mix of three corners' colours); the groups of uncut meshes keep
    their size (light.c's: 22 nodes per pixel, 27 per vertex, as the README says)."""
    from legacy_gl.nodes.equation_group import vertex_group
    key = lighting_key(light_c_setup())
    plain, clipped = vertex_group(key), vertex_group(key, clipped=True)
    assert (materials.node_count(shader_group(key)), materials.node_count(plain)) == (22, 27)
    assert clipped is not plain and clipped is vertex_group(key, clipped=True)
    fetches = [node for node in clipped.nodes if node.bl_idname == "GeometryNodeFieldAtIndex"]
    # the weights and three indices read, then per mixed value: three fetches, three products, two sums
    assert materials.node_count(clipped) - materials.node_count(plain) == 5 + len(fetches) // 3 * 8
    assert len(fetches) in (3, 6) and all(node.domain == "CORNER" for node in fetches)


def test_every_key_feature_changes_the_graph(scene):
    base = shader_group(lighting_key(base_setup()))
    signatures = {graph_signature(base)}
    for name, toggle in sorted(TOGGLES.items()):
        group = shader_group(lighting_key(toggle(base_setup())))
        assert group.name != base.name, name
        signature = graph_signature(group)
        assert signature not in signatures, f"{name}: the graph is the same as another key's"
        signatures.add(signature)


def test_one_group_per_key_is_shared(scene):
    rng = np.random.default_rng(7)
    first = RandomScene(scene, rng, random_setup(rng, two_side=False))
    materials.install_shading(first.material, "PHONG")
    second = bpy.data.materials.new("gl copy")
    fill_material(second, first.setup, list(first.objects.values()))
    second.legacy_gl.front.diffuse = (0.123, 0.5, 0.25, 1.0)  # another value, the same key
    before = len(bpy.data.node_groups)
    materials.install_shading(second, "PHONG")
    materials.install_shading(second, "PHONG")  # idempotent
    assert len(bpy.data.node_groups) == before
    groups = [m.node_tree.nodes["GL lighting"].node_tree for m in (first.material, second)]
    assert groups[0] == groups[1]
    assert len([n for n in second.node_tree.nodes if n.bl_idname == "ShaderNodeGroup"]) == 1


# -- per vertex: both methods against the core ---------------------------------------------
def assert_drivers_valid(owner) -> int:
    """Every driver evaluates, as a simple expression (no Python needed); returns how many."""
    fcurves = owner.animation_data.drivers if owner.animation_data else []
    for fcurve in fcurves:
        assert fcurve.driver.is_valid and fcurve.driver.is_simple_expression, fcurve.data_path
    return len(fcurves)


@pytest.mark.parametrize("method,all_on", [("NUMPY", False), ("GEOMETRY_NODES", False), ("GEOMETRY_NODES", True)])
def test_vertex_colors_match_the_core_on_random_setups(scene, method, all_on):
    rng = np.random.default_rng(11 + all_on)
    worst = 0.0
    for trial in range(4):
        for obj in list(bpy.data.objects):  # keep the groups: building the all-on one takes seconds
            bpy.data.objects.remove(obj)
        random = RandomScene(bpy.context.scene, rng, random_setup(rng))
        front, back = random.expected()
        materials.install_shading(random.material, "GOURAUD", method, all_on=all_on)
        read = original_corner_colors if method == "NUMPY" else evaluated_corner_colors
        bpy.context.view_layer.update()
        worst = max(worst, np.abs(read(random.object, LIT_ATTRIBUTE) - front).max())
        if method == "GEOMETRY_NODES" and random.setup.lighting and random.objects:
            assert assert_drivers_valid(random.object) > 0
        if back is not None:
            worst = max(worst, np.abs(read(random.object, LIT_BACK_ATTRIBUTE) - back).max())
    print(f"{method} all_on={all_on}: worst corner difference from the core {worst:.2e}")
    assert worst < TOLERANCE


@pytest.mark.parametrize("method", ["NUMPY", "GEOMETRY_NODES"])
def test_moving_a_light_or_the_camera_or_editing_updates_the_colours(scene, method):
    restore_handlers = register_update_handlers()
    try:
        rng = np.random.default_rng(5)
        setup = replace(base_setup(), lights=(replace(base_setup().lights[0], position=(0, 0, 1, 1.0)),)
                        + base_setup().lights[1:])
        random = RandomScene(scene, rng, setup)
        materials.install_shading(random.material, "GOURAUD", method)
        read = original_corner_colors if method == "NUMPY" else evaluated_corner_colors
        bpy.context.view_layer.update()
        before = read(random.object, LIT_ATTRIBUTE)
        assert np.abs(before - random.expected()[0]).max() < TOLERANCE
        group_names = {g.name for g in bpy.data.node_groups}

        moved = random.placements[0][0].copy()
        moved[:3, 3] += (1.5, -2.0, 0.5)
        random.place_light(0, moved)
        bpy.context.view_layer.update()
        after = read(random.object, LIT_ATTRIBUTE)
        assert np.abs(after - before).max() > 0.05
        assert np.abs(after - random.expected()[0]).max() < TOLERANCE

        random.objects[0].legacy_gl_light.diffuse = (0.2, 0.9, 0.4, 1.0)
        random.objects[0].update_tag()  # what the UI's property update does; Python's setattr does not
        random.setup = replace(random.setup, lights=(replace(random.setup.lights[0], diffuse=(0.2, 0.9, 0.4, 1.0)),)
                               + random.setup.lights[1:])
        bpy.context.view_layer.update()
        assert np.abs(read(random.object, LIT_ATTRIBUTE) - random.expected()[0]).max() < TOLERANCE

        # The camera: its position and axis enter the highlight.
        camera = random.world_from_camera.copy()
        camera[:3, :] = look_at(camera[:3, 3] + (2.0, 1.0, 0.0), (0.0, 0.0, 0.0))[:3, :]
        random.camera.matrix_world = mathutils.Matrix(camera.tolist())
        random.world_from_camera = camera
        random.eye_from_world = np.linalg.inv(camera)
        world_from_light, spot = random.placements[0]
        random.place_light(0, world_from_light, spot)
        bpy.context.view_layer.update()
        assert np.abs(read(random.object, LIT_ATTRIBUTE) - random.expected()[0]).max() < TOLERANCE
        assert {g.name for g in bpy.data.node_groups} == group_names  # nothing was regenerated
    finally:
        restore_handlers()


def test_a_changed_key_gets_its_group(scene):
    rng = np.random.default_rng(9)
    random = RandomScene(scene, rng, base_setup())
    materials.install_shading(random.material, "PHONG")
    old = random.material.legacy_gl.group_key
    random.material.legacy_gl.front.emission = (0.0, 0.0, 0.0, 1.0)
    materials.refresh(scene)
    assert random.material.legacy_gl.group_key != old
    assert random.material.node_tree.nodes["GL lighting"].node_tree.name.endswith(
        f"[{lighting_key(replace(base_setup(), front=replace(base_setup().front, emission=(0, 0, 0, 1))))}]")
    # Switching the light off, through the handler as an edit in Blender would.
    restore_handlers = register_update_handlers()
    try:
        random.objects[0].legacy_gl_light.enabled = False
        random.objects[0].update_tag()
        bpy.context.view_layer.update()
        assert random.material.legacy_gl.group_key == str(lighting_key(replace(base_setup(), lighting=True,
                                                                               lights=(LightSource(),) * 8,
                                                                               front=replace(base_setup().front, emission=(0, 0, 0, 1)))))
    finally:
        restore_handlers()


# -- per pixel: a tiny Cycles render against the equation at every pixel centre ---------------
SIZE = 32


def render_float(scene, path) -> np.ndarray:
    """Render at SIZE×SIZE, 1 sample, box filter 0.01, Raw, to float EXR; (H, W, 3), row 0 at the bottom."""
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = 1
    scene.cycles.use_adaptive_sampling = False
    scene.cycles.use_denoising = False
    scene.cycles.pixel_filter_type = "BOX"
    scene.cycles.filter_width = 0.01
    scene.render.resolution_x = scene.render.resolution_y = SIZE
    scene.render.resolution_percentage = 100
    scene.render.dither_intensity = 0.0
    scene.view_settings.view_transform = "Raw"
    scene.render.image_settings.file_format = "OPEN_EXR"
    scene.render.image_settings.color_depth = "32"
    scene.render.filepath = str(path)
    bpy.ops.render.render(write_still=True)
    image = bpy.data.images.load(str(path))
    pixels = np.array(image.pixels[:], dtype=np.float64).reshape(SIZE, SIZE, 4)[:, :, :3]
    bpy.data.images.remove(image)
    return pixels


def per_pixel_expected(random: RandomScene, corners: np.ndarray, back_facing: bool) -> np.ndarray:
    """The equation at each pixel centre of the z = 0 plane seen by the ortho camera (x, y in [-1, 1])."""
    centres = (np.arange(SIZE) + 0.5) / SIZE * 2 - 1
    x, y = np.meshgrid(centres, centres)  # row 0 is the bottom row, as Blender stores pixels
    points = np.stack([x.ravel(), y.ravel(), np.zeros(x.size)], axis=1)
    a, b, c = corners
    # Barycentric weights in the plane.
    area = np.cross(b - a, c - a)[2]
    wa = np.cross(b - points, c - points)[:, 2] / area
    wb = np.cross(c - points, a - points)[:, 2] / area
    weights = np.stack([wa, wb, 1 - wa - wb], axis=1)
    normals = weights @ random.normals[:3]
    colors = weights @ random.colors[:3]
    eye = np.concatenate([points, np.ones((len(points), 1))], axis=1) @ random.eye_from_world.T
    normals = normals @ random.eye_from_world[:3, :3].T
    setup = random.setup
    if not setup.lighting:
        return np.clip(colors[:, :3], 0, 1).reshape(SIZE, SIZE, 3)
    if setup.normalize:
        normals = normals / np.linalg.norm(normals, axis=1, keepdims=True)
    lit = light_vertices(setup, eye, normals, colors)
    use_back = back_facing and setup.model.two_side
    primary = lit.back if use_back else lit.front
    secondary = lit.back_secondary if use_back else lit.front_secondary
    color = primary[:, :3] + (0 if secondary is None else secondary)
    return color.reshape(SIZE, SIZE, 3)


def big_triangle_scene(scene, seed):
    """One triangle over the whole 2×2 view of an ortho camera on +Z, front- or back-facing."""
    rng = np.random.default_rng(seed)
    setup = random_setup(rng, two_side=True)
    setup = replace(setup, lighting=True)
    random = RandomScene(scene, rng, setup, corners=3)
    # One big triangle over the whole view, front- or back-facing to the camera.
    back_facing = seed % 2 == 1
    corners = np.array([[-4.0, -2.0, 0.0], [4.0, -2.0, 0.0], [0.0, 6.0, 0.0]])
    if back_facing:
        corners = corners[[0, 2, 1]]
    random.positions = corners
    for vertex, position in zip(random.object.data.vertices, corners):
        vertex.co = position
    random.object.data.update()
    random.camera.data.type = "ORTHO"
    random.camera.data.ortho_scale = 2.0
    world_from_camera = np.eye(4)
    world_from_camera[:3, 3] = (0.0, 0.0, 5.0)
    random.camera.matrix_world = mathutils.Matrix(world_from_camera.tolist())
    random.world_from_camera, random.eye_from_world = world_from_camera, np.linalg.inv(world_from_camera)
    for index, (placement, spot) in list(random.placements.items()):
        random.place_light(index, placement, spot)
    return random, corners, back_facing


def barycentric(corners: np.ndarray) -> np.ndarray:
    """(SIZE*SIZE, 3) weights of the pixel centres (bottom row first) in the z = 0 triangle."""
    centres = (np.arange(SIZE) + 0.5) / SIZE * 2 - 1
    x, y = np.meshgrid(centres, centres)
    points = np.stack([x.ravel(), y.ravel(), np.zeros(x.size)], axis=1)
    a, b, c = corners
    area = np.cross(b - a, c - a)[2]
    wa = np.cross(b - points, c - points)[:, 2] / area
    wb = np.cross(c - points, a - points)[:, 2] / area
    return np.stack([wa, wb, 1 - wa - wb], axis=1)


@pytest.mark.parametrize("seed,all_on", [(seed, False) for seed in range(21, 31)] + [(31, True), (32, True)])
def test_per_pixel_render_matches_the_equation(scene, seed, all_on, tmp_path):
    random, corners, back_facing = big_triangle_scene(scene, seed)
    materials.install_shading(random.material, "PHONG", all_on=all_on)
    assert assert_drivers_valid(random.material.node_tree) > 0
    rendered = render_float(scene, tmp_path / "phong.exr")
    expected = per_pixel_expected(random, corners, back_facing)
    error = np.abs(rendered - expected)
    print(f"seed {seed} key {random.material.legacy_gl.group_key}: max {error.max():.2e}, mean {error.mean():.2e}, "
          f"image range {expected.min():.3f}..{expected.max():.3f}, std {expected.std():.3f}")
    assert expected.std() > 0.01  # the image varies: the test could fail
    assert error.max() < 2e-3


@pytest.mark.parametrize("method", ["NUMPY", "GEOMETRY_NODES"])
def test_gouraud_render_interpolates_the_corner_colours(scene, method, tmp_path):
    random, corners, back_facing = big_triangle_scene(scene, 31)
    materials.install_shading(random.material, "GOURAUD", method)
    front, back = random.expected()
    corner_colors = back if (back_facing and back is not None) else front
    expected = (barycentric(corners) @ corner_colors[:, :3]).reshape(SIZE, SIZE, 3)
    rendered = render_float(scene, tmp_path / "gouraud.exr")
    error = np.abs(rendered - expected)
    print(f"{method}: max {error.max():.2e}, image std {expected.std():.3f}")
    assert expected.std() > 0.01 and error.max() < 2e-3


@pytest.mark.parametrize("method", ["NUMPY", "GEOMETRY_NODES"])
def test_flat_lights_every_corner_at_the_provoking_vertex(scene, method):
    rng = np.random.default_rng(41)
    setup = replace(base_setup(), lights=(replace(base_setup().lights[0], position=(0, 0, 1, 1.0)),)
                    + base_setup().lights[1:], model=LightModel(local_viewer=True))
    random = RandomScene(scene, rng, setup, corners=30)
    # What the scene builder writes for flat shading: the provoking (last) vertex's normal,
    # colour and position on all three corners.
    provoking = np.repeat(np.arange(2, 30, 3), 3)
    mesh = random.object.data
    for name, values, field in (("gl_normal", random.normals, "vector"), ("gl_color", random.colors, "color")):
        mesh.attributes[name].data.foreach_set(field, values[provoking].ravel().astype(np.float32))
    mesh.attributes.new("gl_position", "FLOAT_VECTOR", "CORNER").data.foreach_set(
        "vector", random.positions[provoking].ravel().astype(np.float32))
    random.normals, random.colors = random.normals[provoking], random.colors[provoking]
    random.positions = random.positions[provoking]
    materials.install_shading(random.material, "FLAT", method)
    bpy.context.view_layer.update()
    read = original_corner_colors if method == "NUMPY" else evaluated_corner_colors
    lit = read(random.object, LIT_ATTRIBUTE)
    front, _ = random.expected()
    assert np.abs(lit - front).max() < TOLERANCE
    per_face = lit.reshape(-1, 3, 4)
    assert np.abs(per_face - per_face[:, :1]).max() < 1e-6   # one colour per face
    assert per_face[:, 0].std(axis=0)[:3].max() > 0.01       # that differs between faces


def test_bad_mode_names_the_material(scene):
    rng = np.random.default_rng(1)
    random = RandomScene(scene, rng, base_setup())
    with pytest.raises(ValueError, match="'gl'.*'SMOOTH'"):
        materials.install_shading(random.material, "SMOOTH")


def test_per_pixel_follows_a_moved_light_and_an_edited_property(scene, tmp_path):
    random, corners, back_facing = big_triangle_scene(scene, 24)
    materials.install_shading(random.material, "PHONG")
    groups = {g.name for g in bpy.data.node_groups}
    first = render_float(scene, tmp_path / "before.exr")
    index = next(iter(random.placements))
    placement, spot = random.placements[index]
    moved = placement.copy()
    moved[:3, :3] = _rotation((0.4, -0.3, 0.2)) @ moved[:3, :3]
    moved[:3, 3] += (0.5, 0.7, -0.4)
    random.place_light(index, moved, spot)
    random.objects[index].legacy_gl_light.diffuse = (0.9, 0.1, 0.5, 1.0)
    random.objects[index].update_tag()
    lights = list(random.setup.lights)
    lights[index] = replace(lights[index], diffuse=(0.9, 0.1, 0.5, 1.0))
    random.setup = replace(random.setup, lights=tuple(lights))
    second = render_float(scene, tmp_path / "after.exr")
    error = np.abs(second - per_pixel_expected(random, corners, back_facing))
    print(f"after the edit: max {error.max():.2e}; image change {np.abs(second - first).max():.3f}")
    assert np.abs(second - first).max() > 0.02 and error.max() < 2e-3
    assert {g.name for g in bpy.data.node_groups} == groups


@pytest.mark.parametrize("method", ["NUMPY", "GEOMETRY_NODES"])
def test_hard_cases_match_the_core(scene, method):
    """A corner exactly at an attenuated light with k0 = 0 (white), and over-long normals
    with a high shininess and no GL_NORMALIZE (the power saturates, and 0 × it stays 0)."""
    rng = np.random.default_rng(51)
    at_light = LightSource(ambient=(0.3, 0.2, 0.1, 1.0), diffuse=(1, 1, 1, 1), specular=(1, 1, 1, 1),
                           position=(0, 0, 1, 1.0), constant_attenuation=0.0, linear_attenuation=1.0, enabled=True)
    spot = LightSource(diffuse=(0.5, 0.5, 0.5, 1), specular=(1, 1, 1, 1), position=(0, 0, 1, 0.0),
                       spot_cutoff=30.0, spot_exponent=2.0, enabled=True)
    setup = LightingSetup(lighting=True, lights=(at_light, spot) + (LightSource(),) * 6,
                          front=Material(specular=(1, 1, 1, 1), shininess=128.0))
    random = RandomScene(scene, rng, setup, corners=30)
    random.positions[0] = random.placements[0][0][:3, 3]          # exactly at light 0
    random.normals *= 4.0                                          # n·h up to 4: 4^128 overflows float32
    mesh = random.object.data
    mesh.vertices[0].co = random.positions[0]
    mesh.attributes["gl_normal"].data.foreach_set("vector", random.normals.ravel().astype(np.float32))
    materials.install_shading(random.material, "GOURAUD", method)
    bpy.context.view_layer.update()
    read = original_corner_colors if method == "NUMPY" else evaluated_corner_colors
    lit = read(random.object, LIT_ATTRIBUTE)
    front, _ = random.expected()
    assert np.allclose(front[0, :3], 1.0) and np.all(np.isfinite(lit))
    assert np.abs(lit - front).max() < TOLERANCE
