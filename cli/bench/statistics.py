"""Medians, spreads and fitted exponents of repeated timings."""
from __future__ import annotations

import math

import numpy as np


def median(values) -> float:
    values = [v for v in values if v is not None]
    return float(np.median(values)) if values else math.nan


def spread(values) -> str:
    """'min–max' of the repeats, in the unit the caller formats with ``seconds``."""
    values = [v for v in values if v is not None]
    if not values:
        return "—"
    return f"{seconds(min(values))}–{seconds(max(values))}"


def seconds(value: float) -> str:
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "—"
    if abs(value) >= 10:
        return f"{value:.1f} s"
    if abs(value) >= 0.1:
        return f"{value:.2f} s"
    return f"{value * 1000:.1f} ms"


def fitted_exponent(counts, times) -> float:
    """The slope of log(time) against log(count): time ∝ count^slope."""
    pairs = [(c, t) for c, t in zip(counts, times) if c and t and t > 0 and c > 0]
    if len(pairs) < 2:
        return math.nan
    x, y = np.log([p[0] for p in pairs]), np.log([p[1] for p in pairs])
    return float(np.polyfit(x, y, 1)[0])


def pareto_front(points: list[tuple[float, float]]) -> list[int]:
    """Indices of the points no other point beats in both time and error (lower is better)."""
    front = []
    for i, (time_i, error_i) in enumerate(points):
        dominated = any(time_j <= time_i and error_j <= error_i and (time_j, error_j) != (time_i, error_i)
                        for j, (time_j, error_j) in enumerate(points) if j != i)
        if not dominated:
            front.append(i)
    return front
