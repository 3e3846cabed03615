"""Derived figures shared by the report and the plots: per method and engine, Mesa's
lighting time, the targets of issue 14."""
from __future__ import annotations

import math

from .statistics import median, seconds


def mesa_frame(data: dict, key: str) -> float:
    entry = data["mesa"].get(key)
    return median(entry["frames_s"]) if entry else math.nan


def mesa_lighting(data: dict, scene: str, pick=median) -> tuple[float, float, float]:
    """Mesa's frame of vertex work alone (every polygon culled) with lighting, without, and the
    difference (its time to light the vertices); ``pick`` (median, or min: the frame other
    processes disturbed least) of each run's frames."""
    window = data["scenes"][scene]["window"]
    runs = [data["mesa"].get(f"{scene}|vertex work|{window[0]}x{window[1]}|{kind}") for kind in ("lit", "unlit")]
    if not all(runs):
        return math.nan, math.nan, math.nan
    lit, unlit = (float(pick(run["frames_s"])) for run in runs)
    return lit, unlit, lit - unlit


def render_rows(data: dict) -> list[dict]:
    rows = []
    for row in data["renders"]:
        if "error" in row:
            continue
        frame = median(row["frames_s"])
        rows.append(dict(row, frame_s=frame, ratio=frame / mesa_frame(data, row["mesa"])))
    return rows


def per_method(data: dict) -> list[dict]:
    """One entry per (method, engine) over every scene and size of the matrix: the median frame,
    the median ratio to Mesa, the worst within-1 share and the mean error (mean of the rows)."""
    groups: dict[tuple[str, str], list[dict]] = {}
    for row in render_rows(data):
        groups.setdefault((row["method"], row["engine"]), []).append(row)
    entries = []
    for (method, engine), rows in groups.items():
        entries.append({"method": method, "engine": engine, "renders": len(rows),
                        "frame_s": median([r["frame_s"] for r in rows]),
                        "first_s": median([r["first_s"] for r in rows]),
                        "ratio": median([r["ratio"] for r in rows]),
                        "build_s": median([r["build_s"] for r in rows]),
                        "within_1": min(r["within_1"] for r in rows),
                        "mean": sum(r["mean"] for r in rows) / len(rows),
                        "worst_mean": max(r["mean"] for r in rows)})
    return sorted(entries, key=lambda e: (e["engine"], e["frame_s"]))


def _growth_row(data: dict, scene: str):
    return next((r for r in data["growth"] if r["scene"] == scene
                 and "error" not in r), None)


def _live(data: dict, scene: str, method: str):
    return next((r for r in data["live"] if r["id"] == f"live-{scene}-{method}" and "error" not in r), None)


def _first_steps(data: dict, which: str) -> dict:
    results = data.get("first_frame", {}).get(which) or []
    if not results or "error" in results[0]:
        return {}
    return {step["method"]: step for step in results[0]["steps"]}


def first_frame_split(data: dict) -> dict | None:
    """EEVEE's own pipeline (a plain scene's first frame less its warm frame) against our
    materials' shaders (light.c's first frame less its warm frame, the pipeline already warm)."""
    steps = _first_steps(data, "split")
    if not steps:
        return None
    def compile_s(name):
        step = steps.get(name)
        return step["first_s"] - median(step["frames_s"]) if step else math.nan
    cold = _first_steps(data, "cold").get("gouraud_gn")
    cached = _first_steps(data, "disk_cache").get("gouraud_gn")
    plain_ours = steps.get("plain_ours")  # absent from runs before it was measured
    return {"steps": steps, "pipeline_s": compile_s("plain"), "ours_s": compile_s("gouraud_gn"),
            "plain_warm_s": median(steps["plain"]["frames_s"]) if "plain" in steps else math.nan,
            "plain_ours_warm_s": median(plain_ours["frames_s"]) if plain_ours else math.nan,
            "phong_compile_s": compile_s("phong"), "all_on_compile_s": compile_s("phong_all_on"),
            "cold_first_s": cold["first_s"] if cold else math.nan,
            "cold_warm_s": median(cold["frames_s"]) if cold else math.nan,
            "disk_cache_first_s": cached["first_s"] if cached else math.nan}


def _gn_bound(live: dict, update: float, mesa_lighting_s: float, vertices: int) -> str:
    """What the geometry nodes' update costs per node and point, against Mesa per vertex: a group
    evaluates one node at a time over every point, Mesa runs one compiled program per vertex."""
    corners, nodes = live["corners"], live.get("geometry_nodes", 0)
    text = f"the group lights {corners:,} points or corners for {vertices:,} vertices ({corners / vertices:.1f}× " \
           "the work per vertex)"
    if nodes:
        text += (f" through {nodes} working nodes, each evaluated over every point: "
                 f"{update / (nodes * corners) * 1e9:.2f} ns per node and point, "
                 f"{update / corners * 1e9:.0f} ns per point against Mesa's {mesa_lighting_s / vertices * 1e9:.0f} ns "
                 "per vertex in one compiled program")
    return text


def _verdict(met: bool | None) -> str:
    return "not measured" if met is None else ("met" if met else "missed")


