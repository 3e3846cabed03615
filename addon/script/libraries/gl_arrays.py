"""GL 1.1 vertex arrays: the client state, glVertexPointer / glNormalPointer /
glColorPointer, glInterleavedArrays, glArrayElement, glDrawArrays, glDrawElements,
glDrawRangeElements, glPushClientAttrib / glPopClientAttrib and glGetPointerv.

Memory: a pointer names a script array (``memory.Ptr``); GL reads it at draw time, by
bytes: element ``i``'s component ``c`` lies ``i * stride + c * sizeof(type)`` bytes
after the pointer. Those bytes are mapped onto the interpreter's slots: in a block
whose slots all have one size (``Ptr.unit``; memory from malloc holds one value a
slot, of the type GL reads) a stride must be a whole number of elements, and in a
struct of mixed sizes (a ``LaidOutBlock``) each component must start a member of
the type's size. What the memory model cannot express (a stride inside an element,
bytes of a float read as GL_UNSIGNED_BYTE...) is a ScriptError naming the call.

What the draws do, as Mesa 22.3 does it (measured with llvmpipe; tests/test_vertex_arrays
pins every point):

* glArrayElement(i) is the immediate-mode calls it stands for (glColor*v, glNormal3*v,
  glVertex*v, in that order), so it sets the current colour and normal, and converts
  integers as those calls do;
* glDrawArrays and glDrawElements outside a display list draw one primitive from the
  arrays through the vertex fetch, whose integer → float mapping differs from
  immediate mode's: x · (1 / max) in float32 for bytes, shorts and signed ints (≥ -1),
  the top 23 bits for unsigned ints; they leave the current colour and normal (and
  so the colour-material-tracked material) as they were; with GL_VERTEX_ARRAY
  disabled they still draw, every vertex at the object-space origin;
* in a display list they are compiled as the glArrayElement calls (dereferenced at
  compile time, immediate-mode conversions): the execution of GL_COMPILE_AND_EXECUTE
  sets the current colour and normal as those calls would; a run of the list leaves
  them as they were where Mesa's node of vertex data ends with an array draw (see
  ``finish_list``), and later vertices of the same node inherit the draw's last
  attributes; with GL_VERTEX_ARRAY disabled nothing is compiled; their argument
  errors are compiled too (mode, then count, then type) and raised when the list runs;
* GL_QUADS from glDrawElements, and from any display list, are rasterised along
  another diagonal than glBegin's and glDrawArrays' (see ``draw``);
* pointer, client-state and client-attribute calls are never compiled (GL executes
  them at once), and between glBegin and glEnd they are GL_INVALID_OPERATION, as are
  the draws; argument errors (Mesa's order: stride, type, size; count, mode, type)
  record GL's error and change nothing, except that Mesa 22.3 keeps a pointer call's
  array despite a negative stride (its GL_INVALID_VALUE recorded) when the rest is
  valid: so does the importer, and a draw from such an array is a ScriptError.

Refused with a ScriptError: the texture formats of glInterleavedArrays and the
texture-coordinate array (textures are refused), array types Mesa accepts but the
importer does not model (half floats, packed 2_10_10_10, GL_BGRA colours), the
geometry-shader primitive modes, a draw between glBegin and glEnd while a display
list is compiled (Mesa compiles it as a primitive of its own and the glEnd as an
error), glDrawRangeElements' indices outside its range (undefined in GL), and draws
beyond ``MAX_DRAW_VERTICES``. Ignored with a warning: the colour-index and edge-flag
arrays (glIndexPointer, glEdgeFlagPointer and their client states), which change
nothing filled and RGBA.
"""
from __future__ import annotations

from dataclasses import dataclass, replace
from operator import itemgetter
from typing import Callable

import numpy as np

from ...gl.enums import (GL_INVALID_ENUM, GL_INVALID_VALUE, GL_POINTS, GL_POLYGON, GL_QUADS,
                         GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW, GL_TRIANGLES)
from .gl_entry_points import TEXTURES
from .gl_values import COMPONENT_TO_FLOAT, round3, round4
from ..runtime.interface import ScriptError
from ..runtime.memory import Ptr

# Component types (values of <GL/gl.h>): name, bytes, kind (s signed, u unsigned, f float), suffix.
GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT = 0x1400, 0x1401, 0x1402, 0x1403
GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE = 0x1404, 0x1405, 0x1406, 0x140A
TYPES = {GL_BYTE: ("GL_BYTE", 1, "s", "b"), GL_UNSIGNED_BYTE: ("GL_UNSIGNED_BYTE", 1, "u", "ub"),
         GL_SHORT: ("GL_SHORT", 2, "s", "s"), GL_UNSIGNED_SHORT: ("GL_UNSIGNED_SHORT", 2, "u", "us"),
         GL_INT: ("GL_INT", 4, "s", "i"), GL_UNSIGNED_INT: ("GL_UNSIGNED_INT", 4, "u", "ui"),
         GL_FLOAT: ("GL_FLOAT", 4, "f", "f"), GL_DOUBLE: ("GL_DOUBLE", 8, "f", "d")}
