"""How closely the lighting core agrees with Mesa, measured on GL call lists.

A case is a list of calls ``(name, *args)`` that both :class:`~addon.gl.state.GLState`
and Mesa's replay program (:mod:`.feedback`) execute verbatim, so the two sides
see the same GL. Random states are drawn over every lighting parameter; the
report gives the largest float64 and float32 differences from Mesa's feedback, and, given a
``backend`` (the caller's: ``nodes.setup_lighting.light_setups`` is the node groups' own
equation on the numpy backend), that backend's.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from ..gl.enums import (GL_AMBIENT, GL_AMBIENT_AND_DIFFUSE, GL_BACK, GL_CCW, GL_COLOR_MATERIAL,
                        GL_CONSTANT_ATTENUATION, GL_CW, GL_DIFFUSE, GL_EMISSION, GL_FRONT, GL_FRONT_AND_BACK,
                        GL_LIGHT0, GL_LIGHTING, GL_LIGHT_MODEL_AMBIENT, GL_LIGHT_MODEL_COLOR_CONTROL,
                        GL_LIGHT_MODEL_LOCAL_VIEWER, GL_LIGHT_MODEL_TWO_SIDE, GL_LINEAR_ATTENUATION, GL_MODELVIEW,
                        GL_NORMALIZE, GL_POINTS, GL_POSITION, GL_PROJECTION, GL_QUADRATIC_ATTENUATION,
                        GL_RESCALE_NORMAL, GL_SEPARATE_SPECULAR_COLOR, GL_SHININESS, GL_SINGLE_COLOR, GL_SPECULAR,
                        GL_SPOT_CUTOFF, GL_SPOT_DIRECTION, GL_SPOT_EXPONENT, GL_TRIANGLES)
from ..gl.state import GLState, LightingSetup, LightSource
from ..lighting import eye_normals, eye_positions, light_vertices
from ..lighting.equation import LightGeometry, light_geometry, material_arrays

WINDOW_CENTRE = (32.0, 32.0)  # the replay window is 64×64


def flat_float32(values) -> tuple:
    return tuple(float(v) for v in np.asarray(values, dtype=np.float32).ravel())


def replay(calls: list[tuple], scene: str | None = None) -> tuple[GLState, list[int]]:
    """Runs a call list on a fresh state machine as Mesa's replay program does: ERROR
    answers glGetError, other control words are skipped. With ``scene`` set, call k
    (1-based) runs at source position (scene, k, 1). Returns the state and the errors."""
    state, errors = GLState(), []
    for line, call in enumerate(calls, 1):
        if call[0] == "ERROR":
            errors.append(state.glGetError())
            continue
        method = getattr(state, call[0], None)
        if method is not None:
            if scene is not None:
                state.source_position = (scene, line, 1)
            method(*call[1:])
    return state, errors


def run_state(calls: list[tuple]) -> GLState:
    """The state a call list leaves (see :func:`replay`)."""
    return replay(calls)[0]


@dataclass
class Probe:
    """Vertices to light under the state a case leaves: object positions and raw normals."""
    positions: np.ndarray  # (N, 3) float32 values
    normals: np.ndarray    # (N, 3)
    colors: np.ndarray     # (N, 4) current colour per vertex (read by colour material)


def points_calls(state: GLState, probe: Probe) -> list[tuple]:
    """Draws the probe as GL_POINTS inside feedback, with a projection that clips none of them."""
    eye = eye_positions(state.modelview, np.c_[probe.positions, np.ones(len(probe.positions))])
    extent = max(float(np.abs(eye[:, :3]).max()), 1e-30)
    scale = 0.5 / extent
    calls = [("glMatrixMode", GL_PROJECTION),
             ("glLoadMatrixf", flat_float32([scale, 0, 0, 0, 0, scale, 0, 0, 0, 0, scale, 0, 0, 0, 0, 1])),
             ("glMatrixMode", GL_MODELVIEW)]
    return calls + draw_points(probe)


def probe_vertex_calls(probe: Probe, command: str = "glVertex3f") -> list[tuple]:
    """Each probe vertex as its colour, its normal and then ``command`` at its position
    (glVertex3f, or RASTER for a raster position)."""
    calls = []
    for position, normal, color in zip(probe.positions, probe.normals, probe.colors):
        calls += [("glColor4f", *flat_float32(color)), ("glNormal3f", *flat_float32(normal)), (command, *flat_float32(position))]
    return calls


def draw_points(probe: Probe) -> list[tuple]:
    """The probe as GL_POINTS in feedback, under whatever projection and modelview are set."""
    return [("FEEDBACK",), ("glBegin", GL_POINTS), *probe_vertex_calls(probe), ("glEnd",), ("END_FEEDBACK",)]


def raster_calls(probe: Probe) -> list[tuple]:
    """glRasterPos at each probe vertex (Mesa reports its primary and secondary colours)."""
    return probe_vertex_calls(probe, "RASTER")


def facing_calls(state: GLState, probe: Probe) -> list[tuple]:
    """Draws, for each probe vertex, one small triangle twice: once front-facing and once
    back-facing (by flipping glFrontFace), so feedback shows both of its lit colours.

    Each triangle's projection puts the probe vertex at the window's centre and the
    triangle's other corners a quarter-window away, so its winding is never in doubt."""
    modelview = state.modelview
    inverse = np.linalg.inv(modelview)
    calls = [("FEEDBACK",)]
    for position, normal, color in zip(probe.positions, probe.normals, probe.colors):
        eye = modelview @ np.r_[position, 1.0]
        step = max(1e-3 * float(np.abs(eye[:3]).max()), 1e-3)
        corners = [inverse @ (eye + np.r_[step, 0, 0, 0]), inverse @ (eye + np.r_[0, step, 0, 0])]
        scale = 0.25 / step
        projection = np.eye(4) * scale
        projection[3, 3] = 1.0
        projection[:3, 3] = -eye[:3] * scale
        calls += [("glMatrixMode", GL_PROJECTION), ("glLoadMatrixf", flat_float32(projection.T)),
                  ("glMatrixMode", GL_MODELVIEW), ("glColor4f", *flat_float32(color)), ("glNormal3f", *flat_float32(normal))]
        for winding in (GL_CCW, GL_CW):
            calls += [("glFrontFace", winding), ("glBegin", GL_TRIANGLES), ("glVertex3f", *flat_float32(position)),
                      ("glVertex3f", *flat_float32(corners[0][:3] / corners[0][3])),
                      ("glVertex3f", *flat_float32(corners[1][:3] / corners[1][3])), ("glEnd",)]
    return calls + [("END_FEEDBACK",), ("glFrontFace", GL_CCW)]


