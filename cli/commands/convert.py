"""``./legacygl convert INPUT -o OUTPUT``: a material table (or, later, a scene) into another form.

The input's reader is chosen by its suffix, the output's writer by its suffix. Entries a reader
had to skip are reported as ``file:line: cause`` on stderr and the rest is converted, as are the
reader's warnings (parts taken from GL's defaults); an input that cannot be read at all (or a
table the output's form cannot hold) exits 2 and writes nothing. ``--shininess-unit`` goes to
the readers that take ``shininess_unit_option`` (CSV, JSON, C headers) and is refused for others.
"""
from __future__ import annotations

import importlib
import inspect
import sys
from pathlib import Path

# suffix -> "module:function"; a table reader takes a Path and returns a MaterialTable. Readers of
# forms whose shininess unit must be declared also take ``shininess_unit_option`` (--shininess-unit).
TABLE_READERS = {
    ".json": "legacy_gl.addon.materials.json_table:read_table",      # normalised or wild, by "format"
    ".csv": "legacy_gl.addon.materials.csv_table:read_table",
    ".h": "legacy_gl.addon.materials.c_header:read_table",
}
# suffix -> "module:function"; a table writer takes (MaterialTable, Path).
TABLE_WRITERS = {
    ".json": "legacy_gl.addon.materials.normalised_json:write_table",
    ".csv": "legacy_gl.addon.materials.csv_table:write_table",
}


def _load(reference: str):
    module_name, function_name = reference.split(":")
    return getattr(importlib.import_module(module_name), function_name)


def add_arguments(parser) -> None:
    parser.add_argument("input", type=Path, help="the table to convert")
    parser.add_argument("-o", "--output", type=Path, required=True, help="where to write it; its suffix picks the form")
    parser.add_argument("--shininess-unit", choices=("gl", "fraction"), default=None,
                        help="the unit of the table's shininess: GL's 0-128 or a fraction of 128 (CSV, JSON, "
                             "C headers; must agree with a declaration in the file)")


def run(args) -> int:
    from ...addon.materials.table import TableError
    reader = TABLE_READERS.get(args.input.suffix.lower())
    writer = TABLE_WRITERS.get(args.output.suffix.lower())
    if reader is None or writer is None:
        unknown = args.input if reader is None else args.output
        known = sorted(TABLE_READERS if reader is None else TABLE_WRITERS)
        print(f"legacygl convert: {unknown}: no converter for {unknown.suffix or 'files without a suffix'}"
              f" (known: {', '.join(known)})", file=sys.stderr)
        return 2
    read = _load(reader)
    options = {}
    if getattr(args, "shininess_unit", None):
        if "shininess_unit_option" not in inspect.signature(read).parameters:
            print(f"legacygl convert: --shininess-unit does not apply to {args.input.suffix} files", file=sys.stderr)
            return 2
        options["shininess_unit_option"] = args.shininess_unit
    try:
        table = read(args.input, **options)
    except (OSError, UnicodeDecodeError) as error:
        print(f"legacygl convert: {args.input}: {error}", file=sys.stderr)
        return 2
    except TableError as error:
        print(f"legacygl convert: {error}", file=sys.stderr)
        return 2
    for warning in table.warnings:
        print(f"legacygl convert: warning: {warning}", file=sys.stderr)
    for problem in table.problems:
        print(f"legacygl convert: skipped: {problem}", file=sys.stderr)
    try:
        _load(writer)(table, args.output)
    except TableError as error:
        print(f"legacygl convert: {args.output}: {error}", file=sys.stderr)
        return 2
    print(f"{args.output}: {len(table.entries)} materials"
          + (f", {len(table.problems)} skipped" if table.problems else ""))
    return 0
