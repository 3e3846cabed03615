"""Memory of a running script: blocks, pointers, function references, and the checked
operations the generated code calls.

A *block* is a plain Python list of slots (see ``ctypes_model``); every array, struct,
string literal and address-taken variable lives in one. A pointer is ``Ptr(block,
offset, unit)``: ``offset`` counts slots, ``unit`` is the byte size of one slot of the
pointee (for ``memset``/``memcpy`` byte counts). Pointer arithmetic may reach one past
the end of its block, never further ("pointer arithmetic beyond arrays"); every access
is bounds-checked, so a script cannot read or write outside its own blocks.

Slots hide C's byte sizes, which only a library reading memory by bytes needs (GL's
vertex arrays, with strides in bytes). Where every slot of a block has the same size,
``Ptr.unit`` is that size; a block whose slots differ (a struct mixing chars, floats
and doubles, or an array of such structs) is a ``LaidOutBlock``, which carries the
``SlotLayout`` of its element: the byte offset and size of each slot.
"""
from __future__ import annotations

import math
import struct

from .interface import ScriptError, SourcePosition

_F32 = struct.Struct("<f")
_pack, _unpack = _F32.pack, _F32.unpack
FLT_MAX = 3.4028234663852886e38


def round_to_float32(x) -> float:
    """``x`` rounded to float32 (overflow gives infinity, as in C)."""
    try:
        return _unpack(_pack(x))[0]
    except OverflowError:
        # beyond float32's range: round-to-nearest gives inf only past the halfway point
        return math.copysign(math.inf, x) if abs(x) >= 3.4028235677973366e38 else math.copysign(FLT_MAX, x)


def float_to_int(x: float, bits: int, signed: bool, position: SourcePosition) -> int:
    """C's float-to-integer conversion: truncation toward zero; out of range as x86 (INT_MIN)."""
    try:
        value = int(x)
    except (ValueError, OverflowError):
        return -(1 << (bits - 1)) if signed or bits < 64 else 1 << 63
    lo, hi = (-(1 << (bits - 1)), (1 << (bits - 1)) - 1) if signed else (0, (1 << bits) - 1)
    if lo <= value <= hi:
        return value
    if signed:
        return -(1 << (bits - 1))
    return value & ((1 << bits) - 1)


def float32_rounder():
    """A function equal to ``round_to_float32`` and faster (the generated code calls it for
    every float operation): a float32 cell of its own, written and read back. A C cast, as
    ``struct``'s is, but without struct's overflow check: beyond float32's range the cast gives
    the infinity that ``round_to_float32`` returns there. One per run (the cell is not shared
    between threads)."""
    cell = memoryview(bytearray(4)).cast("f")

    def rounded(x) -> float:
        cell[0] = x
        return cell[0]
    return rounded


def int_div(a: int, b: int, position: SourcePosition) -> int:
    """C integer division (truncates toward zero); the caller wraps the result."""
    if b == 0:
        raise ScriptError("division by zero", position)
    q = abs(a) // abs(b)
    return q if (a < 0) == (b < 0) else -q


def int_mod(a: int, b: int, position: SourcePosition) -> int:
    if b == 0:
        raise ScriptError("division by zero (remainder)", position)
    r = abs(a) % abs(b)
    return -r if a < 0 else r


def float_div(a: float, b: float) -> float:
    """IEEE division: x/0 is ±inf or NaN, as C on x86."""
    if b:
        return a / b
    if a != a or a == 0:
        return math.nan
    return math.copysign(math.inf, a) * math.copysign(1.0, b)