def probe_eye_space(state: GLState, probe: Probe) -> tuple[np.ndarray, np.ndarray]:
    """Eye positions and eye normals of the probe under the state's modelview and enables."""
    positions = np.asarray(probe.positions, dtype=np.float32).astype(np.float64)
    eye = eye_positions(state.modelview, np.c_[positions, np.ones(len(positions))])
    normals = eye_normals(state.lighting_setup(), state.modelview,
                          np.asarray(flat_float32(probe.normals)).reshape(-1, 3))
    return eye, normals


def core_colors(state: GLState, probe: Probe, dtype=np.float64):
    """The core's lit colours for the probe under the state machine's current state."""
    eye, normals = probe_eye_space(state, probe)
    colors = np.asarray(flat_float32(probe.colors)).reshape(-1, 4)
    return light_vertices(state.lighting_setup(), eye, normals, colors, dtype)


def mesa_facing_colors(result) -> tuple[np.ndarray, np.ndarray]:
    """(front, back) colour of each probe vertex from a facing_calls feedback.

    Mesa may start a triangle's feedback at any corner; the probe vertex is the one
    at the window centre."""
    polygons = [item.vertices for item in result.items if item.kind == "POLYGON"]
    colours = []
    for vertices in polygons:
        distance = np.hypot(vertices[:, 0] - WINDOW_CENTRE[0], vertices[:, 1] - WINDOW_CENTRE[1])
        colours.append(vertices[int(np.argmin(distance)), 3:])
    colours = np.array(colours).reshape(-1, 2, 4)
    return colours[:, 0], colours[:, 1]


# -- random states -----------------------------------------------------------------------------

def _color(rng, low=0.0, high=1.0) -> tuple:
    """A colour, now and then with negative or over-bright components (GL allows both)."""
    roll = rng.random()
    if roll < 0.1:
        rgb = rng.uniform(-0.5, 0.5, 3)
    elif roll < 0.2:
        rgb = rng.uniform(0.5, 3.0, 3)
    else:
        rgb = rng.uniform(low, high, 3)
    return flat_float32([*rgb, rng.uniform(0.0, 1.0)])


