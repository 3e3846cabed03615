"""``./legacygl bench [--quick] [--out DIR]``: measure what each way of drawing costs and how
far it is from Mesa, on this machine, and write ``DIR/REPORT.md`` (default ``out/bench``)
with PNG plots beside it and every measurement in ``DIR/results.json``.

The full run takes about 30 minutes on 2 cores (EEVEE compiles shaders for each new material
setup); ``--quick`` (one small scene, two methods, one resolution, Cycles) about a minute.
Exit status 0 when the report is written, 1 when the run could not measure at all."""
from __future__ import annotations

import json
import sys
from pathlib import Path


def add_arguments(parser) -> None:
    parser.add_argument("--quick", action="store_true",
                        help="one small scene, two methods, one resolution, Cycles only (about a minute)")
    parser.add_argument("--out", type=Path, default=Path("out/bench"), help="folder for REPORT.md and the plots")
    parser.add_argument("--rewrite", action="store_true",
                        help="measure nothing: write REPORT.md and the plots again from OUT/results.json")


def run(args) -> int:
    from ..bench import plan as plans
    from ..bench import plots, report, runner
    out = args.out.resolve()
    out.mkdir(parents=True, exist_ok=True)
    if args.rewrite:
        try:
            data = json.loads((out / "results.json").read_text())
        except (OSError, ValueError) as error:
            print(f"legacygl bench: {out / 'results.json'}: {error}", file=sys.stderr)
            return 1
    else:
        scene_folder = out / "scenes"
        plan = plans.quick_plan(scene_folder) if args.quick else plans.full_plan(scene_folder)
        try:
            data = runner.run_plan(plan, out)
        except Exception as error:  # Mesa or the compiler missing: nothing to report
            print(f"legacygl bench: {type(error).__name__}: {error}", file=sys.stderr)
            return 1
        (out / "results.json").write_text(json.dumps(data, indent=1, default=str))
    plots.write_plots(data, out)
    (out / "REPORT.md").write_text(report.write_report(data))
    print(f"{out / 'REPORT.md'}: written in {data['wall_s'] / 60:.1f} minutes")
    return 0
