"""The C preprocessor step: pcpp, the bundled headers, and includes only beside the script.

* ``#include <x.h>`` is served only from the bundled headers (``addon/script/headers``).
* ``#include "x.h"`` is looked up beside the including file, then in the bundled headers.
  An absolute path, or one that leaves the script's folder (``../x.h``, a symlink out), is
  a ScriptError at the directive.
* Every file must be UTF-8 (a decode error is a ScriptError at the line and column of the
  first bad byte; there is no latin-1 fallback, so a binary file is never half-read) and at
  most ``MAX_SOURCE_BYTES`` long, all files together at most ``MAX_TOTAL_BYTES``.

The output keeps pcpp's ``#line`` markers, so pycparser reports original positions.

Speed: pcpp is slow on the GL headers (~60 ms), so the leading run of ``#include <...>``
lines of a script (the usual opening) is preprocessed once per set of headers and cached
with the macros it defines (``preprocess_script``). The code after it goes through pcpp
with those macros, or, when it has no directives, line continuations or function-like
macro uses, through ``expand_object_macros``, which does exactly what pcpp would do there
(replace the headers' object-like macros) and keeps every line where it was; the tests
compare the two on the example scripts.
"""
from __future__ import annotations

import io
import os
import re
from dataclasses import dataclass
from pathlib import Path

from pcpp import Preprocessor
from pcpp.parser import OutputDirective, Action

from ..runtime.interface import ScriptError, SourcePosition

HEADERS_DIR = Path(__file__).resolve().parents[1] / "headers"
MAX_SOURCE_BYTES = 4 * 2**20        # a script with big vertex tables fits; a 20 MB file fails at once
MAX_TOTAL_BYTES = 16 * 2**20
MAX_INCLUDE_DEPTH = 40
MAX_EXPANDED_TOKENS = 2_000_000     # all macro expansions together (a "macro bomb" stops here)


def user_file_name(name: str, main_file: str) -> str:
    """A file name as pcpp reports it (relative to the working folder), as the user knows it:
    the script's path as given, a file beside it relative to that; others unchanged."""
    try:
        resolved = Path(name).resolve()
        main = Path(main_file).resolve()
        if resolved == main:
            return main_file
        if resolved.is_relative_to(main.parent):
            return str(Path(main_file).parent / resolved.relative_to(main.parent))
    except (OSError, ValueError):
        pass
    return name


def decode_source(data: bytes, name: str) -> str:
    """UTF-8 text of a source file, or a positioned ScriptError at the first bad byte."""
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as error:
        before = data[:error.start]
        line = before.count(b"\n") + 1
        column = error.start - (before.rfind(b"\n") + 1) + 1
        raise ScriptError(f"the file is not UTF-8 text: byte 0x{data[error.start]:02x} cannot be decoded",
                          SourcePosition(name, line, column)) from None
    if text.startswith("\ufeff"):
        text = text[1:]
    if "\0" in text:
        offset = text.index("\0")
        line = text.count("\n", 0, offset) + 1
        column = offset - (text.rfind("\n", 0, offset) + 1) + 1
        raise ScriptError("the file contains a NUL byte: not C source text", SourcePosition(name, line, column))
    return text


def read_source(path: Path, name: str, position: SourcePosition | None) -> str:
    size = path.stat().st_size
    if size > MAX_SOURCE_BYTES:
        raise ScriptError(f"source file {name} is too large: {size:,} bytes (limit {MAX_SOURCE_BYTES:,})",
                          position or SourcePosition(name, 1, 1))
    return decode_source(path.read_bytes(), name)


