"""GL feedback as text: the format of feedback_text.h, read back into primitives."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

# Vertices that follow each feedback token (POLYGON says its own count).
VERTICES_PER_TOKEN = {"POINT": 1, "LINE": 2, "LINE_RESET": 2, "BITMAP": 1,
                      "DRAW_PIXEL": 1, "COPY_PIXEL": 1}


@dataclass
class Primitive:
    """One feedback token: ``kind`` is POLYGON, POINT, LINE, LINE_RESET, BITMAP,
    DRAW_PIXEL, COPY_PIXEL or PASS_THROUGH.  ``vertices`` is N×7 float64
    (x, y, z in window coordinates, r, g, b, a), empty for PASS_THROUGH,
    whose ``value`` is the glPassThrough argument."""
    kind: str
    vertices: np.ndarray = field(default_factory=lambda: np.zeros((0, 7)))
    value: float | None = None


def parse_feedback(text: str) -> list[Primitive]:
    """The primitives in feedback text (feedback_text.h's format)."""
    lines = text.splitlines()
    primitives = []
    i = 0
    while i < len(lines):
        kind, *arguments = lines[i].split()
        i += 1
        if kind == "PASS_THROUGH":
            primitives.append(Primitive(kind, value=float.fromhex(arguments[0])))
            continue
        count = int(arguments[0]) if kind == "POLYGON" else VERTICES_PER_TOKEN.get(kind)
        if count is None or i + count > len(lines):
            raise ValueError(f"feedback line {i}: bad or truncated token {lines[i - 1]!r}")
        vertices = np.array([[float.fromhex(value) for value in line.split()]
                             for line in lines[i:i + count]], dtype=np.float64).reshape(count, 7)
        primitives.append(Primitive(kind, vertices))
        i += count
    return primitives
