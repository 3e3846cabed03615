"""A small, hashable description of what a lighting setup needs computed.

Like Mesa's fixed-function vertex-program key (and Wine's), the key keeps only what
changes the *shape* of the equation: which lights contribute and of what kind,
whether attenuation and the spot cone apply, which material terms are non-zero or
track the current colour, and the light-model switches. Values (colours,
positions, exponents) are not in the key: they become inputs of the generated node
group, so editing them never needs a new group.

The key is canonical: a switch that cannot change the result (local viewer
without any specular term, a light whose every term is zero...) is dropped, so
setups that compute the same thing share one group.

``None`` in a field means "decided at run time by a group input"; only the all-on
key (:func:`all_on_key`) uses it, to describe a group that can evaluate any setup.
"""
from __future__ import annotations

import hashlib
from dataclasses import dataclass, replace

from ..gl.enums import MAX_LIGHTS
from ..gl.state import FACES, TRACKED_PROPERTIES, LightingSetup, Material

# Where a material term comes from.
ABSENT = "absent"    # zero: costs no nodes
PARAM = "param"      # a group input (the material's value)
COLOR = "color"      # the current colour (GL_COLOR_MATERIAL tracks it)
EITHER = "either"    # a group input flag chooses (all-on group only)

DIRECTIONAL = "directional"
POSITIONAL = "positional"
ANY_KIND = "any"     # w is a group input (all-on group only)

TERMS = ("ambient", "diffuse", "specular", "emission")


@dataclass(frozen=True)
class LightKey:
    kind: str
    spot: bool | None          # None: a group input says whether the cone applies
    attenuated: bool
    ambient: bool              # the light's term is non-zero (and some material term uses it)
    diffuse: bool
    specular: bool

    def token(self) -> str:
        kind = {DIRECTIONAL: "d", POSITIONAL: "p", ANY_KIND: "*"}[self.kind]
        spot = {True: "s", False: "", None: "s?"}[self.spot]
        terms = "".join(letter for letter, on in zip("ADS", (self.ambient, self.diffuse, self.specular)) if on)
        return f"{kind}{spot}{'a' if self.attenuated else ''}:{terms}"


@dataclass(frozen=True)
class SideKey:
    """One face's material: where each term comes from, and whether shininess is 0."""
    ambient: str = ABSENT
    diffuse: str = ABSENT
    specular: str = ABSENT
    emission: str = ABSENT
    alpha: str = PARAM           # diffuse alpha: PARAM, COLOR or EITHER (never absent)
    shininess_zero: bool | None = False

    def term(self, name: str) -> str:
        return getattr(self, name)

    def token(self) -> str:
        letters = {PARAM: str.lower, COLOR: str.upper, EITHER: lambda c: c + "?"}
        out = "".join(letters[self.term(name)](name[0]) for name in TERMS if self.term(name) != ABSENT)
        out += {PARAM: "", COLOR: "C", EITHER: "C?"}[self.alpha]
        if self.specular != ABSENT:
            out += {True: "0", False: "", None: "0?"}[self.shininess_zero]
        return out or "-"


@dataclass(frozen=True)
class LightingKey:
    lighting: bool | None = True
    lights: tuple[LightKey, ...] = ()
    front: SideKey = SideKey()
    back: SideKey | None = None            # present with two-sided lighting
    two_side: bool | None = False
    scene_ambient: bool = False
    local_viewer: bool | None = False
    separate_specular: bool | None = False
    normalize: bool | None = False
    all_on: bool = False

    def __str__(self) -> str:
        if self.all_on:
            return "all-on"
        if not self.lighting:
            return "unlit"
        flags = "".join(letter for letter, on in (("g", self.scene_ambient), ("v", self.local_viewer),
                                                   ("2", self.two_side), ("+", self.separate_specular),
                                                   ("n", self.normalize)) if on)
        parts = [flags or "-", ",".join(light.token() for light in self.lights) or "-", self.front.token()]
        if self.back is not None:
            parts.append(self.back.token())
        return "_".join(parts)

    def name_token(self, limit: int = 40) -> str:
        """The string form, or (when longer than Blender's names allow) a stable digest of it."""
        text = str(self)
        if len(text) <= limit:
            return text
        return text[:limit - 9] + "~" + hashlib.sha1(text.encode()).hexdigest()[:8]

    @property
    def sides(self) -> tuple[SideKey, ...]:
        return (self.front,) if self.back is None else (self.front, self.back)

    def uses_specular(self) -> bool:
        return any(side.specular != ABSENT for side in self.sides) and any(l.specular for l in self.lights)