def _transform_calls(rng, non_uniform: bool) -> list[tuple]:
    calls = [("glLoadIdentity",)]
    if rng.random() < 0.8:
        calls.append(("glTranslatef", *flat_float32(rng.uniform(-3, 3, 3))))
    if rng.random() < 0.8:
        calls.append(("glRotatef", *flat_float32([rng.uniform(-180, 180), *rng.normal(size=3)])))
    if rng.random() < 0.5:
        factors = rng.uniform(0.4, 2.5, 3) if non_uniform else np.full(3, rng.uniform(0.4, 2.5))
        calls.append(("glScalef", *flat_float32(factors)))
    return calls


@dataclass(frozen=True)
class Structure:
    """The features of a state that pick which vertex program Mesa compiles.

    Mesa builds one program per such key; drawing many states from few keys keeps
    thousands of random states cheap, while the values inside each key stay random."""
    lights: tuple          # per light: None (off) or (directional, spot, attenuated)
    local_viewer: bool
    two_side: bool
    separate_specular: bool
    color_material: tuple | None
    normalize: bool
    rescale_normal: bool
    non_uniform_scale: bool


def random_structure(rng) -> Structure:
    lights = tuple((bool(rng.random() < 0.4), bool(rng.random() < 0.5), bool(rng.random() < 0.5))
                   if rng.random() < 0.5 else None for _ in range(8))
    if all(light is None for light in lights):
        lights = ((bool(rng.random() < 0.5), False, False),) + lights[1:]
    color_material = None
    if rng.random() < 0.3:
        color_material = ((GL_FRONT, GL_BACK, GL_FRONT_AND_BACK)[rng.integers(3)],
                          (GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE)[rng.integers(5)])
    return Structure(lights, bool(rng.random() < 0.5), bool(rng.random() < 0.5), bool(rng.random() < 0.5),
                     color_material, bool(rng.random() < 0.4), bool(rng.random() < 0.3), bool(rng.random() < 0.4))


def _light_calls(rng, light: int, kind: tuple | None) -> list[tuple]:
    directional, spot, attenuated = kind if kind is not None else (
        rng.random() < 0.4, rng.random() < 0.5, rng.random() < 0.5)
    calls = []
    for pname in (GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR):
        if rng.random() < 0.85:
            calls.append(("glLightfv", light, pname, _color(rng)))
    roll = rng.random()
    w = 0.0 if directional else 1.0 if roll < 0.7 else rng.uniform(0.2, 3.0) if roll < 0.85 else rng.uniform(-3.0, -0.2)
    calls.append(("glLightfv", light, GL_POSITION, flat_float32([*rng.uniform(-5, 5, 3), w])))
    if spot:
        # Aimed at the probe vertices later (see _aim_spotlights), with this much scatter.
        calls.append(("glLightfv", light, GL_SPOT_DIRECTION, _AimAtProbe(rng.normal(scale=0.5, size=3))))
        calls.append(("glLightf", light, GL_SPOT_CUTOFF, flat_float32([rng.uniform(0, 90)])[0]))
        exponent = 0.0 if rng.random() < 0.2 else rng.uniform(0, 128)
        calls.append(("glLightf", light, GL_SPOT_EXPONENT, flat_float32([exponent])[0]))
    if attenuated:
        constant, linear, quadratic = rng.uniform(0, 2), rng.uniform(0, 1), rng.uniform(0, 0.5)
        calls += [("glLightf", light, GL_CONSTANT_ATTENUATION, flat_float32([max(constant, 0.05)])[0]),
                  ("glLightf", light, GL_LINEAR_ATTENUATION, flat_float32([linear])[0]),
                  ("glLightf", light, GL_QUADRATIC_ATTENUATION, flat_float32([quadratic])[0])]
    if kind is not None:
        calls.append(("glEnable", light))
    return calls


@dataclass(frozen=True)
class _AimAtProbe:
    """Stands for a spot direction toward the probe's centre, plus scatter (in units of
    the distance), so that most vertices sit in front of a spotlight as in real scenes."""
    scatter: np.ndarray


