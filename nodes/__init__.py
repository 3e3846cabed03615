"""Everything that computes colour in Blender: the lighting node groups and their drivers.

``materials.install_shading`` is the entry point; ``handlers`` (registered with the
add-on) keeps numpy-lit corners and changed keys current.
"""
from __future__ import annotations


def register() -> None:
    from . import handlers
    handlers.register()


def unregister() -> None:
    from . import handlers
    handlers.unregister()
