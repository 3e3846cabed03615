"""USD: tables and scenes written with usd-core (no bpy here), validated, read back bit for bit."""
from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from legacy_gl.addon.materials.normalised_json import read_table as read_json, write_table as write_json
from legacy_gl.addon.materials.principled_mapping import roughness_from_shininess
from legacy_gl.addon.materials.table import MaterialTable, SourceLocation, TableEntry, TableError, gl_material
from legacy_gl.addon.scene.corner_data import corner_data, front_facing, kept_triangles
from legacy_gl.addon.scene.description import describe
from legacy_gl.addon.script.importer import import_script
from legacy_gl.addon.usd import pxr_modules
from legacy_gl.addon.usd.scene_usd import read_scene, write_scene
from legacy_gl.addon.usd.shader_registry import register_shader_definitions
from legacy_gl.addon.usd.table_usd import read_table, write_table
from legacy_gl.addon.usd.validation import validation_errors
from command_line import ROOT

USD = pxr_modules.modules()
HERE = SourceLocation("made.csv", 7)


def _random_table(count: int = 60, seed: int = 3) -> MaterialTable:
    rng = np.random.default_rng(seed)
    entries = []
    for index in range(count):
        faces = [gl_material(HERE, rng.uniform(-2, 2, 4).tolist(), rng.random(4).tolist(), rng.random(4).tolist(),
                             rng.random(4).tolist(), float(rng.uniform(0, 128))) for _ in range(2)]
        entries.append(TableEntry(f"material {index}/ä", faces[0], faces[1] if index % 3 == 0 else None,
                                  lighting=index % 5 != 0, extras=(("mtl_Ns", float(rng.uniform(0, 1000))),
                                                                  ("note", f"row {index}")),
                                  source=SourceLocation("made.csv", index + 2)))
    return MaterialTable(entries, provenance="random, in the test")


def _bits(entry: TableEntry) -> np.ndarray:
    faces = [entry.front, entry.back_material]
    values = [v for face in faces for colour in ("ambient", "diffuse", "specular", "emission")
              for v in getattr(face, colour)] + [face.shininess for face in faces]
    return np.array(values, dtype=np.float32).view(np.uint32)


def _convert(*arguments, timeout=240):
    return subprocess.run([sys.executable, "-m", "legacy_gl.cli", "convert", *map(str, arguments)],
                          capture_output=True, text=True, timeout=timeout, cwd=ROOT)


@pytest.mark.parametrize("suffix", [".usda", ".usdc"])
def test_a_table_written_as_usd_reads_back_with_the_same_float32_bits(tmp_path, suffix):
    table = _random_table()
    write_table(table, tmp_path / f"t{suffix}")
    again = read_table(tmp_path / f"t{suffix}")
    assert again.problems == [] and again.provenance == table.provenance
    assert again.entries == table.entries
    for before, after in zip(table.entries, again.entries):
        assert (_bits(before) == _bits(after)).all()


def test_the_command_line_takes_json_to_usd_to_json_and_rewrites_usd_bit_for_bit(tmp_path):
    table = _random_table(20, seed=8)
    write_json(table, tmp_path / "a.json")
    for source, target in (("a.json", "b.usda"), ("b.usda", "c.usdc"), ("c.usdc", "d.json")):
        done = _convert(tmp_path / source, "-o", tmp_path / target)
        assert done.returncode == 0, done.stderr
        assert "20 materials" in done.stdout
    assert read_json(tmp_path / "d.json").entries == table.entries
    assert (tmp_path / "a.json").read_bytes() == (tmp_path / "d.json").read_bytes()


def test_every_registered_validator_passes_our_files_and_fails_a_broken_one(tmp_path):
    write_table(_random_table(5), tmp_path / "t.usda")
    frame = import_script(str(ROOT / "tests/scenes/spotlights.c")).frame
    write_scene(frame, tmp_path / "s.usda", "spotlights.c")
    assert validation_errors(USD, tmp_path / "t.usda") == []
    assert validation_errors(USD, tmp_path / "s.usda") == []
    # The validators do look at our shader: a mistyped input is an error.
    text = (tmp_path / "t.usda").read_text().replace("float inputs:frontShininess", "double inputs:frontShininess")
    (tmp_path / "bad.usda").write_text(text)
    problems = validation_errors(USD, tmp_path / "bad.usda")
    assert problems and all("ShaderSdrCompliance" in p and "frontShininess" in p for p in problems)


