"""``./legacygl check SCENE.c``: the interpreter's frame against Mesa running the same program.

The script is imported (interpreted) and also compiled and run by the Mesa
reference with the same events; Mesa's feedback (lit vertex colours, window
positions) is compared with what the import predicts. Exit status 0 when every
primitive matches within the tolerances, 1 when not, 2 on a script error.
"""
from __future__ import annotations

import sys
from pathlib import Path

from .event_arguments import add_event_arguments
from .reporting import print_warnings


def add_arguments(parser) -> None:
    parser.add_argument("scene", type=Path, help="the GLUT C program to check")
    add_event_arguments(parser)
    parser.add_argument("--tolerance", type=float, default=1e-5,
                        help="largest position (NDC) and colour difference allowed (default 1e-5)")


def run(args) -> int:
    from ...addon.reference.harness import SceneError
    from ...addon.reference.import_check import check_script
    from ...addon.reference.xdisplay import DisplayError
    from ...addon.script.runtime.interface import ScriptError
    try:
        check = check_script(args.scene, keys=args.keys, clicks=args.clicks)
    except ScriptError as error:
        print(f"legacygl check: {error}", file=sys.stderr)
        return 2
    except (SceneError, DisplayError) as error:
        print(f"legacygl check: the reference could not run the program: {error}", file=sys.stderr)
        return 2
    print_warnings("check", check.import_warnings)
    print(check.summary())
    return 0 if check.passes(args.tolerance, args.tolerance) else 1
