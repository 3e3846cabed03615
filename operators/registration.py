"""Registers everything Blender-facing, in dependency order.

A module lists its classes in ``CLASSES`` and its menu entries in ``MENUS`` ((menu type name,
draw function) pairs); a module with more to set up (properties, handlers, hooks) also has
``register``/``unregister``, called after its classes are registered and before they are removed.
"""
from __future__ import annotations

from .. import nodes
from . import conversions, import_operator, panels, properties, scene_operators, table_operators, usd_hooks, usd_operators

# properties first (the rest refers to them); the node groups' handler keeps per-vertex
# colours and changed keys current when lights, camera or GL properties are edited.
MODULES = (properties, import_operator, scene_operators, conversions, table_operators, usd_operators, usd_hooks,
           panels, nodes)


def register_module(module) -> None:
    import bpy
    for cls in getattr(module, "CLASSES", ()):
        bpy.utils.register_class(cls)
    for menu, draw in getattr(module, "MENUS", ()):
        getattr(bpy.types, menu).append(draw)
    if hasattr(module, "register"):
        module.register()


def unregister_module(module) -> None:
    import bpy
    if hasattr(module, "unregister"):
        module.unregister()
    for menu, draw in reversed(getattr(module, "MENUS", ())):
        getattr(bpy.types, menu).remove(draw)
    for cls in reversed(getattr(module, "CLASSES", ())):
        bpy.utils.unregister_class(cls)


def register() -> None:
    for module in MODULES:
        register_module(module)


def unregister() -> None:
    for module in reversed(MODULES):
        unregister_module(module)
