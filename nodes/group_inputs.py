"""The lighting groups' inputs, one table (as Mesa's STATE tokens in ffvertex_prog.c).

Each kind of group input is one typed entry (:class:`InputKind`): its name in Blender
(with the light slot or the face: "Light 2 spot cos", "Back shininess"), its socket
type and default, and its driver recipe: which properties and matrix entries of the
light, the material or the camera it reads (:class:`Read`) and the simple expression
that combines them, per component (:class:`Recipe`). The emitter asks for an input by
token (``light(slot, SPOT_COS)``, ``material("front", SHININESS)``, ``flag(TWO_SIDED)``);
``nodes/drivers.py`` turns a recipe into drivers; :class:`SetupInputs` evaluates the
same recipe on the Blender data a GL lighting setup becomes with Blender's camera at
GL's eye (world = eye space), which is the value the drivers give, without Blender.

The property names a recipe reads are named here once (:data:`LIGHT`, :data:`FACE`,
:data:`MATERIAL`); ``operators/properties.py`` defines the properties under these
names. No bpy here.
"""
from __future__ import annotations

import math
from array import array
from dataclasses import dataclass, field
from types import SimpleNamespace
from typing import Callable

import numpy as np

from ..addon.blender_contract import (COLOR_MATERIAL_FACE_ITEMS, COLOR_MATERIAL_FACES, COLOR_MATERIAL_MODE_ITEMS,
                                      COLOR_MATERIAL_MODES, EYE_OFFSET_PROPERTY, MATERIAL_SIDES, enum_index)
from ..addon.gl.enums import MAX_LIGHTS
from ..addon.gl.state import FACES, TRACKED_PROPERTIES, LightingSetup, LightSource, Material
from ..addon.lighting.key import TERMS, LightingKey, contributing_lights
from ..addon.scene.light_plan import light_placement

# -- the properties recipes read (operators/properties.py defines them under these names) -----------
LIGHT_GROUP = "legacy_gl_light"   # Object.legacy_gl_light: one GL light's parameters
MATERIAL_GROUP = "legacy_gl"      # Material.legacy_gl: one GL lighting setup

LIGHT = SimpleNamespace(          # in LIGHT_GROUP
    ambient="ambient", diffuse="diffuse", specular="specular", positional="positional",
    spot_direction="spot_direction", spot_exponent="spot_exponent", spot_cutoff="spot_cutoff",
    constant_attenuation="constant_attenuation", linear_attenuation="linear_attenuation",
    quadratic_attenuation="quadratic_attenuation")
FACE = SimpleNamespace(           # in MATERIAL_GROUP.front / .back
    ambient="ambient", diffuse="diffuse", specular="specular", emission="emission", shininess="shininess")
MATERIAL = SimpleNamespace(       # in MATERIAL_GROUP
    front="front", back="back", lighting="lighting", model_ambient="model_ambient",
    local_viewer="local_viewer", two_side="two_side", separate_specular="separate_specular",
    normalize="normalize", color_material_face="color_material_face",
    color_material_mode="color_material_mode")

# Who a recipe reads.
LIGHT_OWNER, MATERIAL_OWNER, CAMERA_OWNER = "light", "material", "camera"


@dataclass(frozen=True)
class Read:
    """One driver variable: ``owner``'s attribute ``path`` (then ``index``), or its custom property.
    ``enum``: the property's item table (a driver reads an enum as its index)."""
    variable: str
    path: tuple[str, ...]
    index: tuple[int, ...] = ()
    custom: bool = False  # path[0] is a custom property: ID["name"]
    enum: tuple | None = None

    @property
    def data_path(self) -> str:
        """The RNA path a driver variable reads ("legacy_gl_light.diffuse[0]", 'matrix_world[3][1]')."""
        base = f'["{self.path[0]}"]' if self.custom else ".".join(self.path)
        return base + "".join(f"[{i}]" for i in self.index)

    def resolve(self, owner) -> float:
        """The value a driver reads on ``owner``: a Blender ID (by its RNA path), or the stand-in
        :class:`SetupInputs` makes (attributes as RNA names them, ``matrix_world[column][row]``)."""
        if hasattr(owner, "path_resolve"):
            value = owner.path_resolve(self.data_path)
        else:
            if self.custom:
                value = owner.get(self.path[0])
            else:
                value = owner
                for name in self.path:
                    value = getattr(value, name)
            for i in self.index:
                value = value[i]
        return float(enum_index(self.enum, value) if self.enum is not None else value)


