"""libtess's ``render.c``: the triangulated mesh sent as GLU 9 sends it, as a stream of
events ("begin", mode), ("vertex", data), ("edge_flag", flag), ("end",). Each inside face
not yet sent starts the largest fan or strip of unsent faces through it (greedy, in
libtess's order of trial); faces that join none are sent last as one GL_TRIANGLES, the last
found first; with edge flags wanted every face is such a lonely triangle."""
from __future__ import annotations

GL_LINE_LOOP, GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN = 0x0002, 0x0004, 0x0005, 0x0006


def _marked(f) -> bool:
    return not f.inside or f.marked


class _Trail:
    """Faces marked for a trial, unmarked again afterwards."""

    def __init__(self) -> None:
        self.faces = []

    def add(self, f) -> None:
        f.marked = True
        self.faces.append(f)

    def free(self) -> None:
        for f in self.faces:
            f.marked = False


def _maximum_fan(e_orig):
    size, trail = 0, _Trail()
    e = e_orig
    while not _marked(e.Lface):
        trail.add(e.Lface)
        size += 1
        e = e.Onext
    e = e_orig
    while not _marked(e.Rface):
        trail.add(e.Rface)
        size += 1
        e = e.Oprev
    trail.free()
    return size, e, "fan"


def _maximum_strip(e_orig):
    head_size = tail_size = 0
    trail = _Trail()
    e = e_orig
    while not _marked(e.Lface):
        trail.add(e.Lface)
        tail_size += 1
        e = e.Dprev
        if _marked(e.Lface):
            break
        trail.add(e.Lface)
        tail_size += 1
        e = e.Onext
    e_tail = e
    e = e_orig
    while not _marked(e.Rface):
        trail.add(e.Rface)
        head_size += 1
        e = e.Oprev
        if _marked(e.Rface):
            break
        trail.add(e.Rface)
        head_size += 1
        e = e.Dnext
    e_head = e
    size = tail_size + head_size
    if tail_size % 2 == 0:
        start = e_tail.Sym
    elif head_size % 2 == 0:
        start = e_head
    else:
        size -= 1
        start = e_head.Onext
    trail.free()
    return size, start, "strip"


def render_mesh(mesh, flag_boundary: bool) -> list:
    out: list = []
    lonely: list = []
    f = mesh.fHead.next
    while f is not mesh.fHead:
        f.marked = False
        f = f.next
    f = mesh.fHead.next
    while f is not mesh.fHead:
        if f.inside and not f.marked:
            _render_maximum_face_group(f, flag_boundary, out, lonely)
        f = f.next
    if lonely:
        _render_lonely_triangles(lonely[::-1], flag_boundary, out)
    return out


def _render_maximum_face_group(f_orig, flag_boundary: bool, out: list, lonely: list) -> None:
    e = f_orig.anEdge
    best = (1, e, "triangle")
    if not flag_boundary:
        for trial in (_maximum_fan(e), _maximum_fan(e.Lnext), _maximum_fan(e.Lprev),
                      _maximum_strip(e), _maximum_strip(e.Lnext), _maximum_strip(e.Lprev)):
            if trial[0] > best[0]:
                best = trial
    size, start, kind = best
    if kind == "triangle":
        start.Lface.marked = True
        lonely.append(start.Lface)
    elif kind == "fan":
        _render_fan(start, out)
    else:
        _render_strip(start, out)


def _render_lonely_triangles(faces: list, flag_boundary: bool, out: list) -> None:
    out.append(("begin", GL_TRIANGLES))
    edge_state = -1
    for f in faces:
        e = f.anEdge
        while True:
            if flag_boundary:
                new_state = int(not e.Rface.inside)
                if edge_state != new_state:
                    edge_state = new_state
                    out.append(("edge_flag", edge_state))
            out.append(("vertex", e.Org.data))
            e = e.Lnext
            if e is f.anEdge:
                break
    out.append(("end",))


def _render_fan(e, out: list) -> None:
    out += [("begin", GL_TRIANGLE_FAN), ("vertex", e.Org.data), ("vertex", e.Dst.data)]
    while not _marked(e.Lface):
        e.Lface.marked = True
        e = e.Onext
        out.append(("vertex", e.Dst.data))
    out.append(("end",))


def _render_strip(e, out: list) -> None:
    out += [("begin", GL_TRIANGLE_STRIP), ("vertex", e.Org.data), ("vertex", e.Dst.data)]
    while not _marked(e.Lface):
        e.Lface.marked = True
        e = e.Dprev
        out.append(("vertex", e.Org.data))
        if _marked(e.Lface):
            break
        e.Lface.marked = True
        e = e.Onext
        out.append(("vertex", e.Dst.data))
    out.append(("end",))


def render_boundary(mesh) -> list:
    out: list = []
    f = mesh.fHead.next
    while f is not mesh.fHead:
        if f.inside:
            out.append(("begin", GL_LINE_LOOP))
            e = f.anEdge
            while True:
                out.append(("vertex", e.Org.data))
                e = e.Lnext
                if e is f.anEdge:
                    break
            out.append(("end",))
        f = f.next
    return out
