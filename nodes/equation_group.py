"""Generates the GL 1.x lighting equation as a node graph, specialised to one lighting key.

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
  with two-sided lighting, *Back color*, *Back alpha*.

Group inputs are named after what drives them (see ``nodes/drivers.py``): light
slot k is the k-th contributing light of the key.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import bpy

from ..addon.lighting.key import (ABSENT, ANY_KIND, COLOR, DIRECTIONAL, EITHER, TERMS, LightingKey,
                                  LightKey, SideKey)
from ..operators.corner_materials import attribute_name as corner_attribute_name
from ..operators.gl_materials import INVERSE_W, OVER_W
from .graph import FLT_MAX, Graph

SIDE_NAMES = ("Front", "Back")
MATERIAL_VALUES = (*TERMS, "alpha", "shininess")
PER_CORNER_SUFFIX = " | material per corner"


@dataclass
class GeometrySources:
    """Where the per-point quantities come from; each is a callable so unused ones emit nothing."""
    position: Callable
    normal: Callable
    color: Callable
    color_alpha: Callable
    backfacing: Callable | None = None
    # ``material(side, value)``: a socket with the corner's own material value ("front"/"back";
    # "ambient"... "alpha", "shininess"), for materials that vary per corner; None: group inputs.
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
    def __init__(self, graph: Graph, key: LightingKey, sources: GeometrySources):
        self.g = graph
        self.key = key
        self.sources = sources
        self._cache: dict[str, object] = {}

    # -- cached inputs --------------------------------------------------------------------
    def _once(self, name: str, make: Callable):
        if name not in self._cache:
            self._cache[name] = make()
        return self._cache[name]

    def param(self, name: str, kind: str = "VECTOR", default=None):
        side, _, value = name.partition(" ")
        if self.sources.material is not None and side in SIDE_NAMES and value in MATERIAL_VALUES:
            return self._once(name, lambda: self.sources.material(side.lower(), value))
        return self.g.input(name, kind, default)

    def flag(self, name: str):
        return self.g.input(name, "FLOAT", 0.0)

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
                return self.g.vmix(raw, self.g.normalize(raw), self.flag("Normalize"))
            return self.g.normalize(raw) if self.key.normalize else raw
        return self._once("normal", make)

    def view(self):
        """Unit vector towards the eye (local viewer) or the eye's +Z axis (infinite viewer)."""
        def make():
            local = lambda: self.g.normalize(self.g.vsub(self.param("Camera position"), self.position()))
            infinite = lambda: self.g.normalize(self.param("Camera Z"))  # unit even if the camera is scaled
            if self.key.local_viewer is None:
                return self.g.vmix(infinite(), local(), self.flag("Local viewer"))
            return local() if self.key.local_viewer else infinite()
        return self._once("view", make)

    # -- lights ---------------------------------------------------------------------------
    def _light_vector(self, light: LightKey, slot: int):
        """(unit VP, distance or None, w or None)."""
        g, prefix = self.g, f"Light {slot}"
        if light.kind == DIRECTIONAL:
            return g.normalize(self.param(f"{prefix} direction")), None, None
        if light.kind == ANY_KIND:
            w = self.param(f"{prefix} w", "FLOAT", 0.0)
            offset = g.vsub(self.param(f"{prefix} position"), g.scale(self.position(), w))
            return g.normalize(offset), g.length(offset), w
        offset = g.vsub(self.param(f"{prefix} position"), self.position())
        return g.normalize(offset), g.length(offset), None

    def _light_terms(self, light: LightKey, slot: int, normal) -> _LightTerms:
        g, prefix = self.g, f"Light {slot}"
        to_light, distance, w = self._light_vector(light, slot)
        strength = 1.0
        if light.attenuated and distance is not None:
            denominator = g.add(g.add(self.param(f"{prefix} constant", "FLOAT", 1.0),
                                      g.mul(self.param(f"{prefix} linear", "FLOAT", 0.0), distance)),
                                g.mul(self.param(f"{prefix} quadratic", "FLOAT", 0.0), g.mul(distance, distance)))
            # 1/0 must saturate (white at an attenuated light with k0 = 0, as in the core and
            # Mesa): Blender's Divide gives 0 there, a power of -1 gives inf, then clamped.
            attenuation = g.minimum(g.power(denominator, -1.0), FLT_MAX)
            strength = attenuation if w is None else g.mix(1.0, attenuation, w)
        if light.spot is not False:
            spot_dot = g.mul(g.dot(to_light, g.normalize(self.param(f"{prefix} spot direction"))), -1.0)
            inside = g.greater(spot_dot, self.param(f"{prefix} spot cos", "FLOAT", 0.0))
            cone = g.mul(inside, g.power(g.maximum(spot_dot, 0.0), self.param(f"{prefix} spot exponent", "FLOAT")))
            if light.spot is None:
                cone = g.mix(1.0, cone, self.flag(f"{prefix} spot on"))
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
        value = self.param(f"{side_name} {term}")
        if source == EITHER:
            return self.g.vmix(value, self.color(), self.flag(f"{side_name} {term} tracked"))
        return value

    def _alpha(self, side: SideKey, side_name: str):
        if side.alpha == COLOR:
            return self.color_alpha()
        value = self.param(f"{side_name} alpha", "FLOAT", 1.0)
        if side.alpha == EITHER:
            return self.g.mix(value, self.color_alpha(), self.flag(f"{side_name} diffuse tracked"))
        return value

    def _specular_factor(self, side: SideKey, side_name: str, n_dot_h):
        g = self.g
        if side.shininess_zero is True:
            return 1.0
        shininess = self.param(f"{side_name} shininess", "FLOAT", 0.0)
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
            base = g.vadd(base, g.vmul(self.param("Scene ambient"), ambient))
        specular_sum = None
        for terms in lights:
            light, prefix = terms.key, f"Light {terms.slot}"
            contribution = None
            # The back face is lit with the negated normal: negate the dot products, once.
            uses_normal = (light.diffuse and diffuse is not None) or (light.specular and specular is not None)
            n_dot_l = g.mul(terms.n_dot_l, -1.0) if (negate and uses_normal) else terms.n_dot_l
            if light.ambient and ambient is not None:
                contribution = g.vmul(self.param(f"{prefix} ambient"), ambient)
            if light.diffuse and diffuse is not None:
                lit = g.scale(g.vmul(self.param(f"{prefix} diffuse"), diffuse), g.maximum(n_dot_l, 0.0))
                contribution = lit if contribution is None else g.vadd(contribution, lit)
            if contribution is not None:
                base = g.vadd(base, g.scale(contribution, terms.strength))
            if light.specular and specular is not None:
                n_dot_h = g.mul(terms.n_dot_h, -1.0) if negate else terms.n_dot_h
                factor = specular_factor(n_dot_h)
                gate = g.mul(g.greater(n_dot_l, 0.0), g.mul(factor, terms.strength))
                lit = g.scale(g.vmul(self.param(f"{prefix} specular"), specular), gate)
                specular_sum = g.vadd(specular_sum, lit)
        return base, specular_sum

    def _finish(self, base, specular):
        """Clamped primary plus clamped secondary (separate specular), or the clamped sum."""
        g = self.g
        if specular is None:
            return g.clamp01(base)
        summed = lambda: g.clamp01(g.vadd(base, specular))
        separate = lambda: g.vadd(g.clamp01(base), g.clamp01(specular))
        if self.key.separate_specular is None:
            return g.vmix(summed(), separate(), self.flag("Separate specular"))
        return separate() if self.key.separate_specular else summed()

    def _unlit(self):
        return self.g.clamp01(self.color()), self.g.clamp01_scalar(self.color_alpha())

    def _with_lighting_switch(self, lit_color, lit_alpha):
        if self.key.lighting is None:
            color, alpha = self._unlit()
            on = self.flag("Lighting on")
            return self.g.vmix(color, lit_color, on), self.g.mix(alpha, lit_alpha, on)
        return lit_color, lit_alpha

    # -- the two face treatments ----------------------------------------------------------
    def emit_both(self) -> dict[str, object]:
        if self.key.lighting is False:
            color, alpha = self._unlit()
            return {"Color": color, "Alpha": alpha}
        normal = self.normal() if self.key.lights else None
        lights = [self._light_terms(light, slot, normal) for slot, light in enumerate(self.key.lights)]
        outputs = {}
        for index, side in enumerate(self.key.sides):
            name = SIDE_NAMES[index]
            base, specular = self._side(self._terms(side, name), lights, negate=index == 1,
                                        specular_factor=lambda n_dot_h: self._specular_factor(side, name, n_dot_h))
            color, alpha = self._with_lighting_switch(self._finish(base, specular),
                                                      self.g.clamp01_scalar(self._alpha(side, name)))
            prefix = "" if index == 0 else "Back "
            outputs[prefix + "Color"] = color
            outputs[prefix + "Alpha"] = alpha
        if self.key.two_side is None:
            on = self.flag("Two-sided")
            outputs["Back Color"] = self.g.vmix(outputs["Color"], outputs["Back Color"], on)
            outputs["Back Alpha"] = self.g.mix(outputs["Alpha"], outputs["Back Alpha"], on)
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
                back = g.mul(back, self.flag("Two-sided"))
        raw_normal = self.normal() if self.key.lights else None
        normal = raw_normal
        if self.key.back is not None and raw_normal is not None:
            normal = g.scale(raw_normal, g.sub(1.0, g.mul(back, 2.0)))
        lights = [self._light_terms(light, slot, normal) for slot, light in enumerate(self.key.lights)]
        front = self.key.front
        if self.key.back is None:
            base, specular = self._side(self._terms(front, "Front"), lights, negate=False,
                                        specular_factor=lambda n_dot_h: self._specular_factor(front, "Front", n_dot_h))
            alpha = self._alpha(front, "Front")
        else:
            base, specular = self._selected_side(lights, back)
            alpha = g.mix(self._alpha(front, "Front"), self._alpha(self.key.back, "Back"), back)
        color, alpha = self._with_lighting_switch(self._finish(base, specular), g.clamp01_scalar(alpha))
        return {"Color": color, "Alpha": alpha}

    def _selected_side(self, lights: list[_LightTerms], back):
        """One evaluation with every material input chosen by facing."""
        g = self.g
        front, rear = self.key.front, self.key.back
        merged = {}
        for term in TERMS:
            a, b = self._term(front, "Front", term), self._term(rear, "Back", term)
            if a is None and b is None:
                merged[term] = None
            else:
                merged[term] = g.vmix(a if a is not None else (0.0, 0.0, 0.0),
                                      b if b is not None else (0.0, 0.0, 0.0), back)

        def factor(n_dot_h):
            # Where one face has no specular term, the merged term is 0 there: the other's factor serves.
            if front.specular == ABSENT:
                return self._specular_factor(rear, "Back", n_dot_h)
            if rear.specular == ABSENT:
                return self._specular_factor(front, "Front", n_dot_h)
            if front.shininess_zero is False and rear.shininess_zero is False:
                shininess = g.mix(self.param("Front shininess", "FLOAT"), self.param("Back shininess", "FLOAT"), back)
                value = g.power(g.maximum(n_dot_h, 0.0), shininess)
                return value if self.key.normalize is True else g.minimum(value, FLT_MAX)
            return g.mix(self._specular_factor(front, "Front", n_dot_h),
                         self._specular_factor(rear, "Back", n_dot_h), back)

        return self._side(merged, lights, negate=False, specular_factor=factor)


