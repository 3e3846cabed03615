"""Our USD stages: their layout and metadata, written atomically, opened with clear errors.

Layout: one root Xform (the default prim) holding ``Materials``, and for a scene also
``Lights``, ``Camera`` and ``Geometry``. The root layer's customLayerData ``legacygl`` says
what the file is (``format``, ``version``, ``content``: "table" or "scene", ``provenance``).
"""
from __future__ import annotations

import os
from pathlib import Path

from ..materials.table import SourceLocation, TableError
from .schema import FORMAT_VERSION

FORMAT = "legacy-gl-usd"
SUFFIXES = (".usda", ".usdc", ".usd")


def new_stage(usd, root_name: str, content: str, provenance: str = ""):
    """An in-memory stage with our metadata; returns (stage, root path)."""
    stage = usd.Usd.Stage.CreateInMemory()
    usd.UsdGeom.SetStageUpAxis(stage, usd.UsdGeom.Tokens.y)   # GL's world: +Y up (gluLookAt's usual up)
    usd.UsdGeom.SetStageMetersPerUnit(stage, 1.0)            # GL has no units; one unit is kept one metre
    root = usd.UsdGeom.Xform.Define(stage, "/" + prim_name(usd, root_name))
    stage.SetDefaultPrim(root.GetPrim())
    usd.Usd.ModelAPI(root.GetPrim()).SetKind("component")
    stage.GetRootLayer().customLayerData = {"legacygl": {"format": FORMAT, "version": FORMAT_VERSION,
                                                         "content": content, "provenance": provenance}}
    return stage, root.GetPath()


def prim_name(usd, name: str, taken: set | None = None) -> str:
    """A valid, unused prim name for ``name``."""
    base = usd.Tf.MakeValidIdentifier(name or "unnamed")
    candidate, number = base, 2
    while taken is not None and candidate in taken:
        candidate, number = f"{base}_{number}", number + 1
    if taken is not None:
        taken.add(candidate)
    return candidate


def save_atomically(stage, path: Path) -> None:
    """Exports to a temporary file of the same format beside ``path``, then renames it: a failure
    leaves no half-written file (and an existing file as it was)."""
    path = Path(path)
    if path.suffix.lower() not in SUFFIXES:
        raise ValueError(f"{path}: a USD file must end in {', '.join(SUFFIXES)}")
    temporary = path.with_name(f".{path.stem}.partial{path.suffix}")
    try:
        if not stage.GetRootLayer().Export(str(temporary)):
            raise OSError(f"{path}: USD could not write the file")
        os.replace(temporary, path)
    finally:
        if temporary.exists():
            temporary.unlink()


def open_ours(usd, path: Path, content: str | None = None, any_writer: bool = False):
    """(stage, our metadata) of ``path``, or TableError naming the file and the cause (unreadable,
    not ours, another version, not a ``content`` file). ``any_writer``: a stage another tool
    wrote (Blender's exporter, through our hook) is taken too, with metadata {}."""
    path = Path(path)
    where = SourceLocation(str(path))
    if not path.is_file():
        raise TableError(where, "no such file")
    try:
        stage = usd.Usd.Stage.Open(str(path), usd.Usd.Stage.LoadNone)
    except usd.Tf.ErrorException as error:
        cause = " ".join(str(error).split())
        raise TableError(where, f"USD cannot read it: {cause[:400]}") from None
    if stage is None:
        raise TableError(where, "USD cannot read it")
    data = stage.GetRootLayer().customLayerData.get("legacygl")
    if any_writer and data is None and content is None:
        return stage, {}
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise TableError(where, f"not a {FORMAT} file (its root layer has no customLayerData legacygl)")
    if data.get("version") != FORMAT_VERSION:
        raise TableError(where, f"version {data.get('version')!r}; this reads {FORMAT_VERSION}")
    if content is not None and data.get("content") != content:
        raise TableError(where, f"holds a {data.get('content')!r}, not a {content}")
    root = stage.GetDefaultPrim()
    if not root:
        raise TableError(where, "has no default prim")
    return stage, data