def _aim_spotlights(calls: list[tuple], probe_centre: np.ndarray) -> list[tuple]:
    final_modelview = run_state([c for c in calls if not isinstance(c[-1], _AimAtProbe)]).modelview
    target = final_modelview @ np.r_[probe_centre, 1.0]
    state, aimed = GLState(), []
    for call in calls:
        if isinstance(call[-1], _AimAtProbe):
            position = np.asarray(state.lights[call[1] - GL_LIGHT0].position)
            toward = -position[:3] if position[3] == 0 else target[:3] - position[:3] / position[3]
            toward = toward + call[-1].scatter * np.linalg.norm(toward)
            call = call[:-1] + (flat_float32(np.linalg.solve(state.modelview[:3, :3], toward)),)
        getattr(state, call[0])(*call[1:])
        aimed.append(call)
    return aimed


def _material_calls(rng) -> list[tuple]:
    """Random materials. Shininess is never 0 here: with shininess 0 and an attenuated or
    spot light, Mesa's vertex program raises n·VP to the power n·VP instead of taking
    the spec's 1 (its LIT reads a replicated n·VP as the exponent); the hard-case tests
    pin that down separately."""
    calls = [("glMaterialf", GL_FRONT_AND_BACK, GL_SHININESS, flat_float32([rng.uniform(0.01, 128)])[0])]
    for face in (GL_FRONT, GL_BACK, GL_FRONT_AND_BACK):
        if rng.random() < 0.4:
            continue
        for pname in (GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE):
            if rng.random() < 0.5:
                high = 0.3 if pname == GL_EMISSION else 1.0
                calls.append(("glMaterialfv", face, pname, _color(rng, 0.0, high)))
        roll = rng.random()
        shininess = 128.0 if roll < 0.05 else rng.uniform(0.01, 128)
        calls.append(("glMaterialf", face, GL_SHININESS, flat_float32([shininess])[0]))
    return calls


def random_case(rng, structure: Structure, count: int = 2) -> tuple[list[tuple], Probe]:
    """A random lighting state of the given structure (every parameter drawn, GL defaults
    left in place now and then) and ``count`` vertices to light under it."""
    calls = [("glEnable", GL_LIGHTING), ("glMatrixMode", GL_MODELVIEW)]
    for index, kind in enumerate(structure.lights):
        if rng.random() < 0.5:
            calls += _transform_calls(rng, non_uniform=rng.random() < 0.3)
        calls += _light_calls(rng, GL_LIGHT0 + index, kind)
    calls += _material_calls(rng)
    if rng.random() < 0.7:
        calls.append(("glLightModelfv", GL_LIGHT_MODEL_AMBIENT, _color(rng, 0.0, 0.5)))
    calls.append(("glLightModeli", GL_LIGHT_MODEL_LOCAL_VIEWER, int(structure.local_viewer)))
    calls.append(("glLightModeli", GL_LIGHT_MODEL_TWO_SIDE, int(structure.two_side)))
    calls.append(("glLightModeli", GL_LIGHT_MODEL_COLOR_CONTROL,
                  GL_SEPARATE_SPECULAR_COLOR if structure.separate_specular else GL_SINGLE_COLOR))
    if structure.color_material:
        calls += [("glColorMaterial", *structure.color_material), ("glEnable", GL_COLOR_MATERIAL)]
    if structure.normalize:
        calls.append(("glEnable", GL_NORMALIZE))
    if structure.rescale_normal:
        calls.append(("glEnable", GL_RESCALE_NORMAL))
    calls += _transform_calls(rng, non_uniform=structure.non_uniform_scale)
    lengths = np.where(rng.random(count) < 0.5, 1.0, rng.uniform(0.3, 2.0, count))
    directions = rng.normal(size=(count, 3))
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    probe = Probe(positions=np.asarray(flat_float32(rng.uniform(-2, 2, (count, 3)))).reshape(count, 3),
                  normals=np.asarray(flat_float32(directions * lengths[:, None])).reshape(count, 3),
                  colors=np.asarray(flat_float32(rng.uniform(0, 1, (count, 4)))).reshape(count, 4))
    return _aim_spotlights(calls, probe.positions.mean(axis=0)), probe


# -- conditioning ----------------------------------------------------------------------------

@dataclass
class LightTerms:
    """One enabled light's float64 geometry at each vertex, shared by the checks below."""
    light: LightSource
    geometry: LightGeometry
    n_dot_l: np.ndarray              # (N,)
    n_dot_h: np.ndarray              # (N,)
    spot_cosine: np.ndarray | None   # (N,) -VP·(unit spot direction), for spotlights


