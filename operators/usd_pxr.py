"""Blender's own USD build (``pxr``) for the add-on's USD operators and hooks.

Inside Blender, ``import pxr`` finds Blender's build. The ``bpy`` module in a virtual
environment that also holds usd-core would find usd-core's first; Blender's exporter and
importer hand their hooks objects of Blender's build, so the add-on asks for that one: its
``site-packages`` goes first on the path before ``pxr`` is first imported. A process that has
already imported a ``pxr`` keeps it (one process holds one).
"""
from __future__ import annotations

import sys
from pathlib import Path

from ..addon.usd import pxr_modules


def blender_site_packages() -> Path | None:
    import bpy
    local = Path(bpy.utils.resource_path("LOCAL"))
    found = sorted(local.glob("python/lib/python3*/site-packages/pxr"))
    return found[0].parent if found else None


_added: list[str] = []  # the path entry prefer_blender_pxr added (removed again by forget)


def prefer_blender_pxr() -> None:
    """Puts Blender's site-packages first, so that the first ``import pxr`` (ours, or Blender's
    when it calls a USDHook) finds Blender's build. Nothing is imported here."""
    if "pxr" in sys.modules:
        return
    site = blender_site_packages()
    if site is not None and str(site) not in sys.path:
        sys.path.insert(0, str(site))
        _added.append(str(site))


def forget_blender_pxr() -> None:
    """Takes the entry prefer_blender_pxr added off the path again (a loaded pxr stays loaded)."""
    while _added:
        entry = _added.pop()
        if entry in sys.path:
            sys.path.remove(entry)


def blender_pxr():
    """The ``pxr`` package (Blender's, unless this process imported another before)."""
    prefer_blender_pxr()
    import pxr
    return pxr


def blender_usd():
    """``pxr_modules.modules`` of Blender's build."""
    return pxr_modules.modules(blender_pxr())
