"""Malformed and hostile scripts: each ends in a ScriptError (or, for GL errors, a recorded
GL error) naming the file, line, column and cause; never a Python traceback, a hang, or
an effect outside the interpreter.

Every script in ``tests/scripts/hostile`` starts with ``// expect: MODE LINE:COLUMN TEXT``:

* ``script``   — ``compile_script`` + ``Program.run`` (libc only) raise ScriptError;
* ``import``   — ``importer.import_script`` raises ScriptError;
* ``gl-error`` — the import succeeds and records a GL error;

with TEXT in the message, at LINE:COLUMN of the script. A few inputs are generated here
instead (a 20 MB file, a macro bomb, deep nesting, an include through a symlink).
"""
from __future__ import annotations

import os
import re
import time
from pathlib import Path

import pytest

from legacy_gl.addon.script.importer import import_script
from legacy_gl.addon.script.runtime.interface import ScriptContext, ScriptError
from legacy_gl.addon.script.c.program import Limits, compile_script

HOSTILE = Path(__file__).resolve().parent / "scripts" / "hostile"
# small budgets keep the runaway scripts quick on a shared machine; the messages are the same
HOSTILE_LIMITS = Limits(step_budget=2_000_000, memory_bytes=64 * 2**20)
EXPECT = re.compile(r"// expect: (script|import|gl-error) (\d+):(\d+) (.+)")


def expectation(path: Path) -> tuple[str, int, int, str]:
    first_line = path.read_bytes().split(b"\n", 1)[0].decode("ascii")
    match = EXPECT.fullmatch(first_line.strip())
    assert match, f"{path.name}: first line must be '// expect: MODE LINE:COLUMN TEXT'"
    mode, line, column, text = match.groups()
    return mode, int(line), int(column), text


def run_script(path: Path, limits: Limits = HOSTILE_LIMITS) -> None:
    program = compile_script(path, limits=limits, library_names=())
    program.run({}, ScriptContext())


SCRIPTS = sorted(HOSTILE.glob("*.c"))


def test_enough_hostile_scripts():
    assert len(SCRIPTS) >= 40


@pytest.mark.parametrize("path", SCRIPTS, ids=[p.name for p in SCRIPTS])
def test_hostile_script(path):
    mode, line, column, text = expectation(path)
    start = time.perf_counter()
    if mode == "gl-error":
        result = import_script(path, limits=HOSTILE_LIMITS)
        matching = [e for e in result.gl_errors if text in str(e)]
        assert matching, f"no GL error with {text!r} in {[str(e) for e in result.gl_errors]}"
        assert matching[0].position[:3] == (str(path), line, column)
        return
    with pytest.raises(ScriptError) as caught:
        if mode == "script":
            run_script(path)
        else:
            import_script(path, limits=HOSTILE_LIMITS)
    error = caught.value
    assert text in error.message, f"message {error.message!r} lacks {text!r}"
    assert error.position is not None, "the error has no position"
    assert (error.position.file, error.position.line, error.position.column) == (str(path), line, column), \
        f"position {error.position}"
    assert time.perf_counter() - start < 30


def test_twenty_megabyte_file_fails_fast(tmp_path):
    path = tmp_path / "huge.c"
    line = "float v%d = 1.0f; /* padding padding padding padding padding padding */\n"
    with path.open("w") as out:
        written = 0
        n = 0
        while written < 20 * 2**20:
            text = line % n
            out.write(text)
            written += len(text)
            n += 1
    start = time.perf_counter()
    with pytest.raises(ScriptError) as caught:
        run_script(path)
    assert time.perf_counter() - start < 2
    assert "too large" in caught.value.message and caught.value.position.file == str(path)


def test_macro_bomb_is_stopped(tmp_path):
    lines = ["#define X0 1+"] + [f"#define X{k} X{k - 1} X{k - 1}" for k in range(1, 40)]
    path = tmp_path / "bomb.c"
    path.write_text("\n".join(lines) + "\nint main(void) { return X39 0; }\n")
    start = time.perf_counter()
    with pytest.raises(ScriptError) as caught:
        run_script(path)
    assert "macro expansion" in caught.value.message
    assert caught.value.position.file == str(path)
    assert time.perf_counter() - start < 20


def test_deeply_nested_expression(tmp_path):
    path = tmp_path / "nested.c"
    path.write_text("int main(void) { int x = 1; return " + "(" * 3000 + "x" + ")" * 3000 + "; }\n")
    with pytest.raises(ScriptError) as caught:
        run_script(path)
    assert caught.value.position is not None and caught.value.position.file == str(path)


def test_long_but_legal_expression(tmp_path):
    """Long flat sums compile (the generated Python stays within its nesting limits)."""
    path = tmp_path / "sum.c"
    path.write_text("int main(void) { int x = 1; return " + " + ".join(["x"] * 1000) + "; }\n")
    program = compile_script(path, library_names=())
    assert program.run({}, ScriptContext()) == 1000


