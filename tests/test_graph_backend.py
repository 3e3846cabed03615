"""The node-group emitter's numpy backend (nodes/numpy_graph.py) against Blender's geometry nodes.

1. It imports without Blender (nothing in its import chain loads bpy).
2. Each primitive it implements gives Blender's float32 result bit for bit, on values
   chosen for the corners of Blender's semantics (division by 0, negative bases, NaN,
   infinities, zero and tiny vectors, COMPARE's epsilon...).
3. The per-vertex group of several lighting keys, built and driven as the add-on does it
   (scene builder's lights and material, camera at GL's eye), stores in gl_lit what the
   numpy backend computes from the table's input values for the same corners; and the
   drivers give exactly the table's values.
"""
from __future__ import annotations

import subprocess
import sys
from dataclasses import replace

import numpy as np
import pytest

import bpy  # noqa: E402

from legacy_gl.addon.gl.enums import (GL_AMBIENT_AND_DIFFUSE, GL_BACK, GL_DIFFUSE, GL_FRONT,  # noqa: E402
                                      GL_FRONT_AND_BACK, GL_SPECULAR)
from legacy_gl.addon.gl.state import LightingSetup, LightModel, LightSource, Material  # noqa: E402
from legacy_gl.addon.lighting.equation import light_vertices  # noqa: E402
from legacy_gl.addon.lighting.key import all_on_key, lighting_key  # noqa: E402
from legacy_gl.nodes import group_inputs, materials  # noqa: E402
from legacy_gl.addon.blender_contract import LIT_ATTRIBUTE, LIT_BACK_ATTRIBUTE  # noqa: E402
from legacy_gl.nodes.graph import Graph  # noqa: E402
from legacy_gl.nodes.numpy_graph import NumpyGraph, evaluate_vertex  # noqa: E402
from legacy_gl.operators.gl_lights import build_light  # noqa: E402
from legacy_gl.operators.gl_materials import fill_properties  # noqa: E402

from test_lighting_key import light_c_setup  # noqa: E402

F32 = np.float32
AGREEMENT = 1e-6  # backend vs Blender, per channel


@pytest.fixture(scope="module", autouse=True)
def registered():
    from legacy_gl.operators import pipeline
    pipeline.ensure_registered()
    yield


@pytest.fixture
def scene():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    return bpy.context.scene


def test_numpy_backend_and_table_import_without_bpy():
    code = ("import sys; import legacy_gl.nodes.numpy_graph, legacy_gl.nodes.group_inputs, "
            "legacy_gl.nodes.equation_emitter, legacy_gl.addon.reference.agreement; "
            "assert 'bpy' not in sys.modules, 'bpy was imported'")
    subprocess.run([sys.executable, "-c", code], check=True)


# -- the table ----------------------------------------------------------------------------------------
# The group input names saved files and drivers rely on (light slot 0 of 8 shown).
SAVED_NAMES = {
    "Light 0 position", "Light 0 direction", "Light 0 w", "Light 0 constant", "Light 0 linear", "Light 0 quadratic",
    "Light 0 spot direction", "Light 0 spot cos", "Light 0 spot exponent", "Light 0 spot on", "Light 0 ambient",
    "Light 0 diffuse", "Light 0 specular",
    *(f"{side} {value}" for side in ("Front", "Back")
      for value in ("ambient", "diffuse", "specular", "emission", "alpha", "shininess", "ambient tracked",
                    "diffuse tracked", "specular tracked", "emission tracked")),
    "Scene ambient", "Lighting on", "Two-sided", "Local viewer", "Separate specular", "Normalize",
    "Camera position", "Camera Z", "Position", "Normal", "Color", "Color alpha", "Backfacing", "Geometry", "Material"}


def test_the_table_names_the_inputs_as_saved_files_do():
    names = {entry.name for entry in group_inputs._BY_NAME.values() if entry.slot in (None, 0)}
    assert names == SAVED_NAMES
    assert {entry.name for entry in group_inputs._BY_NAME.values() if entry.slot == 7} == {
        name.replace("Light 0", "Light 7") for name in SAVED_NAMES if name.startswith("Light 0")}