@dataclass(frozen=True)
class Recipe:
    """One driven component: a simple expression (evaluated by Blender without Python) of ``reads``."""
    expression: str
    reads: tuple[Read, ...]

    def evaluate(self, owner) -> float:
        """The expression's value on ``owner``, in double precision as a driver computes it."""
        values = {read.variable: read.resolve(owner) for read in self.reads}
        return float(_compiled(self.expression)(**values))


_SIMPLE_FUNCTIONS = {"max": max, "min": min, "cos": math.cos, "radians": math.radians}
_COMPILED: dict[str, Callable] = {}


def _compiled(expression: str) -> Callable:
    """A simple expression as a Python function of its variables (its syntax is Python's)."""
    if expression not in _COMPILED:
        code = compile(expression, "<driver expression>", "eval")
        names = [name for name in code.co_names if name not in _SIMPLE_FUNCTIONS]
        _COMPILED[expression] = eval(f"lambda {', '.join(names)}: {expression}", dict(_SIMPLE_FUNCTIONS))
    return _COMPILED[expression]


def _one(path: tuple[str, ...], index: tuple[int, ...] = ()) -> tuple[Recipe, ...]:
    return (Recipe("v", (Read("v", path, index),)),)


def _rgb(path: tuple[str, ...]) -> tuple[Recipe, ...]:
    return tuple(Recipe("v", (Read("v", path, (c,)),)) for c in range(3))


def _column(column: int) -> tuple[Recipe, ...]:
    """A world-matrix column (RNA indexes ``matrix_world[column][row]``: 2 is local +Z, 3 the location)."""
    return tuple(Recipe("v", (Read("v", ("matrix_world",), (column, row)),)) for row in range(3))


# -- the entries ---------------------------------------------------------------------------------------
LIGHT_SCOPE, SIDE_SCOPE, GLOBAL_SCOPE = "light", "side", "global"


@dataclass(frozen=True)
class InputKind:
    """One kind of group input. ``recipe(side, owner)`` gives the driven components (one per
    vector component); ``material_value``: the per-corner material value it stands for
    (``blender_contract.corner_material_attribute``), read from corners instead when the
    material varies per corner."""
    token: str
    scope: str
    socket: str = "FLOAT"
    default: float | None = None
    owner: str | None = None          # LIGHT_OWNER, MATERIAL_OWNER, CAMERA_OWNER; None: geometry, undriven
    recipe: Callable | None = field(default=None, compare=False)
    material_value: str | None = None

    def __repr__(self) -> str:
        return f"InputKind({self.token!r})"


def _light(token, socket, default, recipe) -> InputKind:
    return InputKind(token, LIGHT_SCOPE, socket, default, LIGHT_OWNER, lambda side, owner: recipe)


POSITION = _light("position", "VECTOR", None, tuple(
    # A light of any kind: its location if positional, else its +Z axis.
    Recipe("p * l + (1 - p) * z", (Read("p", (LIGHT_GROUP, LIGHT.positional)),
                                   Read("l", ("matrix_world",), (3, row)), Read("z", ("matrix_world",), (2, row))))
    for row in range(3)))