# Types Mesa accepts for these arrays that the importer does not model.
UNMODELLED_TYPES = {0x140B: "GL_HALF_FLOAT", 0x8D9F: "GL_INT_2_10_10_10_REV",
                    0x8368: "GL_UNSIGNED_INT_2_10_10_10_REV"}
GL_BGRA = 0x80E1

# Client-state capabilities.
GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY = 0x8074, 0x8075, 0x8076
GL_INDEX_ARRAY, GL_TEXTURE_COORD_ARRAY, GL_EDGE_FLAG_ARRAY = 0x8077, 0x8078, 0x8079
CLIENT_CAPABILITIES = {GL_VERTEX_ARRAY: "GL_VERTEX_ARRAY", GL_NORMAL_ARRAY: "GL_NORMAL_ARRAY",
                       GL_COLOR_ARRAY: "GL_COLOR_ARRAY", GL_INDEX_ARRAY: "GL_INDEX_ARRAY",
                       GL_TEXTURE_COORD_ARRAY: "GL_TEXTURE_COORD_ARRAY", GL_EDGE_FLAG_ARRAY: "GL_EDGE_FLAG_ARRAY"}
UNMODELLED_CLIENT_CAPABILITIES = {0x845E: "GL_SECONDARY_COLOR_ARRAY", 0x8457: "GL_FOG_COORD_ARRAY"}

# glInterleavedArrays: format -> (name, colour (size, type) or None, normal?, vertex size,
# colour, normal and vertex byte offsets, element size), GL 1.1 table 2.5.
INTERLEAVED_FORMATS = {
    0x2A20: ("GL_V2F", None, False, 2, 0, 0, 0, 8),
    0x2A21: ("GL_V3F", None, False, 3, 0, 0, 0, 12),
    0x2A22: ("GL_C4UB_V2F", (4, GL_UNSIGNED_BYTE), False, 2, 0, 0, 4, 12),
    0x2A23: ("GL_C4UB_V3F", (4, GL_UNSIGNED_BYTE), False, 3, 0, 0, 4, 16),
    0x2A24: ("GL_C3F_V3F", (3, GL_FLOAT), False, 3, 0, 0, 12, 24),
    0x2A25: ("GL_N3F_V3F", None, True, 3, 0, 0, 12, 24),
    0x2A26: ("GL_C4F_N3F_V3F", (4, GL_FLOAT), True, 3, 0, 16, 28, 40),
}
TEXTURED_INTERLEAVED_FORMATS = {0x2A27: "GL_T2F_V3F", 0x2A28: "GL_T4F_V4F", 0x2A29: "GL_T2F_C4UB_V3F",
                                0x2A2A: "GL_T2F_C3F_V3F", 0x2A2B: "GL_T2F_N3F_V3F",
                                0x2A2C: "GL_T2F_C4F_N3F_V3F", 0x2A2D: "GL_T4F_C4F_N3F_V4F"}

# glDrawElements' index types, glPushClientAttrib's bits and stack, glGetPointerv's names.
INDEX_TYPES = (GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT)
GL_CLIENT_VERTEX_ARRAY_BIT = 0x2
MAX_CLIENT_ATTRIB_STACK_DEPTH = 16        # Mesa's
POINTER_NAMES = {0x808E: "vertex", 0x808F: "normal", 0x8090: "color"}
NULL_POINTER_NAMES = {0x8091, 0x8092, 0x8093, 0x0DF0, 0x0DF3}   # index, texcoord, edge flag, feedback, selection
# Geometry-shader modes (lines/triangles with adjacency, patches): Mesa takes them, the importer does not.
UNMODELLED_MODES = {0xA: "GL_LINES_ADJACENCY", 0xB: "GL_LINE_STRIP_ADJACENCY", 0xC: "GL_TRIANGLES_ADJACENCY",
                    0xD: "GL_TRIANGLE_STRIP_ADJACENCY", 0xE: "GL_PATCHES"}
MAX_DRAW_VERTICES = 1 << 22               # one draw call, beyond which the importer refuses

_F32 = np.float32


@dataclass(frozen=True)
class ClientArray:
    """One array's client state: GL's defaults until a pointer call."""
    size: int
    type: int = GL_FLOAT
    stride: int = 0           # as given (0: tightly packed)
    pointer: object = None    # a memory.Ptr, or whatever the script passed
    byte_offset: int = 0      # bytes after ``pointer`` (glInterleavedArrays' members)
    enabled: bool = False


def _default_arrays() -> dict[str, ClientArray]:
    return {"vertex": ClientArray(4), "normal": ClientArray(3), "color": ClientArray(4)}


# ---- reading script memory by bytes ------------------------------------------------------

