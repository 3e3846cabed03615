"""The machine and the versions a bench run reports."""
from __future__ import annotations

import os
import platform
from pathlib import Path


def _cpuinfo_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def _memory_gib() -> float:
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemTotal:"):
                return int(line.split()[1]) / 1024 ** 2
    except OSError:
        pass
    return float("nan")


def load_average() -> tuple[float, float, float]:
    try:
        return os.getloadavg()
    except OSError:
        return (float("nan"),) * 3


def machine() -> dict:
    usable = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    return {"cpu": _cpuinfo_model(), "cores": os.cpu_count(), "usable_cores": usable,
            "memory_gib": round(_memory_gib(), 1), "system": f"{platform.system()} {platform.release()}"}


def versions() -> dict:
    import numpy
    found = {"python": platform.python_version(), "numpy": numpy.__version__}
    try:
        import matplotlib
        found["matplotlib"] = matplotlib.__version__
    except ImportError:
        found["matplotlib"] = "missing"
    return found
