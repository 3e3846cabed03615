"""REPORT.md from a bench run's measurements (``runner.run_plan``)."""
from __future__ import annotations

import math

from . import summary
from .statistics import fitted_exponent, median, seconds, spread

SUMMARY_COLUMNS = ("method", "engine", "renders", "median frame", "× Mesa", "first frame", "build",
                   "worst within 1", "mean error", "worst mean")
RENDER_COLUMNS = ("scene", "method", "engine", "size", "first frame", "median frame", "spread", "× Mesa",
                  "within 1", "mean")
MESA_COLUMNS = ("scene", "shade model", "size", "median frame", "spread", "first frame")
LIGHTING_COLUMNS = ("scene", "vertices", "frame lit", "frame unlit", "lighting (lit − unlit)", "fastest lit",
                    "fastest unlit", "lighting (fastest)")
IMPORT_COLUMNS = ("scene", "vertices", "lights", "interpreter", "describe", "build", "interpreter / vertex",
                  "describe / vertex", "build / vertex", "first frame", "median frame", "peak memory")
GROWTH_COLUMNS = ("stage", "exponent against vertices", "exponent, largest two vertex counts",
                  "exponent against lights")
LIVE_COLUMNS = ("scene", "corners", "method", "median update", "spread", "Mesa lighting", "× Mesa lighting")
TARGET_COLUMNS = ("target", "measured", "verdict", "what bounds it")
SPECIALISATION_COLUMNS = ("scene", "engine", "size", "nodes (specialised / all-on)", "build (specialised / all-on)",
                          "first frame (specialised / all-on)", "median frame (specialised / all-on)",
                          "frame gain")
FIRST_FRAME_COLUMNS = ("step (fresh EEVEE process, in order)", "nodes", "build", "first frame", "warm frame",
                       "first − warm")


def table(columns, rows) -> str:
    lines = ["| " + " | ".join(columns) + " |", "| " + " | ".join("---" for _ in columns) + " |"]
    lines += ["| " + " | ".join(str(cell).replace("|", "/") for cell in row) + " |" for row in rows]
    return "\n".join(lines)


def _percent(share: float) -> str:
    return "—" if share is None or math.isnan(share) else f"{math.floor(share * 10000) / 100:.2f} %"


def _ratio(value: float) -> str:
    return "—" if value is None or math.isnan(value) else f"{value:.1f}×"


def _per_vertex(value: float, vertices: int) -> str:
    return "—" if not vertices else f"{value / vertices * 1e6:.2f} µs"


def _header(data: dict) -> list[str]:
    m, v = data["machine"], data["versions"]
    before, after = data["load_before"], data["load_after"]
    return [
        "# Benchmark: speed against error",
        "",
        f"Written by `./legacygl bench{' --quick' if data['quick'] else ''}` on {data['started']}, "
        f"in {data['wall_s'] / 60:.1f} minutes. Every number below comes from this run; times are "
        "medians of repeated runs with their min–max spread.",
        "",
        f"* Machine: {m['cpu']}, {m['cores']} cores ({m['usable_cores']} usable), {m['memory_gib']} GiB memory, "
        f"{m['system']}; load average {before[0]:.2f} at the start, {after[0]:.2f} at the end "
        "(other processes share these cores, and move the times).",
        f"* Versions: Python {v['python']}, bpy {v.get('bpy', '—')}, numpy {v['numpy']}, "
        f"matplotlib {v['matplotlib']}, Mesa `{v.get('version', '—')}` on `{v.get('renderer', '—')}`.",
        *[f"* {note}" for note in data["notes"]],
        "",
    ]


def _summary_section(data: dict) -> list[str]:
    rows = [(e["method"], e["engine"], e["renders"], seconds(e["frame_s"]), _ratio(e["ratio"]),
             seconds(e["first_s"]), seconds(e["build_s"]), _percent(e["within_1"]), f"{e['mean']:.3f}",
             f"{e['worst_mean']:.3f}") for e in summary.per_method(data)]
    return ["## Summary", "",
            "Per method and engine over every scene and size of the matrix: the median frame (after the "
            "first; a frame is `bpy.ops.render.render` into the Render Result, with Cycles' Persistent "
            "Data on as for an animation, and the PNG written outside the timing, as Mesa's frame ends "
            "with its pixels in the framebuffer), its median ratio to Mesa's frame of the same scene, size and shade model, the "
            "median first frame and scene build, the worst within-1 share (pixels away from silhouette "
            "edges) and the mean error in 8-bit levels (mean over the renders, and the worst), each "
            "against Mesa drawing the method's shade model (flat: GL_FLAT, Gouraud: GL_SMOOTH, Phong: "
            "the per-fragment reference, Principled: the program as written).", "",
            table(SUMMARY_COLUMNS, rows), "", "![time against error](time_vs_error.png)", ""]


