"""GL's fog as llvmpipe evaluates it (Mesa 22.3), in numpy: the reference the Blender fog
stage (``nodes/fog_stage.py``) follows node for node.

Where Mesa computes it:

* per vertex, the fog coordinate: Mesa's fixed-function vertex program writes |z_eye|, the
  eye-space z of the vertex (not divided by w) made positive (``ffvertex_prog.c``
  ``build_fog``, GL_EYE_PLANE_ABSOLUTE_NV, the default distance mode; GL_FRAGMENT_DEPTH,
  the default coordinate source);
* per fragment, from that coordinate interpolated perspective-correctly as any varying,
  the fog factor, from the "optimised" parameters of ``prog_statevars.c``
  (STATE_FOG_PARAMS_OPTIMIZED, float32): linear f = z·(−1/(end − start)) + end/(end − start)
  (one multiply-add; where end = start the scale is 1 and the bias −end), exp
  f = 2^(−z·density·log2 e), exp2 f = 2^(−(z·density/√ln 2)²); f clamped to [0, 1];
* then the fragment colour C, the colour sum as it is (the clamped primary plus, with
  GL_SEPARATE_SPECULAR_COLOR, the clamped secondary: up to 2), becomes f·C + (1 − f)·C_fog in
  red, green and blue, and only the frame clamps it (measured: a highlight fogged by f = 0.8
  stays 255 where a clamped sum would give 225); alpha is left as it is.
"""
from __future__ import annotations

import math

import numpy as np

from ..gl.state import GL_EXP2_FOG, GL_EXP_FOG, GL_LINEAR_FOG, Fog


def optimized_parameters(fog: Fog) -> tuple[float, float, float, float]:
    """Mesa's STATE_FOG_PARAMS_OPTIMIZED: (linear scale, linear bias, exp, exp2) in float32."""
    f32 = np.float32
    start, end, density = f32(fog.start), f32(fog.end), f32(fog.density)
    scale = f32(1.0) if end == start else f32(-1.0) / (end - start)
    bias = end * -scale
    return (float(scale), float(bias), float(f32(float(density) * (1.0 / math.log(2.0)))),
            float(f32(float(density) * (1.0 / math.sqrt(math.log(2.0))))))


def fog_coordinates(eye_positions: np.ndarray) -> np.ndarray:
    """(V,) the per-vertex fog coordinate: |z_eye| of (V, 4) eye positions (w not divided)."""
    return np.abs(np.asarray(eye_positions, dtype=np.float64)[:, 2]).astype(np.float32)


def fog_factors(fog: Fog, coordinates: np.ndarray) -> np.ndarray:
    """(N,) f in [0, 1] at (N,) interpolated fog coordinates, float32 as llvmpipe computes it."""
    scale, bias, exp_density, exp2_density = (np.float32(v) for v in optimized_parameters(fog))
    z = np.asarray(coordinates, dtype=np.float32)
    if fog.mode == GL_LINEAR_FOG:
        factor = z * scale + bias
    elif fog.mode == GL_EXP_FOG:
        factor = np.exp2(-(z * exp_density))
    elif fog.mode == GL_EXP2_FOG:
        scaled = z * exp2_density
        factor = np.exp2(-(scaled * scaled))
    else:
        raise ValueError(f"unknown fog mode {fog.mode:#x}")
    return np.clip(factor, np.float32(0.0), np.float32(1.0)).astype(np.float32)


def fogged(colors: np.ndarray, fog: Fog, coordinates: np.ndarray) -> np.ndarray:
    """(N, 4) fragment colours (the colour sum, unclamped) with fog applied at (N,) coordinates."""
    colors = np.asarray(colors, dtype=np.float32)
    factor = fog_factors(fog, coordinates)[:, None]
    out = colors.copy()
    out[:, :3] = colors[:, :3] * factor + np.asarray(fog.color[:3], dtype=np.float32) * (1.0 - factor)
    return out
