"""The ``./legacygl`` command line: development and pipeline tooling around the extension.

Not part of the extension package (``./legacygl package`` leaves it out): it drives
Mesa, pytest and headless Blender from outside, and may import bpy, which ``addon/`` never does.
"""