def _targets_section(data: dict) -> list[str]:
    return ["## Targets of issue 14", "", table(TARGET_COLUMNS, summary.targets(data)), ""]


def _renders_section(data: dict) -> list[str]:
    rows = [(r["scene"], r["method"], r["engine"], f"{r['size'][0]}×{r['size'][1]}", seconds(r["first_s"]),
             seconds(r["frame_s"]), spread(r["frames_s"]), _ratio(r["ratio"]), _percent(r["within_1"]),
             f"{r['mean']:.3f}") for r in summary.render_rows(data)]
    failed = [f"* {r['scene']} {r['method']} {r['engine']}: {r['error']}" for r in data["renders"] if "error" in r]
    return ["## Time against error, every render", "", table(RENDER_COLUMNS, rows), "", *failed, ""]


def _mesa_section(data: dict) -> list[str]:
    rows = [(e["scene"], e["reference"], f"{e['size'][0]}×{e['size'][1]}", seconds(median(e["frames_s"])),
             spread(e["frames_s"]), seconds(e["first_s"])) for e in data["mesa"].values()
            if e["lighting"] and e["reference"] != "vertex work"]
    lighting = []
    for name, scene in data["scenes"].items():
        lit, unlit, difference = summary.mesa_lighting(data, name)
        fastest = summary.mesa_lighting(data, name, pick=min)
        if not math.isnan(lit):
            lighting.append((name, f"{scene['vertices']:,}" if scene["vertices"] else "—", seconds(lit),
                             seconds(unlit), seconds(difference), *map(seconds, fastest)))
    return ["## Mesa in the same run", "",
            "Each frame is one `display()` ended by `glFinish`, in a process already started and with its "
            "window mapped (`cli/bench/timed_frames.c`); the first frame is listed apart. \"program\" is "
            "the scene's own shade model.", "", table(MESA_COLUMNS, rows), "",
            "Mesa's time to light the vertices: the program's frame with every polygon culled "
            "(GL_CULL_FACE, GL_FRONT_AND_BACK: its vertices are transformed and lit, nothing is "
            "rasterised) less the same frame with GL_LIGHTING never enabled, from the medians and from "
            "the fastest frames (the ones other processes disturbed least; small scenes' lighting is "
            "within the noise of shared cores).", "",
            table(LIGHTING_COLUMNS, lighting), ""]


def _import_section(data: dict) -> list[str]:
    rows, seen = [], set()
    growth = [r for r in data["growth"] if "error" not in r]
    for r in growth:
        scene = data["scenes"][r["scene"]]
        render = r["renders"][0]
        rows.append((r["scene"], f"{scene['vertices']:,}", scene["lights"], seconds(r["interpret_s"]),
                     seconds(r["describe_s"]), seconds(r["build_s"]), _per_vertex(r["interpret_s"], scene["vertices"]),
                     _per_vertex(r["describe_s"], scene["vertices"]), _per_vertex(r["build_s"], scene["vertices"]),
                     seconds(render["first_s"]), seconds(median(render["frames_s"])), f"{r['peak_memory_mb']:.0f} MB"))
        seen.add(r["scene"])
    failed = [f"* {r['id']}: {r['error']}" for r in data["growth"] if "error" in r]
    lines = ["## Import and scene building", "",
             "GL-exact Gouraud through geometry nodes, Cycles, at the script's window; per vertex, not as "
             "ratios. Peak memory is the Blender process's peak resident size so far (the jobs run in "
             "ascending size, 100k-vertex light sweep first, so the largest scene's row is its peak).", "",
             table(IMPORT_COLUMNS, rows), "", *failed, ""]
    stages = {"interpreter": "interpret_s", "describe": "describe_s", "scene building": "build_s"}
    by_role = {role: [r for r in growth if r["role"] == role] for role in ("vertices", "lights")}
    def exponent(role, pick, largest=None):
        runs = sorted(by_role[role], key=lambda r: data["scenes"][r["scene"]][role])[-(largest or 0):]
        counts = [data["scenes"][r["scene"]][role] for r in runs]
        return fitted_exponent(counts, [pick(r) for r in runs])
    picks = {name: (lambda r, key=key: r[key]) for name, key in stages.items()}
    picks["first frame"] = lambda r: r["renders"][0]["first_s"]
    picks["per frame"] = lambda r: median(r["renders"][0]["frames_s"])
    growth_rows = [(name, _exponent(exponent("vertices", pick)), _exponent(exponent("vertices", pick, 2)),
                    _exponent(exponent("lights", pick))) for name, pick in picks.items()]
    lines += ["## How cost grows", "", "Fitted exponent k of time ∝ count^k (least squares on the log-log "
              "points of the table above; fixed costs flatten the small scenes, so the largest two vertex "
              "counts are fitted apart).", "", table(GROWTH_COLUMNS, growth_rows), "",
              "![cost growth](cost_growth.png)", ""]
    return lines