def _nonzero(color) -> bool:
    return any(float(c) != 0.0 for c in color[:3])


def _tracked(setup: LightingSetup, side: str) -> tuple[str, ...]:
    if setup.color_material is None:
        return ()
    face, mode = setup.color_material
    return TRACKED_PROPERTIES[mode] if side in FACES[face] else ()


def _raw_side(setup: LightingSetup, side: str) -> SideKey:
    material: Material = setup.front if side == "front" else setup.back
    tracked = _tracked(setup, side)
    sources = {name: COLOR if name in tracked else (PARAM if _nonzero(getattr(material, name)) else ABSENT)
               for name in TERMS}
    return SideKey(**sources, alpha=COLOR if "diffuse" in tracked else PARAM,
                   shininess_zero=material.shininess == 0.0)


def contributing_lights(setup: LightingSetup) -> list[int]:
    """Indices (into ``setup.lights``) of the enabled lights that can change a colour.

    Their order is the order of the key's lights, so slot k of a group is the k-th of these."""
    return [index for index, _ in _light_keys(setup)]


def _light_keys(setup: LightingSetup) -> list[tuple[int, LightKey]]:
    sides = [_raw_side(setup, "front")] + ([_raw_side(setup, "back")] if setup.model.two_side else [])
    uses = {name: any(side.term(name) != ABSENT for side in sides) for name in ("ambient", "diffuse", "specular")}
    keys = []
    for index, light in setup.enabled_lights:
        ambient = uses["ambient"] and _nonzero(light.ambient)
        diffuse = uses["diffuse"] and _nonzero(light.diffuse)
        specular = uses["specular"] and _nonzero(light.specular)
        if not (ambient or diffuse or specular):
            continue
        directional = light.is_directional
        keys.append((index, LightKey(kind=DIRECTIONAL if directional else POSITIONAL, spot=light.is_spot,
                                     attenuated=(not directional) and light.is_attenuated,
                                     ambient=ambient, diffuse=diffuse, specular=specular)))
    return keys


def lighting_key(setup: LightingSetup) -> LightingKey:
    """The canonical key of one lighting setup."""
    if not setup.lighting:
        return LightingKey(lighting=False)
    lights = tuple(key for _, key in _light_keys(setup))
    scene_ambient = _nonzero(setup.model.ambient)
    any_light = {name: any(getattr(light, name) for light in lights) for name in ("ambient", "diffuse", "specular")}

    def canonical(side: SideKey) -> SideKey:
        # A term no light (nor the scene ambient) multiplies costs nothing.
        needed = {"ambient": any_light["ambient"] or scene_ambient, "diffuse": any_light["diffuse"],
                  "specular": any_light["specular"], "emission": True}
        side = replace(side, **{name: side.term(name) if needed[name] else ABSENT for name in TERMS})
        if side.specular == ABSENT:
            side = replace(side, shininess_zero=False)
        return side

    front = canonical(_raw_side(setup, "front"))
    back = canonical(_raw_side(setup, "back")) if setup.model.two_side else None
    key = LightingKey(lighting=True, lights=lights, front=front, back=back, two_side=setup.model.two_side,
                      scene_ambient=scene_ambient and any(s.ambient != ABSENT for s in (front, back) if s))
    specular = key.uses_specular()
    normal_used = any(light.diffuse or light.specular for light in lights)
    return replace(key, local_viewer=specular and setup.model.local_viewer,
                   separate_specular=specular and setup.model.separate_specular,
                   normalize=normal_used and setup.normalize)


def all_on_key(light_count: int = MAX_LIGHTS) -> LightingKey:
    """Every light kind and every feature, chosen by group inputs: one group for any setup."""
    light = LightKey(kind=ANY_KIND, spot=None, attenuated=True, ambient=True, diffuse=True, specular=True)
    side = SideKey(ambient=EITHER, diffuse=EITHER, specular=EITHER, emission=EITHER, alpha=EITHER,
                   shininess_zero=None)
    return LightingKey(lighting=None, lights=(light,) * light_count, front=side, back=side, two_side=None,
                       scene_ambient=True, local_viewer=None, separate_specular=None, normalize=None,
                       all_on=True)

