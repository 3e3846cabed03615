"""Checked C (a pycparser AST) to Python source: one Python function per C function.

Names in the generated source (all validated against ``_IDENT``; nothing else from the
script reaches it):

``v_x``   a local scalar whose address is never taken (a Python local)
``g_x``   a global scalar whose address is never taken (a module global)
``b_x``   a block (Python list of slots): arrays, structs, address-taken scalars
``f_x``   a script function; ``F_x`` the same as a function value (``memory.FuncRef``)
``L_x``   a library function; ``LF_x`` the same as a function value
``P_n``   a ``SourcePosition``; ``C_n`` a constant (zero pattern, switch table);
``SB_n``  a string literal's block; ``_t<n>`` temporaries; ``_name`` runtime helpers.

Module layout: ``_init()`` (globals and statics, in source order) and the functions.
``compile_unit`` returns a ``CompiledUnit`` with the source, the Python-line → C-position
map (so unexpected run-time exceptions still get a position), and what the namespace
needs at run time.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field

from pycparser import c_ast

from .compile_decl import DeclarationCompiler, zero_of, zero_pattern
from .compile_expr import ExpressionCompiler, Val
from .compile_literals import py_literal
from .compile_stmt import StatementCompiler, contains, contains_increment
from .ctypes_model import (CType, FloatType, FunctionType, INT, IntType, PointerType, StructType, VOID, VoidType)
from ..runtime.interface import ScriptError, SourcePosition
from .preprocess import user_file_name
from .slot_layout import slot_layout

_IDENT = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")


@dataclass
class Var:
    kind: str           # local | global | block | gblock | const | function | library | undefined
    py: str
    type: CType
    value: object = None
    name: str = ""


@dataclass
class Scope:
    vars: dict = field(default_factory=dict)
    typedefs: dict = field(default_factory=dict)
    structs: dict = field(default_factory=dict)


@dataclass
class FunctionState:
    name: str
    result: CType
    lines: list = field(default_factory=list)       # (text, position id)
    indent: int = 1
    temps: int = 0
    assigned_globals: set = field(default_factory=set)
    breakables: list = field(default_factory=list)
    local_block_bytes: int = 0
    biggest_block: tuple = (0, None)               # (bytes, position id)
    calls: int = 0
    position: int = 0


@dataclass
class FunctionInfo:
    name: str
    type: FunctionType
    params: list            # (name, type) as declared
    defined: bool = False
    node: object = None


@dataclass
class CompiledUnit:
    source: str
    line_positions: list               # per Python line (1-based index - 1): SourcePosition or None
    positions: list                    # P_n
    constants: list                    # C_n
    strings: list                      # SB_n (bytes)
    functions: dict                    # name -> FunctionInfo (script functions)
    libraries_used: set                # names called or taken as values
    library_types: dict                # name -> FunctionType
    call_names: dict                   # position id -> called function name


class Unit:
    """Module-level tables shared by all function compilers."""

    def __init__(self):
        self.positions: list[SourcePosition] = []
        self._position_ids: dict = {}
        self.constants: list = []
        self.strings: list[bytes] = []
        self._string_ids: dict = {}

    def position_id(self, position: SourcePosition) -> int:
        key = (position.file, position.line, position.column)
        if key not in self._position_ids:
            self._position_ids[key] = len(self.positions)
            self.positions.append(position)
        return self._position_ids[key]

    def constant(self, value) -> str:
        self.constants.append(value)
        return f"C_{len(self.constants) - 1}"

    def string_block(self, data: bytes) -> str:
        if data not in self._string_ids:
            self._string_ids[data] = len(self.strings)
            self.strings.append(data)
        return f"SB_{self._string_ids[data]}"


SLOT_BYTES = 8     # what one slot costs the interpreter (a reference in a Python list)


def held_bytes(t: CType) -> int:
    """What an object counts against the memory limit: its C size, or what its slots cost
    the interpreter if that is more (a char array holds 8 bytes per char)."""
    return max(t.size, t.slots * SLOT_BYTES)


def address_taken_names(ast) -> set[str]:
    names = set()

    class Visitor(c_ast.NodeVisitor):
        def visit_UnaryOp(self, node):
            if node.op == "&" and isinstance(node.expr, c_ast.ID):
                names.add(node.expr.name)
            self.generic_visit(node)

    visitor = Visitor()
    for item in ast.ext:
        if isinstance(item, c_ast.FuncDef) or (isinstance(item, c_ast.Decl) and item.init is not None):
            visitor.visit(item)
    return names


class Compiler(ExpressionCompiler, DeclarationCompiler, StatementCompiler):
    def __init__(self, library_names, limits, main_file: str):
        self.library_names = set(library_names)
        self.limits = limits
        self.main_file = main_file
        self.unit = Unit()
        self.global_scope = Scope()
        self.scopes: list[Scope] = []
        self.functions: dict[str, FunctionInfo] = {}
        self.libraries_used: set[str] = set()
        self.library_types: dict[str, FunctionType] = {}
        self.call_names: dict[int, str] = {}
        self.used_py: set[str] = set()
        self.address_taken: set[str] = set()
        self.defined_functions: set[str] = set()
        self.init = FunctionState("_init", VOID)
        self.fn = self.init
        self.in_static_init = False
        self.anonymous = 0
        self.finished: list[FunctionState] = []
        self._file_names: dict[str, str] = {}

    # ----- positions and errors -----
    def pos(self, node) -> SourcePosition:
        coord = getattr(node, "coord", None)
        if coord is None or not coord.file:
            return self.unit.positions[self.fn.position] if self.unit.positions else SourcePosition(self.main_file, 0, 0)
        return SourcePosition(self.file_name(coord.file), coord.line or 0, coord.column or 0)

    def file_name(self, name: str) -> str:
        """The preprocessor's name for a file as the user knows it: the script's path as given,
        files beside it relative to that, bundled headers as pcpp names them."""
        known = self._file_names.get(name)
        if known is None:
            known = user_file_name(name, self.main_file)
            self._file_names[name] = known
        return known

    def error(self, message: str, node) -> ScriptError:
        return ScriptError(message, self.pos(node) if node is not None else self.pos(None))

    def position_name(self, node) -> str:
        return f"P_{self.unit.position_id(self.pos(node))}"

    def set_position(self, node) -> None:
        if getattr(node, "coord", None) is not None:
            self.fn.position = self.unit.position_id(self.pos(node))

    def emit(self, text: str) -> None:
        self.fn.lines.append(("    " * self.fn.indent + text, self.fn.position))

    def temp(self) -> str:
        self.fn.temps += 1
        return f"_t{self.fn.temps}"

    # ----- scopes -----
    def push_scope(self) -> None:
        self.scopes.append(Scope())

    def pop_scope(self) -> None:
        self.scopes.pop()

    def _chain(self):
        yield from reversed(self.scopes)
        yield self.global_scope

    def resolve_lazy(self, var: Var) -> Var:
        if var.kind != "lazy":
            return var
        scopes, self.scopes = self.scopes, []          # resolved at file scope, where it was declared
        try:
            del self.global_scope.vars[var.name]
            return self.declare_function(var.value)
        finally:
            self.scopes = scopes

    def lookup(self, name: str, node) -> Var:
        for scope in self._chain():
            var = scope.vars.get(name)
            if var is not None:
                var = self.resolve_lazy(var)
                if self.in_static_init and var.kind in ("local", "block"):
                    raise self.error(f"the initialiser of a static variable must be constant (uses '{name}')", node)
                return var
        if name in self.library_names:
            return self.implicit_library(name)
        raise self.error(f"undefined name '{name}'", node)

    def implicit_library(self, name: str) -> Var:
        var = Var("library", f"L_{self.mangle(name, node=None)}", FunctionType(INT, (), False, False), name=name)
        self.global_scope.vars[name] = var
        self.library_types.setdefault(name, var.type)
        return var

    def lookup_typedef(self, name: str):
        for scope in self._chain():
            if name in scope.vars:
                return None
            if name in scope.typedefs:
                return scope.typedefs[name]
        return None

    def lookup_struct(self, tag: str, current_scope_only: bool = False):
        chain = [self.scopes[-1] if self.scopes else self.global_scope] if current_scope_only else self._chain()
        for scope in chain:
            if tag in scope.structs:
                return scope.structs[tag]
        return None

    def define_struct(self, tag, struct) -> None:
        if tag:
            (self.scopes[-1] if self.scopes else self.global_scope).structs[tag] = struct

    def anonymous_tag(self) -> str:
        self.anonymous += 1
        return f"<anonymous {self.anonymous}>"

    def define_constant(self, name: str, value: int, node) -> None:
        self.current_scope().vars[name] = Var("const", "", INT, value, name)

    def current_scope(self) -> Scope:
        return self.scopes[-1] if self.scopes else self.global_scope

    def mangle(self, name: str, node) -> str:
        if not _IDENT.match(name or ""):
            raise self.error(f"identifier '{name}' is not supported (only ASCII letters, digits and _)", node)
        return name

    def fresh(self, prefix: str, name: str, node) -> str:
        base = f"{prefix}_{self.mangle(name, node)}"
        py, n = base, 1
        while py in self.used_py:
            n += 1
            py = f"{base}_{n}"
        self.used_py.add(py)
        return py

    def note_assigned(self, place) -> None:
        var = place.var
        if var is not None and var.kind == "global":
            self.fn.assigned_globals.add(var.py)

    def block_slots(self, name: str) -> int | None:
        for scope in self._chain():
            for var in scope.vars.values():
                if var.py == name and var.kind in ("block", "gblock"):
                    return var.type.slots
        return None

    def default_value(self, t: CType) -> str:
        if isinstance(t, StructType):
            pattern, count = zero_pattern(t)
            return f"{self.unit.constant(pattern)} * {count}"
        return py_literal(zero_of(t))

    # ----- the translation unit -----
    def compile(self, ast) -> CompiledUnit:
        self.address_taken = address_taken_names(ast)
        self.defined_functions = {item.decl.name for item in ast.ext if isinstance(item, c_ast.FuncDef)}
        bodies = []
        for item in ast.ext:
            if (isinstance(item, c_ast.Decl) and isinstance(item.type, c_ast.FuncDecl)
                    and item.name not in self.defined_functions and item.name not in self.global_scope.vars):
                # a prototype (the headers have hundreds): its type is resolved when first used
                self.global_scope.vars[item.name] = Var("lazy", "", VOID, item, item.name)
                continue
            self.set_position(item)
            if isinstance(item, c_ast.FuncDef):
                if item.param_decls:
                    raise self.error("old-style (K&R) function definitions are not supported", item)
                bodies.append(item)
                self.declare_function(item.decl, definition=item)
            elif isinstance(item, c_ast.Decl):
                self.declare_global(item)
            elif isinstance(item, c_ast.Typedef):
                self.declare_typedef(item)
            elif isinstance(item, c_ast.Pragma):
                continue
            else:
                raise self.error(f"unsupported top-level construct ({type(item).__name__})", item)
        for item in bodies:
            self.compile_function(item)
        return self.assemble()

    def declare_typedef(self, node) -> None:
        t = self.resolve_type(node.type)
        self.current_scope().typedefs[self.mangle(node.name, node)] = t
        self.current_scope().vars.pop(node.name, None)

    def declare_function(self, decl, definition=None) -> Var:
        name = self.mangle(decl.name, decl)
        ftype = self.resolve_type(decl.type)
        if not isinstance(ftype, FunctionType):
            raise self.error(f"'{name}' is not a function", decl)
        params = []
        args = decl.type.args.params if decl.type.args else []
        for param in args:
            if isinstance(param, c_ast.EllipsisParam):
                continue
            if isinstance(param, c_ast.Typename) and isinstance(self.resolve_type(param.type), VoidType):
                continue
            params.append((getattr(param, "name", None), param))
        info = self.functions.get(name)
        if name in self.defined_functions:
            if info is None:
                info = FunctionInfo(name, ftype, params)
                self.functions[name] = info
            if definition is not None:
                if info.defined:
                    raise self.error(f"function '{name}' is defined twice", decl)
                if ftype.variadic:
                    raise self.error(f"variadic script function '{name}' is not supported", decl)
                info.type, info.params, info.defined, info.node = ftype, params, True, definition
            var = Var("function", f"f_{name}", info.type, name=name)
        elif name in self.library_names:
            var = Var("library", f"L_{name}", ftype, name=name)
            self.library_types[name] = ftype
        else:
            var = Var("undefined", "", ftype, name=name)
        self.global_scope.vars[name] = var
        return var

    def declare_global(self, decl) -> None:
        if decl.name is None:
            self.resolve_type(decl.type)            # struct or enum declaration
            return
        if isinstance(decl.type, c_ast.FuncDecl):
            self.declare_function(decl)
            return
        name = self.mangle(decl.name, decl)
        t = self.resolve_type(decl.type)
        existing = self.global_scope.vars.get(name)
        if "extern" in decl.storage and decl.init is None:
            return      # the definition (later in the file) introduces it; none: "undefined name" where used
        t = self.complete_array_length(t, decl.init)
        if not t.is_complete:
            raise self.error(f"'{name}' has incomplete type {t}", decl)
        if existing is not None and existing.kind in ("global", "gblock"):
            # C's tentative definitions: "int x;" may be repeated, and followed by one "int x = 1;"
            if decl.init is None:
                return
            if existing.value == "initialised":
                raise self.error(f"'{name}' is defined twice", decl)
            if existing.type != t:
                raise self.error(f"'{name}' is redefined with another type ({existing.type}, now {t})", decl)
            var, charge = existing, False
        else:
            var, charge = self.new_global_var(name, t, decl), True
        var.value = "initialised" if decl.init is not None else "tentative"
        self.global_scope.vars[name] = var
        self.fn = self.init
        self.set_position(decl)
        self.initialise(var, t, decl.init, decl, charge=charge)

    def new_global_var(self, name: str, t: CType, decl) -> Var:
        block = not t.is_scalar or name in self.address_taken
        kind = "gblock" if block else "global"
        py = self.fresh("b" if block else "g", name, decl)
        self.init.assigned_globals.add(py)
        return Var(kind, py, t, name=name)

    def initialise(self, var: Var, t: CType, init, decl, charge: bool) -> None:
        """Emits the creation of ``var`` (scalar or block) with its initialiser."""
        entries = self.initial_slots(t, init) if init is not None else []
        if var.kind in ("local", "global"):
            code = entries[0][1].code if entries else self.default_value(t)
            if var.kind == "global":
                self.fn.assigned_globals.add(var.py)
            self.emit(f"{var.py} = {code}")
            return
        pattern, count = zero_pattern(t)
        position = self.position_name(decl)
        if charge:
            self.emit(f"_charge({held_bytes(t)}, {position})")
        constant_entries = all(v.const is not None or v.code == "None" for _, v in entries)
        total = len(pattern) * count
        layout = slot_layout(t)       # slots of different byte sizes: the block carries where they lie
        wrap = (lambda code: f"{self.unit.constant(layout)}({code})") if layout else (lambda code: code)
        if entries and constant_entries and total <= 65536:
            full = pattern * count
            for offset, value in entries:
                full[offset] = value.const if value.const is not None else None
            self.emit(f"{var.py} = {wrap(f'{self.unit.constant(full)}.copy()')}")
        else:
            self.emit(f"{var.py} = {wrap(f'{self.unit.constant(pattern)} * {count}')}")
            for offset, value in entries:
                if isinstance(value.type, StructType):
                    self.emit(f"{var.py}[{offset}:{offset + value.type.slots}] = {value.code}")
                else:
                    self.emit(f"{var.py}[{offset}] = {value.code}")
        if var.kind == "gblock":
            self.fn.assigned_globals.add(var.py)

    def declare_local(self, decl) -> None:
        if decl.name is None:
            self.resolve_type(decl.type)
            return
        if isinstance(decl.type, c_ast.FuncDecl):
            var = self.declare_function(decl)
            self.current_scope().vars[decl.name] = var
            return
        name = self.mangle(decl.name, decl)
        t = self.resolve_type(decl.type)
        if "extern" in decl.storage:
            var = self.global_scope.vars.get(name)
            if var is None:
                raise self.error(f"extern '{name}' has no definition in the script", decl)
            self.current_scope().vars[name] = var
            return
        t = self.complete_array_length(t, decl.init)
        if not t.is_complete or isinstance(t, VoidType):
            raise self.error(f"'{name}' has incomplete type {t}", decl)
        if "static" in decl.storage:
            var = self.new_global_var(name, t, decl)
            function_state = self.fn
            self.fn = self.init
            self.set_position(decl)
            self.in_static_init = True
            try:
                self.initialise(var, t, decl.init, decl, charge=True)
            finally:
                self.in_static_init = False
                self.fn = function_state
            self.current_scope().vars[name] = var
            return
        block = not t.is_scalar or name in self.address_taken
        var = Var("block" if block else "local", self.fresh("b" if block else "v", name, decl), t, name=name)
        if block:
            self.fn.local_block_bytes += held_bytes(t)
            if held_bytes(t) > self.fn.biggest_block[0]:
                self.fn.biggest_block = (held_bytes(t), self.position_name(decl))
        if block and t.is_scalar:
            entries = self.initial_slots(t, decl.init) if decl.init is not None else []
            code = entries[0][1].code if entries else self.default_value(t)
            self.emit(f"{var.py} = [{code}]")
        else:
            self.initialise(var, t, decl.init, decl, charge=False)
        self.current_scope().vars[name] = var

    # ----- functions -----
    def compile_function(self, node) -> None:
        info = self.functions[node.decl.name]
        ftype = info.type
        self.fn = FunctionState(info.name, ftype.result)
        self.set_position(node)
        self.push_scope()
        params_py = []
        prologue = []
        for (pname, pnode), ptype in zip(info.params, ftype.params):
            if pname is None:
                params_py.append(self.fresh("v", f"unnamed{len(params_py)}", pnode))
                continue
            if isinstance(ptype, StructType):
                py = self.fresh("b", pname, pnode)
                var = Var("block", py, ptype, name=pname)
            elif pname in self.address_taken:
                py = self.fresh("b", pname, pnode)
                var = Var("block", py, ptype, name=pname)
                prologue.append(f"{py} = [{py}]")
            else:
                py = self.fresh("v", pname, pnode)
                var = Var("local", py, ptype, name=pname)
            self.scopes[-1].vars[pname] = var
            params_py.append(py)
        for line in prologue:
            self.emit(line)
        self.s_Compound(node.body)
        if not isinstance(ftype.result, VoidType):
            self.emit(f"return {self.default_value(ftype.result)}")
        self.pop_scope()
        self.fn.params_py = params_py
        self.finished.append(self.fn)
        self.fn = self.init

    def function_value(self, var: Var, node) -> str:
        if var.kind == "function":
            return f"F_{var.name}"
        if var.kind == "library":
            self.libraries_used.add(var.name)
            return f"LF_{var.name}"
        raise self.error(f"unknown function '{var.name}'", node)

    def call_function(self, node, statements):
        """A call; at statement level (``statements`` given) appends statements and returns None."""
        self.fn.calls += 1
        callee = node.name
        args = node.args.exprs if node.args is not None else []
        if isinstance(callee, c_ast.ID):
            var = None
            for scope in self._chain():
                if callee.name in scope.vars:
                    var = self.resolve_lazy(scope.vars[callee.name])
                    break
            if var is None:
                if callee.name in self.library_names:
                    var = self.implicit_library(callee.name)
                else:
                    raise self.error(f"unknown function '{callee.name}'", callee)
            if var.kind == "undefined":
                raise self.error(f"unknown function '{callee.name}': it is declared but neither defined in the "
                                 "script nor provided by the libraries", callee)
            if var.kind in ("function", "library"):
                return self.direct_call(var, args, node, statements)
        function = self.expr(callee)
        ftype = function.type.target if isinstance(function.type, PointerType) else function.type
        if not isinstance(ftype, FunctionType):
            raise self.error(f"called object is not a function ({function.type})", node)
        codes = self.argument_codes(ftype, args, node, "the function pointer")
        binders, codes = self.ordered(codes, args, None)
        code = self.with_binders(binders, f"_fcall({function.code}, {self.position_name(node)})({', '.join(codes)})")
        return self.call_result(code, ftype.result, statements, library=False)

    def argument_codes(self, ftype: FunctionType, args, node, name: str) -> list[str]:
        if ftype.prototyped:
            count = len(ftype.params)
            if len(args) < count or (len(args) > count and not ftype.variadic):
                raise self.error(f"{name} takes {count} argument{'s' if count != 1 else ''}"
                                 f"{' or more' if ftype.variadic else ''}, {len(args)} given", node)
        codes = []
        for k, arg in enumerate(args):
            value = self.expr(arg)
            if ftype.prototyped and k < len(ftype.params):
                code = self.convert(value, ftype.params[k], arg, what=f"argument {k + 1} of {name}")
            elif isinstance(value.type, (VoidType,)):
                raise self.error("a void value cannot be an argument", arg)
            else:
                code = value.code
            if isinstance(value.type, StructType):
                code = f"_copy({code})"
            codes.append(code)
        return codes

    @staticmethod
    def right_to_left(args) -> bool:
        """Whether the arguments must be evaluated last to first, as gcc does on x86-64 (so a
        script calling f(rand(), rand()) draws what the reference program draws): when there
        are two or more and one has a side effect."""
        return len(args) > 1 and any(contains(arg, (c_ast.FuncCall, c_ast.Assignment))
                                     or contains_increment(arg) for arg in args)

    def ordered(self, codes: list[str], args, statements) -> tuple[list[str], list[str]]:
        """(binders, argument codes): binders evaluate the arguments in gcc's order into
        temporaries (as statements when ``statements`` is given, else as walrus binders)."""
        if not self.right_to_left(args):
            return [], codes
        temps = [self.temp() for _ in codes]
        pairs = list(zip(temps, codes))[::-1]
        if statements is not None:
            statements.extend(f"{t} = {code}" for t, code in pairs)
            return [], temps
        return [f"({t} := {code})" for t, code in pairs], temps

    @staticmethod
    def with_binders(binders: list[str], call: str) -> str:
        return f"({', '.join(binders)}, {call})[-1]" if binders else call

    def direct_call(self, var: Var, args, node, statements):
        ftype = var.type
        before = self.fn.calls
        codes = self.argument_codes(ftype, args, node, f"'{var.name}'")
        if var.kind == "function":
            binders, codes = self.ordered(codes, args, None)
            call = self.with_binders(binders, f"f_{var.name}({', '.join(codes)})")
            return self.call_result(call, ftype.result, statements, library=False)
        self.libraries_used.add(var.name)
        position = self.position_name(node)
        self.call_names[self.unit.position_id(self.pos(node))] = var.name
        if statements is not None:
            if self.right_to_left(args):
                _, codes = self.ordered(codes, args, statements)
            elif self.fn.calls != before:       # an argument calls something: evaluate before the position is set
                names = []
                for code in codes:
                    t = self.temp()
                    statements.append(f"{t} = {code}")
                    names.append(t)
                codes = names
            statements.append(f"_ctx.position = {position}")
            statements.append(f"L_{var.name}({', '.join(codes)})")
            return None
        binders, codes = self.ordered(codes, args, None)
        code = self.with_binders(binders, f"_lcall({position}, L_{var.name}{''.join(', ' + c for c in codes)})")
        return self.call_result(code, ftype.result, None, library=True)

    def call_result(self, code: str, result: CType, statements, library: bool):
        if statements is not None:
            statements.append(code)
            return None
        if library:
            if isinstance(result, IntType):
                code = f"_ri({code}, {result.bits}, {result.signed})"
            elif isinstance(result, FloatType):
                code = f"_f32({code})" if result.size == 4 else f"_float({code})"
        return Val(code, result)

    # ----- output -----
    def assemble(self) -> CompiledUnit:
        lines: list[str] = []
        line_positions: list = []

        def add(text, position_id=None):
            lines.append(text)
            line_positions.append(self.unit.positions[position_id] if position_id is not None
                                  and position_id < len(self.unit.positions) else None)

        init_globals = sorted(self.init.assigned_globals)
        add("def _init():")
        add("    global _steps" + "".join(f", {g}" for g in init_globals))
        for text, position in self.init.lines:
            add(text, position)
        add("    return None")
        for fn in self.finished:
            info = self.functions[fn.name]
            first_position = fn.lines[0][1] if fn.lines else None
            entry_position = f"P_{self.unit.position_id(self.pos(info.node.decl))}"
            add(f"def f_{fn.name}({', '.join(fn.params_py)}):", first_position)
            add("    global _steps, _depth" + "".join(f", {g}" for g in sorted(fn.assigned_globals)))
            add(f"    _steps -= {1 + len(info.node.body.block_items or [])}")
            add("    _depth += 1")
            add(f"    if _steps < 0 or _depth > {int(self.limits.recursion_depth)}: _enter_fail({entry_position})")
            if fn.local_block_bytes:
                add(f"    _charge({fn.local_block_bytes}, {fn.biggest_block[1]})")
            add("    try:")
            if not fn.lines:
                add("        pass")
            for text, position in fn.lines:
                add("    " + text, position)
            add("    finally:")
            add("        _depth -= 1")
            if fn.local_block_bytes:
                add(f"        _release({fn.local_block_bytes})")
        return CompiledUnit(
            source="\n".join(lines) + "\n", line_positions=line_positions, positions=self.unit.positions,
            constants=self.unit.constants, strings=self.unit.strings,
            functions={name: info for name, info in self.functions.items() if info.defined},
            libraries_used=self.libraries_used, library_types=self.library_types, call_names=self.call_names)
