"""The extension as users get it: packed, installed by Blender's extension system, used from its menu."""
from __future__ import annotations

import json
import os
import subprocess
import sys
import zipfile

from command_line import ROOT, legacygl


# Runs inside a fresh bpy process whose user resources are a temporary folder.
INSTALL_AND_IMPORT = r"""
import json, sys, bpy
package, good, bad = sys.argv[1:4]
result = {"install": list(bpy.ops.extensions.package_install_files(
    filepath=package, repo="user_default", enable_on_install=True))}
result["module"] = bpy.types.Material.bl_rna.properties.get("legacy_gl") is not None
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
print("RESULT " + json.dumps(result))
"""


def test_the_package_holds_the_extension_and_nothing_else(tmp_path):
    package = tmp_path / "legacy_gl.zip"
    legacygl("package", "-o", str(package), timeout=120).check_returncode()
    names = zipfile.ZipFile(package).namelist()
    assert "blender_manifest.toml" in names and "__init__.py" in names
    assert "operators/import_operator.py" in names and "addon/script/headers/GL/gl.h" in names
    assert not [n for n in names if n.startswith(("tests/", ".venv/", ".git/")) or "__pycache__" in n]


def test_blender_installs_the_package_and_imports_from_its_operator(tmp_path):
    package = tmp_path / "legacy_gl.zip"
    legacygl("package", "-o", str(package), timeout=120).check_returncode()
    environment = dict(os.environ, BLENDER_USER_RESOURCES=str(tmp_path / "blender"))
    bad = ROOT / "tests" / "scripts" / "hostile" / "assertion.c"
    completed = subprocess.run([sys.executable, "-c", INSTALL_AND_IMPORT, str(package),
                                str(ROOT / "examples" / "light.c"), str(bad)],
                               env=environment, capture_output=True, text=True, timeout=300, cwd=tmp_path)
    lines = [line for line in completed.stdout.splitlines() if line.startswith("RESULT ")]
    assert lines, completed.stdout + completed.stderr
    result = json.loads(lines[-1][len("RESULT "):])
    assert result["install"] == ["FINISHED"] and result["module"]
    assert "assertion.c:6:" in result["bad"] and result["unchanged_after_bad"]
    assert result["good"] == ["FINISHED"]
    assert result["objects"] == ["CAMERA", "EMPTY", "MESH"]
    assert result["gl_material"]
    # Installed into the temporary user folder, not the machine's.
    assert (tmp_path / "blender" / "extensions" / "user_default" / "legacy_gl" / "blender_manifest.toml").exists()