class _ScriptPreprocessor(Preprocessor):
    def __init__(self, script_dir: Path):
        super().__init__()
        self.script_dir = script_dir.resolve()
        self.add_path(str(HEADERS_DIR))
        self.errors: list[ScriptError] = []
        self.total_bytes = 0
        self.line_directive = "#line"
        self.expanded_tokens = 0

    def _directive_position(self) -> SourcePosition:
        directive = self.lastdirective
        if directive is None:
            return SourcePosition("<preprocessor>", 1, 1)
        return SourcePosition(directive.source or "<script>", directive.lineno, 1)

    def _allowed(self, path: Path) -> bool:
        return path.is_relative_to(self.script_dir) or path.is_relative_to(HEADERS_DIR)

    def on_file_open(self, is_system_include, includepath):
        position = self._directive_position()
        written = self._written_name()
        if written is not None:
            if os.path.isabs(written):
                raise ScriptError(f"#include of an absolute path ({written}) is not allowed: "
                                  "includes must be beside the script", position)
            if ".." in Path(written).parts:
                raise ScriptError(f"#include \"{written}\" leaves the script's folder: not allowed", position)
        path = Path(includepath)
        if not path.is_file():
            raise IOError(includepath)
        resolved = path.resolve()
        if not self._allowed(resolved):
            raise ScriptError(f"#include \"{written}\" resolves outside the script's folder: not allowed", position)
        if len(self.include_stack()) > MAX_INCLUDE_DEPTH:
            raise ScriptError(f"#include nested more than {MAX_INCLUDE_DEPTH} deep", position)
        name = written or path.name
        text = read_source(resolved, name, position)
        self.total_bytes += len(text)
        if self.total_bytes > MAX_TOTAL_BYTES:
            raise ScriptError(f"the script and its includes exceed {MAX_TOTAL_BYTES:,} bytes", position)
        return io.StringIO(text)

    def include_stack(self):
        return self.temp_path

    def _written_name(self) -> str | None:
        return getattr(self, "_current_include", None)

    def include(self, tokens, original_line):
        # remember the file name as written, so on_file_open can judge it
        written = None
        if tokens:
            if tokens[0].type == self.t_STRING:
                written = tokens[0].value[1:-1]
            elif tokens[0].value == "<":
                written = "".join(t.value for t in tokens[1:] if t.value != ">")
        self._current_include = written
        yield from super().include(tokens, original_line)

    def expand_macros(self, tokens, *args, **kwargs):
        expanded = super().expand_macros(tokens, *args, **kwargs)
        self.expanded_tokens += len(expanded)
        if self.expanded_tokens > MAX_EXPANDED_TOKENS:
            first = tokens[0] if tokens else None
            position = SourcePosition(getattr(first, "source", None) or "<script>", getattr(first, "lineno", 0), 1)
            raise ScriptError(f"macro expansion produces more than {MAX_EXPANDED_TOKENS:,} tokens", position)
        return expanded

    def on_include_not_found(self, is_malformed, is_system_include, curdir, includepath):
        position = self._directive_position()
        if is_malformed:
            raise ScriptError(f"malformed #include {includepath}", position)
        where = "among the bundled headers" if is_system_include else "beside the script or among the bundled headers"
        raise ScriptError(f"#include file '{includepath}' not found {where}", position)

    def on_error(self, file, line, msg):
        self.errors.append(ScriptError(f"preprocessor: {msg}", SourcePosition(file or "<script>", line, 1)))

    def on_directive_unknown(self, directive, toks, ifpassthru, precedingtoks):
        if directive.value == "pragma":
            raise OutputDirective(Action.IgnoreAndRemove)
        position = SourcePosition(directive.source or "<script>", directive.lineno, 1)
        if directive.value in ("error",):
            message = "".join(t.value for t in toks).strip()
            raise ScriptError(f"#error {message}", position)
        if directive.value == "warning":
            raise OutputDirective(Action.IgnoreAndRemove)
        raise ScriptError(f"unknown preprocessor directive #{directive.value}", position)


def _run_pcpp(text: str, name: str, script_dir: Path, macros: dict | None = None):
    """pcpp over ``text``; returns (output, the preprocessor)."""
    pre = _ScriptPreprocessor(script_dir)
    if macros:
        pre.macros.update(macros)
    try:
        pre.parse(text, source=name)
        out = io.StringIO()
        pre.write(out)
    except ScriptError as error:
        if error.position is not None:
            error.position = SourcePosition(user_file_name(error.position.file, name), error.position.line,
                                            error.position.column)
        raise
    except RecursionError:
        raise ScriptError("preprocessor: macros nest too deeply", SourcePosition(name, 1, 1)) from None
    except Exception as error:  # pcpp's own failures on malformed input
        position = pre._directive_position()
        raise ScriptError(f"preprocessor failed: {type(error).__name__}: {error}", position) from None
    if pre.errors:
        error = pre.errors[0]
        error.position = SourcePosition(user_file_name(error.position.file, name), error.position.line,
                                        error.position.column)
        raise error
    return out.getvalue(), pre


_SYSTEM_INCLUDE = re.compile(r"#[ \t]*include[ \t]*<([A-Za-z0-9_./]+)>[ \t]*(?://[^\n]*)?(?=\n)")


def system_include_prefix(text: str) -> tuple[int, tuple[str, ...]]:
    """The leading part of a script made only of comments, blank lines and ``#include <...>``
    lines: (its length, the headers in order). Preprocessing it depends on nothing but the
    bundled headers, so its result can be shared between scripts."""
    position, end, headers = 0, 0, []
    length = len(text)
    while position < length:
        if text[position] in " \t\r\n\f\v":
            position += 1
        elif text.startswith("//", position):
            newline = text.find("\n", position)
            position = length if newline < 0 else newline
        elif text.startswith("/*", position):
            close = text.find("*/", position + 2)
            if close < 0:
                break
            position = close + 2
        else:
            match = _SYSTEM_INCLUDE.match(text, position)
            if not match:
                break
            headers.append(match.group(1))
            position = end = match.end()
    return end, tuple(headers)


@dataclass
class PreprocessedScript:
    """A script after preprocessing, split where its system-header prefix ends."""
    name: str
    prefix_key: tuple          # () when there is no shared prefix
    prefix_text: str           # the preprocessed prefix (the headers' declarations)
    body_text: str             # the rest, line numbers as in the file

    @property
    def text(self) -> str:
        return self.prefix_text + self.body_text


