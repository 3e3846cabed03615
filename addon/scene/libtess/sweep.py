"""libtess's sweep (``sweep.c``, with ``dict.c``'s sorted list): the vertices taken in (s, t)
order, the edges crossing the sweep line kept in a dictionary ordered by ``edge_leq``,
crossings split and combined, coincident vertices merged, winding numbers given to the
regions between edges, and each region left monotone, marked inside by the winding rule.
Names follow libtess's so that the port can be read against it."""
from __future__ import annotations

import struct

from . import mesh as m
from .geom import edge_eval, edge_goes_left, edge_intersect, edge_sign, vert_eq, vert_l1_dist, vert_leq
from .priority_queue import PriorityQueue
from .windings import is_winding_inside

SENTINEL_COORD = 4 * 1.0e150


def _f32(value: float) -> float:
    """A double rounded to a C float (GLfloat), back as a double."""
    return struct.unpack("f", struct.pack("f", value))[0]


class _Node:
    __slots__ = ("key", "next", "prev")

    def __init__(self, key) -> None:
        self.key = key
        self.next = self.prev = self


class Region:
    __slots__ = ("eUp", "nodeUp", "windingNumber", "inside", "sentinel", "dirty", "fixUpperEdge")

    def __init__(self, e_up) -> None:
        self.eUp = e_up
        self.nodeUp = None
        self.windingNumber = 0
        self.inside = self.sentinel = self.dirty = self.fixUpperEdge = False


class _Point:
    """The stack-allocated vertex libtess computes a crossing into."""
    __slots__ = ("s", "t")

    def __init__(self) -> None:
        self.s = self.t = 0.0


def below(reg: Region):
    return reg.nodeUp.prev.key


def above(reg: Region):
    return reg.nodeUp.next.key


