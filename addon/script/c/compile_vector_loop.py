"""Vectorised loops: a ``for`` loop whose body is straight-line arithmetic feeding GL vertex calls,
compiled as data (a ``VectorLoop``) that ``runtime.vector_loop`` runs over the whole index range
with numpy arrays, besides the scalar loop the compiler emits as always.

The loop qualifies when it is ``for (j = A; j < B; j++)`` (or ``<=``, ``++j``, ``j += 1``, ``int j``
declared there) over a local ``int j``, ``B`` built from invariant ints with ``+ - *``, and every
statement of its body is one of: a declaration of a local ``int``, ``float`` or ``double`` with an
initialiser, an assignment (``=``) to such a local of the body, or a call of ``glNormal3f``,
``glVertex2f`` or ``glVertex3f`` or their ``d`` variants (the GL library's own). Expressions: constants (as the compiler
folds them), the index, the body's locals, invariant scalar locals and globals of those three
types; ``+ - * /``, ``% & | ^`` on ints, comparisons, ``&& || !``, unary ``- + ~``, ``?:`` and casts to
``float``/``double`` (and int to int). Nothing else: no other call (libm's own roundings have no
bit-exact array form), no pointer, array or struct, no control flow, so the body can neither reach
nor change anything but its own locals and the GL calls, and the loop's trip count is known on
entry. Each operation is typed as the scalar compiler types it (C's usual arithmetic conversions),
and numpy's float32 operations round as the scalar path's float64 operation then float32 rounding
does (+ - * / of float32 operands are exact in float64), so the arrays hold the scalar path's values.

What the body's locals hold after the loop is not written back: C ends their scope with the loop,
and the compiler gives every declaration a Python name of its own.
"""
from __future__ import annotations

from dataclasses import dataclass

from pycparser import c_ast

from .ctypes_model import INT, FloatType, IntType, usual_arithmetic
from ..runtime.interface import ScriptError

# The GL calls a vectorised body may make: name -> (what it sets, argument count). GL keeps every
# argument as float32: the double variants' arguments are rounded at the call instead of where GL
# rounds them (glNormal3d at once, glVertex*d when the vertices are sealed), to the same float32.
VECTOR_CALLS = {"glNormal3f": ("normal", 3), "glVertex2f": ("vertex", 2), "glVertex3f": ("vertex", 3),
                "glNormal3d": ("normal", 3), "glVertex2d": ("vertex", 2), "glVertex3d": ("vertex", 3)}
_INT_OPS = {"%", "&", "|", "^"}
_COMPARE = {"<", ">", "<=", ">=", "==", "!="}


@dataclass(frozen=True)
class VectorLoop:
    """A qualifying loop as data. Expressions are tuples (see ``runtime.vector_loop``); ``body``
    holds ("set", local, expression) and ("call", kind, position name, argument expressions)."""
    body: tuple
    locals_count: int
    invariant_kinds: tuple         # "i", "f" or "d" per invariant, in the order the call passes them
    inclusive: bool                # j <= B (else j < B)
    steps_per_iteration: int       # what the scalar loop charges at each test of its condition
    last_position: str             # the position of the body's last call (the context's after the loop)


class NotVectorisable(Exception):
    """The loop is outside the subset: it runs as the scalar loop alone."""


def _kind(t) -> str:
    if isinstance(t, FloatType):
        return "f" if t.size == 4 else "d"
    if isinstance(t, IntType) and t.size == 4 and t.signed:
        return "i"
    raise NotVectorisable(f"type {t}")


