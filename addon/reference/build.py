"""Compiles C programs against freeglut/GLU/GL, caching binaries by content."""
from __future__ import annotations

import hashlib
import os
import subprocess
from pathlib import Path

CACHE_DIR = Path(os.environ.get("LEGACYGL_CACHE", Path(__file__).resolve().parents[2] / ".cache")) / "bin"
GL_LIBS = ["-lglut", "-lGLU", "-lGL", "-lm"]


class BuildError(RuntimeError):
    """gcc rejected a program; the message carries its diagnostics."""


def compile_program(sources: list[Path], flags: list[str] = (), name: str = "prog",
                    headers: list[Path] = ()) -> Path:
    """Builds ``sources`` into an executable and returns its path.

    The binary is keyed by the contents of the sources, the ``headers`` they include
    and the flags, so an edit rebuilds and an unchanged program is reused across
    runs and processes."""
    digest = hashlib.sha256()
    for flag in flags:
        digest.update(flag.encode() + b"\0")
    for source in [*sources, *headers]:
        digest.update(Path(source).read_bytes() + b"\0")
    CACHE_DIR.mkdir(parents=True, exist_ok=True)
    binary = CACHE_DIR / f"{name}-{digest.hexdigest()[:20]}"
    if binary.exists():
        return binary
    partial = binary.with_suffix(f".tmp{os.getpid()}")
    command = ["gcc", "-O1", "-w", *map(str, sources), *flags, "-o", str(partial), *GL_LIBS]
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        raise BuildError(f"gcc failed for {', '.join(map(str, sources))}:\n{result.stderr.strip()}")
    os.replace(partial, binary)
    return binary
