"""Statements: C statements to Python statements.

Loops become ``while True:`` with the step budget charged at the head of every
iteration (``_steps -= K`` where K counts the body's statements; a check against zero
raises the budget error at the loop). ``for`` loops whose body contains ``continue`` run
their increment at the top of the next iteration (a flag skips it the first time), so
``continue`` is Python's. ``switch`` is a one-shot ``while True:`` whose statements are
guarded by ``if _c <= k:`` (k the label before them), which gives C's fall-through, also
into plain blocks holding labels; a label inside a loop or an if of its switch (Duff's
device) is rejected. ``continue`` inside a switch sets a flag, leaves the switch and
continues the loop outside it. ``goto`` is rejected. A ``for`` loop of straight-line arithmetic
feeding GL vertex calls (``compile_vector_loop``) is preceded by a ``_vloop`` call that runs it
over its whole range at once where it can; the scalar loop runs where that call declines.
"""
from __future__ import annotations

import copy
from dataclasses import dataclass

from pycparser import c_ast

from .compile_vector_loop import vector_loop
from .ctypes_model import IntType, StructType, VoidType, promote


@dataclass
class Breakable:
    kind: str                  # "loop" or "switch"
    continue_flag: str | None = None


def contains(node, kinds, stop=()) -> bool:
    """Whether the subtree has a node of ``kinds``, not looking inside ``stop`` nodes."""
    if isinstance(node, kinds):
        return True
    for _, child in node.children():
        if isinstance(child, stop):
            continue
        if contains(child, kinds, stop):
            return True
    return False


def contains_increment(node) -> bool:
    if isinstance(node, c_ast.UnaryOp) and node.op in ("++", "--", "p++", "p--"):
        return True
    return any(contains_increment(child) for _, child in node.children())


def first_label(node):
    """The first case or default label in ``node`` that belongs to the switch around it
    (a nested switch's own labels are not), or None."""
    if isinstance(node, (c_ast.Case, c_ast.Default)):
        return node
    if isinstance(node, c_ast.Switch):
        return None
    for _, child in node.children():
        label = first_label(child)
        if label is not None:
            return label
    return None


_LOOPS = (c_ast.For, c_ast.While, c_ast.DoWhile)
_STATEMENT_NAMES = {c_ast.For: "a for loop", c_ast.While: "a while loop", c_ast.DoWhile: "a do-while loop",
                    c_ast.If: "an if statement", c_ast.Label: "a labelled statement"}


@dataclass
class _SwitchRegion:
    """Where the compilation of a switch body stands: the label last passed (-1: none yet)
    and whether an ``if selector <= label:`` block is open for the statements after it."""
    selector: str
    label: int = -1
    guard_open: bool = False
    _lines_at_open: int = 0

    def open(self, compiler) -> None:
        if not self.guard_open:
            compiler.emit(f"if {self.selector} <= {self.label}:")
            compiler.fn.indent += 1
            self.guard_open = True
            self._lines_at_open = len(compiler.fn.lines)

    def close(self, compiler) -> None:
        if self.guard_open:
            if len(compiler.fn.lines) == self._lines_at_open:
                compiler.emit("pass")
            compiler.fn.indent -= 1
            self.guard_open = False


def statement_count(node) -> int:
    if isinstance(node, c_ast.Compound):
        return 1 + len(node.block_items or [])
    return 2