DIRECTION = _light("direction", "VECTOR", None, _column(2))
W = _light("w", "FLOAT", 0.0, (Recipe("p", (Read("p", (LIGHT_GROUP, LIGHT.positional)),)),))
CONSTANT = _light("constant", "FLOAT", 1.0, _one((LIGHT_GROUP, LIGHT.constant_attenuation)))
LINEAR = _light("linear", "FLOAT", 0.0, _one((LIGHT_GROUP, LIGHT.linear_attenuation)))
QUADRATIC = _light("quadratic", "FLOAT", 0.0, _one((LIGHT_GROUP, LIGHT.quadratic_attenuation)))
SPOT_DIRECTION = _light("spot direction", "VECTOR", None, tuple(
    # World direction = the object's rotation (its matrix's first three columns) applied to the local one.
    Recipe("m0 * s0 + m1 * s1 + m2 * s2",
           tuple(Read(f"m{c}", ("matrix_world",), (c, row)) for c in range(3))
           + tuple(Read(f"s{c}", (LIGHT_GROUP, LIGHT.spot_direction), (c,)) for c in range(3)))
    for row in range(3)))
# GL keeps the cone's cosine as float32 clamped at 0; the socket's float32 rounds it the same way.
SPOT_COS = _light("spot cos", "FLOAT", 0.0, (Recipe("max(cos(radians(v)), 0)",
                                                    (Read("v", (LIGHT_GROUP, LIGHT.spot_cutoff)),)),))
SPOT_EXPONENT = _light("spot exponent", "FLOAT", None, _one((LIGHT_GROUP, LIGHT.spot_exponent)))
SPOT_ON = _light("spot on", "FLOAT", 0.0, (Recipe("1 if v != 180 else 0",
                                                  (Read("v", (LIGHT_GROUP, LIGHT.spot_cutoff)),)),))
LIGHT_TERMS = {term: _light(term, "VECTOR", None, _rgb((LIGHT_GROUP, getattr(LIGHT, term))))
               for term in ("ambient", "diffuse", "specular")}


def _side(token, socket, default, recipe, material_value=None) -> InputKind:
    """``recipe(side)``: the components for side "front" or "back"."""
    return InputKind(token, SIDE_SCOPE, socket, default, MATERIAL_OWNER, lambda side, owner: recipe(side),
                     material_value)


def _face_path(side: str, name: str) -> tuple[str, ...]:
    return (MATERIAL_GROUP, getattr(MATERIAL, side), name)


MATERIAL_TERMS = {term: _side(term, "VECTOR", None, lambda side, term=term: _rgb(_face_path(side, term)), term)
                  for term in TERMS}
ALPHA = _side("alpha", "FLOAT", 1.0, lambda side: _one(_face_path(side, FACE.diffuse), (3,)), "alpha")
SHININESS = _side("shininess", "FLOAT", 0.0, lambda side: _one(_face_path(side, FACE.shininess)), "shininess")


def _tracked_recipe(side: str, term: str) -> tuple[Recipe, ...]:
    """1 while glColorMaterial makes ``side``'s ``term`` track the current colour (by the enums' indices)."""
    faces = [enum_index(COLOR_MATERIAL_FACE_ITEMS, name) for name, face in COLOR_MATERIAL_FACES.items()
             if side in FACES[face]]
    modes = [enum_index(COLOR_MATERIAL_MODE_ITEMS, name) for name, mode in COLOR_MATERIAL_MODES.items()
             if term in TRACKED_PROPERTIES[mode]]
    test = lambda variable, values: "(" + " or ".join(f"{variable} == {v}" for v in values) + ")"
    return (Recipe(f"1 if {test('f', faces)} and {test('m', modes)} else 0",
                   (Read("f", (MATERIAL_GROUP, MATERIAL.color_material_face), enum=COLOR_MATERIAL_FACE_ITEMS),
                    Read("m", (MATERIAL_GROUP, MATERIAL.color_material_mode), enum=COLOR_MATERIAL_MODE_ITEMS))),)


# "<Side> diffuse tracked" also says whether the diffuse alpha tracks the colour's.
TRACKED = {term: _side(f"{term} tracked", "FLOAT", 0.0, lambda side, term=term: _tracked_recipe(side, term))
           for term in TERMS}


