"""libtess's half-edge mesh (``mesh.c``): vertices, faces (loops) and edge pairs in circular
lists, and the operations that change it. The order of these lists decides the order of
GLU's output, so every insertion is where libtess makes it. Field names are libtess's."""
from __future__ import annotations


class Vertex:
    __slots__ = ("next", "prev", "anEdge", "data", "coords", "s", "t", "pqHandle")

    def __init__(self) -> None:
        self.next = self.prev = self.anEdge = self.data = None
        self.coords = (0.0, 0.0, 0.0)
        self.s = self.t = 0.0
        self.pqHandle = 0


class Face:
    __slots__ = ("next", "prev", "anEdge", "trail", "marked", "inside")

    def __init__(self) -> None:
        self.next = self.prev = self.anEdge = self.trail = None
        self.marked = self.inside = False


class HalfEdge:
    # ``second``: the second half of its pair (libtess tests ``e->Sym < e``, pair addresses)
    __slots__ = ("next", "Sym", "Onext", "Lnext", "Org", "Lface", "activeRegion", "winding", "second")

    def __init__(self, second: bool) -> None:
        self.next = self.Sym = self.Onext = self.Lnext = self.Org = self.Lface = self.activeRegion = None
        self.winding = 0
        self.second = second

    @property
    def Dst(self):
        return self.Sym.Org

    @Dst.setter
    def Dst(self, vertex) -> None:
        self.Sym.Org = vertex

    @property
    def Rface(self):
        return self.Sym.Lface

    @Rface.setter
    def Rface(self, face) -> None:
        self.Sym.Lface = face

    @property
    def Oprev(self):
        return self.Sym.Lnext

    @property
    def Lprev(self):
        return self.Onext.Sym

    @property
    def Dprev(self):
        return self.Lnext.Sym

    @property
    def Rprev(self):
        return self.Sym.Onext

    @property
    def Dnext(self):
        return self.Sym.Onext.Sym


def _edge_pair() -> HalfEdge:
    e, e_sym = HalfEdge(False), HalfEdge(True)
    e.Sym, e_sym.Sym = e_sym, e
    return e


class Mesh:
    def __init__(self) -> None:
        self.vHead = Vertex()
        self.vHead.next = self.vHead.prev = self.vHead
        self.fHead = Face()
        self.fHead.next = self.fHead.prev = self.fHead
        self.eHead = _edge_pair()
        self.eHead.next = self.eHead
        self.eHead.Sym.next = self.eHead.Sym

    def vertices(self):
        v = self.vHead.next
        while v is not self.vHead:
            following = v.next
            yield v
            v = following


def _make_edge(e_next: HalfEdge) -> HalfEdge:
    e = _edge_pair()
    e_sym = e.Sym
    if e_next.second:
        e_next = e_next.Sym
    e_prev = e_next.Sym.next
    e_sym.next = e_prev
    e_prev.Sym.next = e
    e.next = e_next
    e_next.Sym.next = e_sym
    e.Onext = e
    e.Lnext = e_sym
    e_sym.Onext = e_sym
    e_sym.Lnext = e
    return e


def _splice(a: HalfEdge, b: HalfEdge) -> None:
    a_onext, b_onext = a.Onext, b.Onext
    a_onext.Sym.Lnext = b
    b_onext.Sym.Lnext = a
    a.Onext = b_onext
    b.Onext = a_onext


def _make_vertex(e_orig: HalfEdge, v_next: Vertex) -> Vertex:
    v_new = Vertex()
    v_prev = v_next.prev
    v_new.prev = v_prev
    v_prev.next = v_new
    v_new.next = v_next
    v_next.prev = v_new
    v_new.anEdge = e_orig
    e = e_orig
    while True:
        e.Org = v_new
        e = e.Onext
        if e is e_orig:
            break
    return v_new


def _make_face(e_orig: HalfEdge, f_next: Face) -> Face:
    f_new = Face()
    f_prev = f_next.prev
    f_new.prev = f_prev
    f_prev.next = f_new
    f_new.next = f_next
    f_next.prev = f_new
    f_new.anEdge = e_orig
    f_new.inside = f_next.inside
    e = e_orig
    while True:
        e.Lface = f_new
        e = e.Lnext
        if e is e_orig:
            break
    return f_new