def light_terms(setup: LightingSetup, eye: np.ndarray, normals: np.ndarray) -> list[LightTerms]:
    terms = []
    for _, light in setup.enabled_lights:
        geometry = light_geometry(light, setup, eye, np.float64)
        spot_cosine = None
        if light.is_spot:
            direction = np.asarray(light.spot_direction) / np.linalg.norm(light.spot_direction)
            spot_cosine = -(geometry.to_light @ direction)
        terms.append(LightTerms(light, geometry, np.sum(normals * geometry.to_light, axis=1),
                                np.sum(normals * geometry.half, axis=1), spot_cosine))
    return terms


def near_discontinuity(terms: list[LightTerms], normals: np.ndarray, margin: float = 1e-6) -> np.ndarray:
    """Vertices within ``margin`` of a step of the equation (n·VP = 0 gating the specular,
    a spot cone's edge): there float32 rounding alone may land Mesa on the other side."""
    near = np.zeros(normals.shape[0], dtype=bool)
    lengths = np.maximum(np.linalg.norm(normals, axis=1), 1e-30)
    for term in terms:
        near |= np.abs(term.n_dot_l) / lengths < margin
        if term.spot_cosine is not None:
            near |= np.abs(term.spot_cosine - term.light.spot_cos_cutoff) < margin
    return near


def mesa_specular_overflow(setup: LightingSetup, terms: list[LightTerms], colors: np.ndarray) -> np.ndarray:
    """The RGB Mesa shows where its float32 specular power overflows, NaN elsewhere.

    A normal longer than 1 (no GL_NORMALIZE) gives n·h > 1, and (n·h)^shininess can pass
    float32's 2^128. Mesa multiplies that infinity by the light's attenuation and by the
    light-times-material specular of each channel: a positive product gives +inf, a
    negative one -inf, a 0 NaN, and opposite infinities from two lights add to NaN. Its
    clamp then shows +inf and NaN as 1 and -inf as 0. The core keeps the exact (finite)
    value; this models Mesa."""
    count = colors.shape[0]
    shown = np.full((count, 3), np.nan)
    if setup.model.separate_specular:
        return shown  # the overflow lands in the secondary colour, unseen by feedback
    positive = np.zeros((count, 3), dtype=bool)
    negative = np.zeros((count, 3), dtype=bool)
    not_a_number = np.zeros((count, 3), dtype=bool)
    shininess = setup.front.shininess
    material = material_arrays(setup, "front", colors, count, np.float64)["specular"][:, :3]
    for term in terms:
        hit = ((term.n_dot_l > 0) & (term.n_dot_h > 1)
               & (shininess * np.log2(np.maximum(term.n_dot_h, 1)) >= 128))[:, None]
        sign = np.sign(term.geometry.strength) * np.sign(np.asarray(term.light.specular[:3]) * material)
        positive |= hit & (sign > 0)
        negative |= hit & (sign < 0)
        not_a_number |= hit & (sign == 0)
    shown[positive] = 1.0
    shown[negative] = 0.0
    shown[not_a_number | (positive & negative)] = 1.0
    return shown


def float32_rounding_bound(setup: LightingSetup, terms: list[LightTerms], normals: np.ndarray,
                           colors: np.ndarray, roundings: int = 8) -> np.ndarray:
    """A first-order bound on how far any float32 evaluation of the front colour may land
    from the exact one (per vertex, the largest over RGB), for inputs exactly as given.

    Each light's dot products come out of about ``roundings`` float32 operations, so
    each is off by up to that many units of roundoff (times the normal's length). The
    powers amplify it: (n·h)^s moves by s·δ/(n·h) relatively and a spot's c^e by e·δ/c,
    and a pow computed as exp2(y·log2 x), as llvmpipe does, adds |ln x^y| units."""
    unit = roundings * 2.0 ** -24
    count = normals.shape[0]
    length = np.linalg.norm(normals, axis=1, keepdims=True)
    material = material_arrays(setup, "front", colors, count, np.float64)
    shininess = setup.front.shininess
    scene = np.abs(material["emission"][:, :3]) + np.abs(np.asarray(setup.model.ambient[:3]) * material["ambient"][:, :3])
    bound = unit * scene
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        for term in terms:
            light = term.light
            strength = np.abs(term.geometry.strength)
            relative = np.full((count, 1), unit)            # attenuation and products
            if term.spot_cosine is not None:
                spot = np.where(strength > 0, strength, 1.0)
                relative = relative + unit * (light.spot_exponent / np.maximum(np.abs(term.spot_cosine[:, None]), 1e-3)
                                              + np.abs(np.log(np.maximum(spot, 1e-300))))
            n_dot_l, n_dot_h = term.n_dot_l[:, None], term.n_dot_h[:, None]
            ambient = np.abs(np.asarray(light.ambient[:3]) * material["ambient"][:, :3])
            diffuse = np.abs(np.asarray(light.diffuse[:3]) * material["diffuse"][:, :3])
            specular = np.abs(np.asarray(light.specular[:3]) * material["specular"][:, :3])
            bound = bound + strength * ((ambient + np.maximum(n_dot_l, 0) * diffuse) * relative
                                        + (n_dot_l > -unit * length) * diffuse * unit * length)
            factor = np.where(n_dot_l > 0, np.power(np.maximum(n_dot_h, 0), shininess), 0)
            factor = np.minimum(np.nan_to_num(factor, nan=0.0, posinf=1e30), 1e30)
            power = unit * (shininess * length / np.maximum(n_dot_h, 1e-3)
                            + np.abs(np.log(np.where(factor > 0, factor, 1.0))))
            bound = bound + strength * factor * specular * (relative + power)
    return bound.max(axis=1)