def _global(token, socket, default, owner, recipe) -> InputKind:
    """``recipe``: the components, a function of (side, owner) giving them, or None (undriven)."""
    if recipe is not None and not callable(recipe):
        recipe = (lambda components: lambda side, owner: components)(recipe)
    return InputKind(token, GLOBAL_SCOPE, socket, default, owner, recipe)


def _flag(token: str, name: str) -> InputKind:
    return _global(token, "FLOAT", 0.0, MATERIAL_OWNER, _one((MATERIAL_GROUP, name)))


SCENE_AMBIENT = _global("Scene ambient", "VECTOR", None, MATERIAL_OWNER, _rgb((MATERIAL_GROUP, MATERIAL.model_ambient)))
LIGHTING_ON = _flag("Lighting on", MATERIAL.lighting)
TWO_SIDED = _flag("Two-sided", MATERIAL.two_side)
LOCAL_VIEWER = _flag("Local viewer", MATERIAL.local_viewer)
SEPARATE_SPECULAR = _flag("Separate specular", MATERIAL.separate_specular)
NORMALIZE = _flag("Normalize", MATERIAL.normalize)


def _camera_eye(side, camera) -> tuple[Recipe, ...]:
    """GL's eye in world space: the camera's location, moved along its -Z axis by
    ``camera["gl_eye_offset"]`` where the scene builder stood the camera off GL's eye
    (an orthographic near plane at or behind the eye, which Blender cannot start at)."""
    if not camera.get(EYE_OFFSET_PROPERTY):
        return _column(3)
    return tuple(Recipe("l - o * z", (Read("l", ("matrix_world",), (3, row)), Read("z", ("matrix_world",), (2, row)),
                                      Read("o", (EYE_OFFSET_PROPERTY,), custom=True)))
                 for row in range(3))


CAMERA_POSITION = _global("Camera position", "VECTOR", None, CAMERA_OWNER, _camera_eye)
CAMERA_Z = _global("Camera Z", "VECTOR", None, CAMERA_OWNER, _column(2))

# Geometry: fed by the group's user (attributes, Backfacing), never driven.
GEOMETRY_POSITION = _global("Position", "VECTOR", None, None, None)
GEOMETRY_NORMAL = _global("Normal", "VECTOR", None, None, None)
GEOMETRY_COLOR = _global("Color", "VECTOR", None, None, None)
GEOMETRY_COLOR_ALPHA = _global("Color alpha", "FLOAT", 1.0, None, None)
BACKFACING = _global("Backfacing", "FLOAT", 0.0, None, None)
GEOMETRY = _global("Geometry", "GEOMETRY", None, None, None)
MATERIAL_INPUT = _global("Material", "MATERIAL", None, None, None)

LIGHT_KINDS = (POSITION, DIRECTION, W, CONSTANT, LINEAR, QUADRATIC, SPOT_DIRECTION, SPOT_COS, SPOT_EXPONENT,
               SPOT_ON, *LIGHT_TERMS.values())
SIDE_KINDS = (*MATERIAL_TERMS.values(), ALPHA, SHININESS, *TRACKED.values())
GLOBAL_KINDS = (SCENE_AMBIENT, LIGHTING_ON, TWO_SIDED, LOCAL_VIEWER, SEPARATE_SPECULAR, NORMALIZE,
                CAMERA_POSITION, CAMERA_Z, GEOMETRY_POSITION, GEOMETRY_NORMAL, GEOMETRY_COLOR,
                GEOMETRY_COLOR_ALPHA, BACKFACING, GEOMETRY, MATERIAL_INPUT)