def test_include_through_symlink_out_of_folder(tmp_path):
    outside = tmp_path / "outside.h"
    outside.write_text("int secret = 42;\n")
    folder = tmp_path / "scripts"
    folder.mkdir()
    os.symlink(outside, folder / "inside.h")
    path = folder / "sym.c"
    path.write_text('#include "inside.h"\nint main(void) { return secret; }\n')
    with pytest.raises(ScriptError) as caught:
        run_script(path)
    assert "outside the script's folder" in caught.value.message
    assert (caught.value.position.file, caught.value.position.line) == (str(path), 1)


def test_include_beside_script_is_allowed(tmp_path):
    (tmp_path / "values.h").write_text("#define ANSWER 42\nint twice(int v) { return 2 * v; }\n")
    path = tmp_path / "uses.c"
    path.write_text('#include "values.h"\nint main(void) { return twice(ANSWER) - 84; }\n')
    assert compile_script(path, library_names=()).run({}, ScriptContext()) == 0


def test_error_inside_included_file_names_it(tmp_path):
    (tmp_path / "bad.h").write_text("int broken(void) {\n  return undefined_thing;\n}\n")
    path = tmp_path / "main.c"
    path.write_text('#include "bad.h"\nint main(void) { return broken(); }\n')
    with pytest.raises(ScriptError) as caught:
        run_script(path)
    position = caught.value.position
    assert Path(position.file).name == "bad.h" and (position.line, position.column) == (2, 10)


def test_small_step_budget_and_recursion_limit_are_settable(tmp_path):
    path = tmp_path / "loop.c"
    path.write_text("int f(int n) { return n ? f(n - 1) : 0; }\n"
                    "int main(void) { int i, s = 0; for (i = 0; i < 1000; i++) s += i; return f(50); }\n")
    with pytest.raises(ScriptError) as caught:
        run_script(path, Limits(step_budget=500))
    assert "step budget of 500" in caught.value.message and caught.value.position.line == 2
    with pytest.raises(ScriptError) as caught:
        run_script(path, Limits(recursion_depth=20))
    assert "recursion deeper than 20" in caught.value.message and caught.value.position.line == 1
    assert compile_script(path, library_names=()).run({}, ScriptContext()) == 0


def test_library_bug_is_reported_with_position(tmp_path):
    header = tmp_path / "buggy.h"
    header.write_text("void buggy(int x);\n")
    path = tmp_path / "calls.c"
    path.write_text('#include "buggy.h"\nint main(void)\n{\n    buggy(1);\n    return 0;\n}\n')

    def buggy(x):
        return {}["missing"]

    program = compile_script(path, library_names={"buggy"})
    with pytest.raises(ScriptError) as caught:
        program.run({"buggy": buggy}, ScriptContext())
    assert caught.value.message.startswith("internal error in buggy: KeyError")
    assert (caught.value.position.line, caught.value.position.column) == (4, 5)


def test_library_script_error_gets_call_position(tmp_path):
    header = tmp_path / "strict.h"
    header.write_text("void strict(int x);\nvoid run(void (*f)(void));\n")
    path = tmp_path / "calls.c"
    path.write_text('#include "strict.h"\nvoid inner(void)\n{\n    strict(1);\n}\n'
                    "int main(void)\n{\n    run(inner);\n    return 0;\n}\n")

    def strict(x):
        raise ScriptError("strict refuses")

    program = compile_script(path, library_names={"strict", "run"})
    with pytest.raises(ScriptError) as caught:
        program.run({"strict": strict, "run": lambda f: f()}, ScriptContext())
    assert caught.value.message == "strict refuses"
    assert (caught.value.position.line, caught.value.position.column) == (4, 5)


VERTEX_FLOOD = """#include <GL/glut.h>
static void display(void)
{
    long i;
    glBegin(GL_POINTS);
    for (i = 0; i < 400000000L; i++)
        glVertex2f(0.0f, 0.0f);
    glEnd();
}
int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutCreateWindow("flood");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
"""


def test_a_flood_of_vertices_is_stopped_by_the_memory_limit_not_the_step_budget(tmp_path):
    # 400 million glVertex2f: the vertices recorded count against the memory limit, which stops
    # the script long before the step budget (the default one) would.
    path = tmp_path / "flood.c"
    path.write_text(VERTEX_FLOOD)
    limits = Limits(memory_bytes=32 * 2**20)
    start = time.perf_counter()
    with pytest.raises(ScriptError) as caught:
        import_script(path, limits=limits)
    assert "exceed the importer's memory limit of 33,554,432 bytes" in caught.value.message
    assert "step budget" not in caught.value.message
    position = caught.value.position
    assert (position.file, position.line, position.column) == (str(path), 7, 9)
    assert time.perf_counter() - start < 30
