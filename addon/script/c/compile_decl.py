"""Declarations: pycparser type trees to ``ctypes_model`` types, and initialisers to slot lists.

An initialiser becomes a flat list of ``(slot, Val)`` over the object's slots (C's brace
elision, partial initialisation with zeros, strings for char arrays, nested braces).
"""
from __future__ import annotations

from pycparser import c_ast

from .compile_expr import Val, fold_convert
from .compile_literals import parse_string, py_literal
from .ctypes_model import (ArrayType, CType, FloatType, FunctionType, INT, IntType, PointerType, StructType,
                           VoidType, decay, type_from_specifiers)

MAX_ARRAY_SLOTS = 1 << 40


def zero_of(t: CType):
    if isinstance(t, IntType):
        return 0
    if isinstance(t, FloatType):
        return 0.0
    return None


def zero_pattern(t: CType) -> tuple[list, int]:
    """``(pattern, count)``: the zeroed object is ``pattern * count`` (kept small for big arrays)."""
    if isinstance(t, ArrayType):
        pattern, count = zero_pattern(t.element)
        return pattern, count * (t.length or 0)
    if isinstance(t, StructType):
        flat = []
        for member in t.members or ():
            pattern, count = zero_pattern(member.type)
            flat.extend(pattern * count)
        return flat, 1
    return [zero_of(t)], 1


