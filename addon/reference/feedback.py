"""Mesa's own lit vertex colours, through GL feedback mode (GL_3D_COLOR).

A small C program (replay.c) executes a list of GL calls against Mesa; this
module feeds it calls and reads back the feedback buffer exactly (hex floats).
One process serves any number of batches, so thousands of random states cost
one GL context."""
from __future__ import annotations

import subprocess
import threading
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .build import compile_program
from .feedback_text import Primitive, parse_feedback
from .xdisplay import display_env

REPLAY_SOURCE = Path(__file__).with_name("replay.c")
FEEDBACK_TEXT_HEADER = Path(__file__).with_name("feedback_text.h")


class OracleError(RuntimeError):
    """The replay program failed or said something unexpected."""


@dataclass
class ReplayResult:
    items: list[Primitive]
    errors: list[int]     # one glGetError() value per ERROR command
    rasters: list[np.ndarray]  # per RASTER command: valid, primary RGBA, secondary RGBA

    def points(self) -> np.ndarray:
        """Every point's (x, y, z, r, g, b, a), in drawing order."""
        rows = [item.vertices[0] for item in self.items if item.kind == "POINT"]
        return np.array(rows).reshape(len(rows), 7)


def format_call(call: tuple) -> str:
    """A call ('glLightfv', GL_LIGHT0, GL_POSITION, (x, y, z, w)) as one replay line."""
    words = [call[0]]
    for argument in call[1:]:
        values = argument if isinstance(argument, (tuple, list, np.ndarray)) else (argument,)
        for value in values:
            if isinstance(value, (bool, int, np.integer)):
                words.append(str(int(value)))
            else:
                words.append(float(value).hex())
    return " ".join(words)


class MesaReplay:
    """A running replay process; use as a context manager or call close()."""

    def __init__(self) -> None:
        binary = compile_program([REPLAY_SOURCE], name="replay", headers=[FEEDBACK_TEXT_HEADER])
        self._process = subprocess.Popen([str(binary)], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                         stderr=subprocess.PIPE, text=True, env=display_env(), bufsize=1 << 16)

    def __enter__(self) -> "MesaReplay":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def close(self) -> None:
        if self._process.poll() is None:
            self._process.stdin.close()
            try:
                self._process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self._process.kill()

    def run(self, calls: list[tuple]) -> ReplayResult:
        """Executes ``calls`` (GL calls and control words) and returns what Mesa reported."""
        text = "".join(format_call(call) + "\n" for call in calls) + "SYNC\n"
        # Write from a thread: a large feedback dump fills the output pipe before
        # the input is all written, and a single thread would deadlock.
        writer = threading.Thread(target=self._write, args=(text,), daemon=True)
        writer.start()
        result = self._read_until_sync()
        writer.join()
        return result

    def _write(self, text: str) -> None:
        try:
            self._process.stdin.write(text)
            self._process.stdin.flush()
        except BrokenPipeError:
            pass  # the reader reports the failure with the program's stderr

    def _read_line(self) -> str:
        line = self._process.stdout.readline()
        if not line:
            self._process.wait(timeout=10)
            raise OracleError(f"replay exited ({self._process.returncode}): {self._process.stderr.read().strip()}")
        return line

    def _read_until_sync(self) -> ReplayResult:
        items, errors, rasters = [], [], []
        while True:
            line = self._read_line()
            tag, _, rest = line.partition(" ")
            tag = tag.strip()
            if tag == "OK":
                return ReplayResult(items, errors, rasters)
            if tag == "R":
                rasters.append(np.array([float.fromhex(word) for word in rest.split()]))
            elif tag == "FEEDBACK_BEGIN":
                lines = []
                while (line := self._read_line()).strip() != "FEEDBACK_END":
                    lines.append(line)
                items += parse_feedback("".join(lines))
            elif tag == "E":
                errors.append(int(rest))
            else:
                raise OracleError(f"unexpected replay output: {line.strip()!r}")