class Ptr:
    """A pointer into a block (a list of slots)."""
    __slots__ = ("mem", "off", "unit")

    def __init__(self, mem: list, off: int, unit: float = 4):
        self.mem = mem
        self.off = off
        self.unit = unit

    def __eq__(self, other) -> bool:
        return isinstance(other, Ptr) and other.mem is self.mem and other.off == self.off

    def __hash__(self) -> int:
        return hash((id(self.mem), self.off))

    def __repr__(self) -> str:
        return f"Ptr(block of {len(self.mem)}, +{self.off})"

    # --- the interface.Pointer protocol, for libraries ---
    def load(self, count: int) -> list:
        count = int(count)
        if count < 0 or self.off + count > len(self.mem):
            raise ScriptError(f"reading {count} elements through a pointer runs past the end of its array "
                              f"({len(self.mem) - self.off} left)")
        return self.mem[self.off:self.off + count]

    def store(self, values) -> None:
        values = list(values)
        if self.off + len(values) > len(self.mem):
            raise ScriptError(f"writing {len(values)} elements through a pointer runs past the end of its array "
                              f"({len(self.mem) - self.off} left)")
        self.mem[self.off:self.off + len(values)] = values

    def load_string(self) -> str:
        mem, end = self.mem, self.off
        while end < len(mem) and mem[end] != 0:
            end += 1
        if end >= len(mem):
            raise ScriptError("string is not NUL-terminated inside its array")
        return bytes(c & 0xFF for c in mem[self.off:end]).decode("latin-1")


class FuncRef:
    """A function as a value: a script function (``call`` takes converted arguments) or a library one.

    Libraries call it like a Python function (``interface.CFunction``): the arguments are
    converted to the parameter types, the call runs under the same step budget, and the
    library's current source position is restored afterwards."""
    __slots__ = ("name", "call", "convert_args", "context")

    def __init__(self, name, call, convert_args, context):
        self.name = name
        self.call = call
        self.convert_args = convert_args
        self.context = context

    def __call__(self, *args):
        saved = self.context.position
        result = self.call(*self.convert_args(args))
        # restored on return only: an error keeps the innermost call's position
        self.context.position = saved
        return result

    def __repr__(self) -> str:
        return f"<function {self.name}>"


def check_pointer(p, position: SourcePosition) -> Ptr:
    if type(p) is Ptr:
        return p
    if p is None:
        raise ScriptError("dereference of a NULL pointer", position)
    raise ScriptError(f"dereference of a pointer that does not point into script memory ({p!r})", position)


def ptr_load(p, k: int, position: SourcePosition):
    """``p[k]`` where k already counts slots."""
    if type(p) is not Ptr:
        check_pointer(p, position)
    i = p.off + k
    if 0 <= i < len(p.mem):
        return p.mem[i]
    raise ScriptError(f"out-of-bounds read through a pointer: element {i} of an array of {len(p.mem)}", position)


def ptr_store(p, k: int, value, position: SourcePosition):
    if type(p) is not Ptr:
        check_pointer(p, position)
    i = p.off + k
    if 0 <= i < len(p.mem):
        p.mem[i] = value
        return value
    raise ScriptError(f"out-of-bounds write through a pointer: element {i} of an array of {len(p.mem)}", position)


def ptr_slice(p, k: int, n: int, position: SourcePosition) -> list:
    """A copy of ``n`` slots at ``p + k`` (a struct read through a pointer)."""
    p = check_pointer(p, position)
    i = p.off + k
    if 0 <= i and i + n <= len(p.mem):
        return p.mem[i:i + n]
    raise ScriptError(f"out-of-bounds read through a pointer: element {i} of an array of {len(p.mem)}", position)


def ptr_store_slice(p, k: int, values: list, position: SourcePosition) -> list:
    p = check_pointer(p, position)
    i = p.off + k
    if 0 <= i and i + len(values) <= len(p.mem):
        p.mem[i:i + len(values)] = values
        return values
    raise ScriptError(f"out-of-bounds write through a pointer: element {i} of an array of {len(p.mem)}", position)


def ptr_add(p, k: int, position: SourcePosition):
    """``p + k`` (k in slots): may point one past the end, not beyond."""
    if type(p) is not Ptr:
        if p is None:
            raise ScriptError("pointer arithmetic on a NULL pointer", position)
        raise ScriptError("pointer arithmetic beyond arrays: this pointer does not point into an array", position)
    i = p.off + k
    if 0 <= i <= len(p.mem):
        return Ptr(p.mem, i, p.unit)
    raise ScriptError(f"pointer arithmetic beyond arrays: offset {i} in an array of {len(p.mem)}", position)


