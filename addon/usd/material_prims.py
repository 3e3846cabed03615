"""A GL lighting setup's material as a UsdShade Material, and back.

Each Material prim has three faces of the same values:

* our shader (``info:id`` LegacyGL_Material) on the ``legacygl`` render context, with typed
  inputs (front and back as color4f, shininess in GL units, GL_COLOR_MATERIAL, the light
  model): the exact parameters, float32 as GL holds them;
* ``userProperties:legacygl:*`` on the Material prim, the same inputs again, for tools that
  keep user properties and drop unknown shaders (Blender's USD importer);
* a UsdPreviewSurface in the specular workflow on the universal surface output, the
  approximation other tools draw (roughness as ``principled_mapping`` maps shininess).

The entry's name, source and extras (a table's provenance of each value) go on the Material
prim as ``legacygl:name``, ``legacygl:sourceFile``/``legacygl:sourceLine`` and customData.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

from ..gl.state import LightingSetup, LightModel, Material
from ..materials.principled_mapping import roughness_from_shininess
from ..materials.table import SourceLocation, TableEntry, TableError, gl_material
from .schema import (COLOURS, FACE_TOKENS, FACES, MODE_TOKENS, NO_COLOR_MATERIAL, RENDER_CONTEXT, SETUP_INPUTS,
                     SHADER_ID, USER_PROPERTIES, attribute, colour_input, shininess_input)

SHADER_NAME = "LegacyGL"
PREVIEW_NAME = "PreviewSurface"


@dataclass(frozen=True)
class MaterialRecord:
    """What one Material prim holds: a setup's material state (its lights are elsewhere)."""
    name: str
    setup: LightingSetup
    separate_back: bool = True
    extras: tuple = ()
    source: SourceLocation = field(default_factory=lambda: SourceLocation(""))

    @classmethod
    def from_table_entry(cls, entry: TableEntry) -> "MaterialRecord":
        setup = LightingSetup(lighting=entry.lighting, front=entry.front, back=entry.back_material)
        return cls(entry.name, setup, entry.back is not None, entry.extras, entry.source)

    def table_entry(self) -> TableEntry:
        return TableEntry(self.name, self.setup.front, self.setup.back if self.separate_back else None,
                          self.setup.lighting, self.extras, self.source)


@dataclass(frozen=True)
class PrimLocation(SourceLocation):
    """A place in a USD file: the file and a prim's path."""
    prim: str = ""

    def __str__(self) -> str:
        return f"{self.file}: <{self.prim}>" if self.prim else self.file


def _input_values(record: MaterialRecord) -> dict[str, object]:
    setup = record.setup
    values: dict[str, object] = {}
    for face, material in zip(FACES, (setup.front, setup.back)):
        for colour in COLOURS:
            values[colour_input(face, colour)] = tuple(getattr(material, colour))
        values[shininess_input(face)] = material.shininess
    face, mode = setup.color_material or (None, None)
    values.update(lighting=setup.lighting, separateBack=record.separate_back,
                  colorMaterialFace=FACE_TOKENS[face] if face else NO_COLOR_MATERIAL,
                  colorMaterialMode=MODE_TOKENS[mode] if mode else "ambient_and_diffuse",
                  lightModelAmbient=tuple(setup.model.ambient), localViewer=setup.model.local_viewer,
                  twoSide=setup.model.two_side, separateSpecular=setup.model.separate_specular,
                  normalize=setup.normalize, rescaleNormal=setup.rescale_normal)
    return values


def _sdf_type(usd, name: str):
    if name in SETUP_INPUTS:
        return getattr(usd.Sdf.ValueTypeNames, {"bool": "Bool", "token": "Token", "color4f": "Color4f"}[
            SETUP_INPUTS[name]])
    return usd.Sdf.ValueTypeNames.Float if name.endswith("Shininess") else usd.Sdf.ValueTypeNames.Color4f