# -- the agreement report --------------------------------------------------------------------

TOLERANCE = 1e-5

# Equivalent restatements of a state: every light position (x, y, z, w) and spot
# direction multiplied by one factor names the same point or direction, so the GL
# result is the same; only the float32 rounding inside Mesa differs.
RESTATEMENT_FACTORS = (3.0, 0.7, 1.3, 5.0, 0.37, 2.2, 0.9)


def restated(calls: list[tuple], factor: float) -> list[tuple]:
    """``calls`` with every glLightfv position and spot direction scaled by ``factor`` (> 0)."""
    out = []
    for call in calls:
        if call[0] == "glLightfv" and call[2] in (GL_POSITION, GL_SPOT_DIRECTION):
            call = call[:3] + (flat_float32(np.asarray(call[3], dtype=np.float64) * factor),)
        out.append(call)
    return out


@dataclass
class Restatement:
    """One vertex over the tolerance, lit again under equivalent restatements of its state."""
    difference: float    # |core float64 - Mesa| on the state as drawn
    mesa_spread: float   # how far Mesa's own answers for the restatements move
    exact_spread: float  # how far the float64 core's answers move (input rounding only)


@dataclass
class AgreementReport:
    """Core vs Mesa over random states.

    Mesa computes in float32. Where high shininess or spot exponents (or cancelling
    over-bright terms) amplify its rounding, :func:`float32_rounding_bound` exceeds the
    tolerance, and 1e-5 is finer than any float32 evaluation can promise. Each vertex
    over the tolerance is also lit again under equivalent restatements of its state
    (:data:`RESTATEMENT_FACTORS`): how far Mesa's colour then moves, while the exact
    colour stays put, shows how finely Mesa's own answer is determined there."""
    states: int = 0
    vertices: int = 0
    compared: int = 0                 # vertices compared (the rest sit on a discontinuity)
    specular_overflow: int = 0        # vertices under Mesa's float32 specular overflow (modelled)
    over_tolerance: int = 0           # compared vertices with a float64 difference > TOLERANCE
    beyond_rounding_bound: int = 0    # ... and over TOLERANCE + float32_rounding_bound
    rounding_bound_over_tolerance: int = 0  # vertices where float32 cannot promise TOLERANCE
    max_float64: float = 0.0          # largest |core - Mesa| per channel, float64 core
    max_float32: float = 0.0
    seconds_core: float = 0.0         # both cores, float64 and float32
    seconds_mesa: float = 0.0
    # The node groups' equation per state's key, by the numpy backend (float32, as Blender).
    backend_vertices: int = 0         # compared (off every discontinuity)
    backend_keys: int = 0             # distinct lighting keys, one emitted equation each
    max_backend: float = 0.0
    backend_over_tolerance: int = 0
    backend_beyond_rounding_bound: int = 0
    seconds_backend: float = 0.0      # the emitter, its group inputs and the float32 evaluation
    restatements: list = field(default_factory=list)  # one Restatement per vertex over TOLERANCE
    worst: list = field(default_factory=list)  # (difference, calls, probe), largest first

    def summary(self) -> str:
        lines = [f"lighting core vs Mesa feedback: {self.states} random states, {self.vertices} vertices "
                 f"({self.compared} compared, {self.vertices - self.compared} on a discontinuity, "
                 f"{self.specular_overflow} under Mesa's float32 specular overflow)",
                 f"  largest difference, float64 core: {self.max_float64:.3g}; float32 core: {self.max_float32:.3g}",
                 f"  over {TOLERANCE:g}: {self.over_tolerance} vertices"]
        lines[-1] += (f", {self.beyond_rounding_bound} of them beyond 1e-5 plus the float32 rounding bound "
                      f"(which exceeds 1e-5 at {self.rounding_bound_over_tolerance} vertices)")
        if self.restatements:
            lines[-1] += (f"; restating their states equivalently moves Mesa's answer by up to "
                          f"{max(e.mesa_spread for e in self.restatements):.3g} and the exact answer by up to "
                          f"{max(e.exact_spread for e in self.restatements):.3g}")
            lines += ["    " + f"difference {e.difference:.3g}, Mesa's spread {e.mesa_spread:.3g}, exact spread "
                      f"{e.exact_spread:.3g}" for e in sorted(self.restatements, key=lambda e: -e.difference)[:5]]
        lines.append(f"  time: cores (float64 and float32) {self.seconds_core:.2f} s, "
                     f"Mesa (replay, incl. shader builds) {self.seconds_mesa:.2f} s")
        if self.backend_vertices:
            lines += [f"node groups' equation (numpy backend, float32 as Blender evaluates it) vs Mesa feedback: "
                      f"{self.backend_vertices} vertices compared, {self.backend_keys} lighting keys",
                      f"  largest difference: {self.max_backend:.3g}; over {TOLERANCE:g}: "
                      f"{self.backend_over_tolerance} vertices, {self.backend_beyond_rounding_bound} of them beyond "
                      f"1e-5 plus the float32 rounding bound",
                      f"  time: {self.seconds_backend:.2f} s"]
        return "\n".join(lines)

    def add(self, ours64: np.ndarray, ours32: np.ndarray, theirs: np.ndarray, keep: np.ndarray,
            rounding_bound: np.ndarray) -> None:
        if not keep.any():
            return
        difference64 = np.abs(ours64 - theirs).max(axis=1)[keep]
        difference32 = np.abs(ours32 - theirs).max(axis=1)[keep]
        bound = rounding_bound[keep]
        self.over_tolerance += int((difference64 > TOLERANCE).sum())
        self.beyond_rounding_bound += int((difference64 > TOLERANCE + bound).sum())
        self.rounding_bound_over_tolerance += int((bound > TOLERANCE).sum())
        self.max_float64 = max(self.max_float64, float(difference64.max()))
        self.max_float32 = max(self.max_float32, float(difference32.max()))

    def add_backend(self, ours: np.ndarray, theirs: np.ndarray, keep: np.ndarray,
                    rounding_bound: np.ndarray) -> None:
        if not keep.any():
            return
        difference = np.abs(ours - theirs).max(axis=1)[keep]
        self.backend_vertices += int(keep.sum())
        self.backend_over_tolerance += int((difference > TOLERANCE).sum())
        self.backend_beyond_rounding_bound += int((difference > TOLERANCE + rounding_bound[keep]).sum())
        self.max_backend = max(self.max_backend, float(difference.max()))