_PREFIX_CACHE: dict = {}


def _headers_signature() -> tuple:
    return tuple(sorted((str(p.relative_to(HEADERS_DIR)), p.stat().st_mtime_ns, p.stat().st_size)
                        for p in HEADERS_DIR.rglob("*.h")))


def preprocess_script(path: Path) -> PreprocessedScript:
    """Preprocesses the script; the output of a leading run of ``#include <...>`` lines is
    cached (keyed by the headers and their files' stamps), so most imports only run pcpp
    over their own code."""
    path = Path(path)
    name = str(path)
    if not path.is_file():
        raise ScriptError(f"script {name} not found", SourcePosition(name, 0, 0))
    text = read_source(path, name, None)
    end, headers = system_include_prefix(text)
    if not headers:
        output, _ = _run_pcpp(text, name, path.parent)
        return PreprocessedScript(name, (), "", output)
    key = (headers, _headers_signature())
    cached = _PREFIX_CACHE.get(key)
    if cached is None:
        includes = "".join(f"#include <{header}>\n" for header in headers)
        try:
            output, pre = _run_pcpp(includes, "<prefix>", HEADERS_DIR)
        except ScriptError:
            output, _ = _run_pcpp(text, name, path.parent)       # the same error, positioned in the script
            return PreprocessedScript(name, (), "", output)
        cached = (output, dict(pre.macros))
        if len(_PREFIX_CACHE) > 32:
            _PREFIX_CACHE.clear()
        _PREFIX_CACHE[key] = cached
    prefix_output, macros = cached
    first_line = text.count("\n", 0, end) + 1
    body_output = expand_object_macros(text[end:], name, first_line, macros)
    if body_output is None:
        body_output, _ = _run_pcpp("\n" * (first_line - 1) + text[end:], name, path.parent, macros)
    return PreprocessedScript(name, key, prefix_output, body_output)


_FAST_TOKEN = re.compile(r"""(?P<comment>//[^\n]*|/\*.*?\*/)|(?P<string>"(?:\\.|[^"\\\n])*"|'(?:\\.|[^'\\\n])*')"""
                         r"|(?P<ident>[A-Za-z_][A-Za-z0-9_]*)|(?P<number>\.?[0-9](?:[eEpP][+-]|[A-Za-z0-9_.])*)"
                         r"|(?P<other>.)", re.S)
_DIRECTIVE_LINE = re.compile(r"^[ \t]*#", re.M)
_SPECIAL_NAMES = {"__LINE__", "__FILE__", "__DATE__", "__TIME__", "__COUNTER__", "__INCLUDE_LEVEL__",
                  "defined", "_Pragma"}
MAX_MACRO_DEPTH = 64


def expand_object_macros(body: str, name: str, first_line: int, macros: dict) -> str | None:
    """A fast path for the code after the headers: when it has no directives, no line
    continuations and uses no function-like macro, expanding the headers' object-like
    macros is all the preprocessor would do. Comments become spaces (newlines kept, so
    line numbers are the file's). Returns None when pcpp must do it."""
    if _DIRECTIVE_LINE.search(body) or "\\\n" in body or '"' in name or "\\" in name or "??" in body:
        return None
    out = [f'#line {first_line} "{name}"\n']
    expansions: dict[str, str] = {}
    for match in _FAST_TOKEN.finditer(body):
        kind = match.lastgroup
        text = match.group()
        if kind == "comment":
            out.append(" " + "\n" * text.count("\n"))
        elif kind == "ident":
            if text in _SPECIAL_NAMES:
                return None
            macro = macros.get(text)
            if macro is None:
                out.append(text)
                continue
            expansion = expansions.get(text)
            if expansion is None:
                expansion = _expand(text, macros, frozenset(), 0)
                if expansion is None:
                    return None
                expansions[text] = expansion
            out.append(expansion)
        elif kind == "other" and text == "/" and body.startswith("/*", match.start()):
            return None            # an unterminated comment: pcpp reports it
        else:
            out.append(text)
    return "".join(out)


def _expand(identifier: str, macros: dict, disabled: frozenset, depth: int) -> str | None:
    macro = macros[identifier]
    if macro.arglist is not None or depth > MAX_MACRO_DEPTH:
        return None
    value = "".join(token.value for token in macro.value)
    if "#" in value:
        return None
    disabled = disabled | {identifier}
    pieces = []
    for match in _FAST_TOKEN.finditer(value):
        text = match.group()
        if match.lastgroup == "ident" and text in macros and text not in disabled:
            if text in _SPECIAL_NAMES:
                return None
            inner = _expand(text, macros, disabled, depth + 1)
            if inner is None:
                return None
            pieces.append(inner)
        elif match.lastgroup == "ident" and text in _SPECIAL_NAMES:
            return None
        else:
            pieces.append(text)
    return " ".join(pieces) if len(pieces) > 1 else "".join(pieces)


def preprocess(path: Path) -> str:
    """The preprocessed text of the script at ``path`` (with #line markers)."""
    return preprocess_script(path).text