class DeclarationCompiler:
    """Mixin: types and initialisers. Needs the scope tables of the function compiler."""

    # ----- types -----
    def resolve_type(self, node) -> CType:
        if isinstance(node, c_ast.TypeDecl):
            return self.resolve_base(node.type, node)
        if isinstance(node, c_ast.PtrDecl):
            return PointerType(self.resolve_type(node.type))
        if isinstance(node, c_ast.ArrayDecl):
            element = self.resolve_type(node.type)
            if isinstance(element, (VoidType, FunctionType)) or not element.is_complete:
                raise self.error(f"array of incomplete type {element}", node)
            length = None
            if node.dim is not None:
                length = self.constant_int(node.dim, "an array size")
                if length < 0:
                    raise self.error(f"array size is negative ({length})", node)
                if length * max(element.slots, 1) > MAX_ARRAY_SLOTS:
                    raise self.error(f"array of {length:,} elements is far beyond the memory limit", node)
            return ArrayType(element, length)
        if isinstance(node, c_ast.FuncDecl):
            result = self.resolve_type(node.type)
            if isinstance(result, (ArrayType, FunctionType)):
                raise self.error(f"a function cannot return {result}", node)
            params, variadic, prototyped = [], False, node.args is not None
            for param in (node.args.params if node.args else []):
                if isinstance(param, c_ast.EllipsisParam):
                    variadic = True
                    continue
                if not isinstance(param, (c_ast.Decl, c_ast.Typename)):
                    raise self.error("old-style (K&R) parameter lists are not supported: give each parameter "
                                     "a type", param)
                ptype = self.resolve_type(param.type)
                if isinstance(ptype, VoidType) and len(node.args.params) == 1 and getattr(param, "name", None) is None:
                    break
                params.append(decay(ptype))  # C adjusts array and function parameters to pointers
            return FunctionType(result, tuple(params), variadic, prototyped)
        if isinstance(node, c_ast.Typename):
            return self.resolve_type(node.type)
        if isinstance(node, (c_ast.Struct, c_ast.Union, c_ast.Enum, c_ast.IdentifierType)):
            return self.resolve_base(node, node)
        raise self.error(f"unsupported declarator ({type(node).__name__})", node)

    def resolve_typename(self, node) -> CType:
        return self.resolve_type(node.type if isinstance(node, c_ast.Typename) else node)

    def resolve_base(self, node, declarator) -> CType:
        if isinstance(node, c_ast.IdentifierType):
            names = [n for n in node.names]
            if len(names) == 1:
                typedef = self.lookup_typedef(names[0])
                if typedef is not None:
                    return typedef
            ctype = type_from_specifiers(names)
            if ctype is None:
                raise self.error(f"unknown type '{' '.join(names)}'", node)
            return ctype
        if isinstance(node, c_ast.Struct):
            return self.struct_type(node)
        if isinstance(node, c_ast.Union):
            raise self.error("unions are not supported", node)
        if isinstance(node, c_ast.Enum):
            self.enum_type(node)
            return INT
        raise self.error(f"unsupported type ({type(node).__name__})", node)

    def struct_type(self, node) -> StructType:
        tag = node.name
        if node.decls is None:
            existing = self.lookup_struct(tag) if tag else None
            if existing is not None:
                return existing
            struct = StructType(tag or self.anonymous_tag())
            self.define_struct(tag, struct)
            return struct
        struct = self.lookup_struct(tag, current_scope_only=True) if tag else None
        if struct is None or struct.is_complete:
            struct = StructType(tag or self.anonymous_tag())
            if tag:
                self.define_struct(tag, struct)
        fields = []
        for decl in node.decls:
            if decl.bitsize is not None:
                raise self.error("bit-fields are not supported", decl)
            ftype = self.resolve_type(decl.type)
            if not ftype.is_complete or isinstance(ftype, (FunctionType, VoidType)):
                raise self.error(f"struct member '{decl.name}' has incomplete type {ftype}", decl)
            if decl.name is None:
                raise self.error("anonymous struct members are not supported", decl)
            if any(name == decl.name for name, _ in fields):
                raise self.error(f"duplicate struct member '{decl.name}'", decl)
            fields.append((decl.name, ftype))
        struct.complete(fields)
        return struct

    def enum_type(self, node) -> None:
        if node.values is None:
            return
        value = -1
        for enumerator in node.values.enumerators:
            if enumerator.value is not None:
                value = self.constant_int(enumerator.value, "an enumerator value")
            else:
                value += 1
            self.define_constant(enumerator.name, INT.wrap(value), enumerator)

    def constant_int(self, node, what: str) -> int:
        value = self.expr(node)
        if value.const is None or not isinstance(value.const, int) or isinstance(value.type, FloatType):
            raise self.error(f"{what} must be an integer constant", node)
        return value.const

    # ----- initialisers -----
    def complete_array_length(self, t: CType, init) -> CType:
        """``int a[] = {...}`` and ``char s[] = "..."`` get their length from the initialiser."""
        if not isinstance(t, ArrayType) or t.length is not None:
            return t
        if init is None:
            raise self.error("array size missing and no initialiser to count", None)
        if isinstance(init, c_ast.Constant) and init.type == "string" and isinstance(t.element, IntType) and t.element.size == 1:
            return ArrayType(t.element, len(parse_string(init.value, self.pos(init))) + 1)
        if not isinstance(init, c_ast.InitList):
            raise self.error("an array needs a braced initialiser", init)
        count, k, index = 0, 0, 0
        items = init.exprs
        while index < len(items):
            if isinstance(items[index], c_ast.NamedInitializer):
                k = self.designated_index(items[index], None)
                index += 1
            else:
                index = self._fill_sub(t.element, items, index, 0, [], dry=True)
            k += 1
            count = max(count, k)
        return ArrayType(t.element, count)

    def designated_index(self, item, length: int | None) -> int:
        """The element the first designator of ``item`` (``[k] = value``) names."""
        return self._designated_element(item.name[0], length, item)

    def _designated_element(self, designator, length: int | None, item) -> int:
        if not isinstance(designator, c_ast.ArrayDesignator):
            raise self.error("a member designator (.name) used for an array", item)
        k = self.constant_int(designator.expr, "an array designator")
        if k < 0 or (length is not None and k >= length):
            raise self.error(f"array designator [{k}] is outside the array", item)
        return k

    def _designated_member(self, designator, struct: StructType, item):
        if not isinstance(designator, c_ast.ID):
            raise self.error("an array designator ([k]) used for a struct", item)
        member = struct.member(designator.name)
        if member is None:
            raise self.error(f"{struct} has no member named '{designator.name}'", item)
        return member

    def fill_designated(self, t: CType, designators: list, item, offset: int, entries, dry: bool) -> None:
        """Fills the sub-object a chain of designators (``[1].position[2]``) names with ``item.expr``."""
        designator, rest = designators[0], designators[1:]
        if isinstance(t, ArrayType):
            k = self._designated_element(designator, t.length, item)
            sub_type, sub_offset = t.element, offset + k * t.element.slots
        elif isinstance(t, StructType):
            member = self._designated_member(designator, t, item)
            sub_type, sub_offset = member.type, offset + member.offset
        else:
            raise self.error(f"a designator for {t}, which has no members or elements", item)
        if rest:
            self.fill_designated(sub_type, rest, item, sub_offset, entries, dry)
        else:
            self._fill_sub(sub_type, [item.expr], 0, sub_offset, entries, dry)

    def initial_slots(self, t: CType, init) -> list[tuple[int, Val]]:
        """The slots an initialiser sets (others are zero)."""
        entries: list[tuple[int, Val]] = []
        if isinstance(init, c_ast.InitList):
            if t.is_scalar:
                if not init.exprs:
                    raise self.error("empty scalar initialiser", init)
                self._fill_sub(t, init.exprs, 0, 0, entries)
                return entries
            index = self._fill(t, init.exprs, 0, 0, entries, owner=True)
            if index < len(init.exprs):
                raise self.error("too many initialisers", init.exprs[index])
            return entries
        self._fill_sub(t, [init], 0, 0, entries)
        return entries

    def _fill(self, t: CType, items: list, index: int, offset: int, entries, dry: bool = False,
              owner: bool = False) -> int:
        """Fills the sub-objects of aggregate ``t`` from ``items[index:]``; returns the next index.

        ``owner``: the items are ``t``'s own braced list, so designators (``.m =``, ``[k] =``)
        in it name ``t``'s members; in an elided list a designator ends ``t`` (the enclosing
        list's object is meant)."""
        if isinstance(t, ArrayType):
            k = 0
            while index < len(items):
                item = items[index]
                if isinstance(item, c_ast.NamedInitializer):
                    if not owner:
                        break
                    k = self.designated_index(item, t.length)
                    self.fill_designated(t, item.name, item, offset, entries, dry)
                    index += 1
                elif t.length is not None and k >= t.length:
                    break
                else:
                    index = self._fill_sub(t.element, items, index, offset + k * t.element.slots, entries, dry)
                k += 1
            return index
        if isinstance(t, StructType):
            members = t.members or []
            k = 0
            while index < len(items):
                item = items[index]
                if isinstance(item, c_ast.NamedInitializer):
                    if not owner:
                        break
                    k = members.index(self._designated_member(item.name[0], t, item))
                    self.fill_designated(t, item.name, item, offset, entries, dry)
                    index += 1
                elif k >= len(members):
                    break
                else:
                    member = members[k]
                    index = self._fill_sub(member.type, items, index, offset + member.offset, entries, dry)
                k += 1
            return index
        return self._fill_sub(t, items, index, offset, entries, dry)

    def _fill_sub(self, t: CType, items: list, index: int, offset: int, entries, dry: bool = False) -> int:
        item = items[index]
        if isinstance(item, c_ast.NamedInitializer):
            raise self.error("a designator is only allowed directly in a braced list of a struct or array", item)
        aggregate = isinstance(t, (ArrayType, StructType))
        if aggregate:
            if isinstance(item, c_ast.InitList):
                end = self._fill(t, item.exprs, 0, offset, entries, dry, owner=True)
                if end < len(item.exprs):
                    raise self.error("too many initialisers", item.exprs[end])
                return index + 1
            if (isinstance(t, ArrayType) and isinstance(t.element, IntType) and t.element.size == 1
                    and isinstance(item, c_ast.Constant) and item.type == "string"):
                data = parse_string(item.value, self.pos(item))
                if len(data) > (t.length or 0):
                    raise self.error(f"string of {len(data)} chars does not fit in {t}", item)
                if not dry:
                    for k, byte in enumerate(data):
                        value = t.element.wrap(byte)
                        entries.append((offset + k, Val(py_literal(value), t.element, value)))
                return index + 1
            if isinstance(t, StructType) and self.type_of(item) == t:
                if not dry:
                    entries.append((offset, self.expr(item)))
                return index + 1
            return self._fill(t, items, index, offset, entries, dry)     # brace elision
        if isinstance(item, c_ast.InitList):
            if not item.exprs:
                raise self.error("empty scalar initialiser", item)
            if len(item.exprs) > 1:
                raise self.error("too many initialisers for a scalar", item.exprs[1])
            self._fill_sub(t, item.exprs, 0, offset, entries, dry)     # braces around a scalar
            return index + 1
        if not dry:
            value = self.expr(item)
            code = self.convert(value, t, item, what="initialisation")
            const = value.const if value.const is not None and t.is_arithmetic else None
            if const is not None:
                const = fold_convert(const, value.type, t, self.pos(item))
            entries.append((offset, Val(code, t, const)))
        return index + 1