@dataclass
class Expected:
    """What the cores predict Mesa's feedback shows for a probe's front colours."""
    float64: np.ndarray
    float32: np.ndarray
    keep: np.ndarray            # off every discontinuity of the equation
    overflow: np.ndarray        # under Mesa's float32 specular overflow (modelled)
    rounding_bound: np.ndarray  # float32_rounding_bound, infinite under the overflow
    shown: np.ndarray           # (N, 3) the RGB Mesa shows under that overflow, NaN elsewhere
    setup: LightingSetup
    eye: np.ndarray             # (N, 4) the probe in eye space, and its eye normals (N, 3)
    normals: np.ndarray
    colors: np.ndarray          # (N, 4) float32 values


def with_mesa_overflow(colors: np.ndarray, shown: np.ndarray) -> np.ndarray:
    """Front RGBA with the channels under Mesa's float32 specular overflow as Mesa shows them."""
    colors = np.array(colors, dtype=np.float64)
    colors[:, :3] = np.where(np.isnan(shown), colors[:, :3], shown)
    return colors


def expected_colors(state: GLState, probe: Probe) -> Expected:
    """The float64 and float32 cores' front colours as Mesa's feedback shows them (Mesa's
    float32 specular overflow modelled), with what the comparison needs beside them."""
    eye, normals = probe_eye_space(state, probe)
    setup = state.lighting_setup()
    colors = np.asarray(flat_float32(probe.colors)).reshape(-1, 4)
    terms = light_terms(setup, eye, normals)
    shown = mesa_specular_overflow(setup, terms, colors)
    overflow = ~np.isnan(shown).all(axis=1)
    expected64 = with_mesa_overflow(light_vertices(setup, eye, normals, colors).front, shown)
    expected32 = with_mesa_overflow(light_vertices(setup, eye, normals, colors, np.float32).front, shown)
    bound = float32_rounding_bound(setup, terms, normals, colors)
    bound[overflow] = np.inf
    return Expected(expected64, expected32, ~near_discontinuity(terms, normals), overflow, bound, shown,
                    setup, eye, normals, colors)


