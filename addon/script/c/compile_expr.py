"""Expressions: C expression trees to Python expression source, with C's types.

Every expression compiles to a ``Val`` (Python source, C type, and the value when it
is a compile-time constant). Objects that can be assigned or have their address taken
compile to a ``Place``: a Python local (``name``), a slot of a block held in a Python
name (``slot``: ``base[index]``, the index already bounds-checked), or a slot reached
through a pointer value (``ptr``: checked at run time by ``memory.ptr_load``/``ptr_store``).
Generated source only ever contains mangled names, helper names and ``py_literal``s.
"""
from __future__ import annotations

import re
from dataclasses import dataclass

from pycparser import c_ast

from .compile_literals import parse_char, parse_float, parse_int, parse_string, py_literal
from .ctypes_model import (ArrayType, BOOL, CType, FloatType, FunctionType, INT, IntType, LONG,
                           PointerType, StructType, ULONG, VOID, VoidType, CHAR, promote, usual_arithmetic)
from ..runtime.interface import ScriptError
from ..runtime.memory import round_to_float32, float_div, float_to_int, int_div, int_mod

_SIMPLE = re.compile(r"^(?:[A-Za-z_][A-Za-z0-9_]*|-?[0-9]+)$")
_COMPARE = {"<", ">", "<=", ">=", "==", "!="}


@dataclass
class Val:
    code: str
    type: CType
    const: object = None      # int or float when known at compile time
    raw: str | None = None    # integer +,-,*: the unreduced sum/product (unparenthesized), whose wrap is ``code``
    raw_level: str = ""       # "+" or "*": the loosest operator at the top of ``raw``


@dataclass
class Place:
    type: CType
    kind: str                  # "name", "slot", "ptr"
    name: str = ""             # name: the Python variable; slot: the block's Python expression; ptr: pointer code
    index: str = "0"           # slot: checked slot index; ptr: slot offset from the pointer
    var: object = None         # the Var when kind == "name"


def is_simple(code: str) -> bool:
    return bool(_SIMPLE.match(code))


def slot_unit(t: CType) -> float:
    """Bytes per slot of an object of type ``t`` (what ``Ptr.unit`` holds)."""
    if isinstance(t, (VoidType, FunctionType)) or t.slots == 0:
        return 1
    unit = t.size / t.slots
    return int(unit) if unit == int(unit) else unit


def wrap_code(code: str, t: IntType) -> str:
    if t is BOOL:
        return f"(1 if {code} else 0)"
    mask = (1 << t.bits) - 1
    if not t.signed:
        return f"(({code}) & {mask})"
    half = 1 << (t.bits - 1)
    return f"(((({code}) + {half}) & {mask}) - {half})"


def fold_convert(value, source: CType, target: CType, position):
    """A constant converted as C would at run time."""
    if isinstance(target, IntType):
        if target is BOOL:
            return 1 if value else 0
        if isinstance(value, float):
            return float_to_int(value, target.bits, target.signed, position)
        return target.wrap(int(value))
    if isinstance(target, FloatType):
        return round_to_float32(value) if target.size == 4 else float(value)
    return None