def _usd_value(usd, name: str, value):
    if isinstance(value, tuple):
        return usd.Gf.Vec4f(*value)
    return value


def _clamped(values) -> tuple[float, ...]:
    return tuple(min(max(float(v), 0.0), 1.0) for v in values)


def write_gl_parameters(usd, stage, material, record: MaterialRecord) -> None:
    """Our shader on the ``legacygl`` render context and the user properties, on an existing
    UsdShade.Material (ours, or one Blender's exporter made: its own outputs are left alone)."""
    prim = material.GetPrim()
    path = prim.GetPath()
    prim.CreateAttribute(attribute("name"), usd.Sdf.ValueTypeNames.String, custom=True).Set(record.name)
    if record.source.file:
        prim.CreateAttribute(attribute("sourceFile"), usd.Sdf.ValueTypeNames.String, custom=True).Set(
            record.source.file)
        prim.CreateAttribute(attribute("sourceLine"), usd.Sdf.ValueTypeNames.Int, custom=True).Set(
            int(record.source.line))
    if record.extras:
        prim.SetCustomDataByKey("legacygl:extras", dict(record.extras))
    shader = usd.UsdShade.Shader.Define(stage, path.AppendChild(SHADER_NAME))
    shader.CreateIdAttr(SHADER_ID)
    for name, value in _input_values(record).items():
        shader.CreateInput(name, _sdf_type(usd, name)).Set(_usd_value(usd, name, value))
        prim.CreateAttribute(f"{USER_PROPERTIES}:{name}", _sdf_type(usd, name), custom=True).Set(
            _usd_value(usd, name, value))
    material.CreateSurfaceOutput(RENDER_CONTEXT).ConnectToSource(
        shader.CreateOutput("surface", usd.Sdf.ValueTypeNames.Token))


def write_preview_surface(usd, stage, material, front: Material) -> None:
    """The UsdPreviewSurface approximation (specular workflow) on the universal surface output."""
    preview = usd.UsdShade.Shader.Define(stage, material.GetPrim().GetPath().AppendChild(PREVIEW_NAME))
    preview.CreateIdAttr("UsdPreviewSurface")
    colour3 = usd.Sdf.ValueTypeNames.Color3f
    preview.CreateInput("useSpecularWorkflow", usd.Sdf.ValueTypeNames.Int).Set(1)
    preview.CreateInput("diffuseColor", colour3).Set(usd.Gf.Vec3f(*_clamped(front.diffuse[:3])))
    preview.CreateInput("specularColor", colour3).Set(usd.Gf.Vec3f(*_clamped(front.specular[:3])))
    preview.CreateInput("emissiveColor", colour3).Set(usd.Gf.Vec3f(*_clamped(front.emission[:3])))
    preview.CreateInput("roughness", usd.Sdf.ValueTypeNames.Float).Set(roughness_from_shininess(front.shininess))
    preview.CreateInput("opacity", usd.Sdf.ValueTypeNames.Float).Set(_clamped(front.diffuse[3:])[0])
    material.CreateSurfaceOutput().ConnectToSource(preview.CreateOutput("surface", usd.Sdf.ValueTypeNames.Token))


def write_material(usd, stage, path: str, record: MaterialRecord):
    """Defines the Material prim at ``path`` with all three faces; returns its UsdShade.Material."""
    material = usd.UsdShade.Material.Define(stage, path)
    write_gl_parameters(usd, stage, material, record)
    write_preview_surface(usd, stage, material, record.setup.front)
    return material


def is_ours(usd, material) -> bool:
    """Whether the material carries GL parameters (our shader, or our user properties)."""
    return our_shader(usd, material) is not None or bool(
        material.GetPrim().GetAttribute(f"{USER_PROPERTIES}:frontDiffuse"))


# -- reading ---------------------------------------------------------------------------------------

