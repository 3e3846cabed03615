"""Where a converted scene's frame comes from (a script, or a USD file of ours), and a scene's
materials as a table: the scene half of ``./legacygl convert``'s registry."""
from __future__ import annotations

from pathlib import Path

from ..materials.table import MaterialTable
from . import pxr_modules


def script_frame(path: Path, keys: str = "", clicks: int = 0):
    """(Frame, warnings, name) of a scene script; raises ScriptError (file:line:column: cause)."""
    from ..script.importer import import_script
    result = import_script(str(path), keys=keys, clicks=clicks)
    warnings = [f"{entry.position}: {entry.text.rstrip()}" if entry.position else entry.text.rstrip()
                for entry in result.warnings()]
    return result.frame, warnings, Path(path).name


def obj_scene(path: Path, keys: str = "", clicks: int = 0, lights: Path | None = None, mtl_ns: str = "clamp"):
    """(Frame, warnings, name) of an OBJ + MTL asset drawn under a lights JSON (``obj_frame``);
    an OBJ has no events, so keys and clicks are refused."""
    from ..materials.table import SourceLocation, TableError
    from .obj_frame import obj_frame
    if keys or clicks:
        raise TableError(SourceLocation(str(path)), "an OBJ asset has no events to replay (--keys, --clicks)")
    frame, warnings = obj_frame(Path(path), lights, mtl_ns)
    return frame, warnings, Path(path).name


def usd_frame(path: Path, keys: str = "", clicks: int = 0):
    """(Frame, [], the script's name) of a scene file of ours (its events were replayed when it
    was written)."""
    from .scene_usd import read_scene
    frame, name = read_scene(path)
    return frame, [], name


def usd_content(path: Path) -> str | None:
    """"scene" or "table" for a USD file of ours, None for anything else (read errors later)."""
    from .stage_files import FORMAT
    usd = pxr_modules.modules()
    try:
        layer = usd.Sdf.Layer.FindOrOpen(str(path))
    except usd.Tf.ErrorException:
        return None
    data = layer.customLayerData.get("legacygl") if layer else None
    return data.get("content") if isinstance(data, dict) and data.get("format") == FORMAT else None


def scene_table(frame, name: str) -> MaterialTable:
    """The materials a scene's stage holds (one per lighting setup), as a table."""
    from .scene_usd import scene_stage
    from .table_usd import materials_of
    usd = pxr_modules.modules()
    stage, _ = scene_stage(frame, name, usd)
    return materials_of(usd, stage, name)
