"""``./legacygl package``: the extension as the .zip Blender installs (Get Extensions › Install from Disk).

What Blender's own ``extension build`` would pack: the manifest, the package entry
``__init__.py`` and the code folders, without caches, tests or the reference's
build products. No Blender binary is needed.
"""
from __future__ import annotations

import tomllib
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
PACKED = ("blender_manifest.toml", "__init__.py", "README.md", "addon", "nodes", "operators")
SKIPPED_PARTS = {"__pycache__", ".cache", "out"}
SKIPPED_SUFFIXES = {".pyc", ".pyo"}


def manifest() -> dict:
    return tomllib.loads((ROOT / "blender_manifest.toml").read_text())


def packed_files() -> list[Path]:
    files = []
    for name in PACKED:
        path = ROOT / name
        candidates = [path] if path.is_file() else sorted(p for p in path.rglob("*") if p.is_file())
        files += [p for p in candidates if not SKIPPED_PARTS & set(p.relative_to(ROOT).parts)
                  and p.suffix not in SKIPPED_SUFFIXES]
    return files


def build(output: Path) -> Path:
    output.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(output, "w", zipfile.ZIP_DEFLATED) as archive:
        for path in packed_files():
            archive.write(path, path.relative_to(ROOT).as_posix())
    return output


def add_arguments(parser) -> None:
    parser.add_argument("-o", "--output", type=Path, default=None,
                        help="the .zip to write (default: out/<id>-<version>.zip)")


def run(args) -> int:
    info = manifest()
    output = args.output or ROOT / "out" / f"{info['id']}-{info['version']}.zip"
    build(output)
    print(f"{output} ({len(packed_files())} files): install it in Blender with "
          f"Edit › Preferences › Get Extensions › Install from Disk")
    return 0
