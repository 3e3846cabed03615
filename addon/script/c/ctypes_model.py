"""C types as the interpreter models them (LP64, x86-64 sizes), and C's conversions.

Values at run time are plain Python objects: ``int`` for integer types (always kept in
the type's range), ``float`` for ``float``/``double`` (a ``float`` value is always
rounded to float32), and for pointers ``None`` (NULL), a ``memory.Ptr``, a
``memory.FuncRef`` or an opaque object a library returned (a GLU quadric).

Memory is modelled in *slots*: every scalar occupies one slot, an array N times its
element's slots, a struct the sum of its members'. ``sizeof`` still answers C's byte
sizes (with x86-64 alignment), so scripts computing ``sizeof a / sizeof a[0]`` work.
"""
from __future__ import annotations

from dataclasses import dataclass


class CType:
    """Base of all C types."""
    size = 0          # sizeof in bytes
    align = 1
    slots = 1         # slots occupied in a memory block

    @property
    def is_integer(self) -> bool:
        return isinstance(self, IntType)

    @property
    def is_float(self) -> bool:
        return isinstance(self, FloatType)

    @property
    def is_arithmetic(self) -> bool:
        return isinstance(self, (IntType, FloatType))

    @property
    def is_scalar(self) -> bool:
        return isinstance(self, (IntType, FloatType, PointerType))

    @property
    def is_complete(self) -> bool:
        return True


@dataclass(frozen=True, eq=True)
class VoidType(CType):
    size = 1
    slots = 0

    @property
    def is_complete(self) -> bool:
        return False

    def __str__(self) -> str:
        return "void"


@dataclass(frozen=True, eq=True)
class IntType(CType):
    name: str
    nbytes: int
    signed: bool

    @property
    def size(self) -> int:
        return self.nbytes

    @property
    def align(self) -> int:
        return self.size

    @property
    def bits(self) -> int:
        return self.size * 8

    @property
    def min(self) -> int:
        return -(1 << (self.bits - 1)) if self.signed else 0

    @property
    def max(self) -> int:
        return (1 << (self.bits - 1)) - 1 if self.signed else (1 << self.bits) - 1

    def wrap(self, value: int) -> int:
        """The value converted to this type (modulo 2^bits, as gcc does for signed types too)."""
        mask = (1 << self.bits) - 1
        value &= mask
        if self.signed and value > self.max:
            value -= 1 << self.bits
        return value

    def __str__(self) -> str:
        return self.name


@dataclass(frozen=True, eq=True)
class FloatType(CType):
    name: str
    nbytes: int

    @property
    def size(self) -> int:
        return self.nbytes

    @property
    def align(self) -> int:
        return self.size

    def __str__(self) -> str:
        return self.name


@dataclass(frozen=True, eq=False)
class PointerType(CType):
    target: CType
    size = 8
    align = 8

    def __eq__(self, other) -> bool:
        return isinstance(other, PointerType) and self.target == other.target

    def __hash__(self) -> int:
        return hash(("ptr", self.target))

    def __str__(self) -> str:
        return f"{self.target} *"


@dataclass(frozen=True, eq=False)
class ArrayType(CType):
    element: CType
    length: int | None     # None: incomplete (``int a[]`` before its initialiser)

    def __eq__(self, other) -> bool:
        return isinstance(other, ArrayType) and self.element == other.element and self.length == other.length

    def __hash__(self) -> int:
        return hash(("array", self.element, self.length))

    @property
    def size(self) -> int:
        return self.element.size * (self.length or 0)

    @property
    def align(self) -> int:
        return self.element.align

    @property
    def slots(self) -> int:
        return self.element.slots * (self.length or 0)

    @property
    def is_complete(self) -> bool:
        return self.length is not None

    def __str__(self) -> str:
        return f"{self.element}[{'' if self.length is None else self.length}]"


@dataclass(frozen=True)
class Member:
    name: str
    type: CType
    offset: int        # slot offset inside the struct
    byte_offset: int


