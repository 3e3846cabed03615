"""Registers everything Blender-facing, in dependency order."""
from __future__ import annotations

from . import properties

MODULES = (properties,)


def register() -> None:
    for module in MODULES:
        module.register()


def unregister() -> None:
    for module in reversed(MODULES):
        module.unregister()
