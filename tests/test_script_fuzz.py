"""Fuzz: the example scripts, mutated (tokens and lines deleted, duplicated, swapped or
replaced, random bytes inserted, the text truncated), imported with a small step budget.

Every input must end in success or a positioned ScriptError — never another exception,
an "internal error" (a bug that the interpreter caught), or a hang. 5,000 inputs,
derandomized so a failure reproduces.
"""
from __future__ import annotations

import re
import time
from pathlib import Path

from hypothesis import HealthCheck, given, settings, strategies as st

from legacy_gl.addon.script.importer import import_script
from legacy_gl.addon.script.runtime.interface import ScriptError
from legacy_gl.addon.script.c.program import Limits

EXAMPLES = sorted((Path(__file__).resolve().parents[1] / "examples").glob("*.c"))
SOURCES = {path.name: path.read_bytes() for path in EXAMPLES}
TOKEN = re.compile(rb"\s+|[A-Za-z_][A-Za-z0-9_]*|\d+\.?\d*[fF]?|\"[^\"\n]*\"|'[^'\n]*'|.", re.S)
FUZZ_LIMITS = Limits(step_budget=200_000, recursion_depth=200, memory_bytes=32 * 2**20)
INPUTS = 5000


def tokens_of(data: bytes) -> list[bytes]:
    return TOKEN.findall(data)


def split_after_includes(data: bytes) -> tuple[bytes, bytes]:
    """The example's opening comment and #include lines, and the rest."""
    end = 0
    for match in re.finditer(rb"^#include[^\n]*\n", data, re.M):
        end = match.end()
    return data[:end], data[end:]


@st.composite
def mutated_script(draw) -> tuple[str, bytes]:
    """24 in 25 inputs mutate the code after the #include lines; one in 25 anywhere
    (those preprocess the GL headers anew, which makes them several times slower)."""
    name = draw(st.sampled_from(sorted(SOURCES)))
    head, rest = split_after_includes(SOURCES[name])
    if draw(st.integers(0, 2**20)) % 25 == 17:    # (hypothesis favours the ends of a small range)
        head, rest = b"", head + rest
    pieces = tokens_of(rest)
    for _ in range(draw(st.integers(1, 4))):
        kind = draw(st.sampled_from(["delete", "duplicate", "swap", "replace", "bytes", "truncate",
                                     "delete line", "duplicate line", "swap lines", "number"]))
        if not pieces:
            break
        i = draw(st.integers(0, len(pieces) - 1))
        if kind == "delete":
            del pieces[i:i + draw(st.integers(1, 3))]
        elif kind == "duplicate":
            pieces.insert(i, pieces[i])
        elif kind == "swap":
            j = draw(st.integers(0, len(pieces) - 1))
            pieces[i], pieces[j] = pieces[j], pieces[i]
        elif kind == "replace":
            pieces[i] = draw(st.sampled_from(pieces))
        elif kind == "bytes":
            pieces.insert(i, draw(st.binary(min_size=1, max_size=6)))
        elif kind == "truncate":
            pieces = pieces[:i]
        elif kind == "number":
            pieces[i] = draw(st.sampled_from([b"0", b"-1", b"1e30", b"2147483647", b"0.0/0.0", b"100000",
                                              b"1 << 31", b"-0x80000000", b"99999999999"]))
        else:
            lines = b"".join(pieces).split(b"\n")
            k = draw(st.integers(0, len(lines) - 1))
            if kind == "delete line":
                del lines[k]
            elif kind == "duplicate line":
                lines.insert(k, lines[k])
            else:
                m = draw(st.integers(0, len(lines) - 1))
                lines[k], lines[m] = lines[m], lines[k]
            pieces = tokens_of(b"\n".join(lines))
    return name, head + b"".join(pieces)


def test_examples_import_unmutated():
    for path in EXAMPLES:
        assert import_script(path, limits=FUZZ_LIMITS).frames


def test_fuzz_mutated_examples(tmp_path_factory):
    folder = tmp_path_factory.mktemp("fuzz")
    path = folder / "fuzzed.c"
    outcomes = {"imported": 0, "script error": 0}
    slowest = [0.0]

    @settings(max_examples=INPUTS, deadline=None, derandomize=True, database=None,
              suppress_health_check=list(HealthCheck))
    @given(mutated_script())
    def one_input(case):
        name, data = case
        path.write_bytes(data)
        start = time.perf_counter()
        try:
            import_script(path, limits=FUZZ_LIMITS)
            outcomes["imported"] += 1
        except ScriptError as error:
            assert error.position is not None, f"{name} mutated: error without position: {error.message}"
            assert not error.message.startswith("internal error"), f"{name} mutated: {error}"
            outcomes["script error"] += 1
        elapsed = time.perf_counter() - start
        slowest[0] = max(slowest[0], elapsed)
        assert elapsed < 10, f"{name} mutated took {elapsed:.1f} s"

    one_input()
    assert sum(outcomes.values()) >= INPUTS
    assert outcomes["imported"] > 0 and outcomes["script error"] > 0
    print(f"fuzz: {outcomes}, slowest input {slowest[0]:.2f} s")
