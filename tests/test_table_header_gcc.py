"""C material headers read by our interpreter against gcc compiling them: every value of every
material is the float32 gcc's program holds (printed with %a), bit for bit. gcc is the Mesa
reference's compiler, so this module is marked ``mesa`` (tests/conftest.py)."""
from __future__ import annotations

import random
import subprocess
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

from legacy_gl.addon.materials import c_header

ROOT = Path(__file__).resolve().parents[1]
COLOURS = ("ambient", "diffuse", "specular", "emission")

FORMS = """// shininess: gl
#include <GL/gl.h>
GLfloat doubles_ambient[] = {0.24725, 0.1995, 0.0745, 1.0};
GLfloat doubles_diffuse[4] = {0.1234567890123456789, 1e-3, -0.75, 1e-40};
GLfloat doubles_specular[4] = {1.0 / 3, 1 / 3, (GLfloat)(2.0 / 3.0), 3.4e38};
GLfloat doubles_shininess = 0.4 * 128;
GLfloat floats_ambient[4] = {0.1f, 0.2f * 3.0f, 0.1f + 0.2, 0x1.fffffep-1f};
GLfloat floats_diffuse[4] = {1e-40f, -0.0f, 3.4e38f, .5f};
GLfloat floats_specular[] = {1.000000059604644776130284890830237651124648937988281250000000000f, 1.000000059604644776130284890830237651124648937988281250000000000, 7.006492321624085354618647916449580656401e-46f, 0x1.000001p+0f};
GLint floats_shininess = 100;
GLfloat hex_ambient[4] = {0x1.00000100000000001p+0f, 0x1.000001p+0f, 0x.8p1f, -0x10p-4f};
GLdouble wide_emission[4] = {0.1, 0.7, 1.0 / 7, 1e-300};
GLfloat wide_shininess[] = {12.8};
struct material { const char *name; GLfloat ambient[4], diffuse[4]; double shininess; };
struct material single = {"single", {0.329412, 0.223529, 0.027451, 1.0}, {0.780392f, 0.568627f, 0.113725f}, 27.8974};
struct material several[] = {
    {"one", {0.02, 0.02, 0.02, 1.0}, {0.01, 0.01, 0.01, 1.0}, 0.078125 * 128},
    {.diffuse = {0.5, 0.4, 0.4, 1.0}, .name = "two", .shininess = 10.0 / 3},
};
"""
FORMS_PRINTED = {
    "doubles": {"ambient": "doubles_ambient[{i}]", "diffuse": "doubles_diffuse[{i}]",
                "specular": "doubles_specular[{i}]", "shininess": "doubles_shininess"},
    "floats": {"ambient": "floats_ambient[{i}]", "diffuse": "floats_diffuse[{i}]",
               "specular": "floats_specular[{i}]", "shininess": "floats_shininess"},
    "hex": {"ambient": "hex_ambient[{i}]"},
    "wide": {"emission": "wide_emission[{i}]", "shininess": "wide_shininess[0]"},
    "single": {"ambient": "single.ambient[{i}]", "diffuse": "single.diffuse[{i}]", "shininess": "single.shininess"},
    "one": {"ambient": "several[0].ambient[{i}]", "diffuse": "several[0].diffuse[{i}]",
            "shininess": "several[0].shininess"},
    "two": {"ambient": "several[1].ambient[{i}]", "diffuse": "several[1].diffuse[{i}]",
            "shininess": "several[1].shininess"},
}
EXAMPLE_PRINTED = {
    "red_plastic": {"ambient": "red_plastic_ambient[{i}]", "diffuse": "red_plastic_diffuse[{i}]",
                    "specular": "red_plastic_specular[{i}]", "shininess": "red_plastic_shininess"},
    "cyan_plastic": {"ambient": "cyan_plastic_ambient[{i}]", "diffuse": "cyan_plastic_diffuse[{i}]",
                     "specular": "cyan_plastic_specular[{i}]", "shininess": "cyan_plastic_shininess[0]"},
    "mat": {"specular": "mat_specular[{i}]", "shininess": "mat_shininess[0]"},
    **{name: {part: f"{c}.{part}" + ("[{i}]" if part != "shininess" else "") for part in COLOURS + ("shininess",)}
       for name, c in (("white plastic", "white_plastic"), ("black rubber", "rubbers[0]"),
                       ("red rubber", "rubbers[1]"))},
}