def targets(data: dict) -> list[tuple[str, str, str, str]]:
    """(target, measured, verdict, what bounds it) for each target of issue 14."""
    rows = []
    million = next((name for name, s in data["scenes"].items() if s["vertices"] >= 1_000_000 and s["lights"] == 8),
                   None)
    # 1. per-vertex lighting through geometry nodes at 1M vertices, 8 lights, against Mesa's lighting.
    live = _live(data, million, "GEOMETRY_NODES") if million else None
    if live:
        _, _, lighting = mesa_lighting(data, million)
        _, _, least = mesa_lighting(data, million, pick=min)
        update = median(live["updates_s"])
        ratio = update / lighting if lighting > 0 else math.nan
        vertices = data["scenes"][million]["vertices"]
        rows.append(("geometry nodes light 1M vertices, 8 lights, within 2× Mesa's lighting time",
                     f"{seconds(update)} against Mesa's {seconds(lighting)} (×{ratio:.1f}; fastest frames: "
                     f"{seconds(min(live['updates_s']))} against {seconds(least)})",
                     _verdict(ratio <= 2), _gn_bound(live, update, lighting, vertices)))
    else:
        rows.append(("geometry nodes light 1M vertices, 8 lights, within 2× Mesa's lighting time", "—",
                     _verdict(None), "needs the full run"))
    # 2. EEVEE first frame of light.c.
    split = first_frame_split(data)
    if split:
        rows.append(("EEVEE first frame of light.c under 10 s", f"{seconds(split['cold_first_s'])} with an empty "
                     f"shader cache, {seconds(split['disk_cache_first_s'])} with Mesa's disk cache warm (warm "
                     f"frame {seconds(split['cold_warm_s'])})", _verdict(split["cold_first_s"] < 10),
                     f"EEVEE's own pipeline {seconds(split['pipeline_s'])}, our materials' shaders "
                     f"{seconds(split['ours_s'])}: "
                     + ("EEVEE's pipeline bounds it (Mesa's disk shader cache removes most of it on later runs)"
                        if split["pipeline_s"] > split["ours_s"] else "our shaders bound it: shrink them")))
        spec_render = median(split["steps"]["phong"]["frames_s"])
        all_render = median(split["steps"]["phong_all_on"]["frames_s"])
        compile_gain = split["all_on_compile_s"] / split["phong_compile_s"] if split["phong_compile_s"] > 0 else math.nan
        render_gain = all_render / spec_render
        rows.append(("specialised Phong ≥ 1.5× faster to compile and to render than all-on (EEVEE, light.c)",
                     f"compile {seconds(split['phong_compile_s'])} vs {seconds(split['all_on_compile_s'])} "
                     f"(×{compile_gain:.2f}); render {seconds(spec_render)} vs {seconds(all_render)} "
                     f"(×{render_gain:.2f})", _verdict(compile_gain >= 1.5 and render_gain >= 1.5),
                     f"node groups' working nodes {split['steps']['phong']['nodes']} vs "
                     f"{split['steps']['phong_all_on']['nodes']}; a warm EEVEE frame of a plain sphere takes "
                     f"{seconds(split['plain_ours_warm_s'])} here under our settings "
                     f"({seconds(split['plain_warm_s'])} with the world probe at Blender's resolution), "
                     "a floor no shader removes"))
    else:
        rows.append(("EEVEE first frame of light.c under 10 s", "—", _verdict(None), "needs the full run"))
        rows.append(("specialised Phong ≥ 1.5× faster to compile and to render than all-on", "—", _verdict(None),
                     "needs the full run"))
    # 4. Cycles GL-exact light.c at 500×500 against Mesa's frame.
    light = next((r for r in render_rows(data) if r["scene"] == "light" and r["method"] == "gouraud_gn"
                  and r["engine"] == "cycles" and r["size"] == [500, 500]), None)
    if light:
        half = next((r for r in render_rows(data) if r["scene"] == "light" and r["method"] == "gouraud_gn"
                     and r["engine"] == "cycles" and r["size"] == [250, 250]), None)
        if half:
            fixed = light["frame_s"] < 1.5 * half["frame_s"]
            bound = (f"the frame is {seconds(half['frame_s'])} at 250×250 and {seconds(light['frame_s'])} at "
                     f"500×500: " + ("4× the pixels cost under 1.5× the time, so the per-render cost "
                                     "(the render session and its film) bounds it" if fixed else
                                     "it grows with the pixels: Cycles' sampling bounds it"))
        else:
            bound = "—"
        rows.append(("Cycles GL-exact frame of light.c at 500×500 within 20× Mesa's frame",
                     f"{seconds(light['frame_s'])} against {seconds(mesa_frame(data, light['mesa']))} "
                     f"(×{light['ratio']:.1f})", _verdict(light["ratio"] <= 20), bound))
    else:
        rows.append(("Cycles GL-exact frame of light.c at 500×500 within 20× Mesa's frame", "—", _verdict(None),
                     "needs the full run"))
    # 5. script to first image, 1M vertices and 8 lights.
    growth = _growth_row(data, million) if million else None
    if growth:
        render = growth["renders"][0]
        stages = {"interpreter": growth["interpret_s"], "describe": growth["describe_s"],
                  "scene building": growth["build_s"], "first Cycles frame": render["first_s"]}
        total = sum(stages.values())
        slowest = max(stages, key=stages.get)
        rows.append(("script to first image, 1M vertices and 8 lights, under 8 s (Blender's start-up excluded)",
                     f"{seconds(total)}: " + ", ".join(f"{k} {seconds(v)}" for k, v in stages.items()),
                     _verdict(total < 8), f"{slowest} ({stages[slowest] / total:.0%}); "
                     f"peak memory {growth['peak_memory_mb']:.0f} MB"))
    else:
        rows.append(("script to first image, 1M vertices and 8 lights, under 8 s", "—", _verdict(None),
                     "needs the full run"))
    return rows