def _kill_edge(e_del: HalfEdge) -> None:
    if e_del.second:
        e_del = e_del.Sym
    e_next = e_del.next
    e_prev = e_del.Sym.next
    e_next.Sym.next = e_prev
    e_prev.Sym.next = e_next


def _kill_vertex(v_del: Vertex, new_org) -> None:
    e_start = v_del.anEdge
    e = e_start
    while True:
        e.Org = new_org
        e = e.Onext
        if e is e_start:
            break
    v_prev, v_next = v_del.prev, v_del.next
    v_next.prev = v_prev
    v_prev.next = v_next


def _kill_face(f_del: Face, new_lface) -> None:
    e_start = f_del.anEdge
    e = e_start
    while True:
        e.Lface = new_lface
        e = e.Lnext
        if e is e_start:
            break
    f_prev, f_next = f_del.prev, f_del.next
    f_next.prev = f_prev
    f_prev.next = f_next


def make_edge(mesh: Mesh) -> HalfEdge:
    e = _make_edge(mesh.eHead)
    _make_vertex(e, mesh.vHead)
    _make_vertex(e.Sym, mesh.vHead)
    _make_face(e, mesh.fHead)
    return e


def splice(e_org: HalfEdge, e_dst: HalfEdge) -> None:
    if e_org is e_dst:
        return
    joining_vertices = joining_loops = False
    if e_dst.Org is not e_org.Org:
        joining_vertices = True
        _kill_vertex(e_dst.Org, e_org.Org)
    if e_dst.Lface is not e_org.Lface:
        joining_loops = True
        _kill_face(e_dst.Lface, e_org.Lface)
    _splice(e_dst, e_org)
    if not joining_vertices:
        _make_vertex(e_dst, e_org.Org)
        e_org.Org.anEdge = e_org
    if not joining_loops:
        _make_face(e_dst, e_org.Lface)
        e_org.Lface.anEdge = e_org


def delete(e_del: HalfEdge) -> None:
    e_del_sym = e_del.Sym
    joining_loops = False
    if e_del.Lface is not e_del.Rface:
        joining_loops = True
        _kill_face(e_del.Lface, e_del.Rface)
    if e_del.Onext is e_del:
        _kill_vertex(e_del.Org, None)
    else:
        e_del.Rface.anEdge = e_del.Oprev
        e_del.Org.anEdge = e_del.Onext
        _splice(e_del, e_del.Oprev)
        if not joining_loops:
            _make_face(e_del, e_del.Lface)
    if e_del_sym.Onext is e_del_sym:
        _kill_vertex(e_del_sym.Org, None)
        _kill_face(e_del_sym.Lface, None)
    else:
        e_del.Lface.anEdge = e_del_sym.Oprev
        e_del_sym.Org.anEdge = e_del_sym.Onext
        _splice(e_del_sym, e_del_sym.Oprev)
    _kill_edge(e_del)


def add_edge_vertex(e_org: HalfEdge) -> HalfEdge:
    e_new = _make_edge(e_org)
    e_new_sym = e_new.Sym
    _splice(e_new, e_org.Lnext)
    e_new.Org = e_org.Dst
    _make_vertex(e_new_sym, e_new.Org)
    e_new.Lface = e_new_sym.Lface = e_org.Lface
    return e_new


def split_edge(e_org: HalfEdge) -> HalfEdge:
    e_new = add_edge_vertex(e_org).Sym
    _splice(e_org.Sym, e_org.Sym.Oprev)
    _splice(e_org.Sym, e_new)
    e_org.Dst = e_new.Org
    e_new.Dst.anEdge = e_new.Sym
    e_new.Rface = e_org.Rface
    e_new.winding = e_org.winding
    e_new.Sym.winding = e_org.Sym.winding
    return e_new


def connect(e_org: HalfEdge, e_dst: HalfEdge) -> HalfEdge:
    e_new = _make_edge(e_org)
    e_new_sym = e_new.Sym
    joining_loops = False
    if e_dst.Lface is not e_org.Lface:
        joining_loops = True
        _kill_face(e_dst.Lface, e_org.Lface)
    _splice(e_new, e_org.Lnext)
    _splice(e_new_sym, e_dst)
    e_new.Org = e_org.Dst
    e_new_sym.Org = e_dst.Org
    e_new.Lface = e_new_sym.Lface = e_org.Lface
    e_org.Lface.anEdge = e_new_sym
    if not joining_loops:
        _make_face(e_new, e_org.Lface)
    return e_new
