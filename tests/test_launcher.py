"""The ``./legacygl`` launcher as a user meets it: from any folder, checking only what a command needs."""
from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

ROOT = Path(__file__).resolve().parents[1]
LAUNCHER = ROOT / "legacygl"


def run_launcher(*arguments: str, cwd: Path, env: dict | None = None, timeout: float = 300):
    return subprocess.run([str(LAUNCHER), *arguments], cwd=cwd, env=env, capture_output=True, text=True,
                          timeout=timeout)


def sourced(script: str, env: dict | None = None) -> str:
    """Runs ``script`` in bash after sourcing the launcher (which then only defines its functions)."""
    done = subprocess.run(["/bin/bash", "-c", f'source "{LAUNCHER}"; {script}'], env=env, capture_output=True,
                          text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    return done.stdout


def bare_path(tmp_path: Path) -> str:
    """A PATH with the few tools the launcher itself uses, and no compiler, Xvfb or apt-get."""
    tools = tmp_path / "bin"
    tools.mkdir()
    for tool in ("bash", "dirname", "sha256sum", "cut", "ls", "grep", "rm", "touch", "readlink"):
        (tools / tool).symlink_to(shutil.which(tool))
    return str(tools)


def test_relative_paths_are_read_from_the_users_folder(tmp_path):
    shutil.copy(ROOT / "examples" / "light.c", tmp_path / "scene.c")
    imported = run_launcher("import", "scene.c", cwd=tmp_path)
    assert imported.returncode == 0, imported.stderr
    assert "scene.c" in imported.stdout
    for name, value in (("a.png", 10), ("b.png", 12)):
        Image.fromarray(np.full((4, 4, 3), value, np.uint8)).save(tmp_path / name)
    compared = run_launcher("compare", "a.png", "b.png", "--diff", "diff.png", cwd=tmp_path)
    assert compared.returncode == 0, compared.stderr
    assert (tmp_path / "diff.png").is_file()
    assert not (ROOT / "diff.png").exists()


@pytest.mark.blender
@pytest.mark.slow
def test_render_writes_where_the_user_is(tmp_path):
    shutil.copy(ROOT / "examples" / "light.c", tmp_path / "scene.c")
    rendered = run_launcher("render", "scene.c", "-o", "frame.png", "--size", "40x40", cwd=tmp_path)
    assert rendered.returncode == 0, rendered.stderr
    assert Image.open(tmp_path / "frame.png").size == (40, 40)


def test_each_command_asks_only_for_the_system_packages_it_needs():
    needs = {command: sourced(f"needs_for_command {command}").split()
             for command in ("test", "demo", "reference", "check", "render", "import", "compare", "package")}
    assert needs == {"test": ["mesa", "bpy"], "demo": ["mesa", "bpy"], "reference": ["mesa"], "check": ["mesa"],
                     "render": ["bpy"], "import": [], "compare": [], "package": []}
    assert sourced("first_command --verbose compare a b") == "compare\n"
    # convert runs Mesa only to measure each asset's error against it
    assert sourced("needs_for_command convert convert a.c -o a.usda").split() == []
    assert sourced("needs_for_command convert convert a.c b.c -o out --check").split() == ["mesa"]


def test_a_machine_without_the_mesa_toolchain_still_runs_the_other_commands(tmp_path):
    env = {**os.environ, "PATH": bare_path(tmp_path)}
    # The launcher sees what is missing from such a machine...
    missing = sourced("mesa_packages_missing", env=env).split()
    assert {"xvfb", "xauth", "gcc"} <= set(missing)
    # ...and commands that need none of it run there without installing anything.
    Image.fromarray(np.zeros((2, 2, 3), np.uint8)).save(tmp_path / "black.png")
    compared = run_launcher("compare", "black.png", "black.png", cwd=tmp_path, env=env)
    assert compared.returncode == 0, compared.stderr
    assert "installing" not in compared.stderr
