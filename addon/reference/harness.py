"""Mesa's picture of a scene: its unmodified GLUT C file, one frame, llvmpipe.

The scene is compiled with ``-include oneframe.h`` and linked with
``oneframe.c`` (see there), which replace GLUT's event loop: the requested
keys and clicks are replayed, ``display()`` runs once, and the frame (or,
in feedback mode, the GL_3D_COLOR feedback buffer) is written out.  With
``phong=True`` (``--phong``) it is also compiled with ``-include phong.h`` and
linked with ``phong.c``: the per-fragment reference (defined there).

Keys are a string of characters, each one ``keyboard()`` call, with named
keys in angle brackets: ``<F1>``..``<F12>``, ``<LEFT>``, ``<UP>``,
``<RIGHT>``, ``<DOWN>``, ``<PAGE_UP>``, ``<PAGE_DOWN>``, ``<HOME>``,
``<END>``, ``<INSERT>`` (special callback), ``<ESC>``, ``<ENTER>``,
``<TAB>``, ``<BACKSPACE>``, ``<DELETE>`` and ``<LT>`` for ``<``.
"""
from __future__ import annotations

import signal
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

from . import build, images, xdisplay
from .feedback_text import Primitive, parse_feedback  # noqa: F401 - part of this module's API

RUNTIME_DIR = Path(__file__).resolve().parent
ONEFRAME_HEADER = RUNTIME_DIR / "oneframe.h"
ONEFRAME_SOURCE = RUNTIME_DIR / "oneframe.c"
FEEDBACK_TEXT_HEADER = RUNTIME_DIR / "feedback_text.h"
PHONG_HEADER = RUNTIME_DIR / "phong.h"
PHONG_SOURCE = RUNTIME_DIR / "phong.c"

class SceneError(RuntimeError):
    """A scene would not compile, crashed, timed out or produced no frame.

    The first line of the message is a summary naming the scene file; the
    compiler's or the program's full diagnostics follow."""


def _scene_error(summary: str, diagnostics: str = "") -> SceneError:
    """Puts the most telling diagnostic line (gcc's first error, or the
    program's first message) on the summary line."""
    lines = diagnostics.strip().splitlines()
    if not lines:
        return SceneError(summary)
    headline = next((line for line in lines if "error:" in line), lines[0]).strip()
    return SceneError(f"{summary}: {headline}\n" + "\n".join(lines))


def _executable(scene: Path, phong: bool = False) -> Path:
    sources = [scene, ONEFRAME_SOURCE]
    flags = ["-include", str(ONEFRAME_HEADER), "-I", str(scene.parent)]
    # Headers beside the scene may be included by it: an edit to one must rebuild.
    headers = [ONEFRAME_HEADER, FEEDBACK_TEXT_HEADER, *sorted(scene.parent.glob("*.h"))]
    if phong:  # the per-fragment reference: phong.h installs its GLSL program
        sources.append(PHONG_SOURCE)
        flags += ["-include", str(PHONG_HEADER), "-DGL_GLEXT_PROTOTYPES"]
        headers.append(PHONG_HEADER)
    try:
        return build.compile_program(sources, flags, name=scene.stem + ("-phong" if phong else ""),
                                     headers=headers)
    except build.BuildError as error:
        raise _scene_error(f"{scene} does not compile", str(error).partition("\n")[2]) from None


def _run_scene(scene: Path, keys: str, clicks: int, timeout: float, phong: bool = False,
               **outputs: str) -> None:
    """Runs the scene once; ``outputs`` are LEGACYGL_OUT / LEGACYGL_FEEDBACK."""
    scene = Path(scene).resolve()
    if not scene.is_file():
        raise SceneError(f"{scene}: no such scene file")
    if clicks < 0:
        raise SceneError(f"{scene}: clicks must be 0 or more, not {clicks}")
    executable = _executable(scene, phong)
    env = xdisplay.display_env()
    env.update(LEGACYGL_KEYS=keys, LEGACYGL_CLICKS=str(clicks), **outputs)
    try:
        # The scene's folder is its working directory, as when run by hand.
        result = subprocess.run([str(executable)], cwd=scene.parent, env=env,
                                capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        raise SceneError(f"{scene} did not finish its frame within {timeout:g} s") from None
    if result.returncode != 0:
        if result.returncode < 0:
            how = f"was killed by signal {-result.returncode} ({signal.strsignal(-result.returncode)})"
        else:
            how = f"exited with status {result.returncode}"
        raise _scene_error(f"{scene} {how}", result.stderr)


def render_reference(scene: Path, keys: str = "", clicks: int = 0, timeout: float = 60,
                     phong: bool = False) -> np.ndarray:
    """The scene's frame as Mesa draws it, uint8 (H, W, 3), top row first.

    ``phong``: the per-fragment reference instead, the same GL equation evaluated per
    fragment by a GLSL program (phong.h and phong.c define it exactly)."""
    with tempfile.TemporaryDirectory(prefix="legacygl-") as folder:
        frame = Path(folder) / "frame.ppm"
        _run_scene(scene, keys, clicks, timeout, phong, LEGACYGL_OUT=str(frame))
        return images.read_ppm(frame)


def feedback_text(scene: Path, keys: str = "", clicks: int = 0, timeout: float = 60) -> str:
    """The scene's display() in GL_FEEDBACK mode (GL_3D_COLOR), as the runtime
    writes it: one line per token (``POLYGON n``, ``POINT``, ``LINE``,
    ``LINE_RESET``, ``BITMAP``, ``DRAW_PIXEL``, ``COPY_PIXEL``,
    ``PASS_THROUGH v``), each followed by one line per vertex,
    ``x y z r g b a`` as C99 hexadecimal floats (exact)."""
    with tempfile.TemporaryDirectory(prefix="legacygl-") as folder:
        text = Path(folder) / "feedback.txt"
        _run_scene(scene, keys, clicks, timeout, LEGACYGL_FEEDBACK=str(text))
        return text.read_text()


def reference_feedback(scene: Path, keys: str = "", clicks: int = 0, timeout: float = 60) -> list[Primitive]:
    """What the scene's display() sends to the rasterizer, lit, in window coordinates."""
    return parse_feedback(feedback_text(scene, keys, clicks, timeout))


def add_arguments(parser) -> None:
    parser.add_argument("scene", type=Path, help="the scene's GLUT C file")
    parser.add_argument("-o", "--output", type=Path, help="write the frame here (PNG)")
    parser.add_argument("--keys", default="", help="keys to press first, e.g. 'ts' or '<F1>x'")
    parser.add_argument("--clicks", type=int, default=0, help="left clicks after the keys")
    parser.add_argument("--feedback", type=Path, help="write the GL_3D_COLOR feedback tokens here (text)")
    parser.add_argument("--timeout", type=float, default=60, help="seconds per run (default 60)")
    parser.add_argument("--phong", action="store_true",
                        help="render the per-fragment (Phong) reference instead of fixed-function lighting")


def run(args) -> int:
    if args.output is None and args.feedback is None:
        print("legacygl reference: give -o OUT.png and/or --feedback OUT.txt", file=sys.stderr)
        return 2
    try:
        if args.output is not None:
            images.write_png(args.output, render_reference(args.scene, args.keys, args.clicks, args.timeout,
                                                           phong=args.phong))
        if args.feedback is not None:
            args.feedback.write_text(feedback_text(args.scene, args.keys, args.clicks, args.timeout))
    except (SceneError, xdisplay.DisplayError, OSError) as error:
        print(f"legacygl reference: {str(error).splitlines()[0]}", file=sys.stderr)
        return 2
    return 0
