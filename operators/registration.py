"""Registers everything Blender-facing, in dependency order."""
from __future__ import annotations

from .. import nodes
from . import conversions, import_operator, panels, properties, scene_operators, table_operators, usd_hooks, usd_operators

# properties first (the rest refers to them); the node groups' handler keeps per-vertex
# colours and changed keys current when lights, camera or GL properties are edited.
MODULES = (properties, import_operator, scene_operators, conversions, table_operators, usd_operators, usd_hooks,
           panels, nodes)


def register() -> None:
    for module in MODULES:
        module.register()


def unregister() -> None:
    for module in reversed(MODULES):
        module.unregister()
