"""``./legacygl convert`` of many assets: a list or folders of inputs, in parallel processes on this
machine or on a Dask distributed cluster (``--scheduler ADDRESS``).

Every asset is converted on its own (``convert.convert_one``, in a worker process): one that
fails is reported and the others go on. The summary lists each asset's result and time, and
with ``--check`` each script's error against Mesa (``addon/reference/import_check.py``: the
largest colour and position differences from Mesa's feedback of the same program); it is
printed and written as ``convert-summary.json`` in the output folder. Exit status 0 when every
asset converted, 2 when one did not.
"""
from __future__ import annotations

import importlib
import json
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

SUMMARY_NAME = "convert-summary.json"


# How one asset is converted: convert.convert_or_report, by reference (convert.py calls run_many).
CONVERTER = "legacy_gl.cli.commands.convert:convert_or_report"


def asset_inputs(paths: list[Path], known: set[str]) -> list[Path]:
    """The inputs, each folder replaced by the files in it whose suffix is ``known`` (sorted)."""
    found: list[Path] = []
    for path in paths:
        if path.is_dir():
            found += sorted(p for p in path.iterdir() if p.is_file() and p.suffix.lower() in known)
        else:
            found.append(path)
    return found


def output_paths(inputs: list[Path], folder: Path, suffix: str) -> list[Path]:
    """One output per input in ``folder``: its stem and ``suffix``, or its whole name where two stems agree."""
    stems = [p.stem for p in inputs]
    return [folder / f"{p.stem if stems.count(p.stem) == 1 else p.name}{suffix}" for p in inputs]


def _mesa_error(source: Path, keys: str, clicks: int) -> dict:
    from ...addon.reference.import_check import check_script
    check = check_script(source, keys, clicks)
    return {"counts_match": check.counts_match, "max_color_error": check.max_color_error,
            "max_position_error": check.max_position_error}


def convert_asset(source: str, output: str, keys: str = "", clicks: int = 0, check: bool = False,
                  shininess_unit: str | None = None, asset_options: dict | None = None) -> dict:
    """Converts one asset (in a worker); never raises: a failure is the result's ``error``."""
    module_name, function_name = CONVERTER.split(":")
    convert = getattr(importlib.import_module(module_name), function_name)
    started = time.perf_counter()
    result = {"input": source, "output": output, "ok": False, "error": None, "lines": [], "mesa": None}
    try:
        result["ok"], result["lines"], result["error"] = convert(Path(source), Path(output), keys, clicks,
                                                                 shininess_unit, asset_options)
        if result["ok"] and check and Path(source).suffix.lower() == ".c":
            result["mesa"] = _mesa_error(Path(source), keys, clicks)
    except Exception as error:  # noqa: BLE001 - one asset's failure of any kind must not stop the others
        result["error"] = f"{source}: {type(error).__name__}: {error}"
    result["seconds"] = round(time.perf_counter() - started, 3)
    return result


def _on_dask(address: str, jobs: list[tuple]) -> list[dict]:
    from distributed import Client
    with Client(address, timeout=20) as client:
        futures = [client.submit(convert_asset, *job, pure=False) for job in jobs]
        results = []
        for job, future in zip(jobs, futures):
            try:
                results.append(future.result())
            except Exception as error:  # noqa: BLE001 - a lost worker fails its asset only
                results.append({"input": job[0], "output": job[1], "ok": False, "lines": [], "mesa": None,
                                "error": f"{job[0]}: the cluster lost it: {type(error).__name__}: {error}",
                                "seconds": None})
        return results


def _on_processes(workers: int, jobs: list[tuple]) -> list[dict]:
    with ProcessPoolExecutor(max_workers=workers) as pool:
        futures = [pool.submit(convert_asset, *job) for job in jobs]
        results = []
        for job, future in zip(jobs, futures):
            try:
                results.append(future.result())
            except Exception as error:  # noqa: BLE001 - a crashed worker fails its asset only
                results.append({"input": job[0], "output": job[1], "ok": False, "lines": [], "mesa": None,
                                "error": f"{job[0]}: its process failed: {type(error).__name__}: {error}",
                                "seconds": None})
        return results


def _summary_line(result: dict) -> str:
    seconds = "-" if result["seconds"] is None else f"{result['seconds']:.2f} s"
    if not result["ok"]:
        return f"  FAILED  {result['input']}  ({seconds}): {result['error']}"
    mesa = ""
    if result["mesa"]:
        m = result["mesa"]
        mesa = (f"; against Mesa: colour {m['max_color_error']:.3g}, position {m['max_position_error']:.3g} NDC"
                f"{'' if m['counts_match'] else ', counts differ'}")
    return f"  ok      {result['input']} -> {result['output']}  ({seconds}{mesa})"


def run_many(args, known_suffixes: set[str]) -> int:
    inputs = asset_inputs(args.inputs, known_suffixes)
    suffix = args.format if args.format.startswith(".") else f".{args.format}"
    if not inputs:
        print("legacygl convert: no inputs a converter reads", file=sys.stderr)
        return 2
    folder = args.output
    if folder.exists() and not folder.is_dir():
        print(f"legacygl convert: {folder}: with several inputs, -o names a folder", file=sys.stderr)
        return 2
    folder.mkdir(parents=True, exist_ok=True)
    options = {"lights": None if getattr(args, "lights", None) is None else str(args.lights),
               "mtl_ns": getattr(args, "mtl_ns", "clamp")}
    jobs = [(str(source), str(output), args.keys, args.clicks, args.check, getattr(args, "shininess_unit", None),
             options)
            for source, output in zip(inputs, output_paths(inputs, folder, suffix))]
    started = time.perf_counter()
    if args.scheduler:
        try:
            results = _on_dask(args.scheduler, jobs)
        except (OSError, TimeoutError, ValueError) as error:
            print(f"legacygl convert: cannot use the Dask scheduler at {args.scheduler}: {error}", file=sys.stderr)
            return 2
    else:
        results = _on_processes(max(1, args.jobs or os.cpu_count() or 1), jobs)
    elapsed = time.perf_counter() - started
    failed = [r for r in results if not r["ok"]]
    for result in results:
        for line in result["lines"]:
            if line.startswith(("warning: ", "skipped: ")):
                print(f"legacygl convert: {result['input']}: {line}", file=sys.stderr)
    print(f"converted {len(results) - len(failed)} of {len(results)} assets in {elapsed:.2f} s"
          f" ({'Dask at ' + args.scheduler if args.scheduler else 'processes on this machine'}):")
    for result in results:
        print(_summary_line(result))
    temporary = folder / f".{SUMMARY_NAME}.partial"
    temporary.write_text(json.dumps({"elapsed": elapsed, "assets": results}, indent=1) + "\n")
    temporary.replace(folder / SUMMARY_NAME)
    for result in failed:
        print(f"legacygl convert: {result['error']}", file=sys.stderr)
    return 2 if failed else 0
