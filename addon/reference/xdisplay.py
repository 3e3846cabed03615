"""One private Xvfb server per Python process, started on first use.

Mesa's GLX needs an X server; starting Xvfb once and reusing it keeps each
reference run at a fraction of a second instead of paying for ``xvfb-run``.
"""
from __future__ import annotations

import atexit
import os
import shutil
import subprocess
import threading

_lock = threading.Lock()
_server: subprocess.Popen | None = None
_display: str | None = None


class DisplayError(RuntimeError):
    """Xvfb is missing or would not start."""


def _start_server() -> str:
    global _server
    xvfb = shutil.which("Xvfb")
    if xvfb is None:
        raise DisplayError("Xvfb is not installed (Debian package 'xvfb'); run ./legacygl once as root")
    read_fd, write_fd = os.pipe()
    _server = subprocess.Popen(
        [xvfb, "-displayfd", str(write_fd), "-screen", "0", "1600x1200x24",
         "-nolisten", "tcp", "-noreset"],
        pass_fds=(write_fd,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write_fd)
    with os.fdopen(read_fd) as pipe:
        number = pipe.readline().strip()
    if not number:
        _server.kill()
        raise DisplayError("Xvfb started but reported no display number")
    atexit.register(_stop_server)
    return ":" + number


def _stop_server() -> None:
    if _server is not None and _server.poll() is None:
        _server.terminate()
        try:
            _server.wait(timeout=5)
        except subprocess.TimeoutExpired:
            _server.kill()


def display_env() -> dict[str, str]:
    """The environment for a child process that must draw with Mesa's llvmpipe."""
    global _display
    with _lock:
        if _display is None or (_server is not None and _server.poll() is not None):
            _display = _start_server()
    env = dict(os.environ)
    env.update(DISPLAY=_display, LIBGL_ALWAYS_SOFTWARE="1", GALLIUM_DRIVER="llvmpipe",
               MESA_DEBUG="silent")
    return env
