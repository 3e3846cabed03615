"""``./legacygl test``: the whole suite under pytest."""
from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def add_arguments(parser) -> None:
    parser.add_argument("pytest_args", nargs="*", help="passed to pytest after the tests folder")


def run(args) -> int:
    import pytest
    return int(pytest.main([str(ROOT / "tests"), "-q", *args.pytest_args, *args.extra]))
