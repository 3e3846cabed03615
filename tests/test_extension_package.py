"""The extension as users get it: packed by Blender's own build, validated strictly, installed by
Blender's extension system into a Python as bare as a Blender install, used, then removed."""
from __future__ import annotations

import json
import os
import subprocess
import sys
import tomllib
import zipfile

import pytest

from command_line import ROOT, legacygl
from legacy_gl.addon.reference import compare, harness, images
from legacy_gl.cli.commands import package

# Runs inside a fresh bpy process whose user resources are a temporary folder. Before anything
# else it makes the venv's pycparser and pcpp unimportable, as they are in a real Blender: only
# the extension's own wheels may provide them.
BARE_BLENDER = r"""
import importlib, importlib.machinery, json, sys, sysconfig
from pathlib import Path

VENV = Path(sysconfig.get_paths()["purelib"]).resolve()
REFUSED = {"pycparser", "pcpp", "PIL"}


class NotFromTheVenv:
    '''Finds the refused packages anywhere on sys.path except the venv's site-packages.'''
    @staticmethod
    def find_spec(name, path=None, target=None):
        if name.split(".")[0] not in REFUSED or "." in name:
            return None
        elsewhere = [entry for entry in sys.path if not Path(entry or ".").resolve().is_relative_to(VENV)]
        spec = importlib.machinery.PathFinder.find_spec(name, elsewhere)
        if spec is None:
            raise ModuleNotFoundError(f"No module named {name!r} (refused from the venv)", name=name)
        return spec


sys.meta_path.insert(0, NotFromTheVenv)
result = {}
try:
    import pycparser
    result["bare_before_install"] = False
except ModuleNotFoundError:
    result["bare_before_install"] = True

import bpy
import addon_utils

package, good, bad, frame = sys.argv[1:5]
result["install"] = list(bpy.ops.extensions.package_install_files(
    filepath=package, repo="user_default", enable_on_install=True))
import pcpp, pycparser
result["wheel_origins"] = [pcpp.__file__, pycparser.__file__]
result["module"] = bpy.types.Material.bl_rna.properties.get("legacy_gl") is not None

for startup_object in list(bpy.data.objects):  # the factory startup's cube, light and camera
    bpy.data.objects.remove(startup_object)
before = sorted(bpy.data.objects.keys()), sorted(bpy.data.materials.keys()), sorted(bpy.data.collections.keys())
try:
    bpy.ops.import_scene.legacy_gl(filepath=bad)
    result["bad"] = "no error"
except RuntimeError as error:
    result["bad"] = str(error)
after = sorted(bpy.data.objects.keys()), sorted(bpy.data.materials.keys()), sorted(bpy.data.collections.keys())
result["unchanged_after_bad"] = before == after
result["good"] = list(bpy.ops.import_scene.legacy_gl(filepath=good))
collection = bpy.data.collections.get("light.c")
result["objects"] = sorted(o.type for o in collection.objects) if collection else None
result["gl_material"] = any(m.legacy_gl.is_gl for m in bpy.data.materials)

extension = sys.modules["bl_ext.user_default.legacy_gl"]
pipeline = importlib.import_module("bl_ext.user_default.legacy_gl.operators.pipeline")
pipeline.render_png(bpy.context.scene, "cycles", frame)

# What the extension registered, to look for once it is gone.
def ours(function):
    return "legacy_gl" in (getattr(function, "__module__", "") or "")

def left_behind():
    found = []
    for name in ("IMPORT_SCENE_OT_legacy_gl", "IO_FH_legacy_gl", "LegacyGLMaterial", "LegacyGLLight", "LegacyGLScene",
                 "LegacyGLLightModel",
                 "OBJECT_OT_legacy_gl_apply", "MATERIAL_OT_legacy_gl_to_principled", "MATERIAL_OT_legacy_gl_restore",
                 "IMPORT_SCENE_OT_legacy_gl_material_table", "OBJECT_OT_legacy_gl_apply_table_material",
                 "IMPORT_SCENE_OT_legacy_gl_obj"):
        if getattr(bpy.types, name, None) is not None:
            found.append(f"class {name}")
    found += [f"panel {name}" for name in dir(bpy.types) if name.startswith(("MATERIAL_PT_legacy", "OBJECT_PT_legacy", "DATA_PT_legacy",
                                                                             "SCENE_PT_legacy"))]
    for owner, prop in ((bpy.types.Material, "legacy_gl"), (bpy.types.Object, "legacy_gl_light"),
                        (bpy.types.Scene, "legacy_gl"), (bpy.types.Scene, "legacy_gl_light_model")):
        if owner.bl_rna.properties.get(prop) is not None:
            found.append(f"property {owner.__name__}.{prop}")
    for menu in (bpy.types.TOPBAR_MT_file_import, bpy.types.TOPBAR_MT_file_export, bpy.types.VIEW3D_MT_object,
                 bpy.types.MATERIAL_MT_context_menu):
        found += [f"menu entry {f.__qualname__}" for f in getattr(menu.draw, "_draw_funcs", []) if ours(f)]
    for name in dir(bpy.app.handlers):
        handlers = getattr(bpy.app.handlers, name)
        if isinstance(handlers, list):
            found += [f"handler {name}: {f.__qualname__}" for f in handlers if ours(f)]
    found += [f"timer {f.__qualname__}" for f in getattr(extension, "TIMERS", ()) if bpy.app.timers.is_registered(f)]
    return found

result["registered_before_removal"] = left_behind()
addon_utils.disable("bl_ext.user_default.legacy_gl", default_set=True)
user_repository = next(r for r in bpy.context.preferences.extensions.repos if r.module == "user_default")
result["uninstall"] = list(bpy.ops.extensions.package_uninstall(repo_directory=user_repository.directory,
                                                                pkg_id="legacy_gl"))
result["left_behind"] = left_behind()
result["still_enabled"] = "bl_ext.user_default.legacy_gl" in bpy.context.preferences.addons
print("RESULT " + json.dumps(result))
"""


