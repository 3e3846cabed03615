"""The Blender-free core of Legacy GL Lighting.

Everything here imports and runs without ``bpy``: the GL 1.x state machine
(:mod:`addon.gl`), the fixed-function lighting equation (:mod:`addon.lighting`)
and the Mesa reference harness (:mod:`addon.reference`).
"""
