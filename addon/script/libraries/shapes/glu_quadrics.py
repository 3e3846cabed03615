"""GLU quadrics (gluSphere, gluCylinder, gluDisk, gluPartialDisk) as Mesa's GLU 9.0 draws them.

GLU draws in immediate mode (glBegin/glNormal3f/glVertex3f), with float caches of
sines and cosines (libm's double sin/cos of float angles) and double arithmetic mixed
in as C mixes it; the rounding here follows it step by step (``fl`` marks each store
to a GLfloat; float32 operations are done in double and rounded once, which gives
the same result for +, -, *, / and sqrt).  Texture coordinates are not sent
(nothing downstream reads them), but the texture flag still changes how gluSphere
splits its poles, as in GLU.

Two departures, both where GLU reads memory it never wrote: with GLU_FLAT normals
in GLU_POINT or GLU_SILHOUETTE style, gluSphere and gluCylinder read the
smooth-normal cache, which GLU fills only for smooth normals or GLU_LINE; here it is
always filled.  And gluSphere's south-pole normal reads its slice cache at index
``stacks``, past what it filled when stacks > slices; the value there is multiplied
by sin(pi) (about -9e-8) and is taken as 0 here.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from ....gl.enums import GL_LINE_STRIP, GL_POINTS, GL_QUAD_STRIP, GL_TRIANGLE_FAN
from .drawing import Drawing, DrawingBuilder, c_cos, c_sin, cached_drawing, fl
from .limits import check_size, subdivisions

GLU_SMOOTH, GLU_FLAT, GLU_NONE = 100000, 100001, 100002
GLU_POINT, GLU_LINE, GLU_FILL, GLU_SILHOUETTE = 100010, 100011, 100012, 100013
GLU_OUTSIDE, GLU_INSIDE = 100020, 100021
NORMAL_MODES = (GLU_SMOOTH, GLU_FLAT, GLU_NONE)
DRAW_STYLES = (GLU_POINT, GLU_LINE, GLU_FILL, GLU_SILHOUETTE)
ORIENTATIONS = (GLU_OUTSIDE, GLU_INSIDE)

# GLU's sine caches hold 240 entries, so it draws at most 239 slices (and sphere stacks).
CACHE_SIZE = 240
PI = 3.14159265358979323846


@dataclass
class Quadric:
    """gluNewQuadric's state, with GLU's defaults."""
    normals: int = GLU_SMOOTH
    orientation: int = GLU_OUTSIDE
    draw_style: int = GLU_FILL
    texture: bool = False

    def key(self) -> tuple:
        return (self.normals, self.orientation, self.draw_style, bool(self.texture))


# -- gluCylinder ----------------------------------------------------------------------------

@cached_drawing
def _cylinder(key: tuple, base: float, top: float, height: float, slices: int, stacks: int) -> Drawing:
    normals, orientation, style, _ = key
    outside = orientation == GLU_OUTSIDE
    out = DrawingBuilder()
    delta = fl(base - top)
    length = fl(math.sqrt(fl(delta * delta) + height * height))
    if length == 0.0:
        return out.drawing()       # GLU_INVALID_VALUE: nothing drawn
    z_normal = fl(delta / length)
    xy_ratio = fl(height / length)
    sign = 1.0 if outside else -1.0
    sin1, cos1, sin2, cos2, sin3, cos3 = [], [], [], [], [], []
    for i in range(slices):
        angle = fl(2 * PI * i / slices)
        sin2.append(fl(sign * xy_ratio * math.sin(angle)))
        cos2.append(fl(sign * xy_ratio * math.cos(angle)))
        sin1.append(fl(math.sin(angle)))
        cos1.append(fl(math.cos(angle)))
        angle = fl(2 * PI * (i - 0.5) / slices)
        sin3.append(fl(sign * xy_ratio * math.sin(angle)))
        cos3.append(fl(sign * xy_ratio * math.cos(angle)))
    for cache in (sin1, cos1, sin2, cos2, sin3, cos3):
        cache.append(cache[0])

    def ring_normal(i):
        if normals == GLU_FLAT:
            out.normal(sin3[i], cos3[i], z_normal)
        elif normals == GLU_SMOOTH:
            out.normal(sin2[i], cos2[i], z_normal)

    def z_at(j):
        return fl(j * height / stacks)

    def radius_at(j):
        return fl(base - fl(delta * fl(fl(j) / stacks)))

    def ring_vertex(radius, i, z):
        out.vertex(fl(radius * sin1[i]), fl(radius * cos1[i]), z)

    if style == GLU_FILL:
        for j in range(stacks):
            z_low, z_high = z_at(j), z_at(j + 1)
            r_low, r_high = radius_at(j), radius_at(j + 1)
            out.begin(GL_QUAD_STRIP)
            for i in range(slices + 1):
                ring_normal(i)
                if outside:
                    ring_vertex(r_low, i, z_low)
                    ring_vertex(r_high, i, z_high)
                else:
                    ring_vertex(r_high, i, z_high)
                    ring_vertex(r_low, i, z_low)
            out.end()
    elif style == GLU_POINT:
        out.begin(GL_POINTS)
        for i in range(slices):
            if normals != GLU_NONE:
                out.normal(sin2[i], cos2[i], z_normal)
            for j in range(stacks + 1):
                ring_vertex(radius_at(j), i, z_at(j))
        out.end()
    else:
        rings = list(range(1, stacks)) if style == GLU_LINE else []
        rings += [0, stacks] if stacks > 0 else [0]
        for j in rings:
            z, r = z_at(j), radius_at(j)
            out.begin(GL_LINE_STRIP)
            for i in range(slices + 1):
                ring_normal(i)
                ring_vertex(r, i, z)
            out.end()
        for i in range(slices):
            if normals != GLU_NONE:
                out.normal(sin2[i], cos2[i], 0.0)
            out.begin(GL_LINE_STRIP)
            for j in range(stacks + 1):
                ring_vertex(radius_at(j), i, z_at(j))
            out.end()
    return out.drawing()


def glu_cylinder(gl, quadric: Quadric, base, top, height, slices, stacks) -> None:
    n = subdivisions("gluCylinder", slices=slices, stacks=stacks)
    slices, stacks = min(n["slices"], CACHE_SIZE - 1), n["stacks"]
    if slices < 2 or stacks < 1 or base < 0.0 or top < 0.0 or height < 0.0:
        return                     # GLU_INVALID_VALUE: nothing drawn
    check_size("gluCylinder", 2 * (slices + 1) * (stacks + 1))
    _cylinder(quadric.key(), float(base), float(top), float(height), slices, stacks).replay(gl)


# -- gluDisk and gluPartialDisk -------------------------------------------------------------

@cached_drawing
def _partial_disk(key: tuple, inner: float, outer: float, slices: int, loops: int,
                  start: float, sweep: float) -> Drawing:
    normals, orientation, style, _ = key
    outside = orientation == GLU_OUTSIDE
    out = DrawingBuilder()
    if sweep < -360.0:
        sweep = 360.0              # sic: GLU turns a sweep below -360 into a full +360
    if sweep > 360.0:
        sweep = 360.0
    if sweep < 0:
        start += sweep
        sweep = -sweep
    full = sweep == 360.0
    slices2 = slices if full else slices + 1
    delta = fl(outer - inner)
    angle_offset = fl(start / 180.0 * PI)
    sines, cosines = [], []
    for i in range(slices + 1):
        angle = fl(angle_offset + ((PI * sweep) / 180.0) * i / slices)
        sines.append(fl(c_sin(angle)))
        cosines.append(fl(c_cos(angle)))
    if full:
        sines[slices], cosines[slices] = sines[0], cosines[0]
    if normals in (GLU_FLAT, GLU_SMOOTH):
        out.normal(0.0, 0.0, 1.0 if outside else -1.0)

    def radius_at(j):
        return fl(outer - fl(delta * fl(fl(j) / loops)))

    def ring_vertex(radius, i):
        out.vertex(fl(radius * sines[i]), fl(radius * cosines[i]), 0.0)

    def circle(radius):
        out.begin(GL_LINE_STRIP)
        for i in range(slices + 1):
            ring_vertex(radius, i)
        out.end()

    def spoke(i):
        out.begin(GL_LINE_STRIP)
        for j in range(loops + 1):
            ring_vertex(radius_at(j), i)
        out.end()

    if style == GLU_FILL:
        if inner == 0.0:
            finish = loops - 1
            out.begin(GL_TRIANGLE_FAN)
            out.vertex(0.0, 0.0, 0.0)
            r_low = radius_at(loops - 1)
            for i in (range(slices, -1, -1) if outside else range(slices + 1)):
                ring_vertex(r_low, i)
            out.end()
        else:
            finish = loops
        for j in range(finish):
            r_low, r_high = radius_at(j), radius_at(j + 1)
            out.begin(GL_QUAD_STRIP)
            for i in range(slices + 1):
                if outside:
                    ring_vertex(r_low, i)
                    ring_vertex(r_high, i)
                else:
                    ring_vertex(r_high, i)
                    ring_vertex(r_low, i)
            out.end()
    elif style == GLU_POINT:
        out.begin(GL_POINTS)
        for i in range(slices2):
            for j in range(loops + 1):
                ring_vertex(radius_at(j), i)
        out.end()
    elif style == GLU_LINE:
        if inner == outer:
            out.begin(GL_LINE_STRIP)
            for i in range(slices + 1):
                out.vertex(inner * sines[i], inner * cosines[i], 0.0)
            out.end()
        else:
            for j in range(loops + 1):
                circle(radius_at(j))
            for i in range(slices2):
                spoke(i)
    elif style == GLU_SILHOUETTE:
        if sweep < 360.0:
            for i in (0, slices):
                spoke(i)
        for j in (0, loops):
            circle(radius_at(j))
            if inner == outer:
                break
    return out.drawing()


def glu_partial_disk(gl, quadric: Quadric, inner, outer, slices, loops, start, sweep) -> None:
    n = subdivisions("gluPartialDisk", slices=slices, loops=loops)
    slices, loops = min(n["slices"], CACHE_SIZE - 1), n["loops"]
    if slices < 2 or loops < 1 or outer <= 0.0 or inner < 0.0 or inner > outer:
        return                     # GLU_INVALID_VALUE: nothing drawn
    check_size("gluPartialDisk", 2 * (slices + 1) * (loops + 1))
    _partial_disk(quadric.key(), float(inner), float(outer), slices, loops,
                  float(start), float(sweep)).replay(gl)


def glu_disk(gl, quadric: Quadric, inner, outer, slices, loops) -> None:
    glu_partial_disk(gl, quadric, inner, outer, slices, loops, 0.0, 360.0)


# -- gluSphere ------------------------------------------------------------------------------

@cached_drawing
def _sphere(key: tuple, radius: float, slices: int, stacks: int) -> Drawing:
    normals, orientation, style, texture = key
    outside = orientation == GLU_OUTSIDE
    sign = 1.0 if outside else -1.0
    out = DrawingBuilder()
    sin1a, cos1a, sin3a, cos3a = [], [], [], []
    for i in range(slices):
        angle = fl(2 * PI * i / slices)
        sin1a.append(fl(math.sin(angle)))
        cos1a.append(fl(math.cos(angle)))
        angle = fl(2 * PI * (i - 0.5) / slices)
        sin3a.append(fl(math.sin(angle)))
        cos3a.append(fl(math.cos(angle)))
    sin1b, cos1b, sin2b, cos2b, sin3b, cos3b = [], [], [], [], [], []
    for j in range(stacks + 1):
        angle = fl(PI * j / stacks)
        sin2b.append(fl(sign * math.sin(angle)))
        cos2b.append(fl(sign * math.cos(angle)))
        sin1b.append(fl(radius * math.sin(angle)))
        cos1b.append(fl(radius * math.cos(angle)))
        angle = fl(PI * (j - 0.5) / stacks)
        sin3b.append(fl(sign * math.sin(angle)))
        cos3b.append(fl(sign * math.cos(angle)))
    sin1b[0] = sin1b[stacks] = 0.0          # GLU: "make sure it comes to a point"
    for cache in (sin1a, cos1a, sin3a, cos3a):
        cache.append(cache[0])
    sin2a, cos2a = sin1a, cos1a

    def vertex(ring_sine, i, z):
        out.vertex(fl(ring_sine * sin1a[i]), fl(ring_sine * cos1a[i]), z)

    def smooth(i, s, c):
        out.normal(fl(sin2a[i] * s), fl(cos2a[i] * s), c)

    def flat(i, s, c):
        out.normal(fl(sin3a[i] * s), fl(cos3a[i] * s), c)

    def pole_fan(pole, pole_z, ring, flat_row, smooth_row, reverse):
        """One end of the sphere as a fan: ``reverse`` runs the ring from slice ``slices`` down."""
        ring_sine, z_ring = sin1b[ring], cos1b[ring]
        if normals == GLU_FLAT:
            s3, c3 = sin3b[flat_row], cos3b[flat_row]
        elif normals == GLU_SMOOTH:
            s3, c3 = sin2b[smooth_row], cos2b[smooth_row]
            slice_sine = sin2a[pole] if pole <= slices else 0.0
            slice_cosine = cos2a[pole] if pole <= slices else 0.0
            out.normal(fl(slice_sine * sin2b[pole]), fl(slice_cosine * sin2b[pole]), cos2b[pole])
        out.begin(GL_TRIANGLE_FAN)
        out.vertex(0.0, 0.0, pole_z)
        for i in (range(slices, -1, -1) if reverse else range(slices + 1)):
            if normals == GLU_SMOOTH:
                smooth(i, s3, c3)
            elif normals == GLU_FLAT:
                if not reverse:
                    flat(i, s3, c3)
                elif i != slices:
                    flat(i + 1, s3, c3)
            vertex(ring_sine, i, z_ring)
        out.end()

    if style == GLU_FILL:
        if not texture:
            start, finish = 1, stacks - 1
            pole_fan(0, fl(radius), 1, 1, 1, reverse=outside)
            pole_fan(stacks, fl(-radius), stacks - 1, stacks, stacks - 1, reverse=not outside)
        else:
            start, finish = 0, stacks
        for j in range(start, finish):
            z_low, z_high = cos1b[j], cos1b[j + 1]
            ring_low, ring_high = sin1b[j], sin1b[j + 1]
            if normals == GLU_FLAT:
                s4, c4 = sin3b[j + 1], cos3b[j + 1]
            elif normals == GLU_SMOOTH:
                upper, lower = (j + 1, j) if outside else (j, j + 1)
                s3, c3 = sin2b[upper], cos2b[upper]
                s4, c4 = sin2b[lower], cos2b[lower]
            # each strip step: the upper ring's vertex, then the lower one's (seen from outside)
            (first_ring, first_z), (second_ring, second_z) = (
                ((ring_high, z_high), (ring_low, z_low)) if outside else ((ring_low, z_low), (ring_high, z_high)))
            out.begin(GL_QUAD_STRIP)
            for i in range(slices + 1):
                if normals == GLU_SMOOTH:
                    smooth(i, s3, c3)
                vertex(first_ring, i, first_z)
                if normals == GLU_SMOOTH:
                    smooth(i, s4, c4)
                elif normals == GLU_FLAT:
                    flat(i, s4, c4)
                vertex(second_ring, i, second_z)
            out.end()
    elif style == GLU_POINT:
        out.begin(GL_POINTS)
        for j in range(stacks + 1):
            for i in range(slices):
                if normals != GLU_NONE:
                    smooth(i, sin2b[j], cos2b[j])
                vertex(sin1b[j], i, cos1b[j])
        out.end()
    else:  # GLU_LINE and GLU_SILHOUETTE draw the same
        for j in range(1, stacks):
            out.begin(GL_LINE_STRIP)
            for i in range(slices + 1):
                if normals == GLU_FLAT:
                    flat(i, sin2b[j], cos2b[j])
                elif normals == GLU_SMOOTH:
                    smooth(i, sin2b[j], cos2b[j])
                vertex(sin1b[j], i, cos1b[j])
            out.end()
        for i in range(slices):
            out.begin(GL_LINE_STRIP)
            for j in range(stacks + 1):
                if normals == GLU_FLAT:
                    out.normal(fl(sin2a[i] * sin3b[j]), fl(cos2a[i] * sin3b[j]), cos3b[j])
                elif normals == GLU_SMOOTH:
                    out.normal(fl(sin2a[i] * sin2b[j]), fl(cos2a[i] * sin2b[j]), cos2b[j])
                out.vertex(fl(sin1a[i] * sin1b[j]), fl(cos1a[i] * sin1b[j]), cos1b[j])
            out.end()
    return out.drawing()


def glu_sphere(gl, quadric: Quadric, radius, slices, stacks) -> None:
    n = subdivisions("gluSphere", slices=slices, stacks=stacks)
    slices, stacks = min(n["slices"], CACHE_SIZE - 1), min(n["stacks"], CACHE_SIZE - 1)
    if slices < 2 or stacks < 1 or radius < 0.0:
        return                     # GLU_INVALID_VALUE: nothing drawn
    check_size("gluSphere", 2 * (slices + 1) * (stacks + 1))
    _sphere(quadric.key(), float(radius), slices, stacks).replay(gl)