def test_the_shader_definition_is_registered_with_typed_inputs():
    register_shader_definitions(USD)
    node = USD.Sdr.Registry().GetShaderNodeByIdentifier("LegacyGL_Material")
    assert node is not None and node.GetSourceType() == "legacygl"
    types = {name: node.GetShaderInput(name).GetType() for name in node.GetShaderInputNames()}
    assert types["frontDiffuse"] == types["backEmission"] == "color4"
    assert types["frontShininess"] == "float" and types["colorMaterialMode"] == "string"


def _stage(path):
    return USD.Usd.Stage.Open(str(path))


def test_a_scene_reads_back_as_the_frame_it_was_written_from(tmp_path):
    script = ROOT / "tests/scenes/clipsphere.c"
    frame = import_script(str(script)).frame
    write_scene(frame, tmp_path / "c.usdc", "clipsphere.c")
    again, name = read_scene(tmp_path / "c.usdc")
    assert name == "clipsphere.c"
    before, after = describe(frame), describe(again)
    assert len(before.batches) == len(after.batches)
    for a, b in zip(before.batches, after.batches):
        assert a.setup == b.setup and a.vertex_setups == b.vertex_setups
        assert np.array_equal(a.eye_positions, b.eye_positions) and np.array_equal(a.triangles, b.triangles)
        assert np.array_equal(a.clip_weights, b.clip_weights)


def test_a_scene_s_display_colours_are_its_gl_lit_colours_and_what_mesa_reports(tmp_path, mesa):
    from legacy_gl.addon.reference.harness import reference_feedback
    from legacy_gl.addon.reference.import_check import check_description
    script = ROOT / "tests/scenes/twoside.c"
    frame = import_script(str(script)).frame
    write_scene(frame, tmp_path / "t.usda", "twoside.c")
    again, _ = read_scene(tmp_path / "t.usda")
    check = check_description(again, reference_feedback(script))  # the frame read back, against Mesa
    assert check.counts_match and check.max_color_error <= 1e-5, check.summary()
    description = describe(again)
    stage = _stage(tmp_path / "t.usda")
    meshes = [USD.UsdGeom.Mesh(p) for p in stage.Traverse() if p.IsA(USD.UsdGeom.Mesh)]
    assert len(meshes) == len(description.batches)
    for mesh, batch in zip(meshes, description.batches):
        corners = corner_data(batch, description, flat=False)
        facing = front_facing(batch, description)[kept_triangles(batch, description)]
        shown = corners.lit if corners.lit_back is None else np.where(
            np.repeat(facing, 3)[:, None], corners.lit, corners.lit_back)
        primvars = USD.UsdGeom.PrimvarsAPI(mesh)
        colour = primvars.GetPrimvar("displayColor")
        assert colour.GetInterpolation() == "faceVarying"
        assert np.array_equal(np.asarray(colour.Get()), np.clip(shown[:, :3], 0, 1).astype(np.float32))
        assert np.array_equal(np.asarray(primvars.GetPrimvar("legacygl:lit").Get()), corners.lit)
        assert mesh.GetNormalsInterpolation() == "faceVarying"


def test_lights_camera_materials_and_stage_metadata(tmp_path):
    frame = import_script(str(ROOT / "tests/scenes/spotlights.c")).frame
    write_scene(frame, tmp_path / "s.usda", "spotlights.c")
    stage = _stage(tmp_path / "s.usda")
    assert USD.UsdGeom.GetStageUpAxis(stage) == "Y" and USD.UsdGeom.GetStageMetersPerUnit(stage) == 1.0
    assert stage.GetDefaultPrim().GetName() == "spotlights_c"
    description = describe(frame)
    lights = {light for batch in description.batches for light in batch.setup.enabled_lights}
    written = [p for p in stage.Traverse() if p.HasAPI(USD.UsdLux.LightAPI)]
    assert len(written) == len(lights)
    for prim in written:
        index = prim.GetAttribute("legacygl:index").Get()
        light = next(light for i, light in lights if i == index
                     and tuple(prim.GetAttribute("legacygl:eyePosition").Get()) == light.position)
        assert prim.IsA(USD.UsdLux.DistantLight) == light.is_directional
        if not light.is_directional:
            assert USD.UsdLux.SphereLight(prim).GetTreatAsPointAttr().Get() is True
        if light.is_spot:
            assert prim.HasAPI(USD.UsdLux.ShapingAPI)
            assert USD.UsdLux.ShapingAPI(prim).GetShapingConeAngleAttr().Get() == pytest.approx(light.spot_cutoff)
            assert prim.GetAttribute("legacygl:spotExponent").Get() == light.spot_exponent
    assert any(light.is_spot for _, light in lights)
    camera = USD.UsdGeom.Camera(stage.GetPrimAtPath("/spotlights_c/Camera"))
    assert camera and camera.GetProjectionAttr().Get() in ("perspective", "orthographic")
    for prim in stage.Traverse():
        material = USD.UsdShade.Material(prim)
        if not material:
            continue
        preview = material.ComputeSurfaceSource()[0]
        assert preview.GetIdAttr().Get() == "UsdPreviewSurface"
        assert preview.GetInput("useSpecularWorkflow").Get() == 1
        shininess = material.GetPrim().GetAttribute("userProperties:legacygl:frontShininess").Get()
        assert preview.GetInput("roughness").Get() == pytest.approx(roughness_from_shininess(shininess), abs=1e-7)
        ours = material.ComputeSurfaceSource("legacygl")[0]
        assert ours.GetIdAttr().Get() == "LegacyGL_Material"
        assert ours.GetInput("frontShininess").Get() == shininess