class StatementCompiler:
    """Mixin: statements. Needs ``emit``, ``indented``, ``fn`` (the function state) and the expression mixin."""

    def statement(self, node) -> None:
        self.set_position(node)
        method = getattr(self, "s_" + type(node).__name__, None)
        if method is not None:
            method(node)
            return
        if isinstance(node, c_ast.Node) and hasattr(self, "x_" + type(node).__name__):
            self.expression_statement(node)
            return
        raise self.error(f"unsupported statement ({type(node).__name__})", node)

    def body(self, node) -> None:
        """A nested Python block for a C statement (always at least one line)."""
        before = len(self.fn.lines)
        self.fn.indent += 1
        if isinstance(node, c_ast.Compound):
            self.s_Compound(node)
        elif node is not None:
            self.push_scope()
            self.statement(node)
            self.pop_scope()
        if len(self.fn.lines) == before:
            self.emit("pass")
        self.fn.indent -= 1

    def expression_statement(self, node) -> None:
        lines: list[str] = []
        if isinstance(node, c_ast.Assignment):
            self.assignment(node, lines)
        elif isinstance(node, c_ast.UnaryOp) and node.op in ("++", "--", "p++", "p--"):
            self.increment(node, want_value=False, statements=lines)
        elif isinstance(node, c_ast.FuncCall):
            self.call_function(node, statements=lines)
        elif isinstance(node, c_ast.ExprList):
            for expression in node.exprs:
                self.expression_statement(expression)
            return
        elif isinstance(node, c_ast.Cast) and isinstance(self.resolve_typename(node.to_type), VoidType):
            self.expression_statement(node.expr)
            return
        else:
            lines.append(self.expr(node).code)
        for line in lines:
            self.emit(line)

    # ----- blocks and declarations -----
    def s_Compound(self, node) -> None:
        self.push_scope()
        for item in node.block_items or []:
            self.set_position(item)
            if isinstance(item, c_ast.Decl):
                self.declare_local(item)
            elif isinstance(item, c_ast.Typedef):
                self.declare_typedef(item)
            else:
                self.statement(item)
        self.pop_scope()

    def s_Decl(self, node) -> None:
        self.declare_local(node)

    def s_DeclList(self, node) -> None:
        for decl in node.decls:
            self.declare_local(decl)

    def s_Typedef(self, node) -> None:
        self.declare_typedef(node)

    def s_EmptyStatement(self, node) -> None:
        pass

    # ----- control flow -----
    def s_If(self, node) -> None:
        condition = self.condition(node.cond)
        self.emit(f"if {condition}:")
        self.body(node.iftrue)
        # an else-if chain becomes elif (long chains would otherwise nest past Python's limits)
        while isinstance(node.iffalse, c_ast.If):
            node = node.iffalse
            self.set_position(node)
            self.emit(f"elif {self.condition(node.cond)}:")
            self.body(node.iftrue)
        if node.iffalse is not None:
            self.emit("else:")
            self.body(node.iffalse)

    def charge_iteration(self, count: int, node) -> None:
        self.emit(f"_steps -= {count}")
        self.emit(f"if _steps < 0: _out_of_steps({self.position_name(node)})")

    def loop_body(self, node) -> None:
        self.fn.breakables.append(Breakable("loop"))
        self.body(node)
        self.fn.breakables.pop()

    def s_While(self, node) -> None:
        self.emit("while True:")
        self.fn.indent += 1
        self.charge_iteration(statement_count(node.stmt), node)
        condition = self.condition(node.cond)
        self.emit(f"if not {condition}: break")
        self.fn.indent -= 1
        self.loop_body(node.stmt)

    def s_DoWhile(self, node) -> None:
        has_continue = node.stmt is not None and contains(node.stmt, c_ast.Continue,
                                                          (c_ast.For, c_ast.While, c_ast.DoWhile))
        first = self.temp() if has_continue else None
        if first:
            self.emit(f"{first} = False")
        self.emit("while True:")
        self.fn.indent += 1
        self.charge_iteration(statement_count(node.stmt), node)
        if first:
            condition = self.condition(node.cond)
            self.emit(f"if {first} and not {condition}: break")
            self.emit(f"{first} = True")
        self.fn.indent -= 1
        self.loop_body(node.stmt)
        if not first:
            self.fn.indent += 1
            self.set_position(node.cond)
            condition = self.condition(node.cond)
            self.emit(f"if not {condition}: break")
            self.fn.indent -= 1

    def s_For(self, node) -> None:
        self.push_scope()
        if node.init is not None:
            if isinstance(node.init, c_ast.DeclList):
                self.s_DeclList(node.init)
            else:
                self.expression_statement(node.init)
        has_continue = node.stmt is not None and contains(node.stmt, c_ast.Continue,
                                                          (c_ast.For, c_ast.While, c_ast.DoWhile))
        flag = self.temp() if (has_continue and node.next is not None) else None
        vector = None
        if node.stmt is not None and node.cond is not None and not flag:
            self.set_position(node)
            vector = vector_loop(self, node, statement_count(node.stmt))
        if vector is not None:  # run over the whole range at once where it can; else the loop below
            program, index, bound, invariants = vector
            result = self.temp()
            self.emit(f"{result} = _vloop({self.unit.constant(program)}, {index}, {bound}, "
                      f"({''.join(name + ', ' for name in invariants)}))")
            self.emit(f"if {result} is not None:")
            self.emit(f"    {index} = {result}")
            self.emit("else:")
            self.fn.indent += 1
        if flag:
            self.emit(f"{flag} = False")
        self.emit("while True:")
        self.fn.indent += 1
        if flag:
            self.emit(f"if {flag}:")
            self.fn.indent += 1
            self.set_position(node.next)
            self.expression_statement(node.next)
            self.fn.indent -= 1
            self.emit(f"{flag} = True")
        self.set_position(node)
        self.charge_iteration(statement_count(node.stmt), node)
        if node.cond is not None:
            condition = self.condition(node.cond)
            self.emit(f"if not {condition}: break")
        self.fn.indent -= 1
        self.loop_body(node.stmt)
        if node.next is not None and not flag:
            self.fn.indent += 1
            self.set_position(node.next)
            self.expression_statement(node.next)
            self.fn.indent -= 1
        if vector is not None:
            self.fn.indent -= 1
        self.pop_scope()

    def s_Break(self, node) -> None:
        if not self.fn.breakables:
            raise self.error("'break' outside a loop or switch", node)
        self.emit("break")

    def s_Continue(self, node) -> None:
        switches = []
        for frame in reversed(self.fn.breakables):
            if frame.kind == "loop":
                break
            switches.append(frame)
        else:
            raise self.error("'continue' outside a loop", node)
        if not switches:
            self.emit("continue")
            return
        frame = switches[0]
        if frame.continue_flag is None:
            frame.continue_flag = self.temp()
        self.emit(f"{frame.continue_flag} = True")
        self.emit("break")

    def s_Return(self, node) -> None:
        result = self.fn.result
        if node.expr is None:
            self.emit("return" if isinstance(result, VoidType) else f"return {self.default_value(result)}")
            return
        value = self.expr(node.expr)
        if isinstance(result, VoidType):
            self.emit(value.code)
            self.emit("return")
            return
        code = self.convert(value, result, node, what="return")
        if isinstance(result, StructType):
            code = f"_copy({code})"
        self.emit(f"return {code}")

    def s_Switch(self, node) -> None:
        value = self.expr(node.cond)
        if not isinstance(value.type, IntType):
            raise self.error(f"switch on a non-integer ({value.type})", node)
        control = promote(value.type)
        code = self.convert(value, control, node)
        items = node.stmt.block_items if isinstance(node.stmt, c_ast.Compound) else [node.stmt]
        items = [item for item in items or [] if item is not None]
        labels: list[object] = []                  # each label's value (or "default"), in textual order
        self._collect_labels(items, labels, control)
        table, default = {}, len(labels)
        for k, label in enumerate(labels):
            if label == "default":
                if default != len(labels):
                    raise self.error("two default labels in one switch", node)
                default = k
            elif label in table:
                raise self.error(f"duplicate case value {label}", node)
            else:
                table[label] = k
        selector = self.temp()
        table_name = self.unit.constant(table)
        self.emit(f"{selector} = {table_name}.get({code}, {default})")
        frame = Breakable("switch")
        flag_line = len(self.fn.lines)
        self.emit("pass")
        self.fn.breakables.append(frame)
        self.emit("while True:")
        self.fn.indent += 1
        self.push_scope()
        region = _SwitchRegion(selector)
        self._switch_items(items, region)
        region.close(self)
        self.emit("break")
        self.pop_scope()
        self.fn.indent -= 1
        self.fn.breakables.pop()
        if frame.continue_flag:
            text, position = self.fn.lines[flag_line]
            self.fn.lines[flag_line] = (text.replace("pass", f"{frame.continue_flag} = False"), position)
            self.emit(f"if {frame.continue_flag}:")
            self.fn.indent += 1
            self.s_Continue(node)
            self.fn.indent -= 1

    # A switch body is compiled flat: its labels are numbered in textual order, the selector
    # is the number of the label jumped to (past the last one when none matches), and a
    # statement that follows label k (textually, before label k + 1) is guarded by
    # ``if selector <= k:``, which is C's fall-through. Blocks holding labels are opened
    # into the same sequence (C's scopes stay), so a label may sit in a nested block; a
    # label inside a loop or an if (Duff's device) would need a jump into that statement,
    # and is refused. Nested switches keep their own labels.
    def _collect_labels(self, items, labels: list, control) -> None:
        for item in items:
            if isinstance(item, c_ast.Case):
                labels.append(control.wrap(self.constant_int(item.expr, "a case label")))
                self._collect_labels(item.stmts or [], labels, control)
            elif isinstance(item, c_ast.Default):
                labels.append("default")
                self._collect_labels(item.stmts or [], labels, control)
            elif isinstance(item, c_ast.Compound):
                self._collect_labels(item.block_items or [], labels, control)
            else:
                label = first_label(item)
                if label is not None:
                    kind = _STATEMENT_NAMES.get(type(item), "a statement")
                    what = " (Duff's device)" if type(item) in _LOOPS else ""
                    raise self.error(f"a case label inside {kind} of its switch{what} is not supported: only "
                                     f"labels directly in the switch body or in plain blocks of it are", label)

    def _switch_items(self, items, region: "_SwitchRegion") -> None:
        for item in items:
            if isinstance(item, (c_ast.Case, c_ast.Default)):
                region.close(self)
                region.label += 1
                self._switch_items(item.stmts or [], region)
            elif isinstance(item, c_ast.Compound) and first_label(item) is not None:
                region.close(self)
                self.push_scope()
                self._switch_items(item.block_items or [], region)
                region.close(self)
                self.pop_scope()
            elif isinstance(item, c_ast.Typedef):
                self.set_position(item)
                self.declare_typedef(item)
            elif isinstance(item, c_ast.Decl):
                self._switch_declaration(item, region)
            elif region.label >= 0:      # before the first label: unreachable
                region.open(self)
                self.set_position(item)
                self.statement(item)

    def _switch_declaration(self, decl, region: "_SwitchRegion") -> None:
        """A declaration among a switch's labels: in scope from here on whichever label was
        jumped to, initialised only when control passes through it (as in C, where a jump past
        it leaves the object indeterminate: here it holds zeros)."""
        self.set_position(decl)
        if region.label < 0 or decl.name is None or decl.init is None or isinstance(decl.type, c_ast.FuncDecl) \
                or {"static", "extern"} & set(decl.storage):
            region.close(self)
            if decl.init is not None and region.label < 0 and not {"static", "extern"} & set(decl.storage):
                decl = copy.copy(decl)
                decl.init = None
            self.declare_local(decl)
            return
        region.close(self)
        self.emit(f"if {region.selector} <= {region.label}:")
        self.fn.indent += 1
        self.declare_local(decl)
        self.fn.indent -= 1
        var = self.current_scope().vars.get(decl.name)
        if var is not None and var.kind in ("local", "block"):
            self.emit("else:")
            self.fn.indent += 1
            if var.kind == "local":
                self.emit(f"{var.py} = {self.default_value(var.type)}")
            elif var.type.is_scalar:
                self.emit(f"{var.py} = [{self.default_value(var.type)}]")
            else:
                self.initialise(var, var.type, None, decl, charge=False)
            self.fn.indent -= 1

    def s_Case(self, node) -> None:
        raise self.error("a case label outside the body of its switch is not supported", node)

    def s_Default(self, node) -> None:
        raise self.error("a default label outside the body of its switch is not supported", node)

    def s_Goto(self, node) -> None:
        raise self.error(f"goto is not supported (goto {node.name})", node)

    def s_Label(self, node) -> None:
        raise self.error(f"labels and goto are not supported (label '{node.name}')", node)

    def s_Pragma(self, node) -> None:
        pass

    def s_FuncDef(self, node) -> None:
        raise self.error("nested function definitions are not supported", node)
