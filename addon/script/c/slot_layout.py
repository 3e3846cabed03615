"""Byte layouts of mixed-size objects, for blocks that libraries read by bytes.

A block stores one slot per scalar (``ctypes_model``); where the scalars of an object
differ in size (a struct of chars and floats, or an array of such structs), the
compiler makes its block a ``memory.LaidOutBlock`` with the element's ``SlotLayout``,
so that a byte offset (a GL vertex array's stride) can be mapped onto slots.
"""
from __future__ import annotations

from ..runtime.memory import SlotLayout
from .ctypes_model import ArrayType, CType, StructType


def _scalars(t: CType, base: int, out: list) -> None:
    """(byte offset, size) of every scalar slot of ``t`` placed at ``base``, in slot order."""
    if isinstance(t, ArrayType):
        for i in range(t.length or 0):
            _scalars(t.element, base + i * t.element.size, out)
    elif isinstance(t, StructType):
        for member in t.members or ():
            _scalars(member.type, base + member.byte_offset, out)
    elif t.slots:
        out.append((base, t.size))


def slot_layout(t: CType) -> SlotLayout | None:
    """The layout of one element of ``t`` (arrays stripped) where its slots differ in size,
    else None (every slot has the same size: ``Ptr.unit`` already says it)."""
    while isinstance(t, ArrayType):
        t = t.element
    if not isinstance(t, StructType) or not t.is_complete:
        return None
    scalars: list = []
    _scalars(t, 0, scalars)
    if len(scalars) != t.slots or len({size for _, size in scalars}) <= 1:
        return None
    return SlotLayout(t.size, tuple(offset for offset, _ in scalars), tuple(size for _, size in scalars))