def _gcc_values(tmp_path: Path, header: Path, printed: dict) -> dict:
    """{(material, part): [float32 values]} as gcc's program holds them (GLfloat, as glMaterialfv gets them)."""
    lines = ["#include <GL/gl.h>", f'#include "{header.resolve()}"', "#include <stdio.h>", "int main(void) {"]
    for material, parts in printed.items():
        for part, expression in parts.items():
            count = 1 if part == "shininess" else 4
            for i in range(count):
                lines.append(f'    printf("%s|%s|%a\\n", "{material}", "{part}", (double)(GLfloat)({expression.format(i=i)}));')
    lines += ["    return 0;", "}"]
    program = tmp_path / "print_materials.c"
    program.write_text("\n".join(lines) + "\n")
    subprocess.run(["gcc", "-std=c99", "-O0", "-w", str(program), "-o", str(tmp_path / "print_materials")],
                   check=True, timeout=60)
    output = subprocess.run([str(tmp_path / "print_materials")], capture_output=True, text=True, check=True,
                            timeout=30).stdout
    values: dict = {}
    for line in output.splitlines():
        material, part, value = line.split("|")
        values.setdefault((material, part), []).append(float.fromhex(value))
    return values


def _count(printed: dict) -> int:
    return sum(1 if part == "shininess" else 4 for parts in printed.values() for part in parts)


def _assert_same_bits(table, gcc: dict) -> int:
    compared = 0
    for (material, part), expected in gcc.items():
        entry = table.entry(material)
        ours = [entry.front.shininess] if part == "shininess" else list(getattr(entry.front, part))
        assert np.array(ours, np.float32).view(np.uint32).tolist() == \
            np.array(expected, np.float32).view(np.uint32).tolist(), (material, part, ours, expected)
        compared += len(expected)
    return compared


def test_the_forms_of_a_header_hold_what_gcc_computes(tmp_path):
    header = tmp_path / "forms.h"
    header.write_text(FORMS)
    table = c_header.read_table(header)
    assert table.problems == []
    assert _assert_same_bits(table, _gcc_values(tmp_path, header, FORMS_PRINTED)) == _count(FORMS_PRINTED) == 62


def test_the_example_header_holds_what_gcc_computes(tmp_path):
    header = ROOT / "examples" / "materials" / "materials.h"
    table = c_header.read_table(header)
    assert table.problems == [] and sorted(table.names()) == sorted(EXAMPLE_PRINTED)
    assert _assert_same_bits(table, _gcc_values(tmp_path, header, EXAMPLE_PRINTED)) == _count(EXAMPLE_PRINTED) == 82


def _just_past_a_float32_midpoint(rng: random.Random) -> str:
    """A decimal just above the midpoint between a float32 with an even last bit and the next one:
    the nearest double is the midpoint itself, so rounding through a double goes the other way."""
    low = np.float32(rng.uniform(0.001, 1000.0))
    if int(low.view(np.uint32)) & 1:
        low = np.nextafter(low, np.float32(0))
    high = np.nextafter(low, np.float32(np.inf))
    midpoint = (Fraction(float(low)) + Fraction(float(high))) / 2
    value = midpoint + midpoint / 2**70
    digits = 40
    scaled = value * 10**digits
    return f"{scaled.numerator // scaled.denominator}e-{digits}"


def test_random_float_literals_are_rounded_as_gcc_rounds_them(tmp_path):
    rng = random.Random(2024)
    lines, printed = ["// shininess: gl"], {}
    for index in range(120):
        numbers = []
        for _ in range(4):
            kind = rng.randrange(4)
            if kind == 0:
                text = _just_past_a_float32_midpoint(rng) + "f"
            else:
                mantissa = "".join(rng.choice("0123456789") for _ in range(rng.randint(1, 22)))
                text = f"{mantissa[0]}.{mantissa[1:]}e{rng.randint(-30, 30)}" + ("f" if kind == 1 else "")
            numbers.append(("-" if rng.random() < 0.2 else "") + text)
        lines.append(f"float random{index}_diffuse[4] = {{{', '.join(numbers)}}};")
        printed[f"random{index}"] = {"diffuse": f"random{index}_diffuse[{{i}}]"}
    header = tmp_path / "random.h"
    header.write_text("\n".join(lines) + "\n")
    table = c_header.read_table(header)
    assert table.problems == [] and len(table.entries) == 120
    assert _assert_same_bits(table, _gcc_values(tmp_path, header, printed)) == 480


@pytest.mark.parametrize("text", ["float x_ambient[4] = {1.000000059604644776130284890830237651124648937988281250000000000f};"])
def test_the_double_rounding_case_differs_from_rounding_through_a_double(tmp_path, text):
    """The case the random test covers, pinned: gcc and the reader give 0x1.000002p+0, not 1."""
    header = tmp_path / "one.h"
    header.write_text(text + "\n")
    [entry] = c_header.read_table(header).entries
    assert entry.front.ambient[0] == float.fromhex("0x1.000002p+0") != float(np.float32(float(text.split("{")[1][:-3])))