# -- the two kinds of group -----------------------------------------------------------------
SHADER_PREFIX = "GL lighting"
VERTEX_PREFIX = "GL vertex lighting"
LIT_ATTRIBUTE = "gl_lit"
LIT_BACK_ATTRIBUTE = "gl_lit_back"
INVERSE_W_ATTRIBUTE, OVER_W_SUFFIX = INVERSE_W, OVER_W  # as the scene builder writes them
RATIONAL_SUFFIX = " | over w"


def group_name(prefix: str, key: LightingKey) -> str:
    return f"{prefix} [{key.name_token()}]"


def group_key_text(key: LightingKey, per_corner: bool = False) -> str:
    """What identifies a group: the key, and whether it reads the material from corner attributes."""
    return str(key) + (PER_CORNER_SUFFIX if per_corner else "")


def _existing(key_text: str, tree_type: str):
    """The group already built for ``key_text`` (found by its full key: names may be digests)."""
    for group in bpy.data.node_groups:
        if group.bl_idname == tree_type and group.get("legacy_gl_key") == key_text:
            return group
    return None


def _float_value(value: str) -> bool:
    return value in ("alpha", "shininess")


def shader_group(key: LightingKey, per_corner: bool = False) -> bpy.types.ShaderNodeTree:
    """The per-pixel group of a key (created once, then shared). ``per_corner``: the
    material comes from the corner attributes, interpolated, instead of group inputs."""
    key_text = group_key_text(key, per_corner)
    group = _existing(key_text, "ShaderNodeTree")
    if group is not None:
        return group
    group = bpy.data.node_groups.new(group_name(SHADER_PREFIX, key) + ("*" if per_corner else ""), "ShaderNodeTree")
    group["legacy_gl_key"] = key_text
    graph = Graph(group)

    def corner_material(side: str, value: str):
        node = graph.node("ShaderNodeAttribute", attribute_type="GEOMETRY",
                          attribute_name=corner_attribute_name(side, value))
        return node.outputs["Fac" if _float_value(value) else "Vector"]

    sources = GeometrySources(position=lambda: graph.input("Position"), normal=lambda: graph.input("Normal"),
                              color=lambda: graph.input("Color"),
                              color_alpha=lambda: graph.input("Color alpha", "FLOAT", 1.0),
                              backfacing=lambda: graph.input("Backfacing", "FLOAT", 0.0),
                              material=corner_material if per_corner else None)
    outputs = EquationEmitter(graph, key, sources).emit_select()
    graph.output("Color", outputs["Color"])
    graph.output("Alpha", outputs["Alpha"], "FLOAT")
    return group


