"""A material table as USD, and read back: ``./legacygl convert``'s ``.usda``/``.usdc`` table
reader and writer (usd-core's pxr; Blender's side passes its own through ``usd``)."""
from __future__ import annotations

from pathlib import Path

from ..materials.table import MaterialTable, SourceLocation, TableError
from . import pxr_modules
from .material_prims import MaterialRecord, read_material, write_material
from .stage_files import new_stage, open_ours, prim_name, save_atomically


def table_stage(table: MaterialTable, usd, root_name: str = "MaterialTable"):
    stage, root = new_stage(usd, root_name, "table", table.provenance)
    scope = usd.UsdGeom.Scope.Define(stage, root.AppendChild("Materials"))
    taken: set[str] = set()
    for entry in table.entries:
        path = scope.GetPath().AppendChild(prim_name(usd, entry.name, taken))
        write_material(usd, stage, str(path), MaterialRecord.from_table_entry(entry))
    return stage


def write_table(table: MaterialTable, path: Path, usd=None) -> None:
    usd = usd or pxr_modules.modules()
    save_atomically(table_stage(table, usd, Path(path).stem), path)


def materials_of(usd, stage, file: str) -> MaterialTable:
    """Every Material of ours under the default prim; malformed ones are ``problems``."""
    data = stage.GetRootLayer().customLayerData.get("legacygl", {})
    table = MaterialTable([], provenance=str(data.get("provenance", "")))
    seen: set[str] = set()
    for prim in stage.GetDefaultPrim().GetDescendants() if hasattr(stage.GetDefaultPrim(), "GetDescendants") \
            else stage.Traverse():
        material = usd.UsdShade.Material(prim)
        if not material:
            continue
        try:
            record = read_material(usd, material, file)
            if record.name in seen:
                raise TableError(SourceLocation(f"{file}: <{prim.GetPath()}>"),
                                 f"a second material named {record.name!r}")
        except TableError as problem:
            table.problems.append(problem)
            continue
        seen.add(record.name)
        table.entries.append(record.table_entry())
    return table


def read_table(path: Path, usd=None) -> MaterialTable:
    """The materials of a table or scene file; raises TableError when the file is not ours."""
    usd = usd or pxr_modules.modules()
    stage, _ = open_ours(usd, path)
    table = materials_of(usd, stage, str(path))
    if not table.entries and not table.problems:
        raise TableError(SourceLocation(str(path)), "holds no materials")
    return table
