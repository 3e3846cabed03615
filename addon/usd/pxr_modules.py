"""The USD modules one build of ``pxr`` provides, imported lazily.

usd-core (the command line) and Blender (its own build, another USD version) both call their
package ``pxr``; a process holds one of them. Passing the package in keeps this code free of
either and lets Blender's side hand over the one it loaded.
"""
from __future__ import annotations

import importlib
from types import SimpleNamespace

_SUBMODULES = ("Usd", "UsdGeom", "UsdShade", "UsdLux", "UsdUtils", "Sdf", "Gf", "Vt", "Sdr", "Plug", "Tf")


def modules(pxr=None) -> SimpleNamespace:
    """``pxr``: the package (default: whichever ``import pxr`` finds)."""
    if pxr is None:
        pxr = importlib.import_module("pxr")
    found = {name: importlib.import_module(f"{pxr.__name__}.{name}") for name in _SUBMODULES}
    found["package"] = pxr
    return SimpleNamespace(**found)


def version(usd) -> tuple[int, int, int]:
    return tuple(usd.Usd.GetVersion())