class Sweep:
    """One gluTessEndPolygon's sweep over ``mesh`` (vertices projected already). ``combine``
    is called as libtess calls GLU_TESS_COMBINE: (coords, data[4], weights[4], needed) ->
    the new vertex's data (never None here: the caller decides what a NULL would do)."""

    def __init__(self, mesh: m.Mesh, rule: int, combine) -> None:
        self.mesh = mesh
        self.rule = rule
        self.combine = combine
        self.event = None
        self.pq = None
        self.head = _Node(None)

    # -- the edge dictionary ---------------------------------------------------------------
    def _edge_leq(self, reg1: Region, reg2: Region) -> bool:
        event = self.event
        e1, e2 = reg1.eUp, reg2.eUp
        if e1.Dst is event:
            if e2.Dst is event:
                if vert_leq(e1.Org, e2.Org):
                    return edge_sign(e2.Dst, e1.Org, e2.Org) <= 0
                return edge_sign(e1.Dst, e2.Org, e1.Org) >= 0
            return edge_sign(e2.Dst, event, e2.Org) <= 0
        if e2.Dst is event:
            return edge_sign(e1.Dst, event, e1.Org) >= 0
        t1 = edge_eval(e1.Dst, event, e1.Org)
        t2 = edge_eval(e2.Dst, event, e2.Org)
        return t1 >= t2

    def _insert_before(self, node: _Node, key) -> _Node:
        while True:
            node = node.prev
            if node.key is None or self._edge_leq(node.key, key):
                break
        new = _Node(key)
        new.next = node.next
        node.next.prev = new
        new.prev = node
        node.next = new
        return new

    def _search(self, key) -> _Node:
        node = self.head
        while True:
            node = node.next
            if node.key is None or self._edge_leq(key, node.key):
                return node

    # -- regions ---------------------------------------------------------------------------
    def _delete_region(self, reg: Region) -> None:
        reg.eUp.activeRegion = None
        reg.nodeUp.next.prev = reg.nodeUp.prev
        reg.nodeUp.prev.next = reg.nodeUp.next

    def _fix_upper_edge(self, reg: Region, new_edge) -> None:
        m.delete(reg.eUp)
        reg.fixUpperEdge = False
        reg.eUp = new_edge
        new_edge.activeRegion = reg

    def _top_left_region(self, reg: Region) -> Region:
        org = reg.eUp.Org
        while True:
            reg = above(reg)
            if reg.eUp.Org is not org:
                break
        if reg.fixUpperEdge:
            e = m.connect(below(reg).eUp.Sym, reg.eUp.Lnext)
            self._fix_upper_edge(reg, e)
            reg = above(reg)
        return reg

    def _top_right_region(self, reg: Region) -> Region:
        dst = reg.eUp.Dst
        while True:
            reg = above(reg)
            if reg.eUp.Dst is not dst:
                return reg

    def _add_region_below(self, reg_above: Region, e_new_up) -> Region:
        reg_new = Region(e_new_up)
        reg_new.nodeUp = self._insert_before(reg_above.nodeUp, reg_new)
        e_new_up.activeRegion = reg_new
        return reg_new

    def _compute_winding(self, reg: Region) -> None:
        reg.windingNumber = above(reg).windingNumber + reg.eUp.winding
        reg.inside = is_winding_inside(self.rule, reg.windingNumber)

    def _finish_region(self, reg: Region) -> None:
        e = reg.eUp
        f = e.Lface
        f.inside = reg.inside
        f.anEdge = e
        self._delete_region(reg)

    def _finish_left_regions(self, reg_first: Region, reg_last):
        reg_prev = reg_first
        e_prev = reg_first.eUp
        while reg_prev is not reg_last:
            reg_prev.fixUpperEdge = False
            reg = below(reg_prev)
            e = reg.eUp
            if e.Org is not e_prev.Org:
                if not reg.fixUpperEdge:
                    self._finish_region(reg_prev)
                    break
                e = m.connect(e_prev.Lprev, e.Sym)
                self._fix_upper_edge(reg, e)
            if e_prev.Onext is not e:
                m.splice(e.Oprev, e)
                m.splice(e_prev, e)
            self._finish_region(reg_prev)
            e_prev = reg.eUp
            reg_prev = reg
        return e_prev

    def _add_right_edges(self, reg_up: Region, e_first, e_last, e_top_left, clean_up: bool) -> None:
        e = e_first
        while True:
            self._add_region_below(reg_up, e.Sym)
            e = e.Onext
            if e is e_last:
                break
        if e_top_left is None:
            e_top_left = below(reg_up).eUp.Rprev
        reg_prev = reg_up
        e_prev = e_top_left
        first_time = True
        while True:
            reg = below(reg_prev)
            e = reg.eUp.Sym
            if e.Org is not e_prev.Org:
                break
            if e.Onext is not e_prev:
                m.splice(e.Oprev, e)
                m.splice(e_prev.Oprev, e)
            reg.windingNumber = reg_prev.windingNumber - e.winding
            reg.inside = is_winding_inside(self.rule, reg.windingNumber)
            reg_prev.dirty = True
            if not first_time and self._check_for_right_splice(reg_prev):
                _add_winding(e, e_prev)
                self._delete_region(reg_prev)
                m.delete(e_prev)
            first_time = False
            reg_prev = reg
            e_prev = e
        reg_prev.dirty = True
        if clean_up:
            self._walk_dirty_regions(reg_prev)

    # -- combining vertices ----------------------------------------------------------------
    def _call_combine(self, isect, data: list, weights: list, needed: bool) -> None:
        isect.data = self.combine(tuple(isect.coords), data, weights, needed)

    def _splice_merge_vertices(self, e1, e2) -> None:
        data = [e1.Org.data, e2.Org.data, None, None]
        self._call_combine(e1.Org, data, [0.5, 0.5, 0.0, 0.0], False)
        m.splice(e1, e2)

    @staticmethod
    def _vertex_weights(isect, org, dst, coords: list) -> tuple:
        t1 = vert_l1_dist(org, isect)
        t2 = vert_l1_dist(dst, isect)
        w0 = _f32(0.5 * t2 / (t1 + t2))
        w1 = _f32(0.5 * t1 / (t1 + t2))
        for i in range(3):
            coords[i] += w0 * org.coords[i] + w1 * dst.coords[i]
        return w0, w1

    def _get_intersect_data(self, isect, org_up, dst_up, org_lo, dst_lo) -> None:
        data = [org_up.data, dst_up.data, org_lo.data, dst_lo.data]
        coords = [0.0, 0.0, 0.0]
        weights = list(self._vertex_weights(isect, org_up, dst_up, coords))
        weights += self._vertex_weights(isect, org_lo, dst_lo, coords)
        isect.coords = tuple(coords)
        self._call_combine(isect, data, weights, True)

    # -- keeping the dictionary's invariants -----------------------------------------------
    def _check_for_right_splice(self, reg_up: Region) -> bool:
        reg_lo = below(reg_up)
        e_up, e_lo = reg_up.eUp, reg_lo.eUp
        if vert_leq(e_up.Org, e_lo.Org):
            if edge_sign(e_lo.Dst, e_up.Org, e_lo.Org) > 0:
                return False
            if not vert_eq(e_up.Org, e_lo.Org):
                m.split_edge(e_lo.Sym)
                m.splice(e_up, e_lo.Oprev)
                reg_up.dirty = reg_lo.dirty = True
            elif e_up.Org is not e_lo.Org:
                self.pq.delete(e_up.Org.pqHandle)
                self._splice_merge_vertices(e_lo.Oprev, e_up)
        else:
            if edge_sign(e_up.Dst, e_lo.Org, e_up.Org) < 0:
                return False
            above(reg_up).dirty = reg_up.dirty = True
            m.split_edge(e_up.Sym)
            m.splice(e_lo.Oprev, e_up)
        return True

    def _check_for_left_splice(self, reg_up: Region) -> bool:
        reg_lo = below(reg_up)
        e_up, e_lo = reg_up.eUp, reg_lo.eUp
        if vert_leq(e_up.Dst, e_lo.Dst):
            if edge_sign(e_up.Dst, e_lo.Dst, e_up.Org) < 0:
                return False
            above(reg_up).dirty = reg_up.dirty = True
            e = m.split_edge(e_up)
            m.splice(e_lo.Sym, e)
            e.Lface.inside = reg_up.inside
        else:
            if edge_sign(e_lo.Dst, e_up.Dst, e_lo.Org) > 0:
                return False
            reg_up.dirty = reg_lo.dirty = True
            e = m.split_edge(e_lo)
            m.splice(e_up.Lnext, e_lo.Sym)
            e.Rface.inside = reg_up.inside
        return True

    def _check_for_intersect(self, reg_up: Region) -> bool:
        reg_lo = below(reg_up)
        e_up, e_lo = reg_up.eUp, reg_lo.eUp
        org_up, org_lo = e_up.Org, e_lo.Org
        dst_up, dst_lo = e_up.Dst, e_lo.Dst
        event = self.event
        if org_up is org_lo:
            return False
        t_min_up = min(org_up.t, dst_up.t)
        t_max_lo = max(org_lo.t, dst_lo.t)
        if t_min_up > t_max_lo:
            return False
        if vert_leq(org_up, org_lo):
            if edge_sign(dst_lo, org_up, org_lo) > 0:
                return False
        else:
            if edge_sign(dst_up, org_lo, org_up) < 0:
                return False
        isect = _Point()
        edge_intersect(dst_up, org_up, dst_lo, org_lo, isect)
        if vert_leq(isect, event):
            isect.s, isect.t = event.s, event.t
        org_min = org_up if vert_leq(org_up, org_lo) else org_lo
        if vert_leq(org_min, isect):
            isect.s, isect.t = org_min.s, org_min.t
        if vert_eq(isect, org_up) or vert_eq(isect, org_lo):
            self._check_for_right_splice(reg_up)
            return False
        if ((not vert_eq(dst_up, event) and edge_sign(dst_up, event, isect) >= 0)
                or (not vert_eq(dst_lo, event) and edge_sign(dst_lo, event, isect) <= 0)):
            if dst_lo is event:
                m.split_edge(e_up.Sym)
                m.splice(e_lo.Sym, e_up)
                reg_up = self._top_left_region(reg_up)
                e_up = below(reg_up).eUp
                self._finish_left_regions(below(reg_up), reg_lo)
                self._add_right_edges(reg_up, e_up.Oprev, e_up, e_up, True)
                return True
            if dst_up is event:
                m.split_edge(e_lo.Sym)
                m.splice(e_up.Lnext, e_lo.Oprev)
                reg_lo = reg_up
                reg_up = self._top_right_region(reg_up)
                e = below(reg_up).eUp.Rprev
                reg_lo.eUp = e_lo.Oprev
                e_lo = self._finish_left_regions(reg_lo, None)
                self._add_right_edges(reg_up, e_lo.Onext, e_up.Rprev, e, True)
                return True
            if edge_sign(dst_up, event, isect) >= 0:
                above(reg_up).dirty = reg_up.dirty = True
                m.split_edge(e_up.Sym)
                e_up.Org.s, e_up.Org.t = event.s, event.t
            if edge_sign(dst_lo, event, isect) <= 0:
                reg_up.dirty = reg_lo.dirty = True
                m.split_edge(e_lo.Sym)
                e_lo.Org.s, e_lo.Org.t = event.s, event.t
            return False
        m.split_edge(e_up.Sym)
        m.split_edge(e_lo.Sym)
        m.splice(e_lo.Oprev, e_up)
        e_up.Org.s, e_up.Org.t = isect.s, isect.t
        e_up.Org.pqHandle = self.pq.insert(e_up.Org)
        self._get_intersect_data(e_up.Org, org_up, dst_up, org_lo, dst_lo)
        above(reg_up).dirty = reg_up.dirty = reg_lo.dirty = True
        return False

    def _walk_dirty_regions(self, reg_up: Region) -> None:
        reg_lo = below(reg_up)
        while True:
            while reg_lo.dirty:
                reg_up = reg_lo
                reg_lo = below(reg_lo)
            if not reg_up.dirty:
                reg_lo = reg_up
                reg_up = above(reg_up)
                if reg_up is None or not reg_up.dirty:
                    return
            reg_up.dirty = False
            e_up, e_lo = reg_up.eUp, reg_lo.eUp
            if e_up.Dst is not e_lo.Dst:
                if self._check_for_left_splice(reg_up):
                    if reg_lo.fixUpperEdge:
                        self._delete_region(reg_lo)
                        m.delete(e_lo)
                        reg_lo = below(reg_up)
                        e_lo = reg_lo.eUp
                    elif reg_up.fixUpperEdge:
                        self._delete_region(reg_up)
                        m.delete(e_up)
                        reg_up = above(reg_lo)
                        e_up = reg_up.eUp
            if e_up.Org is not e_lo.Org:
                if (e_up.Dst is not e_lo.Dst and not reg_up.fixUpperEdge and not reg_lo.fixUpperEdge
                        and (e_up.Dst is self.event or e_lo.Dst is self.event)):
                    if self._check_for_intersect(reg_up):
                        return
                else:
                    self._check_for_right_splice(reg_up)
            if e_up.Org is e_lo.Org and e_up.Dst is e_lo.Dst:
                _add_winding(e_lo, e_up)
                self._delete_region(reg_up)
                m.delete(e_up)
                reg_up = above(reg_lo)

    # -- the events ------------------------------------------------------------------------
    def _connect_right_vertex(self, reg_up: Region, e_bottom_left) -> None:
        e_top_left = e_bottom_left.Onext
        reg_lo = below(reg_up)
        e_up, e_lo = reg_up.eUp, reg_lo.eUp
        degenerate = False
        if e_up.Dst is not e_lo.Dst:
            self._check_for_intersect(reg_up)
        if vert_eq(e_up.Org, self.event):
            m.splice(e_top_left.Oprev, e_up)
            reg_up = self._top_left_region(reg_up)
            e_top_left = below(reg_up).eUp
            self._finish_left_regions(below(reg_up), reg_lo)
            degenerate = True
        if vert_eq(e_lo.Org, self.event):
            m.splice(e_bottom_left, e_lo.Oprev)
            e_bottom_left = self._finish_left_regions(reg_lo, None)
            degenerate = True
        if degenerate:
            self._add_right_edges(reg_up, e_bottom_left.Onext, e_top_left, e_top_left, True)
            return
        e_new = e_lo.Oprev if vert_leq(e_lo.Org, e_up.Org) else e_up
        e_new = m.connect(e_bottom_left.Lprev, e_new)
        self._add_right_edges(reg_up, e_new, e_new.Onext, e_new.Onext, False)
        e_new.Sym.activeRegion.fixUpperEdge = True
        self._walk_dirty_regions(reg_up)

    def _connect_left_degenerate(self, reg_up: Region, v_event) -> None:
        e = reg_up.eUp
        if vert_eq(e.Org, v_event):
            self._splice_merge_vertices(e, v_event.anEdge)
            return
        if not vert_eq(e.Dst, v_event):
            m.split_edge(e.Sym)
            if reg_up.fixUpperEdge:
                m.delete(e.Onext)
                reg_up.fixUpperEdge = False
            m.splice(v_event.anEdge, e)
            self._sweep_event(v_event)
            return
        reg_up = self._top_right_region(reg_up)
        reg = below(reg_up)
        e_top_right = reg.eUp.Sym
        e_top_left = e_last = e_top_right.Onext
        if reg.fixUpperEdge:
            self._delete_region(reg)
            m.delete(e_top_right)
            e_top_right = e_top_left.Oprev
        m.splice(v_event.anEdge, e_top_right)
        if not edge_goes_left(e_top_left):
            e_top_left = None
        self._add_right_edges(reg_up, e_top_right.Onext, e_last, e_top_left, True)

    def _connect_left_vertex(self, v_event) -> None:
        probe = Region(v_event.anEdge.Sym)
        reg_up = self._search(probe).key
        reg_lo = below(reg_up)
        e_up, e_lo = reg_up.eUp, reg_lo.eUp
        if edge_sign(e_up.Dst, v_event, e_up.Org) == 0:
            self._connect_left_degenerate(reg_up, v_event)
            return
        reg = reg_up if vert_leq(e_lo.Dst, e_up.Dst) else reg_lo
        if reg_up.inside or reg.fixUpperEdge:
            if reg is reg_up:
                e_new = m.connect(v_event.anEdge.Sym, e_up.Lnext)
            else:
                e_new = m.connect(e_lo.Dnext, v_event.anEdge).Sym
            if reg.fixUpperEdge:
                self._fix_upper_edge(reg, e_new)
            else:
                self._compute_winding(self._add_region_below(reg_up, e_new))
            self._sweep_event(v_event)
        else:
            self._add_right_edges(reg_up, v_event.anEdge, v_event.anEdge, None, True)

    def _sweep_event(self, v_event) -> None:
        self.event = v_event
        e = v_event.anEdge
        while e.activeRegion is None:
            e = e.Onext
            if e is v_event.anEdge:
                self._connect_left_vertex(v_event)
                return
        reg_up = self._top_left_region(e.activeRegion)
        reg = below(reg_up)
        e_top_left = reg.eUp
        e_bottom_left = self._finish_left_regions(reg, None)
        if e_bottom_left.Onext is e_top_left:
            self._connect_right_vertex(reg_up, e_bottom_left)
        else:
            self._add_right_edges(reg_up, e_bottom_left.Onext, e_top_left, e_top_left, True)

    # -- set-up and the whole sweep ----------------------------------------------------------
    def _add_sentinel(self, t: float) -> None:
        e = m.make_edge(self.mesh)
        e.Org.s, e.Org.t = SENTINEL_COORD, t
        e.Dst.s, e.Dst.t = -SENTINEL_COORD, t
        self.event = e.Dst
        reg = Region(e)
        reg.sentinel = True
        reg.nodeUp = self._insert_before(self.head, reg)

    def _remove_degenerate_edges(self) -> None:
        e_head = self.mesh.eHead
        e = e_head.next
        while e is not e_head:
            e_next = e.next
            e_lnext = e.Lnext
            if vert_eq(e.Org, e.Dst) and e.Lnext.Lnext is not e:
                self._splice_merge_vertices(e_lnext, e)
                m.delete(e)
                e = e_lnext
                e_lnext = e.Lnext
            if e_lnext.Lnext is e:
                if e_lnext is not e:
                    if e_lnext is e_next or e_lnext is e_next.Sym:
                        e_next = e_next.next
                    m.delete(e_lnext)
                if e is e_next or e is e_next.Sym:
                    e_next = e_next.next
                m.delete(e)
            e = e_next

    def _remove_degenerate_faces(self) -> None:
        f_head = self.mesh.fHead
        f = f_head.next
        while f is not f_head:
            f_next = f.next
            e = f.anEdge
            if e.Lnext.Lnext is e:
                _add_winding(e.Onext, e)
                m.delete(e)
            f = f_next

    def compute_interior(self) -> None:
        self._remove_degenerate_edges()
        pq = self.pq = PriorityQueue()
        for v in self.mesh.vertices():
            v.pqHandle = pq.insert(v)
        pq.init()
        self._add_sentinel(-SENTINEL_COORD)
        self._add_sentinel(SENTINEL_COORD)
        while True:
            v = pq.extract_min()
            if v is None:
                break
            while True:
                v_next = pq.minimum()
                if v_next is None or not vert_eq(v_next, v):
                    break
                v_next = pq.extract_min()
                self._splice_merge_vertices(v.anEdge, v_next.anEdge)
            self._sweep_event(v)
        while self.head.next.key is not None:
            self._delete_region(self.head.next.key)
        self._remove_degenerate_faces()


def _add_winding(e_dst, e_src) -> None:
    e_dst.winding += e_src.winding
    e_dst.Sym.winding += e_src.Sym.winding