class ExpressionCompiler:
    """Mixin of the function compiler: expressions. Needs ``lookup``, ``temp``, ``position_name``,
    ``error``, ``resolve_typename``, ``call_function`` from the classes it is mixed into."""

    # ----- entry points -----
    def expr(self, node) -> Val:
        """The value of an expression, arrays and functions decayed to pointers."""
        method = getattr(self, "x_" + type(node).__name__, None)
        if method is None:
            raise self.error(f"unsupported expression ({type(node).__name__})", node)
        return method(node)

    def condition(self, node) -> str:
        value = self.expr(node)
        if isinstance(value.type, StructType) or isinstance(value.type, VoidType):
            raise self.error(f"a {value.type} value cannot be used as a condition", node)
        return value.code

    def convert(self, value: Val, target: CType, node, what: str = "conversion") -> str:
        source = value.type
        if isinstance(target, VoidType):
            return value.code
        if value.const is not None and target.is_arithmetic and source.is_arithmetic:
            return py_literal(fold_convert(value.const, source, target, self.pos(node)))
        if source == target:
            return value.code
        if isinstance(target, IntType):
            if target is BOOL:
                if source.is_scalar:
                    return f"(1 if {value.code} else 0)"
            elif isinstance(source, IntType):
                if target.min <= source.min and source.max <= target.max:
                    return value.code
                return wrap_code(value.code, target)
            elif isinstance(source, FloatType):
                return f"_f2i({value.code}, {target.bits}, {target.signed}, {self.position_name(node)})"
            elif isinstance(source, PointerType):
                raise self.error(f"{what} of a pointer to an integer is not supported", node)
        elif isinstance(target, FloatType):
            if isinstance(source, IntType):
                if target.size == 8 or source.size <= 2:
                    return f"_float({value.code})"
                return f"_f32({value.code})"
            if isinstance(source, FloatType):
                return value.code if target.size == 8 else f"_f32({value.code})"
            if isinstance(source, PointerType):
                raise self.error(f"{what} of a pointer to a floating type is not possible", node)
        elif isinstance(target, PointerType):
            if isinstance(source, PointerType):
                return value.code
            if isinstance(source, IntType):
                if value.const == 0:
                    return "None"
                raise self.error(f"{what} of an integer to a pointer is not supported "
                                 "(only the constant 0, NULL)", node)
        elif isinstance(target, StructType):
            if source == target:
                return value.code
        raise self.error(f"{what} from {source} to {target} is not possible", node)

    # ----- leaves -----
    def x_Constant(self, node) -> Val:
        position = self.pos(node)
        if node.type == "string":
            return self.read(self.string_place(node), node)
        if node.type == "char":
            value, ctype = parse_char(node.value, position)
        elif node.type in ("float", "double", "long double"):
            value, ctype = parse_float(node.value, position)
        else:
            value, ctype = parse_int(node.value, position)
        return Val(py_literal(value), ctype, value)

    def string_place(self, node) -> Place:
        data = parse_string(node.value, self.pos(node))
        name = self.unit.string_block(data)
        return Place(ArrayType(CHAR, len(data) + 1), "slot", name, "0")

    def x_ID(self, node) -> Val:
        var = self.lookup(node.name, node)
        if var.kind == "const":
            return Val(py_literal(var.value), var.type, var.value)
        if var.kind in ("function", "library"):
            return Val(self.function_value(var, node), PointerType(var.type))
        return self.read(self.place(node), node)

    def x_ArrayRef(self, node) -> Val:
        return self.read(self.place(node), node)

    def x_StructRef(self, node) -> Val:
        return self.read(self.place(node), node)

    # ----- places -----
    def place(self, node) -> Place:
        if isinstance(node, c_ast.ID):
            var = self.lookup(node.name, node)
            if var.kind == "local" or var.kind == "global":
                return Place(var.type, "name", var.py, var=var)
            if var.kind in ("block", "gblock"):
                return Place(var.type, "slot", var.py, "0")
            raise self.error(f"'{node.name}' is not an object that can be assigned or addressed", node)
        if isinstance(node, c_ast.ArrayRef):
            return self.index_place(node)
        if isinstance(node, c_ast.StructRef):
            return self.member_place(node)
        if isinstance(node, c_ast.UnaryOp) and node.op == "*":
            pointer = self.expr(node.expr)
            if not isinstance(pointer.type, PointerType):
                raise self.error(f"'*' applied to a non-pointer ({pointer.type})", node)
            if isinstance(pointer.type.target, (VoidType,)):
                raise self.error("dereference of a void pointer", node)
            return Place(pointer.type.target, "ptr", pointer.code, "0")
        if isinstance(node, c_ast.Constant) and node.type == "string":
            return self.string_place(node)
        raise self.error("this expression is not an object that can be assigned or addressed", node)

    def checked_index(self, index: Val, length: int | None, node, allow_end: bool = False) -> str:
        if not isinstance(index.type, IntType):
            raise self.error(f"array index must be an integer, not {index.type}", node)
        if length is None:
            return index.code
        limit = length + 1 if allow_end else length
        position = self.position_name(node)
        if index.const is not None:
            if 0 <= index.const < limit:
                return py_literal(index.const)
            return f"_oob({py_literal(index.const)}, {length}, {position})"
        if is_simple(index.code):
            return f"({index.code} if -1 < {index.code} < {limit} else _oob({index.code}, {length}, {position}))"
        t = self.temp()
        return f"({t} if -1 < ({t} := {index.code}) < {limit} else _oob({t}, {length}, {position}))"

    def index_place(self, node, allow_end: bool = False) -> Place:
        base_node, index_node = node.name, node.subscript
        base_type = self.type_of(base_node)
        if not isinstance(base_type, (ArrayType, PointerType)):
            base_node, index_node = index_node, base_node      # i[a] is a[i]
            base_type = self.type_of(base_node)
        index = self.expr(index_node)
        if isinstance(base_type, ArrayType):
            base = self.place(base_node)
            element = base_type.element
            checked = self.checked_index(index, base_type.length, node, allow_end)
            offset = self.scaled(checked, element.slots)
            if base.kind == "slot":
                return Place(element, "slot", base.name, self.add_codes(base.index, offset))
            return Place(element, "ptr", base.name, self.add_codes(base.index, offset))
        if isinstance(base_type, PointerType):
            pointer = self.expr(base_node)
            element = base_type.target
            if not element.is_complete or isinstance(element, FunctionType):
                raise self.error(f"indexing a pointer to incomplete type {element}", node)
            if not isinstance(index.type, IntType):
                raise self.error(f"array index must be an integer, not {index.type}", node)
            return Place(element, "ptr", pointer.code, self.scaled(index.code, element.slots, index.const))
        raise self.error(f"subscripted value is neither an array nor a pointer ({base_type})", node)

    @staticmethod
    def scaled(code: str, factor: int, const=None) -> str:
        if const is not None:
            return py_literal(const * factor)
        if factor == 1:
            return code
        return f"({code}) * {factor}"

    @staticmethod
    def add_codes(a: str, b: str) -> str:
        if a == "0":
            return b
        if b == "0":
            return a
        if re.fullmatch(r"-?[0-9]+", a) and re.fullmatch(r"-?[0-9]+", b):
            return str(int(a) + int(b))
        return f"{a} + {b}"

    def member_place(self, node) -> Place:
        if node.type == "->":
            pointer = self.expr(node.name)
            if not isinstance(pointer.type, PointerType) or not isinstance(pointer.type.target, StructType):
                raise self.error(f"'->' applied to {pointer.type}, not a pointer to a struct", node)
            struct = pointer.type.target
            member = self.struct_member(struct, node)
            return Place(member.type, "ptr", pointer.code, str(member.offset))
        base_type = self.type_of(node.name)
        if not isinstance(base_type, StructType):
            raise self.error(f"'.{node.field.name}' applied to {base_type}, not a struct", node)
        member = self.struct_member(base_type, node)
        try:
            base = self.place(node.name)
        except ScriptError:
            base = None
        if base is None:
            # a struct value that is not an object (a function's result): a temporary block
            value = self.expr(node.name)
            t = self.temp()
            return Place(member.type, "slot", f"({t} := {value.code})", str(member.offset))
        return Place(member.type, base.kind, base.name, self.add_codes(base.index, str(member.offset)))

    def struct_member(self, struct: StructType, node):
        if not struct.is_complete:
            raise self.error(f"use of incomplete {struct}", node)
        member = struct.member(node.field.name)
        if member is None:
            raise self.error(f"{struct} has no member named '{node.field.name}'", node)
        return member

    # ----- reading and writing places -----
    def read(self, place: Place, node) -> Val:
        t = place.type
        position = self.position_name(node)
        if isinstance(t, ArrayType):
            target = PointerType(t.element)
            unit = slot_unit(t.element)
            if place.kind == "slot":
                return Val(f"_Ptr({place.name}, {place.index}, {unit})", target)
            return Val(f"_padd({place.name}, {place.index}, {position})", target)
        if isinstance(t, StructType):
            if place.kind == "slot":
                if place.index == "0" and is_simple(place.name) and self.block_slots(place.name) == t.slots:
                    return Val(place.name, t)
                return Val(f"_slice({place.name}, {place.index}, {t.slots})", t)
            return Val(f"_pslice({place.name}, {place.index}, {t.slots}, {position})", t)
        if place.kind == "name":
            return Val(place.name, t)
        if place.kind == "slot":
            return Val(f"{place.name}[{place.index}]", t)
        return Val(f"_pld({place.name}, {place.index}, {position})", t)

    def write_expr(self, place: Place, code: str, node) -> str:
        """An expression that stores ``code`` (already converted) and has its value."""
        position = self.position_name(node)
        if isinstance(place.type, StructType):
            if place.kind == "slot":
                return f"_setslice({place.name}, {place.index}, {code})"
            return f"_pstslice({place.name}, {place.index}, {code}, {position})"
        if place.kind == "name":
            self.note_assigned(place)
            return f"({place.name} := {code})"
        if place.kind == "slot":
            return f"_sets({place.name}, {place.index}, {code})"
        return f"_pst({place.name}, {place.index}, {code}, {position})"

    def write_stmt(self, place: Place, code: str, node) -> str:
        if isinstance(place.type, StructType):
            return self.write_expr(place, code, node)
        if place.kind == "name":
            self.note_assigned(place)
            return f"{place.name} = {code}"
        if place.kind == "slot":
            return f"{place.name}[{place.index}] = {code}"
        return self.write_expr(place, code, node)

    def stable(self, place: Place, statements: list[str] | None) -> tuple[Place, list]:
        """The place with its base and index evaluated once (for read-modify-write).

        At statement level the temporaries are assigned in ``statements``; in an
        expression they are returned as binders for ``bind_first``."""
        if place.kind == "name":
            return place, []
        name, index = place.name, place.index
        binders = []
        if not is_simple(name):
            t = self.temp()
            binders.append((t, name))
            name = t
        if not is_simple(index):
            t = self.temp()
            binders.append((t, index))
            index = t
        if statements is not None:
            for t, code in binders:
                statements.append(f"{t} = {code}")
            binders = []
        return Place(place.type, place.kind, name, index), binders

    @staticmethod
    def bind_first(binders: list, code_using_place: str) -> str:
        """Wraps an expression so the place's temporaries are bound before it runs."""
        if not binders:
            return code_using_place
        bind = ", ".join(f"({t} := {code})" for t, code in binders)
        return f"({bind}, {code_using_place})[-1]"

    # ----- type of an expression without generating code for it -----
    def type_of(self, node) -> CType:
        """The (undecayed) type of an expression (its code is compiled and dropped: sizeof does not evaluate)."""
        if isinstance(node, c_ast.ID):
            var = self.lookup(node.name, node)
            return var.type
        if isinstance(node, c_ast.Constant) and node.type == "string":
            return ArrayType(CHAR, len(parse_string(node.value, self.pos(node))) + 1)
        if isinstance(node, (c_ast.ArrayRef, c_ast.StructRef)) or (isinstance(node, c_ast.UnaryOp) and node.op == "*"):
            return self.place(node).type
        return self.expr(node).type

    # ----- operators -----
    def x_UnaryOp(self, node) -> Val:
        op = node.op
        if op == "sizeof":
            if isinstance(node.expr, c_ast.Typename):
                t = self.resolve_typename(node.expr)
            else:
                t = self.type_of(node.expr)
            if not t.is_complete or isinstance(t, FunctionType):
                raise self.error(f"sizeof of incomplete type {t}", node)
            return Val(str(t.size), ULONG, t.size)
        if op == "&":
            return self.address_of(node)
        if op == "*":
            inner_type = self.type_of(node.expr)
            if isinstance(inner_type, PointerType) and isinstance(inner_type.target, FunctionType):
                return self.expr(node.expr)
            if isinstance(inner_type, FunctionType):
                return self.expr(node.expr)
            return self.read(self.place(node), node)
        if op in ("++", "--", "p++", "p--"):
            return self.increment(node, want_value=True)
        value = self.expr(node.expr)
        t = value.type
        if op == "!":
            if not t.is_scalar:
                raise self.error(f"'!' applied to {t}", node)
            if value.const is not None:
                return Val(py_literal(0 if value.const else 1), INT, 0 if value.const else 1)
            return Val(f"(not {value.code})", INT)
        if not t.is_arithmetic:
            raise self.error(f"unary '{op}' applied to {t}", node)
        if op == "~" and not isinstance(t, IntType):
            raise self.error(f"'~' applied to {t}", node)
        result = promote(t)
        code = self.convert(value, result, node)
        const = None if value.const is None else fold_convert(value.const, t, result, self.pos(node))
        if op == "+":
            return Val(code, result, const)
        if op == "-":
            if const is not None:
                const = fold_convert(-const, result, result, self.pos(node))
                return Val(py_literal(const), result, const)
            if isinstance(result, FloatType):
                return Val(f"(-{code})", result)
            return Val(wrap_code(f"-{code}", result), result)
        if op == "~":
            if const is not None:
                const = result.wrap(~const)
                return Val(py_literal(const), result, const)
            return Val(f"(~{code})" if result.signed else wrap_code(f"~{code}", result), result)
        raise self.error(f"unsupported operator '{op}'", node)

    def address_of(self, node) -> Val:
        inner = node.expr
        if isinstance(inner, c_ast.ID):
            var = self.lookup(inner.name, inner)
            if var.kind in ("function", "library"):
                return Val(self.function_value(var, inner), PointerType(var.type))
        if isinstance(inner, c_ast.UnaryOp) and inner.op == "*":
            pointer = self.expr(inner.expr)           # &*p is p
            return pointer
        if isinstance(inner, c_ast.ArrayRef):
            place = self.index_place(inner, allow_end=True)
        else:
            place = self.place(inner)
        target = PointerType(place.type)
        unit = slot_unit(place.type)
        if place.kind == "name":
            raise self.error("internal: address of a register variable", node)
        if place.kind == "slot":
            return Val(f"_Ptr({place.name}, {place.index}, {unit})", target)
        return Val(f"_padd({place.name}, {place.index}, {self.position_name(node)})", target)

    def x_Cast(self, node) -> Val:
        target = self.resolve_typename(node.to_type)
        value = self.expr(node.expr)
        if isinstance(target, VoidType):
            return Val(value.code, VOID)
        if isinstance(target, (ArrayType, FunctionType)):
            raise self.error(f"cast to {target} is not possible", node)
        code = self.convert(value, target, node, what="cast")
        const = None
        if value.const is not None and target.is_arithmetic:
            const = fold_convert(value.const, value.type, target, self.pos(node))
        return Val(code, target, const)

    def x_BinaryOp(self, node) -> Val:
        op = node.op
        if op in ("&&", "||"):
            left = self.expr(node.left)
            right = self.expr(node.right)
            for side in (left, right):
                if not side.type.is_scalar:
                    raise self.error(f"'{op}' applied to {side.type}", node)
            if left.const is not None and right.const is not None:
                value = int(bool(left.const) and bool(right.const)) if op == "&&" else int(bool(left.const) or bool(right.const))
                return Val(str(value), INT, value)
            word = "and" if op == "&&" else "or"
            return Val(f"(1 if ({left.code} {word} {right.code}) else 0)", INT)
        left = self.expr(node.left)
        right = self.expr(node.right)
        return self.binary(op, left, right, node)

    def binary(self, op: str, left: Val, right: Val, node) -> Val:
        lt, rt = left.type, right.type
        position = self.position_name(node)
        if isinstance(lt, PointerType) or isinstance(rt, PointerType):
            return self.pointer_binary(op, left, right, node)
        if not (lt.is_arithmetic and rt.is_arithmetic):
            raise self.error(f"invalid operands to '{op}' ({lt} and {rt})", node)
        if op in ("<<", ">>", "%", "&", "|", "^") and not (isinstance(lt, IntType) and isinstance(rt, IntType)):
            raise self.error(f"'{op}' needs integer operands, not {lt} and {rt}", node)
        if op in ("<<", ">>"):
            result = promote(lt)
            a = self.convert(left, result, node)
            b = self.convert(right, promote(rt), node)
            if left.const is not None and right.const is not None:
                x = fold_convert(left.const, lt, result, None)
                n = right.const & (result.bits - 1)
                value = result.wrap(x << n) if op == "<<" else x >> n
                return Val(py_literal(value), result, value)
            count = py_literal(right.const & (result.bits - 1)) if right.const is not None else f"({b} & {result.bits - 1})"
            if op == "<<":
                return Val(wrap_code(f"{a} << {count}", result), result)
            return Val(f"({a} >> {count})", result)
        common = usual_arithmetic(lt, rt)
        a = self.convert(left, common, node)
        b = self.convert(right, common, node)
        if left.const is not None and right.const is not None:
            folded = self.fold_binary(op, fold_convert(left.const, lt, common, None),
                                      fold_convert(right.const, rt, common, None), common)
            if folded is not None:
                return folded
        if op in _COMPARE:
            return Val(f"({a} {op} {b})", INT)
        if isinstance(common, FloatType):
            if op == "/":
                code = f"({a} / {b})" if right.const not in (None, 0, 0.0) else f"_fdiv({a}, {b})"
            elif op in ("+", "-", "*"):
                code = f"({a} {op} {b})"
            else:
                raise self.error(f"'{op}' needs integer operands", node)
            return Val(code if common.size == 8 else f"_f32{code}" if code.startswith("(") else f"_f32({code})", common)
        if op in ("+", "-", "*"):
            # wrapping commutes with +, -, *: a chain wraps once, at its end, and Python's own
            # precedence and associativity (exact integers) stand in for parentheses, so long
            # sums stay within Python's nesting limits
            a_raw = self.raw_operand(left, common, a, "+" if op in "+-" else "*", right_side=False)
            b_raw = self.raw_operand(right, common, b, "+" if op in "+-" else "*", right_side=True, op=op)
            raw = f"{a_raw} {op} {b_raw}"
            return Val(wrap_code(raw, common), common, raw=raw, raw_level="+" if op in "+-" else "*")
        if op in ("/", "%") and isinstance(right.const, int) and right.const > 0 and is_simple(a):
            # By a positive constant: C truncates toward zero, inline (no call); never overflows.
            python_op = "//" if op == "/" else "%"
            return Val(f"({a} {python_op} {b} if {a} >= 0 else -(-{a} {python_op} {b}))", common)
        if op == "/":
            return Val(wrap_code(f"_idiv({a}, {b}, {position})", common), common)
        if op == "%":
            return Val(f"_imod({a}, {b}, {position})", common)
        if op in ("&", "|", "^"):
            return Val(f"({a} {op} {b})", common)
        raise self.error(f"unsupported operator '{op}'", node)

    @staticmethod
    def raw_operand(value: Val, common: CType, code: str, level: str, right_side: bool, op: str = "") -> str:
        if value.raw is None or value.type != common:
            return code
        if value.raw_level == "*" or (level == "+" and not (right_side and op == "-")
                                      and not (right_side and value.raw_level == "+")):
            return value.raw
        return f"({value.raw})"

    def fold_binary(self, op: str, x, y, common: CType) -> Val | None:
        try:
            if op in _COMPARE:
                value = int({"<": x < y, ">": x > y, "<=": x <= y, ">=": x >= y, "==": x == y, "!=": x != y}[op])
                return Val(str(value), INT, value)
            if isinstance(common, FloatType):
                value = {"+": lambda: x + y, "-": lambda: x - y, "*": lambda: x * y,
                         "/": lambda: float_div(x, y)}[op]()
                value = round_to_float32(value) if common.size == 4 else float(value)
            else:
                value = {"+": lambda: x + y, "-": lambda: x - y, "*": lambda: x * y,
                         "/": lambda: int_div(x, y, None), "%": lambda: int_mod(x, y, None),
                         "&": lambda: x & y, "|": lambda: x | y, "^": lambda: x ^ y}[op]()
                value = common.wrap(value)
        except (ScriptError, KeyError):
            return None         # e.g. 1/0: left to fail at run time, where it is reached
        return Val(py_literal(value), common, value)

    def pointer_binary(self, op: str, left: Val, right: Val, node) -> Val:
        lt, rt = left.type, right.type
        position = self.position_name(node)
        if op in ("+", "-") and isinstance(lt, PointerType) and isinstance(rt, IntType):
            stride = self.stride(lt, node)
            k = self.scaled(right.code, stride, right.const)
            if op == "-":
                k = py_literal(-right.const * stride) if right.const is not None else f"-({k})"
            return Val(f"_padd({left.code}, {k}, {position})", lt)
        if op == "+" and isinstance(rt, PointerType) and isinstance(lt, IntType):
            return self.pointer_binary(op, right, left, node)
        if op == "-" and isinstance(lt, PointerType) and isinstance(rt, PointerType):
            return Val(f"_pdiff({left.code}, {right.code}, {self.stride(lt, node)}, {position})", LONG)
        if op in ("==", "!="):
            a = self.convert(left, rt if isinstance(rt, PointerType) else lt, node) if not isinstance(lt, PointerType) else left.code
            b = self.convert(right, lt, node) if not isinstance(rt, PointerType) else right.code
            return Val(f"({'' if op == '==' else 'not '}_peq({a}, {b}))", INT)
        if op in ("<", ">", "<=", ">=") and isinstance(lt, PointerType) and isinstance(rt, PointerType):
            return Val(f"(_pcmp({left.code}, {right.code}, {position}) {op} 0)", INT)
        raise self.error(f"pointer arithmetic beyond arrays: '{op}' is not defined for {lt} and {rt}", node)

    def stride(self, t: PointerType, node) -> int:
        target = t.target
        if isinstance(target, VoidType):
            return 1
        if isinstance(target, FunctionType) or not target.is_complete:
            raise self.error(f"pointer arithmetic on a pointer to {target}", node)
        return max(target.slots, 1)

    def x_TernaryOp(self, node) -> Val:
        condition = self.condition(node.cond)
        yes = self.expr(node.iftrue)
        no = self.expr(node.iffalse)
        yt, nt = yes.type, no.type
        if yt.is_arithmetic and nt.is_arithmetic:
            common = usual_arithmetic(yt, nt)
        elif isinstance(yt, PointerType):
            common = yt
        elif isinstance(nt, PointerType):
            common = nt
        elif yt == nt:
            common = yt
        else:
            raise self.error(f"the branches of '?:' have incompatible types {yt} and {nt}", node)
        a = self.convert(yes, common, node)
        b = self.convert(no, common, node)
        return Val(f"({a} if {condition} else {b})", common)

    def x_ExprList(self, node) -> Val:
        values = [self.expr(e) for e in node.exprs]
        if len(values) == 1:
            return values[0]
        codes = ", ".join(v.code for v in values)
        return Val(f"({codes})[-1]", values[-1].type)

    # ----- assignment and increments -----
    def x_Assignment(self, node) -> Val:
        return self.assignment(node, None)

    def assignment(self, node, statements: list[str] | None):
        """Compiles ``a = b`` / ``a op= b``. With ``statements`` (statement level), appends
        Python statements and returns None; otherwise returns the expression's Val."""
        place = self.place(node.lvalue)
        if isinstance(place.type, ArrayType):
            raise self.error("assignment to an array (arrays cannot be assigned in C)", node)
        if isinstance(place.type, FunctionType):
            raise self.error("assignment to a function", node)
        if node.op == "=":
            value = self.expr(node.rvalue)
            code = self.convert(value, place.type, node, what="assignment")
            if statements is not None:
                statements.append(self.write_stmt(place, code, node))
                return None
            return Val(self.write_expr(place, code, node), place.type)
        op = node.op[:-1]
        place, binders = self.stable(place, statements)
        current = self.read(place, node)
        value = self.expr(node.rvalue)
        if isinstance(place.type, PointerType):
            result = self.pointer_binary(op, current, value, node)
        else:
            result = self.binary(op, current, value, node)
        code = self.convert(result, place.type, node, what="assignment")
        if statements is not None:
            statements.append(self.write_stmt(place, code, node))
            return None
        return Val(self.bind_first(binders, self.write_expr(place, code, node)), place.type)

    def increment(self, node, want_value: bool, statements: list[str] | None = None):
        op = node.op
        delta = 1 if "+" in op else -1
        place = self.place(node.expr)
        t = place.type
        if not t.is_scalar:
            raise self.error(f"'{op.lstrip('p')}' applied to {t}", node)
        place, binders = self.stable(place, statements)
        current = self.read(place, node)
        one = Val("1", INT, 1)
        if isinstance(t, PointerType):
            new = self.pointer_binary("+" if delta > 0 else "-", current, one, node)
        else:
            new = self.binary("+" if delta > 0 else "-", current, one, node)
        new_code = self.convert(new, t, node)
        if statements is not None:
            statements.append(self.write_stmt(place, new_code, node))
            return None
        if op in ("++", "--"):
            return Val(self.bind_first(binders, self.write_expr(place, new_code, node)), t)
        old = self.temp()
        if isinstance(t, PointerType):
            from_old = self.pointer_binary("+" if delta > 0 else "-", Val(old, t), one, node)
        else:
            from_old = self.binary("+" if delta > 0 else "-", Val(old, t), one, node)
        store = self.write_expr(place, self.convert(from_old, t, node), node)
        return Val(self.bind_first(binders, f"(({old} := {current.code}), {store})[0]"), t)

    # ----- calls -----
    def x_FuncCall(self, node) -> Val:
        return self.call_function(node, statements=None)

    def x_CompoundLiteral(self, node):
        raise self.error("compound literals are not supported", node)

    def x_InitList(self, node):
        raise self.error("an initialiser list is only allowed in a declaration", node)

    def x_Typename(self, node):
        raise self.error("a type name is not an expression", node)