# -- one input of a group ------------------------------------------------------------------------------
@dataclass(frozen=True)
class GroupInput:
    """One group input: a kind, for light ``slot`` (the slot-th light of the key) or face ``side``."""
    kind: InputKind
    slot: int | None = None
    side: str | None = None  # "front" / "back"

    @property
    def name(self) -> str:
        if self.kind.scope == LIGHT_SCOPE:
            return f"Light {self.slot} {self.kind.token}"
        if self.kind.scope == SIDE_SCOPE:
            return f"{self.side.capitalize()} {self.kind.token}"
        return self.kind.token

    def recipe(self, owner) -> tuple[Recipe, ...]:
        """The driven components, reading ``owner`` (the light of the slot, the material or the camera)."""
        if self.kind.recipe is None:
            raise KeyError(f"group input {self.name!r} is not driven")
        return self.kind.recipe(self.side, owner)


def light(slot: int, kind: InputKind) -> GroupInput:
    assert kind.scope == LIGHT_SCOPE, kind
    return GroupInput(kind, slot=slot)


def material(side: str, kind: InputKind) -> GroupInput:
    assert kind.scope == SIDE_SCOPE and side in MATERIAL_SIDES, (kind, side)
    return GroupInput(kind, side=side)


def flag(kind: InputKind) -> GroupInput:
    """A global input (a light-model switch, the scene ambient, the camera, a geometry input)."""
    assert kind.scope == GLOBAL_SCOPE, kind
    return GroupInput(kind)


def _every_input() -> dict[str, GroupInput]:
    entries = [light(slot, kind) for slot in range(MAX_LIGHTS) for kind in LIGHT_KINDS]
    entries += [material(side, kind) for side in MATERIAL_SIDES for kind in SIDE_KINDS]
    entries += [flag(kind) for kind in GLOBAL_KINDS]
    table = {entry.name: entry for entry in entries}
    assert len(table) == len(entries), "two group inputs share a name"
    return table


_BY_NAME = _every_input()


def by_name(name: str) -> GroupInput | None:
    """The table's entry for a group input of that name (None: not one of the table's)."""
    return _BY_NAME.get(name)


# -- the values for a GL setup, without Blender ---------------------------------------------------------
class _Data(SimpleNamespace):
    """Stands for one Blender ID: attributes as RNA has them, ``get`` for its custom properties."""

    def get(self, key, default=None):
        return self.__dict__.get("custom", {}).get(key, default)


def _f32(values) -> tuple:
    """Values (a flat sequence) as Blender's float32 storage rounds them (±inf beyond its range)."""
    return tuple(array("f", values).tolist())


def _matrix_world(matrix: np.ndarray) -> tuple:
    """A 4×4 as RNA indexes ``matrix_world`` (``[column][row]``), float32 as Blender stores it."""
    return tuple(_f32(column) for column in np.asarray(matrix, dtype=np.float64).T)


def light_data(light_source: LightSource) -> _Data:
    """The light object the scene builder makes for ``light_source`` (eye space) when the
    world is GL's eye space: its world matrix and its ``legacy_gl_light`` properties."""
    placement = light_placement(light_source, np.eye(4))
    matrix, positional, local_spot = placement.matrix, placement.positional, placement.spot_local
    properties = {LIGHT.ambient: _f32(light_source.ambient), LIGHT.diffuse: _f32(light_source.diffuse),
                  LIGHT.specular: _f32(light_source.specular), LIGHT.positional: float(positional),
                  LIGHT.spot_direction: _f32(local_spot), LIGHT.spot_exponent: _f32([light_source.spot_exponent])[0],
                  LIGHT.spot_cutoff: _f32([light_source.spot_cutoff])[0],
                  LIGHT.constant_attenuation: _f32([light_source.constant_attenuation])[0],
                  LIGHT.linear_attenuation: _f32([light_source.linear_attenuation])[0],
                  LIGHT.quadratic_attenuation: _f32([light_source.quadratic_attenuation])[0]}
    return _Data(matrix_world=_matrix_world(matrix), **{LIGHT_GROUP: SimpleNamespace(**properties)})


