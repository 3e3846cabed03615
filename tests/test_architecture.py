"""The layout's rules, checked on the source: every import, including those inside functions.

* No import cycles between our modules.
* ``addon/`` never imports bpy or mathutils, nor the Blender-facing folders.
* ``nodes/`` imports only ``addon/``; ``operators/`` imports ``addon/`` and ``nodes/``; nothing
  that ships in the extension imports ``cli/`` (the command line, left out of the package).
* The pyflakes rules of ruff (pinned) find no fault in the tree.
"""
from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = "legacy_gl"
SKIPPED_FOLDERS = {".venv", ".git", ".cache", "out", "tests", "build", "__pycache__"}
BLENDER_MODULES = {"bpy", "bpy_extras", "mathutils", "gpu", "bmesh"}
# folder -> the first-party folders it may import (itself always allowed).
ALLOWED_LAYERS = {"addon": set(), "nodes": {"addon"}, "operators": {"addon", "nodes"},
                  "cli": {"addon", "nodes", "operators"}, "": {"operators"}}


def module_files(root: Path) -> dict[str, Path]:
    """{dotted module name under legacy_gl: file} for every first-party module."""
    modules = {}
    for path in sorted(root.rglob("*.py")):
        parts = path.relative_to(root).parts
        if SKIPPED_FOLDERS & set(parts[:-1]):
            continue
        name = ".".join((PACKAGE, *parts[:-1], path.stem))
        modules[name.removesuffix(".__init__")] = path
    return modules


def imported_names(name: str, path: Path, modules: dict[str, Path]) -> list[tuple[str, int]]:
    """(absolute module name, line) for every import statement anywhere in the file; ``from P
    import x`` names the submodule P.x where there is one, else P."""
    is_package = path.name == "__init__.py"
    found = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            found += [(alias.name, node.lineno) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level == 0:
                base = node.module or ""
            else:
                parts = name.split(".") if is_package else name.split(".")[:-1]
                parts = parts[:len(parts) - (node.level - 1)]
                base = ".".join(parts + ([node.module] if node.module else []))
            found += [(f"{base}.{alias.name}" if f"{base}.{alias.name}" in modules else base, node.lineno)
                      for alias in node.names]
    return found


def import_graph(root: Path) -> tuple[dict[str, set[str]], dict[str, list[tuple[str, int]]]]:
    """First-party edges between modules, and every import (first-party or not) per module."""
    modules = module_files(root)
    edges, imports = {}, {}
    for name, path in modules.items():
        imports[name] = imported_names(name, path, modules)
        edges[name] = {target for target, _ in imports[name] if target in modules and target != name}
    return edges, imports


def cycles(edges: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components of more than one module, except a package with the
    submodules its ``__init__`` imports (Python resolves those in order: no cycle of design)."""
    index, low, stack, on_stack, components = {}, {}, [], set(), []

    def visit(start: str) -> None:  # Tarjan's algorithm, iterative (deep chains exceed recursion)
        work = [(start, iter(sorted(edges[start])))]
        index[start] = low[start] = len(index)
        stack.append(start)
        on_stack.add(start)
        while work:
            node, successors = work[-1]
            for successor in successors:
                if successor not in index:
                    index[successor] = low[successor] = len(index)
                    stack.append(successor)
                    on_stack.add(successor)
                    work.append((successor, iter(sorted(edges[successor]))))
                    break
                if successor in on_stack:
                    low[node] = min(low[node], index[successor])
            else:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[node])
                if low[node] == index[node]:
                    component = []
                    while True:
                        member = stack.pop()
                        on_stack.discard(member)
                        component.append(member)
                        if member == node:
                            break
                    if len(component) > 1:
                        components.append(sorted(component))

    for node in sorted(edges):
        if node not in index:
            visit(node)
    return [c for c in components if not _package_and_its_submodule(c)]


def _package_and_its_submodule(component: list[str]) -> bool:
    return len(component) == 2 and component[1].startswith(component[0] + ".")


def folder_of(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 2 or (len(parts) == 2 and parts[1] in ALLOWED_LAYERS) else ""


def layer_violations(imports: dict[str, list[tuple[str, int]]], modules: set[str]) -> list[str]:
    found = []
    for name, targets in imports.items():
        folder = folder_of(name)
        for target, line in targets:
            top = target.split(".")[0]
            if folder == "addon" and top in BLENDER_MODULES:
                found.append(f"{name}:{line}: imports {target} (addon/ is Blender-free)")
            if target in modules and target.startswith(PACKAGE + "."):
                target_folder = folder_of(target)
                if target_folder not in ALLOWED_LAYERS[folder] | {folder} and target_folder in ALLOWED_LAYERS:
                    found.append(f"{name}:{line}: imports {target} ({folder or 'the root'}/ may not import "
                                 f"{target_folder}/)")
    return found


def test_no_import_cycles():
    edges, _ = import_graph(ROOT)
    assert len(edges) > 80  # the walk found the tree
    assert cycles(edges) == []


def test_layers_import_only_downwards():
    edges, imports = import_graph(ROOT)
    assert layer_violations(imports, set(edges)) == []


def test_the_checks_can_fail(tmp_path):
    """A tree with a lazy cycle, bpy under addon/ and nodes/ importing operators/ is caught."""
    for folder in ("addon", "nodes", "operators"):
        (tmp_path / folder).mkdir()
        (tmp_path / folder / "__init__.py").write_text("")
    (tmp_path / "addon" / "core.py").write_text("def later():\n    import mathutils\n    from . import helper\n")
    (tmp_path / "addon" / "helper.py").write_text("from .core import later\n")
    (tmp_path / "nodes" / "group.py").write_text("from ..operators.builder import build\n")
    (tmp_path / "operators" / "builder.py").write_text("def build():\n    pass\n")
    edges, imports = import_graph(tmp_path)
    assert cycles(edges) == [["legacy_gl.addon.core", "legacy_gl.addon.helper"]]
    problems = layer_violations(imports, set(edges))
    assert any("addon.core:2: imports mathutils" in p for p in problems)
    assert any("nodes.group:1: imports legacy_gl.operators.builder" in p for p in problems)


def test_pyflakes_rules_find_no_fault():
    ruff = subprocess.run([sys.executable, "-m", "ruff", "check", "--no-cache", "--output-format", "concise",
                           str(ROOT)], capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert ruff.returncode == 0, ruff.stdout + ruff.stderr


@pytest.mark.parametrize("folder", ["addon", "nodes", "operators", "cli"])
def test_each_folder_imports_without_the_launcher_having_changed_directory(folder, tmp_path):
    """The package is installed (editable), not found through the current folder."""
    probe = subprocess.run([sys.executable, "-c", f"import {PACKAGE}.{folder}, {PACKAGE}; print({PACKAGE}.__file__)"],
                           capture_output=True, text=True, cwd=tmp_path, timeout=60)
    assert probe.returncode == 0, probe.stderr
    assert Path(probe.stdout.strip()).resolve() == (ROOT / "__init__.py").resolve()
