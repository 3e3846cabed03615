"""GL shininess ↔ a microfacet roughness, bpy-free: one formula for Blender's Principled BSDF
(``operators/conversions.py``) and USD's UsdPreviewSurface (``addon/usd/``).

Both take a perceptual roughness r whose square is the microfacet α (Cycles squares Principled's
Roughness; UsdPreviewSurface's roughness is specified the same way). The README's "In Blender"
section gives the source of the formula.
"""
from __future__ import annotations

import math

SHININESS_MAX = 128.0


def roughness_from_shininess(shininess: float) -> float:
    """Blinn–Phong exponent s → Beckmann α = sqrt(2 / (s + 2)) (Walter et al. 2007, eq. 33
    inverted) → roughness r = sqrt(α)."""
    alpha = math.sqrt(2.0 / (max(float(shininess), 0.0) + 2.0))
    return math.sqrt(alpha)


def shininess_from_roughness(roughness: float) -> float:
    """The inverse: α = r², s = 2 / α² − 2, clamped to GL's [0, 128] (r below ≈ 0.352 gives 128)."""
    alpha = float(roughness) ** 2
    if alpha <= 0.0:
        return SHININESS_MAX
    return min(max(2.0 / (alpha * alpha) - 2.0, 0.0), SHININESS_MAX)


def specular_level_and_tint(specular) -> tuple[float, tuple[float, float, float]]:
    """GL's specular colour as level × tint: the level its largest component, the tint the
    colour over it (white where the level is 0)."""
    rgb = tuple(float(v) for v in specular[:3])
    level = max(max(rgb), 0.0)
    if level == 0.0:
        return 0.0, (1.0, 1.0, 1.0)
    return level, tuple(max(v, 0.0) / level for v in rgb)
