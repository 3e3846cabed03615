"""The report's PNG plots (matplotlib, no display): time against error with the Pareto front,
cost growth on log-log axes with fitted exponents, EEVEE's first frame split."""
from __future__ import annotations

import math
from pathlib import Path

from . import summary
from .statistics import fitted_exponent, median, pareto_front


def _pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as pyplot
    return pyplot


def time_vs_error(data: dict, path: Path) -> None:
    pyplot = _pyplot()
    from matplotlib.ticker import NullFormatter
    entries = summary.per_method(data)
    figure, axes = pyplot.subplots(figsize=(9, 5), dpi=100)
    points = [(e["frame_s"], e["mean"]) for e in entries]
    front = set(pareto_front(points))
    colours = pyplot.get_cmap("tab10")
    methods = sorted({e["method"] for e in entries})
    for index, (entry, (time_s, error)) in enumerate(zip(entries, points)):
        on_front = index in front
        axes.scatter([time_s], [error], marker="o" if entry["engine"] == "cycles" else "s",
                     color=colours(methods.index(entry["method"])), s=90 if on_front else 45,
                     edgecolors="black" if on_front else "none", linewidths=1.5,
                     label=f"{entry['method']}, {entry['engine']}" + (" (Pareto)" if on_front else ""))
    ordered = sorted(points[i] for i in front)
    axes.plot([p[0] for p in ordered], [p[1] for p in ordered], "k--", linewidth=1, label="Pareto front")
    axes.set_xscale("log")
    axes.xaxis.set_minor_formatter(NullFormatter())
    axes.set_yscale("symlog", linthresh=0.01)
    axes.set_ylim(0, max(p[1] for p in points) * 3 if points else 1)
    axes.set_xlabel("median frame time (s), log scale")
    axes.set_ylabel("mean error against Mesa (8-bit levels), symlog")
    axes.set_title("Time against error: one point per method and engine (circles Cycles, squares EEVEE)",
                   fontsize=10)
    axes.grid(True, which="both", alpha=0.3)
    axes.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.01, 0.5))
    figure.tight_layout()
    figure.savefig(path)
    pyplot.close(figure)


_STAGES = {"interpreter": lambda r: r["interpret_s"], "describe": lambda r: r["describe_s"],
           "scene building": lambda r: r["build_s"], "first frame": lambda r: r["renders"][0]["first_s"],
           "per frame": lambda r: median(r["renders"][0]["frames_s"])}


def cost_growth(data: dict, path: Path) -> None:
    pyplot = _pyplot()
    figure, panels = pyplot.subplots(1, 2, figsize=(11, 4.5), dpi=100)
    growth = [r for r in data["growth"] if "error" not in r]
    for axes, role, label in ((panels[0], "vertices", "vertices"), (panels[1], "lights", "lights")):
        runs = sorted((r for r in growth if r["role"] == role),
                      key=lambda r: data["scenes"][r["scene"]][role])
        counts = [data["scenes"][r["scene"]][role] for r in runs]
        for name, pick in _STAGES.items():
            times = [pick(r) for r in runs]
            if not runs:
                continue
            exponent = fitted_exponent(counts, times)
            tag = "" if math.isnan(exponent) else f", k = {exponent:.2f}"
            axes.plot(counts, times, "o-", label=f"{name}{tag}")
        axes.set_xscale("log")
        axes.set_yscale("log")
        if counts:
            axes.set_xticks(sorted(set(counts)), [f"{c:,}" for c in sorted(set(counts))])
            axes.minorticks_off()
        axes.set_xlabel(label)
        axes.set_ylabel("seconds")
        axes.grid(True, which="both", alpha=0.3)
        if runs:
            axes.legend(fontsize=7)
        else:
            axes.text(0.5, 0.5, "not measured in this run", transform=axes.transAxes, ha="center")
    figure.suptitle("How cost grows (time ∝ count^k)")
    figure.tight_layout()
    figure.savefig(path)
    pyplot.close(figure)


def first_frame(data: dict, path: Path) -> bool:
    split = summary.first_frame_split(data)
    if split is None:
        return False
    pyplot = _pyplot()
    steps = split["steps"]
    names = list(steps)
    compile_s = [steps[n]["first_s"] - median(steps[n]["frames_s"]) for n in names]
    warm = [median(steps[n]["frames_s"]) for n in names]
    figure, axes = pyplot.subplots(figsize=(7, 4), dpi=100)
    axes.bar(names, warm, label="warm frame")
    axes.bar(names, compile_s, bottom=warm, label="first − warm (compilation)")
    axes.set_ylabel("seconds")
    axes.set_title("EEVEE first frame, one fresh process, steps in order")
    axes.legend(fontsize=8)
    figure.tight_layout()
    figure.savefig(path)
    pyplot.close(figure)
    return True


def write_plots(data: dict, folder: Path) -> list[Path]:
    written = [folder / "time_vs_error.png", folder / "cost_growth.png"]
    time_vs_error(data, written[0])
    cost_growth(data, written[1])
    if first_frame(data, folder / "first_frame.png"):
        written.append(folder / "first_frame.png")
    return written
