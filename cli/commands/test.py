"""``./legacygl test``: the whole suite under pytest."""
from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def add_arguments(parser) -> None:
    # Everything after ``test`` goes to pytest unchanged and in order (the CLI passes it as
    # ``args.extra``), so that options with values, such as ``-p no:cacheprovider``, keep their pairs.
    parser.usage = "legacygl test [PYTEST ARGUMENTS...]"


def run(args) -> int:
    import pytest
    return int(pytest.main([str(ROOT / "tests"), "-q", *args.extra]))
