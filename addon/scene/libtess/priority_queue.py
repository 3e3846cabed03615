"""libtess's event queue (``priorityq.c``, ``priorityq-heap.c``): the initial vertices in an
array sorted once by libtess's own randomised quicksort (its seed, its partitioning), the
vertices made later (crossings) in a binary heap; ties between equal keys fall as in GLU 9.
Keys are vertices, ordered by ``vert_leq``; handles >= 0 are the heap's, < 0 the array's."""
from __future__ import annotations

from .geom import vert_leq

_MASK = (1 << 64) - 1          # libtess's seed is an unsigned long (64 bits here)


class _Heap:
    def __init__(self) -> None:
        self.size = 0
        self.nodes = [0, 1]              # position -> handle (nodes[1] = 1: Minimum() is None)
        self.keys = [None, None]         # handle -> key
        self.positions = [0, 0]          # handle -> position (or the next free handle)
        self.free_list = 0
        self.initialized = False

    def _float_down(self, curr: int) -> None:
        n, keys, pos = self.nodes, self.keys, self.positions
        h_curr = n[curr]
        while True:
            child = curr << 1
            if child < self.size and vert_leq(keys[n[child + 1]], keys[n[child]]):
                child += 1
            if child > self.size or vert_leq(keys[h_curr], keys[n[child]]):
                n[curr] = h_curr
                pos[h_curr] = curr
                break
            h_child = n[child]
            n[curr] = h_child
            pos[h_child] = curr
            curr = child

    def _float_up(self, curr: int) -> None:
        n, keys, pos = self.nodes, self.keys, self.positions
        h_curr = n[curr]
        while True:
            parent = curr >> 1
            h_parent = n[parent]
            if parent == 0 or vert_leq(keys[h_parent], keys[h_curr]):
                n[curr] = h_curr
                pos[h_curr] = curr
                break
            n[curr] = h_parent
            pos[h_parent] = curr
            curr = parent

    def init(self) -> None:
        for i in range(self.size, 0, -1):
            self._float_down(i)
        self.initialized = True

    def _grow(self, count: int) -> None:
        while len(self.nodes) <= count:
            self.nodes.append(0)
        while len(self.keys) <= count:
            self.keys.append(None)
            self.positions.append(0)

    def insert(self, key) -> int:
        self.size += 1
        curr = self.size
        self._grow(curr + 1)
        if self.free_list == 0:
            handle = curr
        else:
            handle = self.free_list
            self.free_list = self.positions[handle]
        self.nodes[curr] = handle
        self.positions[handle] = curr
        self.keys[handle] = key
        if self.initialized:
            self._float_up(curr)
        return handle

    def minimum(self):
        return self.keys[self.nodes[1]]

    def is_empty(self) -> bool:
        return self.size == 0

    def extract_min(self):
        n, keys, pos = self.nodes, self.keys, self.positions
        h_min = n[1]
        minimum = keys[h_min]
        if self.size > 0:
            n[1] = n[self.size]
            pos[n[1]] = 1
            keys[h_min] = None
            pos[h_min] = self.free_list
            self.free_list = h_min
            self.size -= 1
            if self.size > 0:
                self._float_down(1)
        return minimum

    def delete(self, h_curr: int) -> None:
        n, keys, pos = self.nodes, self.keys, self.positions
        curr = pos[h_curr]
        n[curr] = n[self.size]
        pos[n[curr]] = curr
        self.size -= 1
        if curr <= self.size:
            if curr <= 1 or vert_leq(keys[n[curr >> 1]], keys[n[curr]]):
                self._float_down(curr)
            else:
                self._float_up(curr)
        keys[h_curr] = None
        pos[h_curr] = self.free_list
        self.free_list = h_curr


class PriorityQueue:
    def __init__(self) -> None:
        self.heap = _Heap()
        self.keys: list = []             # insertion order; None once deleted
        self.order: list = []            # indices into keys, sorted descending
        self.size = 0
        self.initialized = False

    def insert(self, key) -> int:
        if self.initialized:
            return self.heap.insert(key)
        self.keys.append(key)
        self.size += 1
        return -len(self.keys)

    def init(self) -> None:
        keys = self.keys
        order = list(range(len(keys)))

        def lt(x, y):
            return not vert_leq(keys[y], keys[x])

        def gt(x, y):
            return not vert_leq(keys[x], keys[y])

        seed = 2016473283
        stack = [(0, len(order) - 1)]
        while stack:
            p, r = stack.pop()
            while r > p + 10:
                seed = (seed * 1539415821 + 1) & _MASK
                i = p + seed % (r - p + 1)
                piv = order[i]
                order[i] = order[p]
                order[p] = piv
                i, j = p - 1, r + 1
                while True:
                    i += 1
                    while gt(order[i], piv):
                        i += 1
                    j -= 1
                    while lt(order[j], piv):
                        j -= 1
                    order[i], order[j] = order[j], order[i]
                    if not i < j:
                        break
                order[i], order[j] = order[j], order[i]          # undo the last swap
                if i - p < r - j:
                    stack.append((j + 1, r))
                    r = i - 1
                else:
                    stack.append((p, i - 1))
                    p = j + 1
            for i in range(p + 1, r + 1):                         # insertion sort of short runs
                piv = order[i]
                j = i
                while j > p and lt(order[j - 1], piv):
                    order[j] = order[j - 1]
                    j -= 1
                order[j] = piv
        self.order = order
        self.initialized = True
        self.heap.init()

    def _sort_key(self, position: int):
        return self.keys[self.order[position]]

    def is_empty(self) -> bool:
        return self.size == 0 and self.heap.is_empty()

    def minimum(self):
        if self.size == 0:
            return self.heap.minimum()
        sort_min = self._sort_key(self.size - 1)
        if not self.heap.is_empty():
            heap_min = self.heap.minimum()
            if vert_leq(heap_min, sort_min):
                return heap_min
        return sort_min

    def extract_min(self):
        if self.size == 0:
            return self.heap.extract_min()
        sort_min = self._sort_key(self.size - 1)
        if not self.heap.is_empty():
            heap_min = self.heap.minimum()
            if vert_leq(heap_min, sort_min):
                return self.heap.extract_min()
        while True:
            self.size -= 1
            if not (self.size > 0 and self._sort_key(self.size - 1) is None):
                break
        return sort_min

    def delete(self, handle: int) -> None:
        if handle >= 0:
            self.heap.delete(handle)
            return
        self.keys[-(handle + 1)] = None
        while self.size > 0 and self._sort_key(self.size - 1) is None:
            self.size -= 1