def ptr_diff(p, q, stride: int, position: SourcePosition) -> int:
    if type(p) is not Ptr or type(q) is not Ptr or p.mem is not q.mem:
        raise ScriptError("pointer arithmetic beyond arrays: subtracting pointers into different arrays", position)
    return (p.off - q.off) // stride


def ptr_compare(p, q, position: SourcePosition) -> int:
    """-1, 0 or 1 for ``<``-style comparison of two pointers into the same array."""
    if type(p) is not Ptr or type(q) is not Ptr or p.mem is not q.mem:
        raise ScriptError("pointer arithmetic beyond arrays: comparing pointers into different arrays", position)
    return (p.off > q.off) - (p.off < q.off)


def pointer_equal(p, q) -> bool:
    if type(p) is Ptr:
        return p == q
    return p is q or (p is not None and p == q)


def index_error(index: int, length: int, position: SourcePosition):
    raise ScriptError(f"out-of-bounds index {index} for an array of {length} elements", position)


def call_null(f, position: SourcePosition):
    if f is None:
        raise ScriptError("call through a NULL function pointer", position)
    raise ScriptError(f"call through a pointer that is not a function ({f!r})", position)


class MemoryBudget:
    """Bytes of arrays and structs a script holds at once, against ``Limits.memory_bytes``."""

    def __init__(self, limit: int):
        self.limit = limit
        self.used = 0

    def charge(self, nbytes: int, position: SourcePosition | None, what: str = "arrays") -> None:
        if nbytes > self.limit - self.used:
            raise ScriptError(
                f"memory limit exceeded: {what} of {nbytes:,} bytes (as the interpreter holds them) would bring "
                f"the script's memory to {self.used + nbytes:,} bytes (limit {self.limit:,})", position)
        self.used += nbytes

    def release(self, nbytes: int) -> None:
        self.used -= nbytes


def string_block(text: bytes) -> list:
    """A string literal's block: chars are signed, as on x86."""
    return [b - 256 if b > 127 else b for b in text] + [0]


class SlotLayout:
    """Where the slots of one element (a struct whose scalars differ in size) lie in C's
    bytes: ``offsets[k]`` and ``sizes[k]`` for slot k, ``size`` the element's sizeof.
    Called on a list, it makes the list a ``LaidOutBlock`` of such elements."""
    __slots__ = ("size", "offsets", "sizes", "_slot_at")

    def __init__(self, size: int, offsets: tuple, sizes: tuple):
        self.size = size
        self.offsets = tuple(offsets)
        self.sizes = tuple(sizes)
        self._slot_at = {offset: k for k, offset in enumerate(self.offsets)}

    def __call__(self, block: list) -> "LaidOutBlock":
        laid_out = LaidOutBlock(block)
        laid_out.layout = self
        return laid_out

    def __repr__(self) -> str:
        return f"SlotLayout({self.size} bytes: {list(zip(self.offsets, self.sizes))})"

    def byte_of(self, slot: int) -> int:
        """The byte offset of a slot of the block (one past the end included)."""
        element, k = divmod(slot, len(self.offsets))
        return element * self.size + self.offsets[k]

    def slot_at(self, byte: int) -> int | None:
        """The slot that starts at this byte offset of the block, or None (padding, or
        the middle of a scalar)."""
        element, within = divmod(byte, self.size)
        k = self._slot_at.get(within)
        return None if k is None else element * len(self.offsets) + k

    def slot_size(self, slot: int) -> int:
        return self.sizes[slot % len(self.offsets)]


class LaidOutBlock(list):
    """A block whose slots differ in byte size; ``layout`` is its element's ``SlotLayout``."""
    __slots__ = ("layout",)