class VectorLoopCompiler:
    """Translates one ``for`` node for ``compiler`` (its scopes already hold the loop's init)."""

    def __init__(self, compiler, steps_per_iteration: int):
        self.compiler = compiler
        self.steps = steps_per_iteration
        self.locals: dict[str, tuple[int, str, object]] = {}   # C name -> (slot, kind, type)
        self.invariants: dict[str, tuple[int, str]] = {}       # Python name -> (slot, kind)
        self.index_py = ""
        self.constant_nodes: dict[int, bool] = {}             # id(node) -> whether it folds to a constant

    # ----- the loop -----
    def loop(self, node) -> tuple[VectorLoop, str, str, list[str]]:
        """(the program, the index's Python name, the bound's Python code, the invariants' names)."""
        index = self._index_name(node)
        var = self.compiler.lookup(index, node)
        if var.kind != "local" or _kind(var.type) != "i":
            raise NotVectorisable("index")
        self.index_py = var.py
        cond = node.cond
        if not (isinstance(cond, c_ast.BinaryOp) and cond.op in ("<", "<=") and isinstance(cond.left, c_ast.ID)
                and cond.left.name == index):
            raise NotVectorisable("condition")
        bound = self._bound(cond.right)
        self._next(node.next, index)
        items = node.stmt.block_items or [] if isinstance(node.stmt, c_ast.Compound) else [node.stmt]
        body, last_position = [], None
        for item in items:
            statement = self._statement(item)
            body.append(statement)
            if statement[0] == "call":
                last_position = statement[2]
        if not any(s[0] == "call" and s[1] == "vertex" for s in body):
            raise NotVectorisable("no vertex")
        names = sorted(self.invariants, key=lambda py: self.invariants[py][0])
        program = VectorLoop(tuple(body), len(self.locals), tuple(self.invariants[py][1] for py in names),
                             cond.op == "<=", self.steps, last_position)
        return program, self.index_py, bound, names

    def _index_name(self, node) -> str:
        init = node.init
        if isinstance(init, c_ast.Assignment) and init.op == "=" and isinstance(init.lvalue, c_ast.ID):
            return init.lvalue.name
        if isinstance(init, c_ast.DeclList) and len(init.decls) == 1 and init.decls[0].init is not None:
            return init.decls[0].name
        raise NotVectorisable("init")

    @staticmethod
    def _next(step, index: str) -> None:
        if isinstance(step, c_ast.UnaryOp) and step.op in ("p++", "++") and isinstance(step.expr, c_ast.ID) \
                and step.expr.name == index:
            return
        if isinstance(step, c_ast.Assignment) and step.op == "+=" and isinstance(step.lvalue, c_ast.ID) \
                and step.lvalue.name == index and isinstance(step.rvalue, c_ast.Constant) and step.rvalue.value == "1":
            return
        raise NotVectorisable("increment")

    def _bound(self, node) -> str:
        """The bound's scalar code (the compiler's own), once it is known to be invariant and unable to fail."""
        def check(n):
            if isinstance(n, c_ast.Constant):
                return
            if isinstance(n, c_ast.ID):
                var = self.compiler.lookup(n.name, n)
                if var.kind == "const" or (var.kind in ("local", "global") and var.py != self.index_py):
                    return
            if isinstance(n, c_ast.BinaryOp) and n.op in ("+", "-", "*"):
                check(n.left)
                check(n.right)
                return
            if isinstance(n, c_ast.UnaryOp) and n.op == "-":
                check(n.expr)
                return
            raise NotVectorisable("bound")
        check(node)
        value = self._pure_expr(node)
        if _kind(value.type) != "i":
            raise NotVectorisable("bound type")
        return value.code

    def _pure_expr(self, node):
        """The compiler's Val of an expression that must emit no statements."""
        lines = len(self.compiler.fn.lines)
        value = self.compiler.expr(node)
        if len(self.compiler.fn.lines) != lines:
            raise NotVectorisable("statements")
        return value

    # ----- statements -----
    def _statement(self, item):
        if isinstance(item, c_ast.Decl):
            return self._declaration(item)
        if isinstance(item, c_ast.Assignment) and item.op == "=" and isinstance(item.lvalue, c_ast.ID) \
                and item.lvalue.name in self.locals:
            slot, kind, t = self.locals[item.lvalue.name]
            return ("set", slot, self._as(self._expr(item.rvalue), kind))
        if isinstance(item, c_ast.FuncCall) and isinstance(item.name, c_ast.ID) and item.name.name in VECTOR_CALLS:
            name = item.name.name
            if name in self.locals or self.compiler.lookup(name, item).kind != "library":
                raise NotVectorisable("call")
            what, count = VECTOR_CALLS[name]
            args = item.args.exprs if item.args is not None else []
            if len(args) != count:
                raise NotVectorisable("arguments")
            return ("call", what, self.compiler.position_name(item), tuple(self._as(self._expr(a), "f") for a in args))
        raise NotVectorisable(type(item).__name__)

    def _declaration(self, decl):
        if decl.init is None or decl.storage or decl.bitsize is not None or not _plain_type(decl.type) \
                or decl.name in self.compiler.address_taken or isinstance(decl.init, c_ast.InitList) \
                or decl.name in self.locals or _names(decl.init) & {decl.name}:
            raise NotVectorisable("declaration")
        t = self.compiler.resolve_type(decl.type)
        kind = _kind(t)
        value = self._as(self._expr(decl.init), kind)      # the initialiser sees the outer name, as in C
        slot = len(self.locals)
        self.locals[decl.name] = (slot, kind, t)
        return ("set", slot, value)

    # ----- expressions: (tuple, kind, C type) -----
    def _as(self, value, kind: str):
        expression, have, _t = value
        if have == kind:
            return expression
        if kind == "i":  # float to int: C leaves out-of-range values undefined, the scalar path checks
            raise NotVectorisable("float to int")
        return ("convert", kind, expression)

    def _constant(self, node):
        value = self._pure_expr(node)
        if value.const is None or isinstance(value.const, bool):
            raise NotVectorisable("constant")
        kind = _kind(value.type)
        return ("const", kind, float(value.const) if kind != "i" else int(value.const)), kind, value.type

    def _is_constant(self, node) -> bool:
        known = self.constant_nodes.get(id(node))
        if known is None:
            known = self.constant_nodes[id(node)] = self._constant_tree(node)
        return known

    def _constant_tree(self, node) -> bool:
        if isinstance(node, c_ast.Constant):
            return node.type in ("int", "float", "double", "char")
        if isinstance(node, c_ast.ID):
            if node.name in self.locals:
                return False
            return self.compiler.lookup(node.name, node).kind == "const"
        if isinstance(node, c_ast.UnaryOp) and node.op in ("-", "+", "~", "!"):
            return self._is_constant(node.expr)
        if isinstance(node, c_ast.BinaryOp):
            return self._is_constant(node.left) and self._is_constant(node.right)
        if isinstance(node, c_ast.Cast):
            return _plain_type(node.to_type.type) and self._is_constant(node.expr)
        return False

    def _expr(self, node):
        if self._is_constant(node):
            return self._constant(node)
        if isinstance(node, c_ast.ID):
            return self._name(node)
        if isinstance(node, c_ast.UnaryOp):
            return self._unary(node)
        if isinstance(node, c_ast.BinaryOp):
            return self._binary(node)
        if isinstance(node, c_ast.TernaryOp):
            condition = self._expr(node.cond)
            yes, no = self._expr(node.iftrue), self._expr(node.iffalse)
            common = usual_arithmetic(yes[2], no[2])
            kind = _kind(common)
            return ("select", kind, condition[0], self._as(yes, kind), self._as(no, kind)), kind, common
        if isinstance(node, c_ast.Cast):
            if not _plain_type(node.to_type.type):
                raise NotVectorisable("cast")
            target = self.compiler.resolve_typename(node.to_type)
            value = self._expr(node.expr)
            kind = _kind(target)
            if kind == "i" and value[1] != "i":
                raise NotVectorisable("float to int")
            return self._as(value, kind), kind, target
        raise NotVectorisable(type(node).__name__)

    def _name(self, node):
        if node.name in self.locals:
            slot, kind, t = self.locals[node.name]
            return ("local", slot), kind, t
        var = self.compiler.lookup(node.name, node)
        if var.kind not in ("local", "global"):
            raise NotVectorisable("name")
        kind = _kind(var.type)
        if var.py == self.index_py:
            return ("index",), kind, var.type
        if var.py not in self.invariants:
            self.invariants[var.py] = (len(self.invariants), kind)
        return ("invariant", self.invariants[var.py][0]), kind, var.type

    def _unary(self, node):
        value = self._expr(node.expr)
        if node.op == "!":
            return ("not", value[0]), "i", _int_type(value)
        if node.op in ("-", "+", "~"):
            if node.op == "~" and value[1] != "i":
                raise NotVectorisable("~")
            return (("negate", value[1], value[0]) if node.op == "-" else ("invert", value[0]) if node.op == "~"
                    else value[0]), value[1], value[2]
        raise NotVectorisable(node.op)

    def _binary(self, node):
        op = node.op
        left, right = self._expr(node.left), self._expr(node.right)
        if op in ("&&", "||"):
            return ("logic", op, left[0], right[0]), "i", _int_type(left)
        common = usual_arithmetic(left[2], right[2])
        kind = _kind(common)
        a, b = self._as(left, kind), self._as(right, kind)
        if op in _COMPARE:
            return ("compare", op, a, b), "i", _int_type(left)
        if op in ("+", "-", "*", "/") or (op in _INT_OPS and kind == "i"):
            return ("binary", op, kind, a, b), kind, common
        raise NotVectorisable(op)


def _int_type(_value):
    return INT


def _plain_type(node) -> bool:
    """A type named by keywords or a typedef (resolving it declares nothing)."""
    return isinstance(node, c_ast.TypeDecl) and isinstance(node.type, c_ast.IdentifierType)


def _names(node) -> set[str]:
    found = set()
    for child in node:
        found |= _names(child)
    if isinstance(node, c_ast.ID):
        found.add(node.name)
    return found


def vector_loop(compiler, node, steps_per_iteration: int):
    """``VectorLoopCompiler.loop`` for ``node``, or None where the loop is outside the subset (or
    faulty: the scalar compilation then reports the fault as it always does)."""
    try:
        return VectorLoopCompiler(compiler, steps_per_iteration).loop(node)
    except (NotVectorisable, ScriptError, RecursionError):
        return None
