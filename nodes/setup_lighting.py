"""The node groups' own equation lighting GL setups without Blender.

Each setup's lighting key is emitted onto the numpy backend (``numpy_graph``), in float32
as Blender's geometry nodes evaluate it, with the group inputs its drivers would give
(``group_inputs.SetupInputs``: Blender's camera at GL's eye, so eye space is the group's
world). The random-state suite holds this against Mesa
(``addon.reference.agreement.compare_random_states(..., backend=light_setups)``).
"""
from __future__ import annotations

import numpy as np

from ..addon.lighting.key import lighting_key
from . import group_inputs
from .numpy_graph import evaluate_vertex


def light_setups(cases) -> tuple[list[np.ndarray], int]:
    """``cases``: (setup, eye positions (N, 3), eye normals (N, 3), colours (N, 4)) per probe.
    Returns each probe's front primary colour (without the separate specular one, as feedback
    shows it) as RGBA (N, 4), and how many distinct keys were emitted. Probes whose setups
    share a key are evaluated together, with their inputs per vertex."""
    groups: dict = {}
    for index, (setup, *_) in enumerate(cases):
        groups.setdefault(lighting_key(setup), []).append(index)
    out: list[np.ndarray] = [None] * len(cases)
    for key, indices in groups.items():
        members = [cases[i] for i in indices]
        counts = [len(colors) for *_, colors in members]
        tables = [group_inputs.SetupInputs(setup, key) for setup, *_ in members]

        def inputs(name: str, tables=tables, counts=counts):
            values = [table.by_name(name) for table in tables]
            if all(value is None for value in values):
                return None  # no driver anywhere: the socket's default
            width = len(next(value for value in values if value is not None))
            default = group_inputs.by_name(name).kind.default or 0.0
            rows = np.array([value if value is not None else (default,) * width for value in values], np.float32)
            rows = np.repeat(rows, counts, axis=0)
            return rows[:, 0] if width == 1 else rows

        lit = evaluate_vertex(key, inputs, np.concatenate([eye for _, eye, _, _ in members]),
                              np.concatenate([normals for _, _, normals, _ in members]),
                              np.concatenate([colors for *_, colors in members]), primary=True)
        front = np.concatenate([lit["Primary"], lit["Alpha"][:, None]], axis=1)
        for index, rows in zip(indices, np.split(front, np.cumsum(counts)[:-1])):
            out[index] = rows
    return out, len(groups)
