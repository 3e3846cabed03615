"""How the GL entry points and capabilities that no part of the library implements answer.

``gl_classification`` puts every entry point <GL/gl.h> declares, and every capability, in
one class. The modelled ones are implemented by ``gl_library`` and its parts, and the
argument-dependent state by ``gl_unmodelled``; ``unmodelled_entry_point`` builds the
callable for the rest: a harmless one is ignored with a warning (once per source
position), one refused at the call raises ``NotModelledError`` naming it and why (with
``--approximate``, a warning instead, and the call does nothing), and one the table does
not know is a ScriptError that says so (the tests keep the table complete).

Capabilities likewise (``capability_kind``): GLState's own (lights and
``STATE_CAPABILITIES``); ``"refused"`` (textures, the client arrays);
``"tracked"`` (the rest: kept by ``gl_unmodelled``, harmless or checked at each draw, and
the modelled ones it keeps, ``TRACKED_MODELLED``: GL_FOG and GL_BLEND, which ``gl_fog`` and
``gl_blend`` hand to the primitives drawn with them).
"""
from __future__ import annotations

from typing import Callable

from ...gl.enums import (GL_CLIP_PLANE0, GL_COLOR_MATERIAL, GL_CULL_FACE, GL_DEPTH_TEST, GL_LIGHT0, GL_LIGHTING,
                         GL_NORMALIZE, GL_RESCALE_NORMAL, MAX_CLIP_PLANES, MAX_LIGHTS)
from .gl_classification import HARMLESS, MODELLED, TEXTURES, UNMODELLED, classify, classify_capability
from ..runtime.interface import ScriptError

__all__ = ["TEXTURES", "STATE_CAPABILITIES", "CLIP_PLANE_CAPABILITIES", "capability_kind", "is_light",
           "is_clip_plane", "unmodelled_entry_point"]

# GL_CLIP_PLANE0..7: Mesa's llvmpipe has 8 (gl.h names the first 6, but glEnable takes all 8).
CLIP_PLANE_CAPABILITIES = frozenset(range(GL_CLIP_PLANE0, GL_CLIP_PLANE0 + MAX_CLIP_PLANES))
GL_FOG, GL_BLEND = 0x0B60, 0x0BE2
TRACKED_MODELLED = frozenset({GL_FOG, GL_BLEND})  # modelled, but enabled in gl_unmodelled's table (and its attrib groups)
STATE_CAPABILITIES = {GL_LIGHTING, GL_COLOR_MATERIAL, GL_NORMALIZE, GL_RESCALE_NORMAL,
                      GL_CULL_FACE, GL_DEPTH_TEST, *CLIP_PLANE_CAPABILITIES}


def is_light(cap: int) -> bool:
    """Whether ``cap`` is a light (GL_LIGHT0..7)."""
    return 0 <= cap - GL_LIGHT0 < MAX_LIGHTS


def is_clip_plane(cap: int) -> bool:
    return cap in CLIP_PLANE_CAPABILITIES


def capability_kind(cap: int) -> str:
    """"state" (GLState keeps it, or answers GL_INVALID_ENUM for it), "refused" or "tracked"."""
    if is_light(cap) or cap in STATE_CAPABILITIES:
        return "state"
    if cap in TRACKED_MODELLED:
        return "tracked"
    entry = classify_capability(cap)
    if entry is None or entry[1].kind == MODELLED:
        return "state"
    row = entry[1]
    return "refused" if row.kind == UNMODELLED and row.refused == "call" else "tracked"


def unmodelled_entry_point(name: str, library) -> Callable:
    """The callable for an entry point the library does not implement: ignored with a
    warning, refused with its family's reason, or unsupported."""
    row = classify(name)
    if row is not None and row.kind == HARMLESS:
        text = f"{name} ignored: {row.reason}"

        def ignored(*args):
            library.warn_once(text)
            return 0
        return ignored
    if row is not None and row.kind == UNMODELLED:
        text = f"{name}: {row.reason}"

        def refused(*args):
            library.refuse(text, approximable=row.approximable)
            return 0
        return refused

    def unsupported(*args):
        raise ScriptError(f"{name} is not supported by the importer (outside the GL 1.x "
                          f"lighting and geometry subset)")
    return unsupported
