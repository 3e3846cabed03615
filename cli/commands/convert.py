"""``./legacygl convert INPUT... -o OUTPUT``: material tables, scenes and assets into another form.

The input's reader is chosen by its suffix, the output's writer by its suffix. Entries a reader
had to skip are reported as ``file:line: cause`` on stderr and the rest is converted; an input
that cannot be read at all exits 2 and writes nothing.

A scene script (``.c``) is interpreted (``--keys``/``--clicks`` replayed first) and written as a
USD stage (``addon/usd/scene_usd.py``), or as the table of its materials; a USD file of ours is
rewritten (a scene from the frame it holds) or read as its material table. Several inputs, or a
folder, convert in parallel (``convert_assets.py``; ``--scheduler`` on a Dask cluster) into the
folder ``-o`` names, with a summary.
"""
from __future__ import annotations

import importlib
import sys
from pathlib import Path

from .event_arguments import add_event_arguments

# suffix -> "module:function"; a table reader takes a Path and returns a MaterialTable.
TABLE_READERS = {
    ".json": "legacy_gl.addon.materials.normalised_json:read_table",
    ".usda": "legacy_gl.addon.usd.table_usd:read_table",
    ".usdc": "legacy_gl.addon.usd.table_usd:read_table",
    ".usd": "legacy_gl.addon.usd.table_usd:read_table",
}
# suffix -> "module:function"; a table writer takes (MaterialTable, Path).
TABLE_WRITERS = {
    ".json": "legacy_gl.addon.materials.normalised_json:write_table",
    ".usda": "legacy_gl.addon.usd.table_usd:write_table",
    ".usdc": "legacy_gl.addon.usd.table_usd:write_table",
    ".usd": "legacy_gl.addon.usd.table_usd:write_table",
}
# suffix -> "module:function"; a scene reader takes (Path, keys, clicks) and returns (Frame, warnings, name).
SCENE_READERS = {
    ".c": "legacy_gl.addon.usd.scene_sources:script_frame",
    ".usda": "legacy_gl.addon.usd.scene_sources:usd_frame",
    ".usdc": "legacy_gl.addon.usd.scene_sources:usd_frame",
    ".usd": "legacy_gl.addon.usd.scene_sources:usd_frame",
}
# suffix -> "module:function"; a scene writer takes (Frame, Path, name) and returns warnings.
SCENE_WRITERS = {
    ".usda": "legacy_gl.addon.usd.scene_usd:write_scene",
    ".usdc": "legacy_gl.addon.usd.scene_usd:write_scene",
    ".usd": "legacy_gl.addon.usd.scene_usd:write_scene",
}
# A scene written as a table: the table of its materials.
SCENE_TABLE = "legacy_gl.addon.usd.scene_sources:scene_table"


class ConversionError(Exception):
    """One input that could not be converted; the message names the file and the cause."""


def _load(reference: str):
    module_name, function_name = reference.split(":")
    return getattr(importlib.import_module(module_name), function_name)


def add_arguments(parser) -> None:
    parser.add_argument("inputs", type=Path, nargs="+", metavar="input",
                        help="a table, scene script or USD file; several, or a folder, convert in parallel")
    parser.add_argument("-o", "--output", type=Path, required=True,
                        help="where to write it, its suffix picking the form; with several inputs a folder")
    parser.add_argument("--format", default=".usda",
                        help="with several inputs: the suffix of each output (default .usda)")
    add_event_arguments(parser)
    parser.add_argument("--jobs", type=int, default=None, help="with several inputs: parallel processes")
    parser.add_argument("--scheduler", default=None,
                        help="with several inputs: run on the Dask distributed scheduler at ADDRESS")
    parser.add_argument("--check", action="store_true",
                        help="with several inputs: each script's error against Mesa in the summary")


def _is_scene(path: Path) -> bool:
    """A scene script, or a USD file of ours that holds a scene."""
    suffix = path.suffix.lower()
    if suffix == ".c":
        return True
    if suffix in (".usda", ".usdc", ".usd"):
        from ...addon.usd.scene_sources import usd_content
        return usd_content(path) == "scene"
    return False


def convert_one(source: Path, output: Path, keys: str = "", clicks: int = 0) -> list[str]:
    """Converts one input; returns the report lines (warnings first, "warning: " prefixed), or
    raises ConversionError. Nothing is written on failure (every writer writes atomically)."""
    from ...addon.materials.table import TableError
    from ...addon.script.runtime.interface import ScriptError
    in_suffix, out_suffix = source.suffix.lower(), output.suffix.lower()
    try:
        # A script is a scene whatever the output; a USD scene is rebuilt only into a scene (its
        # table is read from its materials, as the file holds them).
        script_to_table = in_suffix == ".c" and out_suffix in TABLE_WRITERS
        if _is_scene(source) and (out_suffix in SCENE_WRITERS or script_to_table):
            frame, warnings, name = _load(SCENE_READERS[in_suffix])(source, keys, clicks)
            if out_suffix in SCENE_WRITERS:
                warnings += _load(SCENE_WRITERS[out_suffix])(frame, output, name)
                return [f"warning: {w}" for w in warnings] + [f"{output}: the scene of {name}"]
            table = _load(SCENE_TABLE)(frame, name)
            _load(TABLE_WRITERS[out_suffix])(table, output)
            return [f"warning: {w}" for w in warnings] + [f"{output}: {len(table.entries)} materials"]
        reader = TABLE_READERS.get(in_suffix)
        writer = TABLE_WRITERS.get(out_suffix)
        if reader is None or writer is None:
            unknown = source if reader is None else output
            known = sorted(set(TABLE_READERS) | set(SCENE_READERS) if reader is None else TABLE_WRITERS)
            raise ConversionError(f"{unknown}: no converter for {unknown.suffix or 'files without a suffix'}"
                                  f" (known: {', '.join(known)})")
        table = _load(reader)(source)
        lines = [f"skipped: {problem}" for problem in table.problems]
        _load(writer)(table, output)
        return lines + [f"{output}: {len(table.entries)} materials"
                        + (f", {len(table.problems)} skipped" if table.problems else "")]
    except (OSError, UnicodeDecodeError) as error:
        raise ConversionError(f"{source}: {error}") from None
    except (TableError, ScriptError) as error:
        raise ConversionError(str(error)) from None


def convert_or_report(source: Path, output: Path, keys: str = "", clicks: int = 0) -> tuple[bool, list[str], str | None]:
    """``convert_one`` for a worker: (converted, report lines, error message or None)."""
    try:
        return True, convert_one(source, output, keys, clicks), None
    except ConversionError as error:
        return False, [], str(error)


def run(args) -> int:
    if len(args.inputs) > 1 or args.inputs[0].is_dir():
        from .convert_assets import run_many
        return run_many(args, set(SCENE_READERS) | set(TABLE_READERS))
    try:
        lines = convert_one(args.inputs[0], args.output, args.keys, args.clicks)
    except ConversionError as error:
        print(f"legacygl convert: {error}", file=sys.stderr)
        return 2
    for line in lines:
        if line.startswith(("warning: ", "skipped: ")):
            print(f"legacygl convert: {line}", file=sys.stderr)
        else:
            print(line)
    return 0
