"""``./legacygl`` command line: one sub-command per job, each in its own module."""
from __future__ import annotations

import argparse
import importlib
import sys

# name -> (module, help); each module has ``add_arguments(parser)`` and ``run(args) -> int``.
COMMANDS = {
    "demo": ("legacy_gl.cli.commands.demo", "set up and run the main job on the bundled example"),
    "test": ("legacy_gl.cli.commands.test", "run the test suite (extra arguments go to pytest)"),
    "reference": ("legacy_gl.addon.reference.harness", "render a scene's C file with Mesa (llvmpipe)"),
    "compare": ("legacy_gl.addon.reference.compare", "per-pixel error between two PNG images, in 8-bit levels"),
    "import": ("legacy_gl.cli.commands.import_scene", "interpret a scene's C file and summarise its frame"),
    "check": ("legacy_gl.cli.commands.check", "check an imported scene against Mesa running the same program"),
    "package": ("legacy_gl.cli.commands.package", "build the extension's .zip for Blender's Install from Disk"),
    "convert": ("legacy_gl.cli.commands.convert", "convert material tables, scene scripts and USD files (-o OUT.json|.usda|.usdc)"),
    "render": ("legacy_gl.cli.commands.render", "import a scene's C file into Blender and render it headless"),
    "bench": ("legacy_gl.cli.commands.bench", "measure speed against error and write out/bench/REPORT.md"),
}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="legacygl", description="Legacy GL Lighting")
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    modules = {}
    for name, (module_name, help_text) in COMMANDS.items():
        sub = commands.add_parser(name, help=help_text, description=help_text)
        module = importlib.import_module(module_name)
        module.add_arguments(sub)
        modules[name] = module
    args, extra = parser.parse_known_args(argv)
    if extra and args.command != "test":
        parser.error(f"unrecognized arguments: {' '.join(extra)}")
    args.extra = extra
    try:
        return modules[args.command].run(args)
    except BrokenPipeError:  # the reader (head, less) went away: not an error of ours
        sys.stderr.close()
        return 0

