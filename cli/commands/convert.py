"""``./legacygl convert INPUT... -o OUTPUT``: material tables, scenes and assets into another form.

The input's reader is chosen by its suffix, the output's writer by its suffix. Entries a reader
had to skip are reported as ``file:line: cause`` on stderr and the rest is converted, as are the
reader's warnings (parts taken from GL's defaults); an input that cannot be read at all (or a
table the output's form cannot hold) exits 2 and writes nothing. ``--shininess-unit`` goes to
the readers that take ``shininess_unit_option`` (CSV, JSON, C headers) and is refused for others.

A scene script (``.c``) is interpreted (``--keys``/``--clicks`` replayed first) and written as a
USD stage (``addon/usd/scene_usd.py``), or as the table of its materials; a USD scene of ours is
rewritten from the frame it holds, and its table read from its materials. Several inputs, or a
folder, convert in parallel (``convert_assets.py``; ``--scheduler`` on a Dask cluster) into the
folder ``-o`` names, with a summary.
"""
from __future__ import annotations

import importlib
import inspect
import sys
from pathlib import Path

from ...addon.materials import table_forms
from .event_arguments import add_event_arguments

# Table readers and writers: addon/materials/table_forms.py (USD among them).
# suffix -> "module:function"; a scene reader takes (Path, keys, clicks) and returns (Frame, warnings, name).
SCENE_READERS = {
    ".c": "legacy_gl.addon.usd.scene_sources:script_frame",
    ".obj": "legacy_gl.addon.usd.scene_sources:obj_scene",  # also takes lights= and mtl_ns=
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
# A script written as a table: the table of its materials.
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
    parser.add_argument("--shininess-unit", choices=("gl", "fraction"), default=None,
                        help="the unit of the table's shininess: GL's 0-128 or a fraction of 128 (CSV, JSON, "
                             "C headers; must agree with a declaration in the file)")
    add_event_arguments(parser)
    parser.add_argument("--lights", type=Path, default=None,
                        help="an OBJ asset: the lights JSON it is drawn under (addon/materials/lights_json.py)")
    parser.add_argument("--mtl-ns", default="clamp",
                        choices=("clamp", "scale", "assimp", "passthrough", "blender-roughness"),
                        help="an OBJ asset: how its MTL's Ns becomes GL shininess (default clamp)")
    parser.add_argument("--format", default=".usda",
                        help="with several inputs: the suffix of each output (default .usda)")
    parser.add_argument("--jobs", type=int, default=None, help="with several inputs: parallel processes")
    parser.add_argument("--scheduler", default=None,
                        help="with several inputs: run on the Dask distributed scheduler at ADDRESS")
    parser.add_argument("--check", action="store_true",
                        help="with several inputs: each script's error against Mesa in the summary")


def known_inputs() -> set[str]:
    return set(SCENE_READERS) | set(table_forms.READERS)


def _is_scene(path: Path) -> bool:
    """A scene script, an OBJ asset, or a USD file of ours that holds a scene."""
    suffix = path.suffix.lower()
    if suffix in (".c", ".obj"):
        return True
    if suffix in SCENE_WRITERS:
        from ...addon.usd.scene_sources import usd_content
        return usd_content(path) == "scene"
    return False


def _convert_table(source: Path, output: Path, shininess_unit: str | None) -> list[str]:
    read, write = table_forms.reader_for(source), table_forms.writer_for(output)
    if read is None or write is None:
        unknown = source if read is None else output
        known = sorted(known_inputs() if read is None else set(table_forms.WRITERS) | set(SCENE_WRITERS))
        raise ConversionError(f"{unknown}: no converter for {unknown.suffix or 'files without a suffix'}"
                              f" (known: {', '.join(known)})")
    options = {}
    if shininess_unit:
        if "shininess_unit_option" not in inspect.signature(read).parameters:
            raise ConversionError(f"--shininess-unit does not apply to {source.suffix} files")
        options["shininess_unit_option"] = shininess_unit
    table = read(source, **options)
    lines = [f"warning: {warning}" for warning in table.warnings]
    lines += [f"skipped: {problem}" for problem in table.problems]
    from ...addon.materials.table import TableError
    try:
        write(table, output)
    except TableError as error:
        raise ConversionError(f"{output}: {error}") from None
    return lines + [f"{output}: {len(table.entries)} materials"
                    + (f", {len(table.problems)} skipped" if table.problems else "")]


def convert_one(source: Path, output: Path, keys: str = "", clicks: int = 0,
                shininess_unit: str | None = None, asset_options: dict | None = None) -> list[str]:
    """Converts one input; returns the report lines ("warning: " and "skipped: " ones first), or
    raises ConversionError. Nothing is written on failure (every writer writes atomically).
    ``asset_options``: ``lights`` and ``mtl_ns`` for the scene readers that take them (OBJ)."""
    from ...addon.materials.lights_json import LightsError
    from ...addon.materials.table import TableError
    from ...addon.script.runtime.interface import ScriptError
    in_suffix, out_suffix = source.suffix.lower(), output.suffix.lower()
    try:
        # A script is a scene whatever the output; a USD scene is rebuilt only into a scene (its
        # table is read from its materials, as the file holds them).
        script_to_table = in_suffix in (".c", ".obj") and table_forms.writer_for(output) is not None
        if _is_scene(source) and (out_suffix in SCENE_WRITERS or script_to_table):
            if shininess_unit:
                raise ConversionError(f"--shininess-unit does not apply to {source.suffix} files")
            read = _load(SCENE_READERS[in_suffix])
            accepted = inspect.signature(read).parameters
            options = {key: value for key, value in (asset_options or {}).items() if key in accepted}
            frame, warnings, name = read(source, keys, clicks, **options)
            if out_suffix in SCENE_WRITERS:
                warnings += _load(SCENE_WRITERS[out_suffix])(frame, output, name)
                return [f"warning: {w}" for w in warnings] + [f"{output}: the scene of {name}"]
            table = _load(SCENE_TABLE)(frame, name)
            table_forms.writer_for(output)(table, output)
            return [f"warning: {w}" for w in warnings] + [f"{output}: {len(table.entries)} materials"]
        return _convert_table(source, output, shininess_unit)
    except (OSError, UnicodeDecodeError) as error:
        raise ConversionError(f"{source}: {error}") from None
    except (TableError, ScriptError, LightsError) as error:
        raise ConversionError(str(error)) from None


def convert_or_report(source: Path, output: Path, keys: str = "", clicks: int = 0,
                      shininess_unit: str | None = None, asset_options: dict | None = None
                      ) -> tuple[bool, list[str], str | None]:
    """``convert_one`` for a worker: (converted, report lines, error message or None)."""
    try:
        return True, convert_one(source, output, keys, clicks, shininess_unit, asset_options), None
    except ConversionError as error:
        return False, [], str(error)


def asset_options(args) -> dict:
    return {"lights": getattr(args, "lights", None), "mtl_ns": getattr(args, "mtl_ns", "clamp")}


def run(args) -> int:
    if len(args.inputs) > 1 or args.inputs[0].is_dir():
        from .convert_assets import run_many
        return run_many(args, known_inputs())
    try:
        lines = convert_one(args.inputs[0], args.output, args.keys, args.clicks,
                            getattr(args, "shininess_unit", None), asset_options(args))
    except ConversionError as error:
        print(f"legacygl convert: {error}", file=sys.stderr)
        return 2
    for line in lines:
        if line.startswith(("warning: ", "skipped: ")):
            print(f"legacygl convert: {line}", file=sys.stderr)
        else:
            print(line)
    return 0
