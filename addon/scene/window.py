"""Eye coordinates → GL window coordinates, as feedback mode reports them.

Clip = projection · eye; normalised device coordinates = clip / w; window x, y by the
viewport, z by the default depth range [0, 1] (GL 1.5 section 2.11.1)."""
from __future__ import annotations

import numpy as np


def window_coordinates(eye: np.ndarray, projection: np.ndarray,
                       viewport: tuple[int, int, int, int]) -> np.ndarray:
    """(N, 4) eye coordinates → (N, 3) window coordinates (x, y in pixels, z in [0, 1])."""
    clip = np.asarray(eye, dtype=np.float64) @ np.asarray(projection, dtype=np.float64).T
    ndc = clip[:, :3] / clip[:, 3:4]
    x, y, width, height = viewport
    return np.stack([(ndc[:, 0] + 1.0) * width / 2.0 + x,
                     (ndc[:, 1] + 1.0) * height / 2.0 + y,
                     (ndc[:, 2] + 1.0) / 2.0], axis=1)