def vertex_group(key: LightingKey, per_corner: bool = False, rational: bool = False) -> bpy.types.GeometryNodeTree:
    """The per-vertex geometry-nodes group of a key: stores gl_lit (and gl_lit_back) on corners.

    Flat shading reads the provoking vertex's position from a ``gl_position`` corner
    attribute where the mesh has one (its normal and colour are already copied).
    ``per_corner``: each corner's material from its ``gl_front_*`` / ``gl_back_*`` attributes.
    Where the mesh has ``gl_inverse_w`` (vertices with w != 1), the colours are also stored
    premultiplied by it (``gl_lit_over_w``...), for GL's interpolation (``rational``)."""
    key_text = group_key_text(key, per_corner) + (RATIONAL_SUFFIX if rational else "")
    group = _existing(key_text, "GeometryNodeTree")
    if group is not None:
        return group
    group = bpy.data.node_groups.new(group_name(VERTEX_PREFIX, key) + ("*" if per_corner else "")
                                     + ("/w" if rational else ""), "GeometryNodeTree")
    group["legacy_gl_key"] = key_text
    graph = Graph(group)
    geometry = graph.input("Geometry", "GEOMETRY")
    selection = graph.node("GeometryNodeMaterialSelection")
    graph.feed(selection.inputs["Material"], graph.input("Material", "MATERIAL"))

    def named(name: str, data_type: str):
        node = graph.node("GeometryNodeInputNamedAttribute", data_type=data_type)
        node.inputs["Name"].default_value = name
        return node

    def position():
        provoking = named("gl_position", "FLOAT_VECTOR")
        switch = graph.node("GeometryNodeSwitch", input_type="VECTOR")
        graph.feed(switch.inputs["Switch"], provoking.outputs["Exists"])
        graph.feed(switch.inputs["False"], graph.node("GeometryNodeInputPosition").outputs[0])
        graph.feed(switch.inputs["True"], provoking.outputs["Attribute"])
        return switch.outputs[0]

    color_node = {}

    def color_attribute():
        if not color_node:
            color_node["node"] = named("gl_color", "FLOAT_COLOR")
        return color_node["node"].outputs["Attribute"]

    def color_alpha():
        split = graph.node("FunctionNodeSeparateColor")
        graph.feed(split.inputs[0], color_attribute())
        return split.outputs["Alpha"]

    def corner_material(side: str, value: str):
        return named(corner_attribute_name(side, value), "FLOAT" if _float_value(value) else "FLOAT_VECTOR"
                     ).outputs["Attribute"]

    sources = GeometrySources(position=position, normal=lambda: named("gl_normal", "FLOAT_VECTOR").outputs["Attribute"],
                              color=color_attribute, color_alpha=color_alpha,
                              material=corner_material if per_corner else None)
    outputs = EquationEmitter(graph, key, sources).emit_both()
    stored = [(LIT_ATTRIBUTE, outputs["Color"], outputs["Alpha"])]
    if "Back Color" in outputs:
        stored.append((LIT_BACK_ATTRIBUTE, outputs["Back Color"], outputs["Back Alpha"]))
    if rational:
        inverse_w = named(INVERSE_W_ATTRIBUTE, "FLOAT").outputs["Attribute"]
        stored += [(attribute + OVER_W_SUFFIX, graph.scale(color, inverse_w), graph.mul(alpha, inverse_w))
                   for attribute, color, alpha in stored]
    for attribute, color, alpha in stored:
        split = graph.node("ShaderNodeSeparateXYZ")
        graph.feed(split.inputs[0], color)
        combine = graph.node("FunctionNodeCombineColor")
        for channel, axis in zip(("Red", "Green", "Blue"), ("X", "Y", "Z")):
            graph.feed(combine.inputs[channel], split.outputs[axis])
        graph.feed(combine.inputs["Alpha"], alpha)
        store = graph.node("GeometryNodeStoreNamedAttribute", data_type="FLOAT_COLOR", domain="CORNER")
        store.inputs["Name"].default_value = attribute
        graph.feed(store.inputs["Geometry"], geometry)
        graph.feed(store.inputs["Selection"], selection.outputs["Selection"])
        graph.feed(store.inputs["Value"], combine.outputs[0])
        geometry = store.outputs["Geometry"]
    graph.output("Geometry", geometry, "GEOMETRY")
    return group