def _exponent(value: float) -> str:
    return "—" if math.isnan(value) else f"{value:.2f}"


def _live_section(data: dict) -> list[str]:
    rows = []
    for r in data["live"]:
        if "error" in r:
            continue
        _, _, lighting = summary.mesa_lighting(data, r["scene"])
        update = median(r["updates_s"])
        rows.append((r["scene"], f"{r['corners']:,}", r["id"].rsplit("-", 1)[1], seconds(update),
                     spread(r["updates_s"]), seconds(lighting),
                     _ratio(update / lighting) if lighting > 0 else "—"))
    failed = [f"* {r['id']}: {r['error']}" for r in data["live"] if "error" in r]
    return ["## Live editing", "",
            "From moving a GL light's empty to the evaluated mesh holding the new colours "
            "(`view_layer.update()`; numpy: the depsgraph handler writes the mesh and a second update "
            "evaluates it), against Mesa lighting the same vertices.", "", table(LIVE_COLUMNS, rows), "",
            *failed, ""]


def _first_frame_section(data: dict) -> list[str]:
    split = summary.first_frame_split(data)
    if split is None:
        return ["## EEVEE's first frame", "", "Not measured in this run" +
                (" (--quick)." if data["quick"] else " (the process failed: see the run's output)."), ""]
    rows = [(name, step["nodes"], seconds(step["build_s"]), seconds(step["first_s"]),
             seconds(median(step["frames_s"])), seconds(step["first_s"] - median(step["frames_s"])))
            for name, step in split["steps"].items()]
    return ["## EEVEE's first frame", "",
            f"light.c's first EEVEE frame in a fresh process with an empty Mesa shader cache: "
            f"{seconds(split['cold_first_s'])} (warm frame {seconds(split['cold_warm_s'])}); in another fresh "
            f"process that finds the compiled shaders in Mesa's disk cache: "
            f"{seconds(split['disk_cache_first_s'])}. Split, in one fresh process with an empty cache: a plain "
            "sphere with Blender's "
            f"default material and a world pays EEVEE's own pipeline ({seconds(split['pipeline_s'])}), its "
            "world probe baked at Blender's resolution (`plain`), then at ours (`plain_ours`: "
            "`configure_engine` bakes the world at the smallest resolution, which changes none of our "
            f"pixels); light.c after them pays only our materials' shaders ({seconds(split['ours_s'])}); "
            "then Phong specialised and all-on, each a new shader. Node counts are the working nodes of "
            "the scene's node groups.", "",
            table(FIRST_FRAME_COLUMNS, rows), "", "![first frame](first_frame.png)", ""]


def _specialisation_section(data: dict) -> list[str]:
    rows_by_key = {(r["scene"], r["engine"], tuple(r["size"]), r["method"]): r for r in summary.render_rows(data)}
    rows = []
    for (scene, engine, size, method), special in sorted(rows_by_key.items()):
        all_on = rows_by_key.get((scene, engine, size, "phong_all_on"))
        if method != "phong" or all_on is None:
            continue
        rows.append((scene, engine, f"{size[0]}×{size[1]}", f"{special['nodes']} / {all_on['nodes']}",
                     f"{seconds(special['build_s'])} / {seconds(all_on['build_s'])}",
                     f"{seconds(special['first_s'])} / {seconds(all_on['first_s'])}",
                     f"{seconds(special['frame_s'])} / {seconds(all_on['frame_s'])}",
                     _ratio(all_on["frame_s"] / special["frame_s"])))
    if not rows:
        return ["## What specialisation buys", "", "Not measured in this run (no Phong methods).", ""]
    return ["## What specialisation buys", "",
            "Phong with the group specialised to each material's lighting key against the all-on group, "
            "in the time-against-error matrix (nodes: working nodes of the node groups in use; in a "
            "process that already compiled other scenes' shaders, so EEVEE's first frame here is a "
            "lower bound of compilation; the clean compile times are in \"EEVEE's first frame\").", "",
            table(SPECIALISATION_COLUMNS, rows), ""]


def write_report(data: dict) -> str:
    lines = [*_header(data), *_summary_section(data), *_targets_section(data), *_first_frame_section(data),
             *_specialisation_section(data),
             *_live_section(data), *_import_section(data), *_mesa_section(data), *_renders_section(data)]
    return "\n".join(lines) + "\n"