def our_shader(usd, material):
    """The LegacyGL_Material shader behind the material's legacygl output, or None."""
    output = material.GetSurfaceOutput(RENDER_CONTEXT)
    if not output:
        return None
    for source in output.GetConnectedSources()[0]:
        shader = usd.UsdShade.Shader(source.source.GetPrim())
        if shader and shader.GetIdAttr().Get() == SHADER_ID:
            return shader
    return None


def _read_values(usd, material, where: PrimLocation) -> dict[str, object]:
    """The inputs from our shader, else from the user properties (a tool dropped the shader)."""
    shader = our_shader(usd, material)
    prim = material.GetPrim()
    values = {}
    for name in _input_values(MaterialRecord("", LightingSetup())):
        holder = shader.GetInput(name) if shader else None
        attr = holder.GetAttr() if holder else prim.GetAttribute(f"{USER_PROPERTIES}:{name}")
        if not attr or not attr.HasAuthoredValue():
            raise TableError(where, f"the material has no {name} (neither on a {SHADER_ID} shader "
                                    f"nor as {USER_PROPERTIES}:{name})")
        expected = _sdf_type(usd, name)
        if attr.GetTypeName() != expected:
            raise TableError(where, f"{name} is {attr.GetTypeName()}, not {expected}")
        value = attr.Get()
        values[name] = tuple(float(v) for v in value) if expected == usd.Sdf.ValueTypeNames.Color4f else value
    return values


def _face_material(values, face: str, where) -> Material:
    colours = [values[colour_input(face, colour)] for colour in COLOURS]
    return gl_material(where, *colours, float(values[shininess_input(face)]))


def _enum(tokens: dict[int, str], token: str, name: str, where) -> int:
    for enum, candidate in tokens.items():
        if candidate == token:
            return enum
    raise TableError(where, f"{name} {token!r} is none of {', '.join(tokens.values())}")


def read_material(usd, material, file: str) -> MaterialRecord:
    """Raises TableError (file: <prim>: cause) for a material that is not one of ours or is malformed."""
    prim = material.GetPrim()
    where = PrimLocation(file, 0, 0, str(prim.GetPath()))
    values = _read_values(usd, material, where)
    front = _face_material(values, "front", where)
    back = _face_material(values, "back", where)
    face = str(values["colorMaterialFace"])
    color_material = None
    if face != NO_COLOR_MATERIAL:
        color_material = (_enum(FACE_TOKENS, face, "colorMaterialFace", where),
                          _enum(MODE_TOKENS, str(values["colorMaterialMode"]), "colorMaterialMode", where))
    ambient = values["lightModelAmbient"]
    if not all(math.isfinite(v) for v in ambient):
        raise TableError(where, f"lightModelAmbient {ambient} is not finite")
    setup = LightingSetup(lighting=bool(values["lighting"]), front=front, back=back,
                          model=LightModel(ambient, bool(values["localViewer"]), bool(values["twoSide"]),
                                           bool(values["separateSpecular"])),
                          color_material=color_material, normalize=bool(values["normalize"]),
                          rescale_normal=bool(values["rescaleNormal"]))
    name_attr = prim.GetAttribute(attribute("name"))
    name = name_attr.Get() if name_attr and name_attr.HasAuthoredValue() else prim.GetName()
    source_file = prim.GetAttribute(attribute("sourceFile"))
    source_line = prim.GetAttribute(attribute("sourceLine"))
    source = SourceLocation(source_file.Get() if source_file and source_file.HasAuthoredValue() else "",
                            int(source_line.Get()) if source_line and source_line.HasAuthoredValue() else 0)
    extras = prim.GetCustomDataByKey("legacygl:extras") or {}
    if not isinstance(extras, dict) or not all(isinstance(v, (int, float, str)) and not isinstance(v, bool)
                                               for v in extras.values()):
        raise TableError(where, "customData legacygl:extras must map names to numbers or strings")
    return MaterialRecord(str(name), setup, bool(values["separateBack"]), tuple(sorted(extras.items())), source)