@dataclass(eq=False)
class StructType(CType):
    """A struct (or union, modelled only as a struct: unions are rejected by the compiler)."""
    tag: str
    members: list[Member] | None = None      # None while incomplete
    _size: int = 0
    _align: int = 1
    _slots: int = 0

    def complete(self, fields: list[tuple[str, CType]]) -> None:
        members, byte_offset, slot_offset, align = [], 0, 0, 1
        for name, ctype in fields:
            byte_offset = (byte_offset + ctype.align - 1) // ctype.align * ctype.align
            members.append(Member(name, ctype, slot_offset, byte_offset))
            byte_offset += ctype.size
            slot_offset += ctype.slots
            align = max(align, ctype.align)
        self.members = members
        self._align = align
        self._size = (byte_offset + align - 1) // align * align
        self._slots = slot_offset

    def member(self, name: str) -> Member | None:
        for member in self.members or ():
            if member.name == name:
                return member
        return None

    @property
    def size(self) -> int:
        return self._size

    @property
    def align(self) -> int:
        return self._align

    @property
    def slots(self) -> int:
        return self._slots

    @property
    def is_complete(self) -> bool:
        return self.members is not None

    def __str__(self) -> str:
        return f"struct {self.tag}"


@dataclass(frozen=True, eq=False)
class FunctionType(CType):
    result: CType
    params: tuple[CType, ...]
    variadic: bool = False
    prototyped: bool = True   # False for ``int f();`` (no parameter information)
    size = 1

    def __eq__(self, other) -> bool:
        return (isinstance(other, FunctionType) and self.result == other.result
                and self.params == other.params and self.variadic == other.variadic)

    def __hash__(self) -> int:
        return hash(("fn", self.result, self.params, self.variadic))

    def __str__(self) -> str:
        params = ", ".join(str(p) for p in self.params) + (", ..." if self.variadic else "")
        return f"{self.result} ({params})"


VOID = VoidType()
CHAR = IntType("char", 1, True)
SCHAR = IntType("signed char", 1, True)
UCHAR = IntType("unsigned char", 1, False)
SHORT = IntType("short", 2, True)
USHORT = IntType("unsigned short", 2, False)
INT = IntType("int", 4, True)
UINT = IntType("unsigned int", 4, False)
LONG = IntType("long", 8, True)
ULONG = IntType("unsigned long", 8, False)
LLONG = IntType("long long", 8, True)
ULLONG = IntType("unsigned long long", 8, False)
BOOL = IntType("_Bool", 1, False)
FLOAT = FloatType("float", 4)
DOUBLE = FloatType("double", 8)
LDOUBLE = FloatType("long double", 8)   # computed as double: documented limitation

# pycparser gives the type specifiers as a list of words; sorted words -> type
_SPECIFIERS = {
    ("void",): VOID,
    ("char",): CHAR, ("char", "signed"): SCHAR, ("char", "unsigned"): UCHAR,
    ("short",): SHORT, ("int", "short"): SHORT, ("short", "signed"): SHORT, ("int", "short", "signed"): SHORT,
    ("short", "unsigned"): USHORT, ("int", "short", "unsigned"): USHORT,
    ("int",): INT, ("signed",): INT, ("int", "signed"): INT,
    ("unsigned",): UINT, ("int", "unsigned"): UINT,
    ("long",): LONG, ("int", "long"): LONG, ("long", "signed"): LONG, ("int", "long", "signed"): LONG,
    ("long", "unsigned"): ULONG, ("int", "long", "unsigned"): ULONG,
    ("long", "long"): LLONG, ("int", "long", "long"): LLONG, ("long", "long", "signed"): LLONG,
    ("int", "long", "long", "signed"): LLONG,
    ("long", "long", "unsigned"): ULLONG, ("int", "long", "long", "unsigned"): ULLONG,
    ("_Bool",): BOOL,
    ("float",): FLOAT, ("double",): DOUBLE, ("double", "long"): LDOUBLE,
}


def type_from_specifiers(words: list[str]) -> CType | None:
    """The basic type named by a list of specifier words, or None if it is not one."""
    return _SPECIFIERS.get(tuple(sorted(words)))


def promote(t: CType) -> CType:
    """C's integer promotions."""
    if isinstance(t, IntType) and t.size < 4:
        return INT
    return t


def usual_arithmetic(a: CType, b: CType) -> CType:
    """The common type of a binary arithmetic operator's operands (C11 6.3.1.8)."""
    if a.is_float or b.is_float:
        if DOUBLE in (a, b) or LDOUBLE in (a, b):
            return DOUBLE
        return FLOAT
    a, b = promote(a), promote(b)
    if a == b:
        return a
    if a.signed == b.signed:
        return a if a.size >= b.size else b
    unsigned, signed = (a, b) if not a.signed else (b, a)
    if unsigned.size >= signed.size:
        return unsigned
    return signed   # the signed type is wider and holds every unsigned value


def decay(t: CType) -> CType:
    """Array-to-pointer and function-to-pointer conversion of an expression's type."""
    if isinstance(t, ArrayType):
        return PointerType(t.element)
    if isinstance(t, FunctionType):
        return PointerType(t)
    return t
