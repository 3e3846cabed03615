"""libtess's ``tessmono.c``: each monotone region marked inside cut into triangles by
diagonals, in libtess's order (which decides the triangles and their faces' order)."""
from __future__ import annotations

from . import mesh as m
from .geom import edge_goes_left, edge_goes_right, edge_sign, vert_leq


def tessellate_mono_region(face) -> None:
    up = face.anEdge
    while vert_leq(up.Dst, up.Org):
        up = up.Lprev
    while vert_leq(up.Org, up.Dst):
        up = up.Lnext
    lo = up.Lprev
    while up.Lnext is not lo:
        if vert_leq(up.Dst, lo.Org):
            while lo.Lnext is not up and (edge_goes_left(lo.Lnext)
                                          or edge_sign(lo.Org, lo.Dst, lo.Lnext.Dst) <= 0):
                lo = m.connect(lo.Lnext, lo).Sym
            lo = lo.Lprev
        else:
            while lo.Lnext is not up and (edge_goes_right(up.Lprev)
                                          or edge_sign(up.Dst, up.Org, up.Lprev.Org) >= 0):
                up = m.connect(up, up.Lprev).Sym
            up = up.Lnext
    while lo.Lnext.Lnext is not up:
        lo = m.connect(lo.Lnext, lo).Sym


def tessellate_interior(mesh: m.Mesh) -> None:
    f = mesh.fHead.next
    while f is not mesh.fHead:
        following = f.next
        if f.inside:
            tessellate_mono_region(f)
        f = following


def keep_only_boundary(mesh: m.Mesh) -> None:
    """``__gl_meshSetWindingNumber(mesh, 1, TRUE)``: the edges between inside and outside
    kept (winding +1 with the inside on the left), all others deleted."""
    e = mesh.eHead.next
    while e is not mesh.eHead:
        following = e.next
        if e.Rface.inside != e.Lface.inside:
            e.winding = 1 if e.Lface.inside else -1
        else:
            m.delete(e)
        e = following
