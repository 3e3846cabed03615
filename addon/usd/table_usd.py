"""A material table as USD, and read back: ``./legacygl convert``'s ``.usda``/``.usdc`` table
reader and writer (usd-core's pxr; Blender's side passes its own through ``usd``)."""
from __future__ import annotations

from pathlib import Path

from ..materials.table import MaterialTable, SourceLocation, TableError
from . import pxr_modules
from .material_prims import MaterialRecord, is_ours, read_material, write_material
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
    """Every Material of ours on the stage (our shader or our user properties); malformed ones are
    ``problems``."""
    data = stage.GetRootLayer().customLayerData.get("legacygl", {})
    table = MaterialTable([], provenance=str(data.get("provenance", "")))
    seen: set[str] = set()
    for prim in stage.Traverse():
        material = usd.UsdShade.Material(prim)
        if not material or not is_ours(usd, material):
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
    """The materials of a table or scene file of ours, or of any USD file whose materials carry
    ours (Blender's exporter with our hook); raises TableError when there are none."""
    usd = usd or pxr_modules.modules()
    stage, data = open_ours(usd, path, any_writer=True)
    table = materials_of(usd, stage, str(path))
    if not table.entries and not table.problems:
        raise TableError(SourceLocation(str(path)), "holds no materials of Legacy GL Lighting"
                         + ("" if data else " (and is not a legacy-gl-usd file)"))
    return table
