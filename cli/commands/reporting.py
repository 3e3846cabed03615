"""How the commands report the interpreter's warnings and script errors (on standard error)."""
from __future__ import annotations

import sys


def print_warnings(command: str, warnings) -> None:
    """Every warning of the interpreter on standard error, position first."""
    for entry in warnings:
        where = f"{entry.position}: " if entry.position else ""
        print(f"legacygl {command}: warning: {where}{entry.text.rstrip()}", file=sys.stderr)


def print_script_error(command: str, error) -> None:
    from ...addon.script.runtime.interface import NotModelledError
    print(f"legacygl {command}: {error}", file=sys.stderr)
    if isinstance(error, NotModelledError) and error.approximable:
        print(f"legacygl {command}: --approximate goes on without it (with a warning)", file=sys.stderr)

