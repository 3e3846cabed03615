"""The speed work's fast paths give what the paths they short-cut give, bit for bit.

* the terminator screen (``terminator.primitives_to_check``): the import's warnings with the
  screen equal the warnings with every primitive checked, on scenes with and without
  terminator vertices.
"""
from __future__ import annotations

from pathlib import Path

import pytest

from legacy_gl.addon.lighting import terminator
from legacy_gl.addon.script import importer
from test_terminator import terminator_program

ROOT = Path(__file__).resolve().parents[1]
SCENES = [ROOT / "examples" / "light.c", ROOT / "examples" / "movelight.c", ROOT / "tests" / "scenes" / "twoside.c",
          ROOT / "tests" / "scenes" / "spotlights.c", ROOT / "tests" / "scenes" / "localviewer.c",
          ROOT / "tests" / "scenes" / "scales.c", ROOT / "tests" / "scenes" / "directional.c"]


def _warnings(path) -> list[tuple]:
    return [(entry.text, entry.position) for entry in importer.import_script(path).warnings()]


def _screened_and_not(monkeypatch, path) -> tuple[list, list]:
    screened = _warnings(path)
    with monkeypatch.context() as patch:
        patch.setattr(terminator, "primitives_to_check", lambda primitives: [True] * len(primitives))
        unscreened = _warnings(path)
    return screened, unscreened


@pytest.mark.parametrize("path", SCENES, ids=lambda path: path.name)
def test_terminator_screen_keeps_every_warning(monkeypatch, path):
    screened, unscreened = _screened_and_not(monkeypatch, path)
    assert screened == unscreened


@pytest.mark.parametrize("shininess", [0.0, 3.0])
def test_terminator_screen_passes_the_vertices_on_the_terminator(monkeypatch, tmp_path, shininess):
    path = terminator_program(tmp_path, shininess)
    screened, unscreened = _screened_and_not(monkeypatch, path)
    assert any("on the terminator" in text for text, _ in unscreened)
    assert screened == unscreened
    primitives = importer.import_script(path).frame.primitives
    flagged = terminator.primitives_to_check(primitives)
    assert 0 < sum(flagged) and all(flagged[k] for k, p in enumerate(primitives) if terminator.primitive_terminator(p))
