"""Generates the GL 1.x lighting equation, specialised to one lighting key, on any graph backend.

The equation is ``addon/lighting/equation.py``'s, in world space (Blender's camera
is GL's eye, and the rigid world→eye transform keeps every dot product and
distance): the same gating of the specular term on n·L > 0, the spot cone for
directional lights too, the strict cone test, shininess 0 → factor 1, zero vectors
→ 0, colour material, two-sided lighting with the back material and the negated
normal, and the separate specular colour added after clamping.

Two ways to treat the faces:

* ``"select"`` (per pixel): a *Backfacing* input picks the back material and
  negates the normal, and the equation is evaluated once; outputs *Color*, *Alpha*.
* ``"both"`` (per vertex): front and back colours are computed at every corner, as
  GL does before the rasteriser picks one per face; outputs *Color*, *Alpha* and,
  with two-sided lighting, *Back Color*, *Back Alpha*.

The graph is a ``graph_base.GraphBase``: Blender nodes (``graph.Graph``) or float32
arrays (``numpy_graph.NumpyGraph``). Group inputs come from the table in
``group_inputs`` (named after what drives them, see ``nodes/drivers.py``): light slot
k is the k-th contributing light of the key. No bpy here.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from ..addon.blender_contract import MATERIAL_SIDES
from ..addon.lighting.key import (ABSENT, ANY_KIND, COLOR, DIRECTIONAL, EITHER, TERMS, LightingKey,
                                  LightKey, SideKey)
from . import group_inputs as inputs
from .graph_base import FLT_MAX, GraphBase

PER_CORNER_SUFFIX = " | material per corner"


@dataclass
class GeometrySources:
    """Where the per-point quantities come from; each is a callable so unused ones emit nothing."""
    position: Callable
    normal: Callable
    color: Callable
    color_alpha: Callable
    backfacing: Callable | None = None
    # ``material(side, value)``: the corner's own material value ("front"/"back"; "ambient"...
    # "alpha", "shininess"), for materials that vary per corner; None: group inputs.
    material: Callable | None = None


@dataclass
class _LightTerms:
    key: LightKey
    slot: int
    to_light: object
    half: object | None
    strength: object
    n_dot_l: object
    n_dot_h: object | None


class EquationEmitter:
    def __init__(self, graph: GraphBase, key: LightingKey, sources: GeometrySources):
        self.g = graph
        self.key = key
        self.sources = sources
        self._cache: dict[str, object] = {}

    # -- cached inputs --------------------------------------------------------------------
    def _once(self, name: str, make: Callable):
        if name not in self._cache:
            self._cache[name] = make()
        return self._cache[name]

    def param(self, entry: inputs.GroupInput):
        """A group input, or the corner's own material value where the material varies per corner."""
        if self.sources.material is not None and entry.kind.material_value is not None:
            return self._once(entry.name, lambda: self.sources.material(entry.side, entry.kind.material_value))
        return self.g.input_of(entry)

    def _light(self, slot: int, kind: inputs.InputKind):
        return self.param(inputs.light(slot, kind))

    def _material(self, side: str, kind: inputs.InputKind):
        return self.param(inputs.material(side, kind))

    def flag(self, kind: inputs.InputKind):
        return self.param(inputs.flag(kind))

    def position(self):
        return self._once("position", self.sources.position)

    def color(self):
        return self._once("color", self.sources.color)

    def color_alpha(self):
        return self._once("color alpha", self.sources.color_alpha)

    def normal(self):
        def make():
            raw = self.sources.normal()
            if self.key.normalize is None:
                return self.g.vmix(raw, self.g.normalize(raw), self.flag(inputs.NORMALIZE))
            return self.g.normalize(raw) if self.key.normalize else raw
        return self._once("normal", make)

    def view(self):
        """Unit vector towards the eye (local viewer) or the eye's +Z axis (infinite viewer)."""
        def make():
            local = lambda: self.g.normalize(self.g.vsub(self.flag(inputs.CAMERA_POSITION), self.position()))
            infinite = lambda: self.g.normalize(self.flag(inputs.CAMERA_Z))  # unit even if the camera is scaled
            if self.key.local_viewer is None:
                return self.g.vmix(infinite(), local(), self.flag(inputs.LOCAL_VIEWER))
            return local() if self.key.local_viewer else infinite()
        return self._once("view", make)

    # -- lights ---------------------------------------------------------------------------
    def _light_vector(self, light: LightKey, slot: int):
        """(unit VP, distance or None, w or None)."""
        g = self.g
        if light.kind == DIRECTIONAL:
            return g.normalize(self._light(slot, inputs.DIRECTION)), None, None
        if light.kind == ANY_KIND:
            w = self._light(slot, inputs.W)
            offset = g.vsub(self._light(slot, inputs.POSITION), g.scale(self.position(), w))
            return g.normalize(offset), g.length(offset), w
        offset = g.vsub(self._light(slot, inputs.POSITION), self.position())
        return g.normalize(offset), g.length(offset), None

    def _light_terms(self, light: LightKey, slot: int, normal) -> _LightTerms:
        g = self.g
        to_light, distance, w = self._light_vector(light, slot)
        strength = 1.0
        if light.attenuated and distance is not None:
            denominator = g.add(g.add(self._light(slot, inputs.CONSTANT),
                                      g.mul(self._light(slot, inputs.LINEAR), distance)),
                                g.mul(self._light(slot, inputs.QUADRATIC), g.mul(distance, distance)))
            # 1/0 must saturate (white at an attenuated light with k0 = 0, as in the core and
            # Mesa): Blender's Divide gives 0 there, a power of -1 gives inf, then clamped.
            attenuation = g.minimum(g.power(denominator, -1.0), FLT_MAX)
            strength = attenuation if w is None else g.mix(1.0, attenuation, w)
        if light.spot is not False:
            spot_dot = g.mul(g.dot(to_light, g.normalize(self._light(slot, inputs.SPOT_DIRECTION))), -1.0)
            inside = g.greater(spot_dot, self._light(slot, inputs.SPOT_COS))
            cone = g.mul(inside, g.power(g.maximum(spot_dot, 0.0), self._light(slot, inputs.SPOT_EXPONENT)))
            if light.spot is None:
                cone = g.mix(1.0, cone, self._light(slot, inputs.SPOT_ON))
            strength = g.mul(strength, cone)
        half = n_dot_h = None
        if light.specular:
            half = g.normalize(g.vmath("ADD", to_light, self.view()))
            n_dot_h = g.dot(normal, half)
        n_dot_l = g.dot(normal, to_light) if (light.diffuse or light.specular) else None
        return _LightTerms(light, slot, to_light, half, strength, n_dot_l, n_dot_h)

    # -- materials ------------------------------------------------------------------------
    def _term(self, side: SideKey, side_name: str, term: str):
        source = side.term(term)
        if source == ABSENT:
            return None
        if source == COLOR:
            return self.color()
        value = self._material(side_name, inputs.MATERIAL_TERMS[term])
        if source == EITHER:
            return self.g.vmix(value, self.color(), self._material(side_name, inputs.TRACKED[term]))
        return value

    def _alpha(self, side: SideKey, side_name: str):
        if side.alpha == COLOR:
            return self.color_alpha()
        value = self._material(side_name, inputs.ALPHA)
        if side.alpha == EITHER:
            return self.g.mix(value, self.color_alpha(), self._material(side_name, inputs.TRACKED["diffuse"]))
        return value

    def _specular_factor(self, side: SideKey, side_name: str, n_dot_h):
        g = self.g
        if side.shininess_zero is True:
            return 1.0
        shininess = self._material(side_name, inputs.SHININESS)
        factor = g.power(g.maximum(n_dot_h, 0.0), shininess)
        if self.key.normalize is not True:
            # Over-long normals can overflow the power: saturate, so that 0 × it stays 0.
            factor = g.minimum(factor, FLT_MAX)
        if side.shininess_zero is None:
            factor = g.mix(factor, 1.0, g.equal(shininess, 0.0))
        return factor

    def _terms(self, side: SideKey, side_name: str) -> dict:
        return {term: self._term(side, side_name, term) for term in TERMS}

    def _side(self, terms: dict, lights: list[_LightTerms], negate: bool, specular_factor: Callable):
        """Unclamped (base RGB, specular RGB or None) of one face, from its material terms."""
        g = self.g
        ambient, diffuse, specular, emission = (terms[name] for name in TERMS)
        base = emission if emission is not None else (0.0, 0.0, 0.0)
        if self.key.scene_ambient and ambient is not None:
            base = g.vadd(base, g.vmul(self.flag(inputs.SCENE_AMBIENT), ambient))
        specular_sum = None
        for terms in lights:
            light, slot = terms.key, terms.slot
            contribution = None
            # The back face is lit with the negated normal: negate the dot products, once.
            uses_normal = (light.diffuse and diffuse is not None) or (light.specular and specular is not None)
            n_dot_l = g.mul(terms.n_dot_l, -1.0) if (negate and uses_normal) else terms.n_dot_l
            if light.ambient and ambient is not None:
                contribution = g.vmul(self._light(slot, inputs.LIGHT_TERMS["ambient"]), ambient)
            if light.diffuse and diffuse is not None:
                lit = g.scale(g.vmul(self._light(slot, inputs.LIGHT_TERMS["diffuse"]), diffuse),
                              g.maximum(n_dot_l, 0.0))
                contribution = lit if contribution is None else g.vadd(contribution, lit)
            if contribution is not None:
                base = g.vadd(base, g.scale(contribution, terms.strength))
            if light.specular and specular is not None:
                n_dot_h = g.mul(terms.n_dot_h, -1.0) if negate else terms.n_dot_h
                factor = specular_factor(n_dot_h)
                gate = g.mul(g.greater(n_dot_l, 0.0), g.mul(factor, terms.strength))
                lit = g.scale(g.vmul(self._light(slot, inputs.LIGHT_TERMS["specular"]), specular), gate)
                specular_sum = g.vadd(specular_sum, lit)
        return base, specular_sum

    def _finish(self, base, specular):
        """(colour, primary): the clamped primary plus the clamped secondary (separate specular),
        or the clamped sum; and a callable giving the primary colour alone (what GL's feedback
        reports), emitting nodes only where the colour does not already hold it."""
        g = self.g
        if specular is None:
            color = g.clamp01(base)
            return color, lambda: color
        parts = {}

        def summed():
            parts["summed"] = g.clamp01(g.vadd(base, specular))
            return parts["summed"]

        def separate():
            parts["primary"] = g.clamp01(base)
            return g.vadd(parts["primary"], g.clamp01(specular))
        if self.key.separate_specular is None:
            on = self.flag(inputs.SEPARATE_SPECULAR)
            color = g.vmix(summed(), separate(), on)
            return color, lambda: g.vmix(parts["summed"], parts["primary"], on)
        if self.key.separate_specular:
            color = separate()
            return color, lambda: parts["primary"]
        color = summed()
        return color, lambda: color

    def _unlit(self):
        return self.g.clamp01(self.color()), self.g.clamp01_scalar(self.color_alpha())

    def _with_lighting_switch(self, lit_color, lit_alpha):
        if self.key.lighting is None:
            color, alpha = self._unlit()
            on = self.flag(inputs.LIGHTING_ON)
            return self.g.vmix(color, lit_color, on), self.g.mix(alpha, lit_alpha, on)
        return lit_color, lit_alpha

    # -- the two face treatments ----------------------------------------------------------
    def emit_both(self, primary: bool = False) -> dict[str, object]:
        """Front (and back) colour and alpha at every point. ``primary``: also *Primary* (and
        *Back Primary*), the colour without the separate specular colour, as GL's feedback
        shows it (extra nodes only for the all-on key; the groups never ask)."""
        if self.key.lighting is False:
            color, alpha = self._unlit()
            return {"Color": color, "Alpha": alpha, **({"Primary": color} if primary else {})}
        normal = self.normal() if self.key.lights else None
        lights = [self._light_terms(light, slot, normal) for slot, light in enumerate(self.key.lights)]
        outputs = {}
        primaries = {}
        for index, side in enumerate(self.key.sides):
            name = MATERIAL_SIDES[index]
            base, specular = self._side(self._terms(side, name), lights, negate=index == 1,
                                        specular_factor=lambda n_dot_h: self._specular_factor(side, name, n_dot_h))
            lit, lit_primary = self._finish(base, specular)
            lit_alpha = self.g.clamp01_scalar(self._alpha(side, name))
            color, alpha = self._with_lighting_switch(lit, lit_alpha)
            prefix = "" if index == 0 else "Back "
            outputs[prefix + "Color"] = color
            outputs[prefix + "Alpha"] = alpha
            primaries[prefix + "Primary"] = (lit_primary, lit_alpha)
        if self.key.two_side is None:
            on = self.flag(inputs.TWO_SIDED)
            outputs["Back Color"] = self.g.vmix(outputs["Color"], outputs["Back Color"], on)
            outputs["Back Alpha"] = self.g.mix(outputs["Alpha"], outputs["Back Alpha"], on)
        if primary:
            for name, (lit_primary, lit_alpha) in primaries.items():
                outputs[name] = self._with_lighting_switch(lit_primary(), lit_alpha)[0]
            if self.key.two_side is None:
                outputs["Back Primary"] = self.g.vmix(outputs["Primary"], outputs["Back Primary"],
                                                      self.flag(inputs.TWO_SIDED))
        return outputs

    def emit_select(self) -> dict[str, object]:
        if self.key.lighting is False:
            color, alpha = self._unlit()
            return {"Color": color, "Alpha": alpha}
        g = self.g
        if self.key.back is None:
            back = 0.0
        else:
            back = self.sources.backfacing()
            if self.key.two_side is None:
                back = g.mul(back, self.flag(inputs.TWO_SIDED))
        raw_normal = self.normal() if self.key.lights else None
        normal = raw_normal
        if self.key.back is not None and raw_normal is not None:
            normal = g.scale(raw_normal, g.sub(1.0, g.mul(back, 2.0)))
        lights = [self._light_terms(light, slot, normal) for slot, light in enumerate(self.key.lights)]
        front = self.key.front
        if self.key.back is None:
            base, specular = self._side(self._terms(front, "front"), lights, negate=False,
                                        specular_factor=lambda n_dot_h: self._specular_factor(front, "front", n_dot_h))
            alpha = self._alpha(front, "front")
        else:
            base, specular = self._selected_side(lights, back)
            alpha = g.mix(self._alpha(front, "front"), self._alpha(self.key.back, "back"), back)
        color, alpha = self._with_lighting_switch(self._finish(base, specular)[0], g.clamp01_scalar(alpha))
        return {"Color": color, "Alpha": alpha}

    def _selected_side(self, lights: list[_LightTerms], back):
        """One evaluation with every material input chosen by facing."""
        g = self.g
        front, rear = self.key.front, self.key.back
        merged = {}
        for term in TERMS:
            a, b = self._term(front, "front", term), self._term(rear, "back", term)
            if a is None and b is None:
                merged[term] = None
            else:
                merged[term] = g.vmix(a if a is not None else (0.0, 0.0, 0.0),
                                      b if b is not None else (0.0, 0.0, 0.0), back)

        def factor(n_dot_h):
            # Where one face has no specular term, the merged term is 0 there: the other's factor serves.
            if front.specular == ABSENT:
                return self._specular_factor(rear, "back", n_dot_h)
            if rear.specular == ABSENT:
                return self._specular_factor(front, "front", n_dot_h)
            if front.shininess_zero is False and rear.shininess_zero is False:
                shininess = g.mix(self._material("front", inputs.SHININESS), self._material("back", inputs.SHININESS),
                                  back)
                value = g.power(g.maximum(n_dot_h, 0.0), shininess)
                return value if self.key.normalize is True else g.minimum(value, FLT_MAX)
            return g.mix(self._specular_factor(front, "front", n_dot_h),
                         self._specular_factor(rear, "back", n_dot_h), back)

        return self._side(merged, lights, negate=False, specular_factor=factor)
