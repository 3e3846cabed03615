"""``python -m legacy_gl.cli``: what ``./legacygl`` runs."""
import sys

from .main import main

sys.exit(main())