def test_every_input_of_the_all_on_groups_is_a_table_entry(scene):
    sockets = {"NodeSocketFloat": "FLOAT", "NodeSocketVector": "VECTOR", "NodeSocketGeometry": "GEOMETRY",
               "NodeSocketMaterial": "MATERIAL"}
    for group in (materials.all_on_group(), materials.all_on_group(per_vertex=True)):
        items = [item for item in group.interface.items_tree if getattr(item, "in_out", None) == "INPUT"]
        assert len(items) > 100
        for item in items:
            entry = group_inputs.by_name(item.name)
            assert entry is not None, item.name
            assert sockets[item.socket_type] == entry.kind.socket, item.name
            if entry.kind.default is not None:
                assert item.default_value == pytest.approx(entry.kind.default), item.name


def test_every_recipe_reads_a_property_blender_has(scene):
    """The property definitions (operators/properties.py) have every property the table's recipes
    read, under the table's names: each recipe evaluates on Blender's data as on the stand-in."""
    setup = _all_on()
    light_objects = {index: build_light(f"GL_LIGHT{index}", index, light_source, np.eye(4))
                     for index, light_source in setup.enabled_lights}
    material = bpy.data.materials.new("gl")
    fill_properties(material, setup, False, light_objects)
    camera = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    blender = group_inputs.DataInputs(list(light_objects.values()), material, camera)
    stand_in = group_inputs.SetupInputs(setup, all_on_key())
    checked = 0
    for entry in group_inputs._BY_NAME.values():
        if entry.kind.recipe is None or (entry.slot is not None and entry.slot >= len(light_objects)):
            continue
        ours, theirs = np.asarray(stand_in.value(entry), F32), np.asarray(blender.value(entry), F32)
        assert np.abs(ours - theirs).max() <= 4 * np.spacing(np.maximum(np.abs(ours), 1).astype(F32)).max(), \
            entry.name
        checked += 1
    assert checked == len(light_objects) * len(group_inputs.LIGHT_KINDS) + 2 * len(group_inputs.SIDE_KINDS) + 8