def _read_components(function: str, what: str, array: ClientArray, indices) -> list[np.ndarray]:
    """The components of the array's elements ``indices`` (a range or a list), one array
    per component, as C holds them, reinterpreted as the array's GL type."""
    name, width, kind, _ = TYPES[array.type]
    pointer = array.pointer
    if type(pointer) is not Ptr:
        where = "the indices pointer" if what == "index" else f"the {what} array's pointer"
        if pointer is None:
            raise ScriptError(f"{function}: {where} is NULL")
        raise ScriptError(f"{function}: {where} does not point into script memory ({pointer!r})")
    size = array.size
    if array.stride < 0:
        raise ScriptError(f"{function}: the {what} array keeps the negative stride {array.stride} of its pointer "
                          f"call (Mesa records GL_INVALID_VALUE but keeps the array, and then reads memory before "
                          f"the pointer); the importer does not draw from it")
    stride = array.stride or size * width
    mem = pointer.mem
    layout = getattr(mem, "layout", None)
    if layout is None:
        unit = pointer.unit
        element = width if unit == 1 else unit        # malloc'd memory: one value a slot
        if element != int(element):
            raise ScriptError(f"{function}: the {what} array points into a struct whose members differ in size "
                              f"and whose byte layout the interpreter does not know here (a struct passed by "
                              f"value?): point it into a variable or array of the struct")
        element = int(element)
        if element != width:
            raise ScriptError(f"{function}: the {what} array is read as {name} ({width}-byte components) from an "
                              f"array of {element}-byte elements: the interpreter keeps each element as one value "
                              f"and cannot reinterpret its bytes")
        if stride % element or array.byte_offset % element:
            raise ScriptError(f"{function}: the {what} array's stride of {stride} bytes (offset "
                              f"{array.byte_offset}) is not a whole number of its {element}-byte elements; the "
                              f"interpreter cannot address bytes inside an element")
        start = pointer.off + array.byte_offset // element
        step = stride // element
        starts = None
    else:
        base = layout.byte_of(pointer.off) + array.byte_offset
        starts = []
        for c in range(size):
            slot = layout.slot_at(base + c * width)
            if slot is None or layout.slot_size(slot) != width or (c and slot != starts[-1] + 1):
                raise ScriptError(f"{function}: component {c} of the {what} array's first element lies at byte "
                                  f"{base + c * width} of a struct laid out as {_describe(layout)}: not a "
                                  f"{width}-byte member where {name} needs one")
            starts.append(slot)
        start = starts[0]
        if stride % layout.size == 0:
            step = stride // layout.size * len(layout.offsets)
            starts = None
        else:
            step = None
    columns = _gather(function, what, mem, start, step, size, indices, layout,
                      base if starts is not None else 0, stride, width, name)
    return [_reinterpret(function, what, column, kind, width, name) for column in columns]


def _describe(layout) -> str:
    return "{" + ", ".join(f"{size} bytes at {offset}" for offset, size in zip(layout.offsets, layout.sizes)) \
        + f"}} of {layout.size} bytes"


def _take(mem: list, slots: np.ndarray) -> list:
    """``mem[s]`` for each slot, gathered at C speed."""
    if len(slots) == 1:
        return [mem[int(slots[0])]]
    return list(itemgetter(*slots.tolist())(mem))


def _gather(function, what, mem, start, step, size, indices, layout, base, stride, width, name) -> list:
    """The slots' values: one list per component, one value per index."""
    length = len(mem)
    count = len(indices)
    if count == 0:
        return [[] for _ in range(size)]
    if step is not None:
        if isinstance(indices, range) and indices.step == 1:
            first = start + indices.start * step
            last = first + (count - 1) * step + size - 1
            if first < 0 or last >= length:
                _out_of_bounds(function, what, indices.start if first < 0 else indices[-1], length)
            return [mem[first + c:last + 1:step] for c in range(size)]
        index = np.asarray(indices, dtype=np.int64)
        slots = start + index * step
        outside = (slots < 0) | (slots + size > length)
        if outside.any():
            _out_of_bounds(function, what, int(index[np.argmax(outside)]), length)
        return [_take(mem, slots + c) for c in range(size)]
    firsts = []     # a stride that is not a whole number of struct elements: each element mapped anew
    for i in indices:
        first = layout.slot_at(base + i * stride)
        if first is None or layout.slot_size(first) != width or any(
                layout.slot_at(base + i * stride + c * width) != first + c for c in range(1, size)):
            raise ScriptError(f"{function}: element {i} of the {what} array lies at byte {base + i * stride} of a "
                              f"struct laid out as {_describe(layout)}: not {size} {width}-byte members where "
                              f"{name} needs them (is the stride the struct's size?)")
        if first < 0 or first + size > length:
            _out_of_bounds(function, what, i, length)
        firsts.append(first)
    slots = np.asarray(firsts, dtype=np.int64)
    return [_take(mem, slots + c) for c in range(size)]


def _out_of_bounds(function: str, what: str, index: int, length: int):
    raise ScriptError(f"{function}: element {index} of the {what} array lies outside its script array "
                      f"(an array of {length} elements)")


