"""Per-corner GL materials, for glMaterial calls between the vertices of one glBegin/glEnd.

GL lights every vertex with the material in force when it was given, then
interpolates the colours; a batch whose vertices carry different materials is
written with each corner's own material as corner attributes, which the
lighting groups and the numpy method read instead of the material's inputs
(``Material.legacy_gl.material_per_corner``). No bpy here.
"""
from __future__ import annotations

import numpy as np

from ..blender_contract import MATERIAL_SIDES, corner_material_attribute
from ..gl.state import LightingSetup
from ..lighting.key import TERMS as COLOUR_TERMS


def materials_vary(setups: list[LightingSetup], reference: LightingSetup) -> bool:
    """Whether some vertex was given a front or back material other than ``reference``'s."""
    return any(setup.front != reference.front or setup.back != reference.back for setup in setups)


def corner_materials(setups: list[LightingSetup], corners: np.ndarray) -> dict[str, np.ndarray]:
    """{attribute name: (C, 3) or (C,) values} of each corner's vertex's material
    (``corners``: each corner's index into ``setups``)."""
    # Built once per setup used, then handed to the corners: corners share a few setups.
    used, inverse = np.unique(np.asarray(corners, dtype=np.int64), return_inverse=True)
    values: dict[str, np.ndarray] = {}
    for side in MATERIAL_SIDES:
        materials = [getattr(setups[index], side) for index in used.tolist()]
        for term in COLOUR_TERMS:
            values[corner_material_attribute(side, term)] = np.array(
                [getattr(m, term)[:3] for m in materials], dtype=np.float64).reshape(-1, 3)[inverse]
        values[corner_material_attribute(side, "alpha")] = np.array([m.diffuse[3] for m in materials],
                                                                    dtype=np.float64)[inverse]
        values[corner_material_attribute(side, "shininess")] = np.array([m.shininess for m in materials],
                                                                        dtype=np.float64)[inverse]
    return values
