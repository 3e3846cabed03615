"""What the bundled headers (headers/GL: gl.h, glu.h, glut.h, freeglut*.h) declare.

The libraries build their entry-point tables from these: every function a header
declares gets an entry (implemented, ignored or refused with a reason), and tables
that need a header's constant read it here instead of keeping a second copy.
"""
from __future__ import annotations

import re
from functools import lru_cache
from pathlib import Path

HEADERS = Path(__file__).resolve().parents[1] / "headers" / "GL"


@lru_cache(maxsize=None)
def declared_functions(header: str) -> tuple[str, ...]:
    """The entry points a bundled header declares, in order."""
    text = (HEADERS / header).read_text()
    return tuple(re.findall(r"^[A-Za-z][^\n(]*?\b(\w+)\((?:[^()]|\([^()]*\))*\);$", text, re.M))


@lru_cache(maxsize=None)
def _header_constants(header: str) -> dict[str, int]:
    text = (HEADERS / header).read_text()
    return {name: int(value, 0) for name, value in
            re.findall(r"^#define\s+(\w+)\s+(0x[0-9A-Fa-f]+|\d+)\s*$", text, re.M)}


def header_constant(header: str, name: str) -> int:
    """The value a bundled header gives ``name`` (so that tables need no second copy)."""
    return _header_constants(header)[name]