def _reinterpret(function: str, what: str, column: list, kind: str, width: int, name: str) -> np.ndarray:
    """A component's values as the GL type reads them: float64, or int64 reinterpreted to
    the type's width and signedness (C's conversion between integers of one size)."""
    wanted = float if kind == "f" else int
    if not set(map(type, column)) <= {wanted}:
        value = next(v for v in column if type(v) is not wanted)
        need = "a floating-point value" if kind == "f" else "an integer"
        raise ScriptError(f"{function}: the {what} array holds {value!r} where {name} needs {need} "
                          f"(is it an array of the type the call names?)")
    if kind == "f":
        return np.asarray(column, dtype=np.float64)
    mask = (1 << (width * 8)) - 1
    try:
        values = np.asarray(column, dtype=np.int64) & mask
    except OverflowError:               # a 64-bit value left in malloc'd memory
        values = np.asarray([value & mask for value in column], dtype=np.int64)
    if kind == "s":
        sign = 1 << (width * 8 - 1)
        values = (values ^ sign) - sign
    return values


# ---- GL's conversions -----------------------------------------------------------------------

def _fetch_normalized(values: np.ndarray, gl_type: int) -> np.ndarray:
    """Mesa's (llvmpipe's) vertex fetch of normalized integers, float32 throughout."""
    _, width, kind, _ = TYPES[gl_type]
    bits = width * 8
    if kind == "u" and bits == 32:
        return (_F32(values >> 9) * _F32(1.0 / ((1 << 23) - 1))).astype(np.float64)
    scale = _F32(1.0 / ((1 << (bits - 1)) - 1 if kind == "s" else (1 << bits) - 1))
    converted = values.astype(np.float32) * scale
    if kind == "s":
        converted = np.maximum(converted, _F32(-1.0))
    return converted.astype(np.float64)


def convert_columns(attribute: str, columns: list[np.ndarray], gl_type: int, immediate: bool) -> list:
    """The values each element gives its vertex, one row per element: positions
    (x, y, z, w), normals (x, y, z) or colours (r, g, b, a). ``immediate``: as
    glArrayElement's calls convert them (also in display lists); else as the vertex
    fetch of glDrawArrays/glDrawElements."""
    count = len(columns[0])
    if count == 0:
        return []
    size = len(columns)
    _, _, kind, suffix = TYPES[gl_type]
    if attribute == "vertex":           # glVertex*v's float(v); glEnd rounds to float32, as the fetch does
        pad = [[0.0] * count, [1.0] * count][size - 2:] if size < 4 else []
        return list(zip(*[column.astype(np.float64).tolist() for column in columns], *pad))
    if kind == "f":
        if immediate:                   # glNormal3*v's and glColor*v's float32 rounding
            rows = zip(*(column.tolist() for column in columns))
            if attribute == "normal":
                return [round3(*row) for row in rows]
            return [round4(*row) if size == 4 else round4(*row, 1.0) for row in rows]
        with np.errstate(over="ignore"):
            values = [column.astype(np.float32).astype(np.float64) for column in columns]
    elif immediate:
        convert = COMPONENT_TO_FLOAT[suffix]
        values = [np.fromiter(map(convert, column.tolist()), dtype=np.float64, count=count) for column in columns]
    else:
        values = [_fetch_normalized(column, gl_type) for column in columns]
    values = [value.tolist() for value in values]
    if attribute == "color" and size == 3:
        values.append([1.0] * count)
    return list(zip(*values))


# ---- the entry points ----------------------------------------------------------------------

