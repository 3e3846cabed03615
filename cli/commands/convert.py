"""``./legacygl convert INPUT -o OUTPUT``: a material table (or, later, a scene) into another form.

The input's reader is chosen by its suffix, the output's writer by its suffix. Entries a reader
had to skip are reported as ``file:line: cause`` on stderr and the rest is converted, as are the
reader's warnings (parts taken from GL's defaults); an input that cannot be read at all (or a
table the output's form cannot hold) exits 2 and writes nothing. ``--shininess-unit`` goes to
the readers that take ``shininess_unit_option`` (CSV, JSON, C headers) and is refused for others.
"""
from __future__ import annotations

import inspect
import sys
from pathlib import Path

from ...addon.materials import table_forms


def add_arguments(parser) -> None:
    parser.add_argument("input", type=Path, help="the table to convert")
    parser.add_argument("-o", "--output", type=Path, required=True, help="where to write it; its suffix picks the form")
    parser.add_argument("--shininess-unit", choices=("gl", "fraction"), default=None,
                        help="the unit of the table's shininess: GL's 0-128 or a fraction of 128 (CSV, JSON, "
                             "C headers; must agree with a declaration in the file)")


def run(args) -> int:
    from ...addon.materials.table import TableError
    read = table_forms.reader_for(args.input)
    write = table_forms.writer_for(args.output)
    if read is None or write is None:
        unknown = args.input if read is None else args.output
        known = sorted(table_forms.READERS if read is None else table_forms.WRITERS)
        print(f"legacygl convert: {unknown}: no converter for {unknown.suffix or 'files without a suffix'}"
              f" (known: {', '.join(known)})", file=sys.stderr)
        return 2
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
        write(table, args.output)
    except TableError as error:
        print(f"legacygl convert: {args.output}: {error}", file=sys.stderr)
        return 2
    print(f"{args.output}: {len(table.entries)} materials"
          + (f", {len(table.problems)} skipped" if table.problems else ""))
    return 0