def _face_data(face: Material) -> SimpleNamespace:
    return SimpleNamespace(**{FACE.ambient: _f32(face.ambient), FACE.diffuse: _f32(face.diffuse),
                              FACE.specular: _f32(face.specular), FACE.emission: _f32(face.emission),
                              FACE.shininess: _f32([face.shininess])[0]})


_FACE_IDENTIFIERS = {face: name for name, face in COLOR_MATERIAL_FACES.items()}
_MODE_IDENTIFIERS = {mode: name for name, mode in COLOR_MATERIAL_MODES.items()}


def material_data(setup: LightingSetup) -> _Data:
    """The material's ``legacy_gl`` properties for ``setup`` (as ``operators/gl_materials.py`` fills
    them; booleans as 0/1)."""
    face, mode = ("NONE", "AMBIENT_AND_DIFFUSE") if setup.color_material is None else (
        _FACE_IDENTIFIERS[setup.color_material[0]], _MODE_IDENTIFIERS[setup.color_material[1]])
    properties = {MATERIAL.front: _face_data(setup.front), MATERIAL.back: _face_data(setup.back),
                  MATERIAL.lighting: float(setup.lighting), MATERIAL.model_ambient: _f32(setup.model.ambient),
                  MATERIAL.local_viewer: float(setup.model.local_viewer),
                  MATERIAL.two_side: float(setup.model.two_side),
                  MATERIAL.separate_specular: float(setup.model.separate_specular),
                  MATERIAL.normalize: float(setup.normalize),
                  MATERIAL.color_material_face: face, MATERIAL.color_material_mode: mode}
    return _Data(**{MATERIAL_GROUP: SimpleNamespace(**properties)})


def camera_data() -> _Data:
    """Blender's camera at GL's eye: the identity world matrix (looking down -Z, +Y up), no offset."""
    return _Data(matrix_world=_matrix_world(np.eye(4)))


def light_slots(setup: LightingSetup, key: LightingKey) -> list[LightSource]:
    """The lights feeding the key's slots: the contributing lights of a specialised key
    (``blender_setup.material_key``), every enabled light in index order for the all-on one."""
    if key.all_on:
        return [light_source for _, light_source in setup.enabled_lights]
    return [setup.lights[index] for index in contributing_lights(setup)] if setup.lighting else []


class DataInputs:
    """The value of every group input, its recipe evaluated on the data its drivers read: the
    light objects by slot, the material and the camera (Blender's, or stand-ins for them)."""

    def __init__(self, lights: list, material, camera):
        self.lights, self.material, self.camera = lights, material, camera

    def owner(self, entry: GroupInput):
        """What ``entry``'s recipe reads; None for a light slot beyond the setup's lights."""
        if entry.kind.owner == LIGHT_OWNER:
            return self.lights[entry.slot] if entry.slot < len(self.lights) else None
        return self.camera if entry.kind.owner == CAMERA_OWNER else self.material

    def value(self, entry: GroupInput) -> tuple[float, ...] | None:
        """The float32 value of each component (as the socket holds it); None where no driver
        feeds the input (the socket keeps its default), as for a slot with no light."""
        owner = self.owner(entry)
        if owner is None:
            return None
        return _f32([recipe.evaluate(owner) for recipe in entry.recipe(owner)])

    def by_name(self, name: str) -> tuple[float, ...] | None:
        entry = by_name(name)
        if entry is None or entry.kind.recipe is None:
            raise KeyError(f"no driven group input named {name!r}")
        return self.value(entry)


class SetupInputs(DataInputs):
    """The value of every group input for one GL lighting setup, as the drivers give it in a
    scene built from the setup with Blender's camera at GL's eye (world = eye space), without
    Blender. (Blender keeps a rotated light's matrix as a rotation and rebuilds it, in float32:
    its entries may then differ from these by a few ulps.)"""

    def __init__(self, setup: LightingSetup, key: LightingKey):
        super().__init__([light_data(light_source) for light_source in light_slots(setup, key)],
                         material_data(setup), camera_data())
        self.setup = setup
