"""``./legacygl package``: the extension as the .zip Blender installs (Get Extensions › Install from Disk).

Built the way Blender's own ``blender --command extension build`` builds it, by the same
tool (``bl_pkg/cli/blender_ext.py``, shipped in the bpy wheel, run without Blender): the
manifest is checked by its strict validator first, the files are chosen by the
manifest's ``[build]`` patterns, and the C front end's pure-Python dependencies go in as
the wheels the manifest names, downloaded here from the pins in ``requirements.txt``.
"""
from __future__ import annotations

import importlib.util
import re
import subprocess
import sys
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
WHEELS = ROOT / "wheels"
# What the add-on imports at run time that Blender does not ship (numpy it does).
RUNTIME_DEPENDENCIES = ("pcpp", "pycparser")


class PackageError(RuntimeError):
    pass


def manifest() -> dict:
    return tomllib.loads((ROOT / "blender_manifest.toml").read_text())


def pinned_versions() -> dict[str, str]:
    """{name: version} of the ``name==version`` lines in requirements.txt."""
    pins = {}
    for line in (ROOT / "requirements.txt").read_text().splitlines():
        match = re.fullmatch(r"\s*([A-Za-z0-9_.-]+)==([^\s#]+)\s*(#.*)?", line)
        if match:
            pins[match[1].lower()] = match[2]
    return pins


def blender_extension_tool() -> Path:
    """Blender's extension command-line tool inside the bpy wheel (found without importing bpy)."""
    spec = importlib.util.find_spec("bpy")
    if spec is None or not spec.submodule_search_locations:
        raise PackageError("the bpy wheel is not installed: run ./legacygl once to set it up")
    for location in spec.submodule_search_locations:
        tools = sorted(Path(location).glob("*/scripts/addons_core/bl_pkg/cli/blender_ext.py"))
        if tools:
            return tools[-1]
    raise PackageError("the bpy wheel has no bl_pkg/cli/blender_ext.py")


def fetch_wheels() -> list[Path]:
    """The manifest's wheels, downloaded from the pins where missing; they must be the pins."""
    pins = pinned_versions()
    wanted = [ROOT / wheel for wheel in manifest().get("wheels", [])]
    for dependency in RUNTIME_DEPENDENCIES:
        version = pins[dependency]
        if not any(path.name.lower().startswith(f"{dependency}-{version}-") for path in wanted):
            raise PackageError(f"blender_manifest.toml's wheels do not include {dependency} {version}, "
                               f"the version requirements.txt pins")
    missing = [path for path in wanted if not path.is_file()]
    if missing:
        WHEELS.mkdir(exist_ok=True)
        requested = [f"{name}=={pins[name]}" for name in RUNTIME_DEPENDENCIES]
        completed = subprocess.run([sys.executable, "-m", "pip", "download", "--quiet", "--no-deps",
                                    "--only-binary", ":all:", "--dest", str(WHEELS), *requested],
                                   capture_output=True, text=True)
        if completed.returncode != 0:
            raise PackageError(f"downloading {' '.join(requested)} failed:\n{completed.stderr}")
    still_missing = [path.name for path in wanted if not path.is_file()]
    if still_missing:
        raise PackageError(f"pip gave no wheel named {', '.join(still_missing)}")
    return wanted


def _run_tool(*arguments: str) -> str:
    completed = subprocess.run([sys.executable, str(blender_extension_tool()), *arguments],
                               capture_output=True, text=True)
    if completed.returncode != 0:
        raise PackageError(f"blender_ext {arguments[0]}: {(completed.stdout + completed.stderr).strip()}")
    return completed.stdout


def validate() -> None:
    """Blender's strict validator, as the extensions platform runs it."""
    _run_tool("validate", str(ROOT))


def build(output: Path) -> Path:
    fetch_wheels()
    validate()
    output = Path(output).resolve()
    output.parent.mkdir(parents=True, exist_ok=True)
    output.unlink(missing_ok=True)
    _run_tool("build", "--source-dir", str(ROOT), "--output-filepath", str(output))
    return output


def add_arguments(parser) -> None:
    parser.add_argument("-o", "--output", type=Path, default=None,
                        help="the .zip to write (default: out/<id>-<version>.zip under the repository)")


def run(args) -> int:
    info = manifest()
    output = args.output or ROOT / "out" / f"{info['id']}-{info['version']}.zip"
    try:
        built = build(output)
    except PackageError as error:
        print(f"legacygl package: {error}", file=sys.stderr)
        return 2
    print(f"{built}: install it in Blender with Edit › Preferences › Get Extensions › Install from Disk")
    return 0