class VertexArrays:
    """The vertex-array entry points of one ``GLLibrary``."""

    def __init__(self, library) -> None:
        self.library = library
        self.state, self.lists, self.context = library.state, library.lists, library.context
        self.arrays = _default_arrays()
        self.other_enabled: set[int] = set()      # index and edge-flag arrays: tracked, no effect
        self._stack: list[tuple[int, dict | None, set | None]] = []
        self._list_has_draws = False              # the list being compiled holds a compiled draw
        self._noted: list[tuple] = []             # current values noted before a list's vertex node

    def functions(self) -> dict[str, Callable]:
        # glTexCoordPointer, glIndexPointer and glEdgeFlagPointer are answered by their class
        # (gl_classification: refused with the textures, ignored with a warning).
        return {
            "glVertexPointer": lambda size, kind, stride, pointer:
                self.set_pointer("glVertexPointer", "vertex", size, kind, stride, pointer),
            "glNormalPointer": lambda kind, stride, pointer:
                self.set_pointer("glNormalPointer", "normal", 3, kind, stride, pointer),
            "glColorPointer": lambda size, kind, stride, pointer:
                self.set_pointer("glColorPointer", "color", size, kind, stride, pointer),
            "glEnableClientState": lambda cap: self.client_state("glEnableClientState", cap, True),
            "glDisableClientState": lambda cap: self.client_state("glDisableClientState", cap, False),
            "glInterleavedArrays": self.interleaved,
            "glArrayElement": self.array_element,
            "glDrawArrays": self.draw_arrays,
            "glDrawElements": lambda mode, count, kind, indices:
                self.draw_elements("glDrawElements", mode, count, kind, indices),
            "glDrawRangeElements": self.draw_range_elements,
            "glPushClientAttrib": self.push,
            "glPopClientAttrib": self.pop,
            "glGetPointerv": self.get_pointer,
        }

    # -- client state (never compiled into lists) --------------------------------------------
    def _outside_begin_end(self, function: str) -> bool:
        return self.state._outside_begin_end(function)

    def set_pointer(self, function: str, which: str, size: int, kind: int, stride: int, pointer) -> None:
        state = self.state
        if not self._outside_begin_end(function):
            return
        if stride < 0:     # Mesa 22.3 records the error, then goes on and keeps the array if all else is valid
            state._error(GL_INVALID_VALUE, function, f"negative stride {stride} (Mesa keeps the array "
                                                     f"nevertheless)")
        legal = {"vertex": (GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE),
                 "normal": (GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE)}.get(which, tuple(TYPES))
        if kind in UNMODELLED_TYPES:
            raise ScriptError(f"{function}({UNMODELLED_TYPES[kind]}): this array type is not modelled by the "
                              f"importer (use GL_FLOAT, GL_DOUBLE or an integer type)")
        if kind not in legal:
            state._error(GL_INVALID_ENUM, function, f"invalid type {kind:#x}")
            return
        if which == "color" and size == GL_BGRA:
            raise ScriptError(f"{function}: GL_BGRA colours are not modelled by the importer (use size 3 or 4)")
        sizes = {"vertex": (2, 3, 4), "normal": (3,), "color": (3, 4)}[which]
        if size not in sizes:
            state._error(GL_INVALID_VALUE, function, f"invalid size {size}")
            return
        self.arrays[which] = replace(self.arrays[which], size=size, type=kind, stride=stride,
                                     pointer=pointer, byte_offset=0)

    def client_state(self, function: str, cap: int, on: bool) -> None:
        if cap in UNMODELLED_CLIENT_CAPABILITIES:
            raise ScriptError(f"{function}({UNMODELLED_CLIENT_CAPABILITIES[cap]}): this array is not modelled "
                              f"by the importer")
        if cap == GL_TEXTURE_COORD_ARRAY and on:
            raise ScriptError(f"{function}(GL_TEXTURE_COORD_ARRAY): {TEXTURES}")
        if not self._outside_begin_end(function):
            return
        which = {GL_VERTEX_ARRAY: "vertex", GL_NORMAL_ARRAY: "normal", GL_COLOR_ARRAY: "color"}.get(cap)
        if which is not None:
            self.arrays[which] = replace(self.arrays[which], enabled=on)
        elif cap in CLIENT_CAPABILITIES:
            if on and cap != GL_TEXTURE_COORD_ARRAY:
                self.library.warn_once(f"{function}({CLIENT_CAPABILITIES[cap]}) ignored: that array changes "
                                       f"neither lighting nor filled geometry")
            (self.other_enabled.add if on else self.other_enabled.discard)(cap)
        else:
            self.state._error(GL_INVALID_ENUM, function, f"invalid client capability {cap:#x}")

    def is_enabled(self, cap: int) -> bool | None:
        """glIsEnabled for a client capability; None for any other."""
        which = {GL_VERTEX_ARRAY: "vertex", GL_NORMAL_ARRAY: "normal", GL_COLOR_ARRAY: "color"}.get(cap)
        if which is not None:
            return self.arrays[which].enabled
        if cap in CLIENT_CAPABILITIES:
            return cap in self.other_enabled
        return None

    def interleaved(self, format: int, stride: int, pointer) -> None:
        function, state = "glInterleavedArrays", self.state
        if not self._outside_begin_end(function):
            return
        if stride < 0:
            state._error(GL_INVALID_VALUE, function, f"negative stride {stride}")
            return
        if format in TEXTURED_INTERLEAVED_FORMATS:
            raise ScriptError(f"{function}({TEXTURED_INTERLEAVED_FORMATS[format]}): {TEXTURES} (use a format "
                              f"without T2F/T4F)")
        spec = INTERLEAVED_FORMATS.get(format)
        if spec is None:
            state._error(GL_INVALID_ENUM, function, f"invalid format {format:#x}")
            return
        _, colour, normal, vertex_size, colour_offset, normal_offset, vertex_offset, element = spec
        stride = stride or element
        arrays = self.arrays
        self.other_enabled.clear()        # edge flags, indices and texture coordinates off
        if colour is not None:
            arrays["color"] = ClientArray(colour[0], colour[1], stride, pointer, colour_offset, True)
        else:
            arrays["color"] = replace(arrays["color"], enabled=False)
        if normal:
            arrays["normal"] = ClientArray(3, GL_FLOAT, stride, pointer, normal_offset, True)
        else:
            arrays["normal"] = replace(arrays["normal"], enabled=False)
        arrays["vertex"] = ClientArray(vertex_size, GL_FLOAT, stride, pointer, vertex_offset, True)

    def push(self, mask: int) -> None:
        state = self.state
        if not self._outside_begin_end("glPushClientAttrib"):
            return
        if len(self._stack) >= MAX_CLIENT_ATTRIB_STACK_DEPTH:
            state._error(GL_STACK_OVERFLOW, "glPushClientAttrib",
                         f"client attribute stack is full ({MAX_CLIENT_ATTRIB_STACK_DEPTH} deep)")
            return
        if mask & GL_CLIENT_VERTEX_ARRAY_BIT:
            self._stack.append((mask, dict(self.arrays), set(self.other_enabled)))
        else:
            self._stack.append((mask, None, None))     # the pixel-store group: nothing modelled

    def pop(self) -> None:
        state = self.state
        if not self._outside_begin_end("glPopClientAttrib"):
            return
        if not self._stack:
            state._error(GL_STACK_UNDERFLOW, "glPopClientAttrib", "client attribute stack is empty")
            return
        _, arrays, other = self._stack.pop()
        if arrays is not None:
            self.arrays, self.other_enabled = arrays, other

    @property
    def stack_depth(self) -> int:
        return len(self._stack)

    def get_pointer(self, pname: int, params) -> None:
        which = POINTER_NAMES.get(pname)
        if which is None and pname not in NULL_POINTER_NAMES:
            self.state._error(GL_INVALID_ENUM, "glGetPointerv", f"invalid name {pname:#x}")
            return
        value = None
        if which is not None:
            array = self.arrays[which]
            value = array.pointer
            if array.byte_offset:
                value = _offset_pointer(array)
        self.library.store("glGetPointerv", params, [value])

    def query(self, pname: int) -> list[tuple[float, str]] | None:
        """glGet's values for the client state, or None for another parameter."""
        arrays = self.arrays
        table = {
            0x807A: lambda: [(arrays["vertex"].size, "int")], 0x807B: lambda: [(arrays["vertex"].type, "int")],
            0x807C: lambda: [(arrays["vertex"].stride, "int")], 0x807E: lambda: [(arrays["normal"].type, "int")],
            0x807F: lambda: [(arrays["normal"].stride, "int")], 0x8081: lambda: [(arrays["color"].size, "int")],
            0x8082: lambda: [(arrays["color"].type, "int")], 0x8083: lambda: [(arrays["color"].stride, "int")],
            0x0BB1: lambda: [(len(self._stack), "int")],                      # GL_CLIENT_ATTRIB_STACK_DEPTH
            0x0D3B: lambda: [(MAX_CLIENT_ATTRIB_STACK_DEPTH, "int")],         # GL_MAX_CLIENT_ATTRIB_STACK_DEPTH
        }
        if pname in CLIENT_CAPABILITIES:
            return [(int(self.is_enabled(pname)), "bool")]
        produce = table.get(pname)
        return None if produce is None else produce()

    # -- drawing -------------------------------------------------------------------------------
    def _mode_refusal(self, function: str, mode: int) -> None:
        if mode in UNMODELLED_MODES:
            raise ScriptError(f"{function}({UNMODELLED_MODES[mode]}): geometry-shader primitives are not "
                              f"modelled by the importer")

    def _compiling(self, function: str) -> bool:
        """Whether a display list is being compiled (the draw is then compiled, not run)."""
        lists = self.lists
        if lists.recording is None:
            return False
        if self.library.drawing.compile_begin_open:
            raise ScriptError(f"{function} between glBegin and glEnd while a display list is compiled: Mesa "
                              f"compiles it as a primitive of its own and the glEnd as an error; not modelled")
        return True

    def _compile_error(self, code: int, function: str, message: str) -> None:
        """An argument error compiled into the list: raised when the list runs (and now, for
        GL_COMPILE_AND_EXECUTE), as Mesa's display lists do."""
        self.library.emit(self.state._error, code, function, message)

    def draw_arrays(self, mode: int, first: int, count: int) -> None:
        function = "glDrawArrays"
        self._mode_refusal(function, mode)
        if self._compiling(function):
            if not GL_POINTS <= mode <= GL_POLYGON:
                self._compile_error(GL_INVALID_ENUM, function, f"invalid mode {mode:#x}")
            elif count < 0:
                self._compile_error(GL_INVALID_VALUE, function, f"negative count {count}")
            else:
                self._compile_draw(function, mode, range(first, first + count))
            return
        if not self._validate_draw(function, mode, count):
            return
        self._draw_now(function, mode, range(first, first + count))

    def draw_elements(self, function: str, mode: int, count: int, kind: int, indices,
                      bounds: tuple[int, int] | None = None) -> None:
        self._mode_refusal(function, mode)
        if self._compiling(function):
            if not GL_POINTS <= mode <= GL_POLYGON:
                self._compile_error(GL_INVALID_ENUM, function, f"invalid mode {mode:#x}")
            elif count < 0:
                self._compile_error(GL_INVALID_VALUE, function, f"negative count {count}")
            elif kind not in INDEX_TYPES:
                self._compile_error(GL_INVALID_ENUM, function, f"invalid index type {kind:#x}")
            else:
                self._compile_draw(function, mode, self._indices(function, count, kind, indices, bounds))
            return
        if not self._validate_draw(function, mode, count):
            return
        if kind not in INDEX_TYPES:
            self.state._error(GL_INVALID_ENUM, function, f"invalid index type {kind:#x}")
            return
        self._draw_now(function, mode, self._indices(function, count, kind, indices, bounds))

    def draw_range_elements(self, mode: int, start: int, end: int, count: int, kind: int, indices) -> None:
        function = "glDrawRangeElements"
        if end < start:
            if self._compiling(function):
                self._compile_error(GL_INVALID_VALUE, function, f"end {end} before start {start}")
            elif self._outside_begin_end(function):
                self.state._error(GL_INVALID_VALUE, function, f"end {end} before start {start}")
            return
        self.draw_elements(function, mode, count, kind, indices, (start, end))

    def _validate_draw(self, function: str, mode: int, count: int) -> bool:
        state = self.state
        if not self._outside_begin_end(function):
            return False
        if count < 0:
            state._error(GL_INVALID_VALUE, function, f"negative count {count}")
            return False
        if not GL_POINTS <= mode <= GL_POLYGON:
            state._error(GL_INVALID_ENUM, function, f"invalid mode {mode:#x}")
            return False
        return True

    def _check_count(self, function: str, count: int) -> None:
        if count > MAX_DRAW_VERTICES:
            raise ScriptError(f"{function}: {count:,} vertices in one call exceed the importer's limit of "
                              f"{MAX_DRAW_VERTICES:,}")
        self.context.charge(count)

    def _indices(self, function: str, count: int, kind: int, pointer, bounds=None) -> list[int]:
        if count == 0:
            return []
        self._check_count(function, count)
        array = ClientArray(1, kind, 0, pointer)
        indices = _read_components(function, "index", array, range(count))[0]
        if bounds is not None:
            start, end = bounds
            outside = next((int(i) for i in indices if not start <= i <= end), None)
            if outside is not None:
                raise ScriptError(f"{function}: index {outside} lies outside the range [{start}, {end}] the call "
                                  f"declares (GL leaves the result undefined; Mesa clamps it)")
        return indices

    def _attributes(self, function: str, indices, immediate: bool) -> tuple:
        """(positions or None, colours or None, normals or None) of the enabled arrays."""
        out = []
        for which in ("vertex", "color", "normal"):
            array = self.arrays[which]
            if not array.enabled:
                out.append(None)
                continue
            columns = _read_components(function, which, array, indices)
            out.append(convert_columns(which, columns, array.type, immediate))
        return tuple(out)

    def _draw_now(self, function: str, mode: int, indices) -> None:
        """glDrawArrays/glDrawElements outside a list: the vertex fetch's values, one primitive,
        the current colour and normal left as they were."""
        self._check_count(function, len(indices))
        positions, colors, normals = self._attributes(function, indices, immediate=False)
        if positions is None:      # Mesa draws every vertex at the origin
            positions = [(0.0, 0.0, 0.0, 1.0)] * len(indices)
        self.draw(mode, positions, colors, normals, update_current=False,
                  quads_as_triangles=not isinstance(indices, range))

    def _compile_draw(self, function: str, mode: int, indices) -> None:
        """A draw compiled into a list: the arrays read now, as glArrayElement reads them."""
        self._check_count(function, len(indices))
        if not self.arrays["vertex"].enabled:
            return                 # Mesa compiles nothing (and draws nothing)
        positions, colors, normals = self._attributes(function, indices, immediate=True)
        flat = (tuple(v for row in positions for v in row), _flat(colors), _flat(normals))
        self.lists.record(self._replay, (mode, len(indices), *flat, True))
        self._list_has_draws = True
        if self.lists.execute_while_recording:
            self._replay(mode, len(indices), *flat, False)

    def _replay(self, mode: int, count: int, positions: tuple, colors: tuple | None,
                normals: tuple | None, from_list: bool) -> None:
        """A compiled draw, run (from the list, or at once for GL_COMPILE_AND_EXECUTE) as the
        glArrayElement calls it stands for; ``finish_list`` adds what Mesa keeps current."""
        self.context.charge(count)
        rows = lambda flat, n: None if flat is None else [flat[k:k + n] for k in range(0, len(flat), n)]  # noqa: E731
        self.draw(mode, rows(positions, 4), rows(colors, 4), rows(normals, 3), update_current=True,
                  quads_as_triangles=from_list)

    # -- what a list's run leaves current: Mesa's vertex-list nodes ------------------------------
    def finish_list(self) -> None:
        """Before glEndList: brackets each run of vertex data ending in a compiled draw.

        Mesa compiles consecutive vertex data (glBegin/glEnd blocks with what lies between
        them, and array draws, with no other compiled call in between) into one node whose
        vertices carry the attributes set earlier in it (as immediate mode would), and
        copies its last attributes to the current ones when the list runs unless the
        node's last primitive is an array draw. So such a node gets an entry before it that
        notes the current colour and normal and one after it that puts them back."""
        lists = self.lists
        if not self._list_has_draws or lists.recording is None or self.state.inside_begin_end:
            return
        self._list_has_draws = False
        drawing, state = self.library.drawing, self.state
        begins, ends = (drawing.begin, drawing.rect), drawing.end
        attributes = (state.color_f32, state.normal_f32)
        out, node, last, inside = [], [], None, False

        def close():
            if node and last == "array":
                out.append((self._note_current, (), node[0][2]))
                out.extend(node)
                out.append((self._restore_current, (), node[-1][2]))
            else:
                out.extend(node)
            node.clear()

        for entry in lists.recording:
            run = entry[0]
            if run == self._replay:
                last = "array"
            elif run in begins:
                last, inside = "begin", run == drawing.begin
            elif run == ends:
                inside = False
            elif not (run == state.vertex or (inside and run in attributes)):
                close()
                last = None
                out.append(entry)
                continue
            node.append(entry)
        close()
        lists.recording[:] = out

    def _note_current(self) -> None:
        self._noted.append((self.state.current_color, self.state.current_normal))

    def _restore_current(self) -> None:
        color, normal = self._noted.pop()
        self.state.color_f32(*color)
        self.state.normal_f32(*normal)

    def draw(self, mode: int, positions: list, colors: list | None, normals: list | None,
             update_current: bool, quads_as_triangles: bool = False) -> None:
        """One primitive from per-vertex values (already converted).

        ``quads_as_triangles``: llvmpipe rasterises GL_QUADS drawn by glDrawElements, and
        any drawn from a display list, along the diagonal feedback reports, (0, 1, 3),
        (1, 2, 3) (glBegin's and glDrawArrays' quads: along 0-2, see ``scene.triangulate``),
        so such quads are recorded as those triangles: the same feedback, provoking
        vertex and facing, and the diagonal the frame shows."""
        state = self.state
        saved_color, saved_normal = state.current_color, state.current_normal
        last = (colors[-1] if colors else None, normals[-1] if normals else None)
        if quads_as_triangles and mode == GL_QUADS:
            order = [i + k for i in range(0, len(positions) - 3, 4) for k in (0, 1, 3, 1, 2, 3)]
            mode, positions = GL_TRIANGLES, [positions[i] for i in order]
            colors = None if colors is None else [colors[i] for i in order]
            normals = None if normals is None else [normals[i] for i in order]
        self.library.drawing.begin(mode)     # a list run between glBegin and glEnd: as a compiled glBegin
        vertex, color, normal = state.vertex, state.color_f32, state.normal_f32
        if colors is None and normals is None:
            for position in positions:
                vertex(*position)
        elif normals is None:
            for position, rgba in zip(positions, colors):
                color(*rgba)
                vertex(*position)
        elif colors is None:
            for position, xyz in zip(positions, normals):
                normal(*xyz)
                vertex(*position)
        else:
            for position, rgba, xyz in zip(positions, colors, normals):
                color(*rgba)
                normal(*xyz)
                vertex(*position)
        self.library.drawing.end()
        if not update_current:
            if colors is not None:
                color(*saved_color)
            if normals is not None:
                normal(*saved_normal)
        else:          # the last element's values, also where it was left out of a triangle
            if last[0] is not None:
                color(*last[0])
            if last[1] is not None:
                normal(*last[1])

    def array_element(self, index: int) -> None:
        """glArrayElement: the immediate-mode calls for element ``index`` (compiled like them)."""
        function, emit, state = "glArrayElement", self.library.emit, self.state
        positions, colors, normals = self._attributes(function, [index], immediate=True)
        if colors is not None:
            emit(state.color_f32, *colors[0])
        if normals is not None:
            emit(state.normal_f32, *normals[0])
        if positions is not None:
            emit(state.vertex, *positions[0])


def _flat(rows: list | None) -> tuple | None:
    return None if rows is None else tuple(v for row in rows for v in row)


def _offset_pointer(array: ClientArray):
    """The pointer ``byte_offset`` bytes after the array's (glGetPointerv after glInterleavedArrays)."""
    pointer = array.pointer
    if type(pointer) is not Ptr:
        raise ScriptError("glGetPointerv: the array's pointer does not point into script memory")
    layout = getattr(pointer.mem, "layout", None)
    if layout is None:
        element = TYPES[array.type][1] if pointer.unit == 1 else pointer.unit
        if array.byte_offset % element:
            raise ScriptError(f"glGetPointerv: byte {array.byte_offset} of the interleaved array is inside one of "
                              f"its elements; the interpreter cannot point there")
        return Ptr(pointer.mem, pointer.off + int(array.byte_offset // element), pointer.unit)
    slot = layout.slot_at(layout.byte_of(pointer.off) + array.byte_offset)
    if slot is None:
        raise ScriptError(f"glGetPointerv: byte {array.byte_offset} of the interleaved array starts no member; "
                          f"the interpreter cannot point there")
    return Ptr(pointer.mem, slot, layout.slot_size(slot))
