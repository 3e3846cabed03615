"""Converted scenes and material tables as USD, and read back (bpy-free).

Every function takes the ``pxr`` package it works with (``pxr_modules.modules``): usd-core's on
the command line, Blender's own inside Blender, which is another USD version.
"""