@pytest.mark.parametrize("content, cause", [
    ("this is no USD", "USD cannot read it"),
    ("#usda 1.0\ndef Xform \"x\" {}\n", "not a legacy-gl-usd file"),
])
def test_malformed_usd_exits_2_with_its_cause_and_writes_nothing(tmp_path, content, cause):
    (tmp_path / "in.usda").write_text(content)
    (tmp_path / "kept.json").write_text("as it was")
    for target in ("out.json", "kept.json", "out.usdc"):
        done = _convert(tmp_path / "in.usda", "-o", tmp_path / target)
        assert done.returncode == 2 and cause in done.stderr and str(tmp_path / "in.usda") in done.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["in.usda", "kept.json"]
    assert (tmp_path / "kept.json").read_text() == "as it was"


def test_a_bad_material_is_skipped_with_its_prim_and_a_bad_frame_refused(tmp_path):
    write_table(_random_table(3), tmp_path / "t.usda")
    text = (tmp_path / "t.usda").read_text()
    first = text.index("float inputs:frontShininess = ")
    end = text.index("\n", first)
    (tmp_path / "t.usda").write_text(text[:first] + "float inputs:frontShininess = 300" + text[end:])
    table = read_table(tmp_path / "t.usda")
    assert len(table.entries) == 2
    [problem] = table.problems
    assert "outside GL's 0–128" in str(problem) and "<" in str(problem)
    frame = import_script(str(ROOT / "examples/light.c")).frame
    write_scene(frame, tmp_path / "s.usda", "light.c")
    text = (tmp_path / "s.usda").read_text().replace('"mode":', '"mood":', 1)
    (tmp_path / "s.usda").write_text(text)
    with pytest.raises(TableError, match="legacygl:frame"):
        read_scene(tmp_path / "s.usda")
    done = _convert(tmp_path / "s.usda", "-o", tmp_path / "again.usda")
    assert done.returncode == 2 and "legacygl:frame" in done.stderr and not (tmp_path / "again.usda").exists()


def test_a_script_error_exits_2_and_writes_nothing(tmp_path):
    (tmp_path / "broken.c").write_text("int main(void) { glBegin(GL_TRIANGLES) }\n")
    done = _convert(tmp_path / "broken.c", "-o", tmp_path / "out.usda")
    assert done.returncode == 2 and "broken.c:1:" in done.stderr
    assert not (tmp_path / "out.usda").exists()


def test_a_scene_s_table_is_its_materials(tmp_path):
    done = _convert(ROOT / "examples/light.c", "-o", tmp_path / "light.json")
    assert done.returncode == 0, done.stderr
    [entry] = json.loads((tmp_path / "light.json").read_text())["materials"]
    frame = import_script(str(ROOT / "examples/light.c")).frame
    [batch] = describe(frame).batches
    assert entry["front"]["shininess"] == batch.setup.front.shininess
    assert entry["source"] == {"file": "light.c", "line": 36}


def test_a_write_that_fails_leaves_no_file_and_the_old_one_as_it_was(tmp_path):
    from legacy_gl.addon.usd.stage_files import save_atomically

    class Layer:
        def Export(self, name):  # writes half a file, then fails, as a full disk would
            with open(name, "w") as handle:
                handle.write("#usda 1.0\n(")
            raise OSError("no space left on device")

    class Stage:
        def GetRootLayer(self):
            return Layer()

    (tmp_path / "old.usda").write_text("as it was")
    for name in ("new.usda", "old.usda"):
        with pytest.raises(OSError, match="no space"):
            save_atomically(Stage(), tmp_path / name)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["old.usda"]
    assert (tmp_path / "old.usda").read_text() == "as it was"


