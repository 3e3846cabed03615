"""Legacy GL Lighting: Blender's entry point.

Blender imports this package and calls register(); everything Blender-facing is
in ``operators/`` and ``nodes/``, and the GL core under ``addon/`` never imports
bpy, so importing this file outside Blender costs nothing.
"""


def register():
    from .operators import registration
    registration.register()


def unregister():
    from .operators import registration
    registration.unregister()
