"""A vectorised loop's glNormal3f / glVertex2f / glVertex3f calls (and their d variants, whose
arguments arrive rounded to the float32 GL keeps), recorded at once.

``VertexLoop.record`` leaves the GL state exactly as the loop's calls one by one would: each
vertex with the normal current at its call (the same iteration's, the previous iteration's, or
the one before the loop), the current colour, the setup the first vertex gets (nothing in the
loop changes it), the vertices sealed into float32 chunks at the same counts and charged against
the memory limit at the same moments, the rest left in the chunk being filled as the scalar calls
leave them, and the last normal current afterwards (with the template flag it sets). It records
only where that is certain (``ready``): outside display-list compilation, inside glBegin/glEnd,
with the memory the vertices take within the limit; elsewhere the scalar loop runs.
"""
from __future__ import annotations

import numpy as np

from ...gl.state import RECORDED_SETUP_BYTES, RECORDED_VERTEX_BYTES, VERTEX_CHUNK

NAMES = ("glNormal3f", "glVertex2f", "glVertex3f", "glNormal3d", "glVertex2d", "glVertex3d")


class VertexLoop:
    def __init__(self, state, lists, table: dict) -> None:
        self.state, self.lists = state, lists
        self.functions = {name: table[name] for name in NAMES}

    def serves(self, libraries) -> bool:
        """Whether the script's GL calls are this library's own (not replaced or wrapped)."""
        return all(libraries.get(name) is function for name, function in self.functions.items())

    def ready(self, vertex_count: int) -> bool:
        state = self.state
        primitive = state._open
        if self.lists.recording is not None or primitive is None:
            return False
        filled = primitive.uncharged + len(primitive.positions)
        chunks = (filled + vertex_count) // VERTEX_CHUNK
        needed = RECORDED_SETUP_BYTES + chunks * VERTEX_CHUNK * RECORDED_VERTEX_BYTES
        return needed <= state.memory.limit - state.memory.used

    def record(self, calls: list, count: int) -> None:
        """``calls``: the body's calls in order, (kind, [float32 arrays of ``count``])."""
        state = self.state
        primitive = state._open
        normal_calls = [k for k, (kind, _) in enumerate(calls) if kind == "normal"]
        vertices = []
        for k, (kind, arrays) in enumerate(calls):
            if kind != "vertex":
                continue
            position = np.empty((count, 4), dtype=np.float32)
            position[:, 0], position[:, 1] = arrays[0], arrays[1]
            position[:, 2] = arrays[2] if len(arrays) == 3 else 0.0
            position[:, 3] = 1.0
            vertices.append((position, self._normals(calls, normal_calls, k, count)))
        if len(vertices) == 1:
            positions, normals = vertices[0]
        else:  # iteration by iteration, the body's vertices in order
            positions = np.stack([v[0] for v in vertices], axis=1).reshape(-1, 4)
            normals = np.stack([v[1] for v in vertices], axis=1).reshape(-1, 3)
        setup = state._setup_cache
        if setup is None:
            setup = state.lighting_setup()
        if setup is not primitive.last_setup:
            state._charge_recording(RECORDED_SETUP_BYTES)
            primitive.add_setup(setup)
        self._append(primitive, positions, normals)
        if normal_calls:
            last = calls[normal_calls[-1]][1]
            state.normal_f32(float(last[0][-1]), float(last[1][-1]), float(last[2][-1]))

    def _normals(self, calls, normal_calls, vertex_call: int, count: int) -> np.ndarray:
        """(count, 3) the normal current at each call of one vertex call of the body."""
        normals = np.empty((count, 3), dtype=np.float32)
        before = [k for k in normal_calls if k < vertex_call]
        if before:
            for axis, values in enumerate(calls[before[-1]][1]):
                normals[:, axis] = values
            return normals
        normals[:] = np.asarray(self.state.current_normal, dtype=np.float32)
        if normal_calls:  # the previous iteration's last normal
            for axis, values in enumerate(calls[normal_calls[-1]][1]):
                normals[1:, axis] = values[:-1]
        return normals

    def _append(self, primitive, positions: np.ndarray, normals: np.ndarray) -> None:
        colors = np.empty((len(positions), 4), dtype=np.float32)
        colors[:] = np.asarray(self.state.current_color, dtype=np.float32)
        for _ in range(primitive.add_arrays(positions, normals, colors)):
            self.state._charge_recording(VERTEX_CHUNK * RECORDED_VERTEX_BYTES)