def test_keys_and_clicks_are_replayed_before_the_frame_is_written(tmp_path):
    script = ROOT / "examples/movelight.c"
    done = _convert(script, "-o", tmp_path / "m.usda", "--clicks", "2")
    assert done.returncode == 0, done.stderr
    frame, _ = read_scene(tmp_path / "m.usda")
    expected = describe(import_script(str(script), clicks=2).frame)
    unclicked = describe(import_script(str(script)).frame)
    lights = [light.position for batch in describe(frame).batches for _, light in batch.setup.enabled_lights]
    assert lights == [light.position for batch in expected.batches for _, light in batch.setup.enabled_lights]
    assert lights != [light.position for batch in unclicked.batches for _, light in batch.setup.enabled_lights]
    stage = _stage(tmp_path / "m.usda")
    written = [tuple(p.GetAttribute("legacygl:eyePosition").Get()) for p in stage.Traverse()
               if p.HasAPI(USD.UsdLux.LightAPI)]
    assert written == lights


def test_a_scene_whose_material_was_edited_after_writing_is_refused_not_rebuilt_without_the_edit(tmp_path):
    frame = import_script(str(ROOT / "examples/light.c")).frame
    write_scene(frame, tmp_path / "s.usda", "light.c")
    assert read_scene(tmp_path / "s.usda")[1] == "light.c"
    text = (tmp_path / "s.usda").read_text()
    assert text.count("float inputs:frontShininess = 50") == 1
    (tmp_path / "s.usda").write_text(text.replace("float inputs:frontShininess = 50", "float inputs:frontShininess = 7"))
    done = _convert(tmp_path / "s.usda", "-o", tmp_path / "again.usdc")
    assert done.returncode == 2 and "light_c_36_material" in done.stderr and "edited" in done.stderr
    assert not (tmp_path / "again.usdc").exists()
    done = _convert(tmp_path / "s.usda", "-o", tmp_path / "table.json")  # the table reads what the file says
    assert done.returncode == 0 and json.loads((tmp_path / "table.json").read_text())[
        "materials"][0]["front"]["shininess"] == 7.0


def test_an_obj_asset_s_frame_is_the_frame_of_the_gl_program_drawing_it(tmp_path):
    from legacy_gl.addon.usd.obj_frame import obj_frame
    assets = ROOT / "tests/materials"
    frame, warnings = obj_frame(assets / "asset.obj", assets / "asset_lights.json")
    assert any("clamped at 128" in w for w in warnings)
    program = describe(import_script(str(assets / "asset.c")).frame)  # make_asset.py's program for Mesa
    ours = describe(frame)
    assert (ours.window_size, ours.viewport, ours.clear_color) == (program.window_size, program.viewport,
                                                                  program.clear_color)
    assert np.array_equal(ours.view, program.view) and np.array_equal(ours.projection, program.projection)
    assert len(ours.batches) == len(program.batches) == 3
    for a, b in zip(ours.batches, program.batches):
        assert a.setup == b.setup and np.array_equal(a.eye_positions, b.eye_positions)
        assert np.array_equal(a.eye_normals, b.eye_normals) and np.array_equal(a.colors, b.colors)
        assert np.array_equal(a.triangles, b.triangles)
    done = _convert(assets / "asset.obj", "--lights", assets / "asset_lights.json", "-o", tmp_path / "a.usdc")
    assert done.returncode == 0, done.stderr
    assert validation_errors(USD, tmp_path / "a.usdc") == []
    assert read_scene(tmp_path / "a.usdc")[1] == "asset.obj"


@pytest.mark.parametrize("line, cause, where", [
    ("f 1 2 3", "without a normal", "5:3"), ("l 1 2", "lines are not modelled", "5:1"),
    ("f 1//1 2//1 9//1", "index 9 names no element", "5:13"),
    ("usemtl nowhere\nf 1//1 2//1 3//1", "no MTL of the OBJ defines it", "5:8")])
def test_an_obj_the_frame_cannot_hold_exactly_exits_2_at_its_position(tmp_path, line, cause, where):
    (tmp_path / "m.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\n" + line + "\n")
    done = _convert(tmp_path / "m.obj", "-o", tmp_path / "m.usda")
    assert done.returncode == 2 and cause in done.stderr and f"m.obj:{where}:" in done.stderr, done.stderr
    assert not (tmp_path / "m.usda").exists()