def _blender_run(tmp_path, *arguments: str) -> dict:
    environment = dict(os.environ, BLENDER_USER_RESOURCES=str(tmp_path / "blender"))
    completed = subprocess.run([sys.executable, "-c", BARE_BLENDER, *arguments], env=environment,
                               capture_output=True, text=True, timeout=600, cwd=tmp_path)
    lines = [line for line in completed.stdout.splitlines() if line.startswith("RESULT ")]
    assert lines, completed.stdout[-4000:] + completed.stderr[-4000:]
    return json.loads(lines[-1][len("RESULT "):])


@pytest.fixture(scope="module")
def built_package(tmp_path_factory):
    output = tmp_path_factory.mktemp("package") / "legacy_gl.zip"
    completed = legacygl("package", "-o", str(output), timeout=300)
    assert completed.returncode == 0, completed.stderr
    return output


def test_the_manifest_passes_blenders_strict_validator():
    package.validate()  # raises with the validator's words


def test_the_validator_is_strict_where_the_old_manifest_failed(tmp_path):
    """The same tool rejects a tagline of 65 characters (the manifest's before this was checked)."""
    source = (ROOT / "blender_manifest.toml").read_text()
    tagline = tomllib.loads(source)["tagline"]
    (tmp_path / "blender_manifest.toml").write_text(source.replace(tagline, "x" * 65))
    completed = subprocess.run([sys.executable, str(package.blender_extension_tool()), "validate", str(tmp_path)],
                               capture_output=True, text=True)
    assert completed.returncode != 0 and "64" in completed.stdout + completed.stderr


def test_the_bundled_wheels_are_the_pinned_runtime_dependencies():
    pins = package.pinned_versions()
    wheels = sorted(os.path.basename(w) for w in package.manifest()["wheels"])
    assert [w.split("-")[:2] for w in wheels] == [[name, pins[name]] for name in sorted(package.RUNTIME_DEPENDENCIES)]


def test_the_package_holds_what_runs_in_blender_and_nothing_else(built_package):
    names = zipfile.ZipFile(built_package).namelist()
    assert "blender_manifest.toml" in names and "__init__.py" in names and "LICENSE" in names
    assert "operators/import_operator.py" in names and "addon/script/headers/GL/gl.h" in names
    assert sorted(n for n in names if n.startswith("wheels/")) == sorted(
        w.removeprefix("./") for w in package.manifest()["wheels"])
    tooling = ("tests/", "cli/", "addon/reference/", ".venv/", ".git/", "out/", "wheels/PIL", "pyproject.toml")
    assert not [n for n in names if n.startswith(tooling) or "__pycache__" in n or n.startswith(".")]


def test_a_bare_blender_installs_it_imports_renders_and_removes_it_cleanly(built_package, tmp_path):
    frame = tmp_path / "light.png"
    bad = ROOT / "tests" / "scripts" / "hostile" / "assertion.c"
    result = _blender_run(tmp_path, str(built_package), str(ROOT / "examples" / "light.c"), str(bad), str(frame))
    # Without the extension, the interpreter's dependencies are not there at all...
    assert result["bare_before_install"]
    # ...and installed, they come from its own wheels, in the temporary user folder.
    assert result["install"] == ["FINISHED"] and result["module"]
    assert all(origin.startswith(str(tmp_path / "blender")) for origin in result["wheel_origins"]), result
    assert "assertion.c:6:" in result["bad"] and result["unchanged_after_bad"]
    assert result["good"] == ["FINISHED"]
    assert result["objects"] == ["CAMERA", "LIGHT", "MESH"]
    assert result["gl_material"]
    error = compare.compare_images(images.read_png(frame), harness.render_reference(ROOT / "examples" / "light.c"))
    assert error.within_1 >= 0.999 and error.mean_abs <= 0.1, error.summary()
    # Removed, it leaves nothing of its own registered.
    assert result["registered_before_removal"], "the probe found nothing even while installed"
    assert result["uninstall"] == ["FINISHED"]
    assert result["left_behind"] == [] and not result["still_enabled"]
    assert not (tmp_path / "blender" / "extensions" / "user_default" / "legacy_gl").exists()
