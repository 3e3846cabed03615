"""Reading material tables in the wild (CSV, JSON, C headers): exact numbers, the declared
shininess unit, the naming rule, skipped entries with their positions, and ``convert``'s exit 2
on files it cannot read (writing nothing). The C headers against gcc: test_table_header_gcc."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from legacy_gl.addon.materials import c_header, csv_table, json_table, mtl, normalised_json
from legacy_gl.addon.gl.state import Material
from legacy_gl.addon.materials.table import TableError
from legacy_gl.cli.main import main

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples" / "materials"
EXAMPLE_FILES = ("hill_materials.csv", "materials.json", "materials.h", "materials.mtl", "classic_24.json")
READERS = {".csv": csv_table.read_table, ".json": json_table.read_table, ".h": c_header.read_table,
           ".mtl": mtl.read_mtl}
CSV_HEADER = ("name,ambient_r,ambient_g,ambient_b,ambient_a,diffuse_r,diffuse_g,diffuse_b,diffuse_a,"
              "specular_r,specular_g,specular_b,specular_a,emission_r,emission_g,emission_b,emission_a,shininess")


def _bits(material) -> np.ndarray:
    values = [*material.ambient, *material.diffuse, *material.specular, *material.emission, material.shininess]
    return np.array(values, np.float32).view(np.uint32)


def _write(tmp_path, name: str, text: str) -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


# ----- exact round trips -----
@pytest.mark.parametrize("example", EXAMPLE_FILES)
def test_each_example_converts_and_reads_back_bit_for_bit(tmp_path, example, capsys):
    source = EXAMPLES / example
    table = READERS[source.suffix](source)
    assert table.problems == [] and len(table.entries) >= 6
    out = tmp_path / "out.json"
    assert main(["convert", str(source), "-o", str(out)]) == 0
    again = normalised_json.read_table(out)
    assert again.names() == table.names()
    for before, after in zip(table.entries, again.entries):
        assert (_bits(before.front) == _bits(after.front)).all(), before.name
        assert before.extras == after.extras
    assert json_table.read_table(out).entries == again.entries     # the .json reader sees the format key


def test_random_csv_numbers_read_as_c_makes_a_double_a_glfloat_and_survive_csv_and_json(tmp_path):
    rng = np.random.default_rng(12)
    rows, expected = [CSV_HEADER], []
    for index in range(300):
        colours = rng.uniform(-2, 2, 16)
        shininess = rng.uniform(0, 128)
        texts = [f"{v:.{rng.integers(1, 18)}g}" for v in colours] + [f"{shininess:.{rng.integers(1, 12)}f}"]
        rows.append(",".join([f"m{index}"] + texts))
        expected.append(np.array([np.float32(float(t)) for t in texts], np.float32).view(np.uint32))
    path = _write(tmp_path, "random.csv", "# shininess: gl\n" + "\n".join(rows) + "\n")
    table = csv_table.read_table(path)
    assert table.problems == [] and table.warnings == []
    for entry, bits in zip(table.entries, expected, strict=True):
        assert (_bits(entry.front) == bits).all()
    csv_table.write_table(table, tmp_path / "again.csv")
    normalised_json.write_table(table, tmp_path / "again.json")
    for again in (csv_table.read_table(tmp_path / "again.csv"), normalised_json.read_table(tmp_path / "again.json")):
        assert again.names() == table.names()
        assert all((_bits(a.front) == _bits(b.front)).all() for a, b in zip(table.entries, again.entries))


def test_the_json_forms_are_told_apart_by_the_format_key(tmp_path):
    wild = json_table.read_table(EXAMPLES / "materials.json")
    normalised_json.write_table(wild, tmp_path / "n.json")
    again = json_table.read_table(tmp_path / "n.json")
    assert [(e.name, e.front, e.extras) for e in again.entries] == [(e.name, e.front, e.extras) for e in wild.entries]
    plain = json.loads((tmp_path / "n.json").read_text())
    plain["format"] = "something-else"
    _write(tmp_path, "other.json", json.dumps(plain))
    with pytest.raises(TableError, match="not a legacy-gl-material-table"):
        json_table.read_table(tmp_path / "other.json")


# ----- the shininess unit -----
def test_a_fraction_of_128_and_the_gl_exponent_give_the_same_glfloat(tmp_path):
    """teapots.c's 0.6 (times 128) and Hill's 76.8 are one GL shininess, bit for bit."""
    fraction = _write(tmp_path, "f.csv", "# shininess: fraction\nname,diffuse_r,diffuse_g,diffuse_b,shininess\n"
                                         "a,1,1,1,0.6\nb,1,1,1,0.088\n")
    gl = _write(tmp_path, "g.csv", "name,diffuse_r,diffuse_g,diffuse_b,shininess_gl\na,1,1,1,76.8\nb,1,1,1,11.264\n")
    for a, b in zip(csv_table.read_table(fraction).entries, csv_table.read_table(gl).entries, strict=True):
        assert np.float32(a.front.shininess).view(np.uint32) == np.float32(b.front.shininess).view(np.uint32)
        assert a.extra("shininess_fraction") in (0.6, 0.088) and b.extras == ()
    wild = json_table.read_table(EXAMPLES / "materials.json")
    assert wild.entry("emerald").front.shininess == csv_table.read_table(fraction).entry("a").front.shininess


@pytest.mark.parametrize("text, option, cause", [
    ("name,diffuse_r,diffuse_g,diffuse_b,shininess\na,1,1,1,5\n", None, "does not declare their unit"),
    ("# shininess: gl\nname,diffuse_r,diffuse_g,diffuse_b,shininess_fraction\na,1,1,1,0.5\n", None,
     "declared twice"),
    ("# shininess: gl\nname,diffuse_r,diffuse_g,diffuse_b,shininess\na,1,1,1,5\n", "fraction", "declared twice"),
    ("# shininess: percent\nname,diffuse_r\n", None, "neither 'gl'"),
])
def test_an_undeclared_or_contradictory_csv_unit_refuses_the_file(tmp_path, text, option, cause):
    with pytest.raises(TableError, match=cause):
        csv_table.read_table(_write(tmp_path, "t.csv", text), option)


def test_the_command_line_option_declares_the_unit(tmp_path, capsys):
    path = _write(tmp_path, "t.csv", "name,diffuse_r,diffuse_g,diffuse_b,shininess\na,1,1,1,0.5\n")
    assert main(["convert", str(path), "-o", str(tmp_path / "no.json")]) == 2
    assert "does not declare their unit" in capsys.readouterr().err and not (tmp_path / "no.json").exists()
    assert main(["convert", str(path), "-o", str(tmp_path / "f.json"), "--shininess-unit", "fraction"]) == 0
    assert normalised_json.read_table(tmp_path / "f.json").entry("a").front.shininess == 64.0
    assert main(["convert", str(path), "-o", str(tmp_path / "g.json"), "--shininess-unit", "gl"]) == 0
    assert normalised_json.read_table(tmp_path / "g.json").entry("a").front.shininess == 0.5
    normalised = tmp_path / "g.json"
    assert main(["convert", str(normalised), "-o", str(tmp_path / "h.json"), "--shininess-unit", "fraction"]) == 2
    assert not (tmp_path / "h.json").exists()


def test_a_table_without_shininess_needs_no_unit_and_missing_parts_are_gl_defaults_with_a_warning(tmp_path):
    table = csv_table.read_table(_write(tmp_path, "t.csv", "name,diffuse_r,diffuse_g,diffuse_b\nred,1,0,0\n"))
    [entry] = table.entries
    assert entry.front.diffuse == (1.0, 0.0, 0.0, 1.0)                  # no alpha column: alpha 1
    assert entry.front.ambient == Material().ambient and entry.front.shininess == 0.0
    [warning] = table.warnings
    assert "ambient, specular, emission, shininess" in str(warning) and "t.csv:1" in str(warning)


# ----- bad entries: reported with their position and skipped -----
def test_bad_csv_rows_are_reported_with_line_and_column_and_skipped(tmp_path):
    path = _write(tmp_path, "t.csv", "# shininess: fraction\n"
                                     "name, diffuse_r, diffuse_g, diffuse_b, shininess\n"
                                     "good,1,1,1,0.5\n"
                                     "letters,1,x,1,0.5\n"
                                     "range,1,1,1,1.5\n"
                                     "short,1,1\n"
                                     "\"quote,1,1,1,0.5\n"
                                     "good,0,0,0,0\n"
                                     "\"a, b\",0.5,0.5,0.5,nan\n"
                                     "\"a, b\",0.5,0.5,0.5,0.25\n")
    table = csv_table.read_table(path)
    assert table.names() == ["good", "a, b"]
    messages = [str(problem) for problem in table.problems]
    assert messages[0].startswith(f"{path}:4:11: diffuse_g 'x' is not a decimal number")
    assert messages[1].startswith(f"{path}:5:13: shininess 1.5 is outside 0–1")
    assert messages[2].startswith(f"{path}:6: 3 fields; the header has 5")
    assert messages[3].startswith(f"{path}:7:1: a quoted field is not closed")
    assert messages[4].startswith(f"{path}:8:1: a second material named 'good'")
    assert messages[5].startswith(f"{path}:9:") and "'nan' is not a decimal number" in messages[5]
    assert len(messages) == 6


def test_bad_wild_json_materials_are_reported_with_line_and_column_and_skipped(tmp_path):
    path = _write(tmp_path, "t.json", '{"shininess_unit": "gl",\n'
                                      ' "ok": {"diffuse": [1, 0, 0], "shininess": 10},\n'
                                      ' "rgb2": {"diffuse": [1, 0]},\n'
                                      ' "high": {"shininess": 129},\n'
                                      ' "typo": {"difuse": [1, 0, 0]},\n'
                                      ' "huge": {"diffuse": [1, 1, 1' + '0' * 400 + ']},\n'
                                      ' "ok": {"diffuse": [0, 1, 0]}}\n')
    table = json_table.read_table(path)
    assert table.names() == ["ok"] and table.entry("ok").front.diffuse == (1.0, 0.0, 0.0, 1.0)
    messages = [str(problem) for problem in table.problems]
    assert messages[0].startswith(f"{path}:3:22: diffuse must be three")
    assert messages[1].startswith(f"{path}:4:24: shininess 129 is outside GL's 0–128")
    assert messages[2].startswith(f"{path}:5:11: unknown key 'difuse'")
    assert messages[3].startswith(f"{path}:6:22: diffuse must be three")
    assert messages[4].startswith(f"{path}:7:2: a second material named 'ok'")


HEADER = """// shininess: gl
#include <GL/gl.h>
GLfloat gold_ambient[] = {0.24725, 0.1995, 0.0745, 1.0};
GLfloat gold_diffuse[] = {0.75164, 0.60648, 0.22648, 1.0};
GLfloat gold_shininess = 0.4 * 128;
GLfloat mat_gold_ambient_and_diffuse[4] = {0.5f, 0.25f, 0.125f, 1};
GLfloat lone[4] = {1, 2, 3, 4};
GLint int_ambient[4] = {1, 2, 3, 4};
GLfloat three_ambient[3] = {1, 2, 3};
GLfloat three_diffuse[4] = {1, 2, 3, 1};
GLfloat twice_ambient_and_diffuse[4] = {1, 1, 1, 1};
GLfloat twice_diffuse[4] = {0, 0, 0, 1};
struct m { const char *name; GLfloat diffuse[4]; GLfloat shininess; };
struct m plastic = {0, {0.5, 0, 0, 1}, 32};
struct m list[] = {{"gold", {1, 1, 0, 1}, 1}, {"", {0, 1, 0, 1}, 2}, {.shininess = 3, .name = "named"}};
GLfloat late_diffuse[4];
struct { char name[8]; GLfloat emission[4]; } in_place = {"glow", {1, 0.5, 0, 1}};
GLfloat late_diffuse[4] = {0.25, 0.25, 0.25, 1};
"""


def test_the_header_naming_rule_and_its_edge_cases(tmp_path):
    path = _write(tmp_path, "m.h", HEADER)
    table = c_header.read_table(path)
    assert table.names() == ["gold", "mat_gold", "plastic", "list_1", "named", "glow", "late"]
    assert table.entry("glow").front.emission == (1.0, 0.5, 0.0, 1.0)
    assert table.entry("late").front.diffuse == (0.25, 0.25, 0.25, 1.0) and table.entry("late").source.line == 18
    assert table.entry("mat_gold").front.ambient == table.entry("mat_gold").front.diffuse == (0.5, 0.25, 0.125, 1.0)
    assert table.entry("gold").front.shininess == np.float32(0.4 * 128)
    assert table.entry("named").front.diffuse == (0.0, 0.0, 0.0, 0.0)     # an uninitialised member: C's zeros
    assert table.entry("gold").source.line == 3 and table.entry("list_1").source.line == 15
    messages = [str(problem) for problem in table.problems]
    expected = [(7, "'lone' fits no material"), (8, "integer array"), (9, "has 3 numbers; glMaterialfv reads 4"),
                (12, "gives diffuse a second time"), (15, "a second material named 'gold'"),
                (8, "material 'int' skipped"), (9, "material 'three' skipped"), (11, "material 'twice' skipped")]
    for (line, cause), message in zip(sorted(expected), sorted(messages, key=lambda m: int(m.split(":")[1]))):
        assert message.startswith(f"{path}:{line}:") and cause in message, message
    assert len(messages) == len(expected)
    warned = {w.cause.split("'")[1]: w.cause for w in table.warnings}
    assert "specular, emission" in warned["gold"] and "ambient" in warned["plastic"]


@pytest.mark.parametrize("text, where, cause", [
    ("float f(void) { return 1; }\nfloat x_ambient[4] = {1, 1, 1, 1};\n", "1:7", "'f' is a function definition"),
    ("#include <math.h>\nfloat x_shininess = sqrt(2.0);\n", "2:21", "calls sqrt"),
    ("float a = 1;\nfloat x_shininess = a;\n", "2:21", "refers to 'a'"),
    ("float x_shininess = sizeof(float);\n", "1:21", "operator 'sizeof'"),
    ("float x_shininess = 1 ? 2 : 3;\n", "1:21", "TernaryOp"),
    ("float x_ambient[4] = {1, 2, (3, 4)};\n", "1:30", "ExprList"),
    ("float x_ambient[4];\n", "1:7", "'x_ambient' has no initialiser"),
    ("float x_ambient[4] = {1, 2, 3, 4}\n", "1:1", "syntax error at the end of the file"),
    ("float a_ambient[4] = {1, 2, 3, 4};\nstatic 7const float x_ambient[4] = {1, 2, 3, 4};\n", "2:1",
     "syntax error near here: Invalid declaration"),
    ("float x_ambient[4] = {1, 2, 3, 4};\nint y = x_ambient[0] == 1;\n", "2:9", "operator '=='"),
    ("float x_ambient[4] = {1, 2, 3, 4};\nfloat *y = x_ambient;\n", "2:12", "refers to 'x_ambient'"),
    ("float x_ambient[4] = {1, 2, 3, 4};\nfloat y = x_ambient[1];\n", "2:11", "refers to another object"),
])
def test_the_header_reader_refuses_anything_but_plain_initialisers(tmp_path, text, where, cause, capsys):
    path = _write(tmp_path, "h.h", "// shininess: gl\n" + text)
    line, column = where.split(":")
    with pytest.raises(TableError, match=cause) as refused:
        c_header.read_table(path)
    assert str(refused.value).startswith(f"{path}:{int(line) + 1}:{column}")
    out = tmp_path / "out.json"
    assert main(["convert", str(path), "-o", str(out)]) == 2
    assert cause.split("'")[0] in capsys.readouterr().err and not out.exists()


def test_gl_types_need_no_include_and_an_undeclared_unit_refuses_a_header_with_shininess(tmp_path):
    table = c_header.read_table(_write(tmp_path, "a.h", "GLfloat red_diffuse[] = {1, 0, 0, 1};\n"))
    assert table.names() == ["red"] and table.problems == []
    with pytest.raises(TableError, match="does not declare their unit"):
        c_header.read_table(_write(tmp_path, "b.h", "GLfloat red_shininess = 5;\n"))
    assert c_header.read_table(tmp_path / "b.h", "gl").entry("red").front.shininess == 5.0


@pytest.mark.parametrize("name, text, cause", [
    ("t.csv", "# only comments\n", "no header line"),
    ("t.csv", "name,diffuse_r,diffuse_g\n", "diffuse has no diffuse_b column"),
    ("t.csv", "name,diffuse_r,diffuse_g,diffuse_b,colour\n", "unknown column 'colour'"),
    ("t.csv", "diffuse_r,diffuse_g,diffuse_b\n", "no 'name' column"),
    ("t.json", '{"a": {"diffuse": [1, 1, 1]}', "Expecting"),
    ("t.json", '{"a": [1, 1, 1]}', "is not a material"),
    ("t.json", '[{"name": "a"}]', "a JSON material table is an object"),
    ("t.h", "float f(void) { return 1.0f; }\n", "function definition"),
    ("t.h", "\xff\n", "cannot"),
])
def test_a_malformed_file_exits_2_from_convert_and_writes_nothing(tmp_path, name, text, cause, capsys):
    path = tmp_path / name
    path.write_bytes(text.encode("latin-1") if "\xff" in text else text.encode())
    out = tmp_path / "out.json"
    out_csv = tmp_path / "out.csv"
    assert main(["convert", str(path), "-o", str(out)]) == 2
    assert main(["convert", str(path), "-o", str(out_csv)]) == 2
    err = capsys.readouterr().err
    assert cause in err and str(path) in err
    assert list(tmp_path.iterdir()) == [path]


def test_a_header_may_include_a_file_beside_it_and_positions_name_that_file(tmp_path):
    _write(tmp_path, "colours.h", "GLfloat blue_diffuse[4] = {0, 0, 1, 1};\nGLfloat blue_specular[3] = {1, 1, 1};\n")
    path = _write(tmp_path, "main.h", '#include <GL/gl.h>\n#include "colours.h"\nGLfloat red_diffuse[] = {1, 0, 0, 1};\n')
    table = c_header.read_table(path)
    assert table.names() == ["red"]
    assert str(table.problems[0]).startswith(f"{tmp_path / 'colours.h'}:2:9: blue_specular has 3 numbers")
    refused = _write(tmp_path, "code.h", "float f(void) { return 1; }\n")
    with pytest.raises(TableError, match=f"^{refused}:1:7: 'f' is a function definition"):
        c_header.read_table(_write(tmp_path, "top.h", '#include "code.h"\n'))


@pytest.mark.parametrize("example", EXAMPLE_FILES)
def test_mutated_examples_read_or_are_refused_with_a_position_never_a_traceback(tmp_path, example):
    rng = np.random.default_rng(31)
    text = (EXAMPLES / example).read_text()
    alphabet = list(',;"{}[]()0123456789.-+eEf*/_ \n#:abxyz\\\'')
    outcomes = {"read": 0, "refused": 0}
    for _ in range(60):
        chars = list(text)
        for _ in range(int(rng.integers(1, 5))):
            k = int(rng.integers(len(chars)))
            operation = int(rng.integers(3))
            if operation == 0:
                del chars[k]
            elif operation == 1:
                chars.insert(k, str(rng.choice(alphabet)))
            else:
                chars[k] = str(rng.choice(alphabet))
        path = _write(tmp_path, example, "".join(chars))
        try:
            table = READERS[path.suffix](path)
        except TableError as error:
            assert str(error).startswith(str(path.parent)) and error.where.line >= 1, str(error)
            outcomes["refused"] += 1
            continue
        assert all(problem.where.line >= 1 for problem in table.problems + table.warnings)
        outcomes["read"] += 1
    assert outcomes["read"] and outcomes["refused"], outcomes


def test_a_header_declared_in_fractions_matches_the_same_header_in_gl_units(tmp_path, capsys):
    fraction = _write(tmp_path, "f.h", "/* shininess: fraction */\nGLfloat gold_shininess = 0.4;\n"
                                       "struct { GLfloat shininess; } tin = {0.078125};\n")
    gl = _write(tmp_path, "g.h", "GLfloat gold_shininess = 0.4f * 128;\nstruct { GLfloat shininess; } tin = {10};\n")
    out = tmp_path / "g.json"
    assert main(["convert", str(gl), "-o", str(out), "--shininess-unit", "gl"]) == 0
    by_fraction, by_gl = c_header.read_table(fraction), normalised_json.read_table(out)
    assert [(e.name, e.front) for e in by_fraction.entries] == [(e.name, e.front) for e in by_gl.entries]
    assert by_fraction.entry("gold").extra("shininess_fraction") == float(np.float32(0.4))
    assert main(["convert", str(fraction), "-o", str(tmp_path / "x.json"), "--shininess-unit", "gl"]) == 2
    assert "declared twice" in capsys.readouterr().err and not (tmp_path / "x.json").exists()


def test_shininess_unit_is_refused_for_a_reader_that_takes_none(tmp_path, capsys, monkeypatch):
    from legacy_gl.addon.materials import table_forms
    monkeypatch.setitem(table_forms.READERS, ".mtl", "normalised_json:read_table")
    path = _write(tmp_path, "t.mtl", "newmtl a\n")
    assert main(["convert", str(path), "-o", str(tmp_path / "t.json"), "--shininess-unit", "gl"]) == 2
    assert "--shininess-unit does not apply to .mtl files" in capsys.readouterr().err
    assert not (tmp_path / "t.json").exists()