# -- helpers ---------------------------------------------------------------------------------------
def corner_mesh(scene, count: int, name: str = "corners"):
    """A mesh of separate triangles with ``count`` corners (a multiple of 3), corner i = vertex i."""
    assert count % 3 == 0
    mesh = bpy.data.meshes.new(name)
    mesh.from_pydata([(float(i), float(i % 7), 0.0) for i in range(count)], [],
                     [(3 * t, 3 * t + 1, 3 * t + 2) for t in range(count // 3)])
    obj = bpy.data.objects.new(name, mesh)
    scene.collection.objects.link(obj)
    return obj


def set_corners(mesh, name: str, data_type: str, values: np.ndarray) -> None:
    field = {"FLOAT": "value", "FLOAT_VECTOR": "vector", "FLOAT_COLOR": "color"}[data_type]
    attribute = mesh.attributes.get(name) or mesh.attributes.new(name, data_type, "CORNER")
    attribute.data.foreach_set(field, np.ascontiguousarray(values, dtype=F32).ravel())


def evaluated_corners(obj, name: str, width: int) -> np.ndarray:
    mesh = obj.evaluated_get(bpy.context.evaluated_depsgraph_get()).data
    attribute = mesh.attributes[name]
    assert attribute.domain == "CORNER", name
    field = {1: "value", 3: "vector", 4: "color"}[width]
    values = np.empty(len(mesh.loops) * width, dtype=F32)
    attribute.data.foreach_get(field, values)
    return values.reshape(-1, width) if width > 1 else values


def same_bits(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Equal as float32 bit patterns (any NaN equals any NaN)."""
    a, b = np.asarray(a, dtype=F32), np.asarray(b, dtype=F32)
    return (a.view(np.uint32) == b.view(np.uint32)) | (np.isnan(a) & np.isnan(b))


# -- 2. each primitive, bit for bit ----------------------------------------------------------------------
SPECIAL = np.array([0.0, -0.0, 1.0, -1.0, 0.5, -0.5, 2.0, -2.0, 3.0, -3.0, 0.3, -0.3, 128.0, 50.5, 1e-20,
                    1.1920929e-07, 5e-08, 1e-39, 1e30, 3.4028235e38, -3.4028235e38, np.inf, -np.inf, np.nan],
                   dtype=F32)
SCALAR_OPERATIONS = ("ADD", "SUBTRACT", "MULTIPLY", "DIVIDE", "POWER", "MINIMUM", "MAXIMUM", "GREATER_THAN")
VECTOR_OPERATIONS = ("ADD", "SUBTRACT", "MULTIPLY", "MINIMUM", "MAXIMUM", "NORMALIZE", "DOT_PRODUCT", "LENGTH",
                     "SCALE")


def _operands(rng):
    """Scalars a, b, c over every pair of special values (and random ones); vectors u, v with
    zero, tiny (squared length at and under 1e-35), huge, infinite and NaN ones."""
    a, b = (grid.ravel() for grid in np.meshgrid(SPECIAL, SPECIAL))
    random = rng.uniform(-3, 3, (2, 300)).astype(F32)
    a, b = np.concatenate([a, random[0]]), np.concatenate([b, random[1]])
    count = -(-len(a) // 3) * 3
    a, b = np.resize(a, count), np.resize(b, count)
    c = rng.permutation(np.resize(SPECIAL, count))
    with np.errstate(over="ignore"):
        u = rng.normal(size=(count, 3)).astype(F32) * rng.choice(SPECIAL[np.isfinite(SPECIAL)], (count, 1))
    v = rng.normal(size=(count, 3)).astype(F32)
    specials = np.array([[0, 0, 0], [1e-18, 0, 0], [3.2e-18, 0, 0], [3.17e-18, 3e-19, 0], [1e30, 1e30, 0],
                         [np.inf, 0, 0], [np.nan, 1, 0], [0, -0.0, 1], [1, 1, 1], [-2, 0.5, 4]], dtype=F32)
    u[:len(specials)], v[len(specials):2 * len(specials)] = specials, specials
    return a.astype(F32), b.astype(F32), c.astype(F32), u, v


def test_each_primitive_gives_blenders_float32_result(scene):
    rng = np.random.default_rng(3)
    a, b, c, u, v = _operands(rng)
    obj = corner_mesh(scene, len(a))
    for name, data_type, values in (("a", "FLOAT", a), ("b", "FLOAT", b), ("c", "FLOAT", c),
                                    ("u", "FLOAT_VECTOR", u), ("v", "FLOAT_VECTOR", v)):
        set_corners(obj.data, name, data_type, values)

    def build(graph, read):
        """The primitives on operands from ``read(name)``, as {result name: (value, is vector)}."""
        sa, sb, sc, vu, vv = (read(name) for name in "abcuv")
        results = {f"math {op}": (graph.math(op, sa, sb), False) for op in SCALAR_OPERATIONS}
        results["math COMPARE"] = (graph.math("COMPARE", sa, sb, 0.0), False)
        results["math COMPARE eps"] = (graph.math("COMPARE", sa, sb, sc), False)
        results["math ADD clamped"] = (graph.math("ADD", sa, sb, clamp=True), False)
        results["math POWER -1"] = (graph.math("POWER", sa, -1.0), False)
        for op in VECTOR_OPERATIONS:
            operands = (vu, sa) if op == "SCALE" else (vu,) if op in ("NORMALIZE", "LENGTH") else (vu, vv)
            output = "Value" if op in ("DOT_PRODUCT", "LENGTH") else "Vector"
            results[f"vector {op}"] = (graph.vmath(op, *operands, output=output), output == "Vector")
        results["mix FLOAT"] = (graph.mix_node("FLOAT", sc, sa, sb), False)
        results["mix VECTOR"] = (graph.mix_node("VECTOR", sc, vu, vv), True)
        results["clamp01"] = (graph.clamp01(vu), True)
        return results

    tree = bpy.data.node_groups.new("primitives", "GeometryNodeTree")
    graph = Graph(tree)
    geometry = graph.input("Geometry", "GEOMETRY")

    def named(name):
        node = graph.node("GeometryNodeInputNamedAttribute", data_type="FLOAT_VECTOR" if name in "uv" else "FLOAT")
        node.inputs["Name"].default_value = name
        return node.outputs["Attribute"]
    built = build(graph, named)
    for name, (socket, vector) in built.items():
        store = graph.node("GeometryNodeStoreNamedAttribute", data_type="FLOAT_VECTOR" if vector else "FLOAT",
                           domain="CORNER")
        store.inputs["Name"].default_value = name
        graph.feed(store.inputs["Geometry"], geometry)
        graph.feed(store.inputs["Value"], socket)
        geometry = store.outputs["Geometry"]
    graph.output("Geometry", geometry, "GEOMETRY")
    obj.modifiers.new("primitives", "NODES").node_group = tree

    operands = {"a": a, "b": b, "c": c, "u": u, "v": v}
    with np.errstate(all="ignore"):  # infinities and NaN are results here, as in Blender
        expected = build(NumpyGraph({}), lambda name: operands[name])
    failures = []
    for name, (value, vector) in expected.items():
        blender = evaluated_corners(obj, name, 3 if vector else 1)
        ours = np.broadcast_to(value, blender.shape)
        same = same_bits(ours, blender)
        if not same.all():
            rows = np.nonzero(~same.reshape(len(a), -1).all(axis=1))[0][:4]
            failures.append(f"{name}: {int((~same).sum())} differ, e.g. "
                            + "; ".join(f"a={a[r]!r} b={b[r]!r} c={c[r]!r} u={u[r]} v={v[r]}: blender "
                                        f"{blender[r]} ours {ours[r]}" for r in rows))
    assert not failures, "\n".join(failures)


# -- 3. the per-vertex group, driven, against the backend on the same corners ------------------------------
WHITE = (1.0, 1.0, 1.0, 1.0)
AT_LIGHT = (0.5, -0.25, 1.0)  # exactly representable: a corner sits exactly there


def _spot_attenuated() -> LightingSetup:
    spot = LightSource(ambient=(0.1, 0.1, 0.1, 1.0), diffuse=(0.9, 0.8, 0.7, 1.0), specular=WHITE,
                       position=(-1.0, 2.0, 3.0, 1.0), spot_direction=(0.3, -0.6, -1.0), spot_cutoff=35.0,
                       spot_exponent=7.5, constant_attenuation=0.5, linear_attenuation=0.2,
                       quadratic_attenuation=0.05, enabled=True)
    at_vertex = LightSource(ambient=(0.2, 0.1, 0.0, 1.0), diffuse=WHITE, specular=(0.5, 0.5, 1.0, 1.0),
                            position=(*AT_LIGHT, 1.0), constant_attenuation=0.0, linear_attenuation=1.0,
                            enabled=True)
    return LightingSetup(lighting=True, lights=(spot, LightSource(), at_vertex) + (LightSource(),) * 5,
                         front=Material(ambient=(0.2, 0.2, 0.2, 1.0), diffuse=(0.8, 0.6, 0.4, 0.9),
                                        specular=WHITE, emission=(0.05, 0.0, 0.1, 1.0), shininess=128.0),
                         model=LightModel(ambient=(0.1, 0.1, 0.2, 1.0), local_viewer=True))


def _two_sided() -> LightingSetup:
    directional = LightSource(ambient=(0.1, 0.2, 0.3, 1.0), diffuse=(1.0, 0.9, 0.8, 1.0), specular=WHITE,
                              position=(1.0, 1.0, 1.0, 0.0), enabled=True)
    positional = LightSource(diffuse=(0.4, 0.4, 0.9, 1.0), specular=(0.7, 0.7, 0.7, 1.0),
                             position=(0.0, -3.0, 2.0, 2.0), enabled=True)
    return LightingSetup(lighting=True, lights=(directional, positional) + (LightSource(),) * 6,
                         front=Material(specular=(0.9, 0.9, 0.9, 1.0), shininess=0.0),
                         back=Material(ambient=(0.3, 0.1, 0.1, 1.0), diffuse=(0.2, 0.7, 0.2, 0.5),
                                       specular=WHITE, emission=(0.0, 0.1, 0.0, 1.0), shininess=128.0),
                         model=LightModel(two_side=True, separate_specular=True),
                         color_material=(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE))


def _all_on() -> LightingSetup:
    lights = list(_spot_attenuated().lights)
    lights[1] = LightSource(diffuse=(0.6, 0.6, 0.6, 1.0), specular=WHITE, position=(-1.0, 0.5, 2.0, 0.0),
                            spot_direction=(1.0, -0.5, -2.0), spot_cutoff=60.0, spot_exponent=2.0, enabled=True)
    lights[5] = LightSource(ambient=(0.05, 0.05, 0.05, 1.0), diffuse=(0.3, 0.5, 0.7, 1.0), specular=WHITE,
                            position=(2.0, 2.0, -1.0, -0.5), quadratic_attenuation=0.3, enabled=True)
    return LightingSetup(lighting=True, lights=tuple(lights),
                         front=Material(specular=WHITE, emission=(0.1, 0.0, 0.0, 1.0), shininess=0.0),
                         back=Material(diffuse=(0.5, 0.5, 1.0, 1.0), specular=(0.5, 0.5, 0.5, 1.0), shininess=20.0),
                         model=LightModel(local_viewer=True, two_side=True, separate_specular=True),
                         color_material=(GL_BACK, GL_DIFFUSE), normalize=True)


CASES = {  # name: (setup, the all-on group)
    "light.c": (light_c_setup(), False),
    "spot and attenuated, k0 = 0 at a vertex, local viewer, shininess 128": (_spot_attenuated(), False),
    "two-sided, colour material, separate specular, shininess 0 and 128": (_two_sided(), False),
    "all-on": (_all_on(), True),
    "all-on, colour material off and specular tracked": (replace(_all_on(), color_material=(GL_FRONT, GL_SPECULAR),
                                                                  model=LightModel(two_side=False)), True),
    "all-on, lighting off": (replace(_all_on(), lighting=False), True),
}


def _corners(rng, setup: LightingSetup, count: int = 3000):
    """Random corners, with zero normals, a normal exactly perpendicular to the first light's half
    vector (n·h = 0, n·L > 0), and for a light at a vertex a corner exactly there."""
    positions = rng.uniform(-2, 2, (count, 3)).astype(F32)
    directions = rng.normal(size=(count, 3))
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    normals = (directions * rng.uniform(0.5, 1.5, (count, 1))).astype(F32)
    colors = rng.uniform(-0.2, 1.2, (count, 4)).astype(F32)
    normals[:30] = 0.0
    first = setup.enabled_lights[0][1]
    if first.position[3] == 0 and not setup.model.local_viewer:
        graph = NumpyGraph({})
        half = graph.normalize(graph.vadd(graph.normalize(first.position[:3]), (0.0, 0.0, 1.0)))[0]
        normals[30:60] = (half[2], 0.0, -half[0])  # n·h = h_z·h_x + 0·h_y - h_x·h_z = 0 exactly
    for _, light_source in setup.enabled_lights:
        if tuple(light_source.position[:3]) == AT_LIGHT:
            positions[60:63] = AT_LIGHT
    return positions, normals, colors


def _gl_scene(scene, setup: LightingSetup, positions, normals, colors):
    """The setup as the scene builder makes it, with Blender's camera at GL's eye (world = eye space)."""
    camera = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    scene.collection.objects.link(camera)
    scene.camera = camera
    lights = {}
    for index, light_source in setup.enabled_lights:
        lights[index] = build_light(f"GL_LIGHT{index}", index, light_source, np.eye(4))
        scene.collection.objects.link(lights[index])
    material = bpy.data.materials.new("gl")
    if material.node_tree is None:
        material.use_nodes = True
    fill_properties(material, setup, False, lights)
    obj = corner_mesh(scene, len(positions), "gl_mesh")
    obj.data.vertices.foreach_set("co", positions.ravel())
    set_corners(obj.data, "gl_normal", "FLOAT_VECTOR", normals)
    set_corners(obj.data, "gl_color", "FLOAT_COLOR", colors)
    obj.data.materials.append(material)
    return obj, material


def _driven_inputs(obj) -> dict[str, np.ndarray]:
    """The evaluated modifier's group inputs, as the drivers set them."""
    modifier = obj.evaluated_get(bpy.context.evaluated_depsgraph_get()).modifiers[0]
    values = {}
    for item in modifier.node_group.interface.items_tree:
        if getattr(item, "in_out", None) == "INPUT" and item.socket_type in ("NodeSocketFloat", "NodeSocketVector"):
            values[item.name] = np.asarray(modifier[item.identifier], dtype=F32).ravel()
    return values


def _agreement(ours: np.ndarray, blender: np.ndarray) -> float:
    """The largest difference; NaN (from inf·0 in Blender's float32, where the core has 0) must agree."""
    nan = np.isnan(blender)
    assert np.array_equal(nan, np.isnan(ours)), "NaN at other corners"
    return float(np.abs(np.where(nan, 0, ours - blender)).max())


def _ulps(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """How many float32 steps apart (at the larger magnitude's spacing)."""
    return np.abs(a - b) / np.spacing(np.maximum(np.abs(a), np.abs(b)).astype(F32))


@pytest.mark.parametrize("case", list(CASES))
def test_vertex_group_stores_what_the_backend_computes(scene, case):
    setup, all_on = CASES[case]
    rng = np.random.default_rng(sum(map(ord, case)))
    positions, normals, colors = _corners(rng, setup)
    obj, material = _gl_scene(scene, setup, positions, normals, colors)
    key = materials.install_shading(material, "GOURAUD", "GEOMETRY_NODES", all_on=all_on)
    assert key == (all_on_key() if all_on else lighting_key(setup))
    bpy.context.view_layer.update()
    lit = evaluated_corners(obj, LIT_ATTRIBUTE, 4)
    back = evaluated_corners(obj, LIT_BACK_ATTRIBUTE, 4) if key.back is not None else None

    # The table's recipes, evaluated on the Blender data, give what the drivers put in the inputs.
    slots = [bpy.data.objects[name] for name in material[materials.SLOTS_PROPERTY].split(",") if name]
    blender_data = group_inputs.DataInputs(slots, material, scene.camera)
    driven = _driven_inputs(obj)
    for name, value in driven.items():
        expected = blender_data.by_name(name)
        if expected is None:  # no light in that slot: the socket keeps its default
            expected = group_inputs.by_name(name).kind.default or 0.0
        assert same_bits(value, np.broadcast_to(np.asarray(expected, dtype=F32), value.shape)).all(), name

    # On those values, the backend computes what the group stored, within 1e-6 (in fact bit for bit).
    ours = evaluate_vertex(key, blender_data.by_name, positions, normals, colors)
    pairs = [(ours["Color"], lit[:, :3]), (ours["Alpha"], lit[:, 3])]
    if back is not None:
        pairs += [(ours["Back Color"], back[:, :3]), (ours["Back Alpha"], back[:, 3])]
    worst = max(_agreement(a, b) for a, b in pairs)
    exact = np.mean([same_bits(a, b).all() for a, b in pairs])

    # From the GL setup alone, without Blender, the table gives the same values but where Blender
    # rebuilt a rotated light's matrix from its rotation (a few ulps).
    from_setup = group_inputs.SetupInputs(setup, key)
    worst_ulps = 0.0
    for name, value in driven.items():
        expected = from_setup.by_name(name)
        if expected is not None:
            worst_ulps = max(worst_ulps, float(_ulps(np.asarray(expected, dtype=F32), value).max()))
    setup_ours = evaluate_vertex(key, from_setup.by_name, positions, normals, colors)
    setup_worst = _agreement(setup_ours["Color"], lit[:, :3])
    print(f"{case} [{key}]: {len(driven)} driven inputs; backend vs Blender {worst:.3g} "
          f"({exact:.0%} of the outputs bit for bit); from the setup alone: inputs within {worst_ulps:g} ulps, "
          f"colours within {setup_worst:.3g}")
    assert worst <= AGREEMENT
    assert worst_ulps <= 4

    # Not vacuous: the colours vary, and they are the lighting equation's (the float64 core's).
    assert lit[:, :3].std() > 0.05
    if setup.lighting:
        eye_normals = normals.astype(np.float64)
        if setup.normalize:
            length = np.linalg.norm(eye_normals, axis=1, keepdims=True)
            eye_normals = np.where(length > 0, eye_normals / np.where(length > 0, length, 1), 0)
        core = light_vertices(setup, np.c_[positions, np.ones(len(positions))].astype(np.float64), eye_normals,
                              colors.astype(np.float64))
        front = core.front[:, :3] + (0 if core.front_secondary is None else core.front_secondary)
        assert np.abs(np.nan_to_num(ours["Color"]) - front).max() < 2e-4
