"""How the tests run the command line: the ``./legacygl`` launcher, or ``render`` in this Python."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def legacygl(*arguments: str, timeout: float = 180) -> subprocess.CompletedProcess:
    """Runs ``./legacygl ARGUMENTS`` and returns it finished, output captured as text."""
    return subprocess.run([str(ROOT / "legacygl"), *arguments], cwd=ROOT, capture_output=True,
                          text=True, timeout=timeout)


def render_command(*arguments) -> subprocess.CompletedProcess:
    """Runs ``legacygl render ARGUMENTS`` with the venv's Python (bpy), output captured as text."""
    return subprocess.run([sys.executable, "-m", "legacy_gl.cli", "render", *map(str, arguments)],
                          capture_output=True, text=True, timeout=300, cwd=ROOT)
