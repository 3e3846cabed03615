"""Shared fixtures: one Mesa replay process for the whole session."""
from __future__ import annotations

import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT / "tests") not in sys.path:
    sys.path.insert(0, str(ROOT / "tests"))


@pytest.fixture(scope="session")
def mesa():
    from legacy_gl.addon.reference.feedback import MesaReplay
    with MesaReplay() as replay:
        yield replay