def restate_vertex(mesa, calls: list[tuple], probe: Probe, row: int, exact: np.ndarray,
                   theirs: np.ndarray) -> Restatement:
    """Lights ``probe``'s vertex ``row`` under the equivalent restatements of ``calls``;
    ``exact`` and ``theirs`` are the core's and Mesa's colours for ``calls`` as drawn
    (a case is lit alike in a batch and alone, see RESET in replay.c)."""
    mesa_spread = exact_spread = 0.0
    for factor in RESTATEMENT_FACTORS:
        variant = restated(calls, factor)
        state = run_state(variant)
        restated_theirs = mesa.run([("RESET",)] + variant + points_calls(state, probe)).points()[row, 3:]
        restated_exact = expected_colors(state, probe).float64[row]
        mesa_spread = max(mesa_spread, float(np.abs(restated_theirs - theirs).max()))
        exact_spread = max(exact_spread, float(np.abs(restated_exact - exact).max()))
    return Restatement(float(np.abs(exact - theirs).max()), mesa_spread, exact_spread)


def compare_random_states(mesa, rng, states: int, states_per_structure: int = 100,
                          batch: int = 1000, backend=None) -> AgreementReport:
    """Draws ``states`` random states (two vertices each) and compares core and Mesa, then, when
    given, ``backend`` and Mesa: ``backend(cases)`` takes (setup, eye positions (N, 3), eye
    normals (N, 3), colours (N, 4)) per probe and returns each probe's front primary RGBA and
    how many distinct lighting keys it evaluated."""
    report = AgreementReport(states=states)
    structure = None
    done = 0
    compared = []  # (Expected, Mesa's colours) of every probe, for the backend
    while done < states:
        calls, cases = [], []
        for _ in range(min(batch, states - done)):
            if done % states_per_structure == 0:
                structure = random_structure(rng)
            setup_calls, probe = random_case(rng, structure)
            state = run_state(setup_calls)
            calls += [("RESET",)] + setup_calls + points_calls(state, probe)
            cases.append((state, probe, setup_calls))
            done += 1
        started = time.perf_counter()
        result = mesa.run(calls)
        report.seconds_mesa += time.perf_counter() - started
        mesa_points = result.points()[:, 3:]
        row = 0
        for state, probe, state_calls in cases:
            count = len(probe.positions)
            theirs = mesa_points[row:row + count]
            row += count
            started = time.perf_counter()
            expected = expected_colors(state, probe)
            report.seconds_core += time.perf_counter() - started
            report.vertices += count
            report.compared += int(expected.keep.sum())
            report.specular_overflow += int(expected.overflow.sum())
            report.add(expected.float64, expected.float32, theirs, expected.keep, expected.rounding_bound)
            compared.append((expected, theirs))
            differences = np.abs(expected.float64 - theirs).max(axis=1)
            for vertex in np.nonzero(expected.keep & (differences > TOLERANCE))[0]:
                report.restatements.append(restate_vertex(mesa, state_calls, probe, int(vertex),
                                                          expected.float64[vertex], theirs[vertex]))
            if differences.max() > TOLERANCE:
                report.worst = sorted(report.worst + [(float(differences.max()), state_calls, probe)],
                                      key=lambda entry: -entry[0])[:5]
    if backend is not None:
        started = time.perf_counter()
        ours, report.backend_keys = backend([(e.setup, e.eye[:, :3], e.normals, e.colors) for e, _ in compared])
        for colors, (expected, theirs) in zip(ours, compared):
            report.add_backend(with_mesa_overflow(colors, expected.shown), theirs, expected.keep,
                               expected.rounding_bound)
        report.seconds_backend = time.perf_counter() - started
    return report
