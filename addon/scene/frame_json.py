"""A frame as JSON of plain numbers, and back, validated field by field.

A job file on shared storage is untrusted input: unlike a pickle, reading this can
only ever build a ``Frame`` of the dataclasses below, with every field checked
against its declared type. Arrays travel as ``{"dtype", "shape", "data"}`` with the
non-finite values GL can produce (an overflowing transform) spelled "inf", "-inf"
and "nan", so the file is strict JSON.
"""
from __future__ import annotations

import dataclasses
import math
import types
import typing

import numpy as np

from ..gl.state import LightingSetup, LightModel, LightSource, Material, Primitive
from .description import Frame

# The only classes a file may build.
DATACLASSES = {cls.__name__: cls for cls in (Frame, Primitive, LightingSetup, LightSource, Material, LightModel)}
ARRAY_DTYPES = ("float64", "float32", "int64", "int32", "bool")
_NON_FINITE = {"inf": math.inf, "-inf": -math.inf, "nan": math.nan}
MAX_ARRAY_ELEMENTS = 50_000_000


class FrameFormatError(ValueError):
    """``path`` names the offending field, e.g. ``primitives[3].positions``."""
    def __init__(self, path: str, message: str):
        super().__init__(f"{path or 'frame'}: {message}")


# -- writing ------------------------------------------------------------------------------------
def _number(value: float):
    return value if math.isfinite(value) else ("nan" if math.isnan(value) else ("inf" if value > 0 else "-inf"))


def to_plain(value):
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {field.name: to_plain(getattr(value, field.name)) for field in dataclasses.fields(value)}
    if isinstance(value, np.ndarray):
        dtype = str(value.dtype)
        if dtype not in ARRAY_DTYPES:
            raise TypeError(f"arrays of {dtype} are not part of the format")
        flat = value.ravel().tolist()
        data = [_number(x) for x in flat] if value.dtype.kind == "f" else flat
        return {"dtype": dtype, "shape": list(value.shape), "data": data}
    if isinstance(value, (list, tuple)):
        return [to_plain(item) for item in value]
    if isinstance(value, (bool, int, str)) or value is None:
        return value
    if isinstance(value, (float, np.floating)):
        return _number(float(value))
    if isinstance(value, np.integer):
        return int(value)
    raise TypeError(f"{type(value).__name__} is not part of the frame format")


def frame_to_json(frame: Frame) -> dict:
    return {"format": "legacy_gl frame", "version": 1, "frame": to_plain(frame)}


# -- reading --------------------------------------------------------------------------------------
def _float(value, path: str) -> float:
    if isinstance(value, str) and value in _NON_FINITE:
        return _NON_FINITE[value]
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise FrameFormatError(path, f"expected a number, found {value!r:.40}")
    return float(value)


def _array(value, path: str) -> np.ndarray:
    if not isinstance(value, dict) or set(value) != {"dtype", "shape", "data"}:
        raise FrameFormatError(path, "expected an array {dtype, shape, data}")
    dtype, shape, data = value["dtype"], value["shape"], value["data"]
    if dtype not in ARRAY_DTYPES:
        raise FrameFormatError(path, f"unknown dtype {dtype!r:.40}")
    if not isinstance(shape, list) or not all(isinstance(n, int) and not isinstance(n, bool) and n >= 0
                                              for n in shape) or len(shape) > 4:
        raise FrameFormatError(path, "shape must be a list of at most 4 non-negative integers")
    count = math.prod(shape)
    if count > MAX_ARRAY_ELEMENTS:
        raise FrameFormatError(path, f"{count} elements is more than a frame may hold")
    if not isinstance(data, list) or len(data) != count:
        raise FrameFormatError(path, f"expected {count} values for shape {shape}")
    if dtype.startswith("float"):
        values = [_float(x, f"{path}.data[{i}]") for i, x in enumerate(data)]
    elif dtype == "bool":
        if not all(isinstance(x, bool) for x in data):
            raise FrameFormatError(path, "expected true or false values")
        values = data
    else:
        if not all(isinstance(x, int) and not isinstance(x, bool) for x in data):
            raise FrameFormatError(path, "expected integer values")
        values = data
    return np.array(values, dtype=dtype).reshape(shape)


def _decode(value, hint, path: str):
    origin, arguments = typing.get_origin(hint), typing.get_args(hint)
    if origin in (typing.Union, types.UnionType):
        if value is None and type(None) in arguments:
            return None
        others = [argument for argument in arguments if argument is not type(None)]
        return _decode(value, others[0] if len(others) == 1 else typing.Union[tuple(others)], path)
    if hint is np.ndarray:
        return _array(value, path)
    if isinstance(hint, type) and dataclasses.is_dataclass(hint):
        return _dataclass(value, hint, path)
    if hint is tuple or origin is tuple:
        if not isinstance(value, list):
            raise FrameFormatError(path, "expected a list")
        if not arguments:  # a source position: (file, line, column), plain scalars
            if not all(isinstance(x, (str, int)) and not isinstance(x, bool) or x is None for x in value):
                raise FrameFormatError(path, "expected a list of strings and integers")
            return tuple(value)
        if len(arguments) == 2 and arguments[1] is Ellipsis:
            return tuple(_decode(x, arguments[0], f"{path}[{i}]") for i, x in enumerate(value))
        if len(value) != len(arguments):
            raise FrameFormatError(path, f"expected {len(arguments)} values, found {len(value)}")
        return tuple(_decode(x, a, f"{path}[{i}]") for i, (x, a) in enumerate(zip(value, arguments)))
    if origin is list:
        if not isinstance(value, list):
            raise FrameFormatError(path, "expected a list")
        return [_decode(x, arguments[0], f"{path}[{i}]") for i, x in enumerate(value)]
    if hint is bool:
        if not isinstance(value, bool):
            raise FrameFormatError(path, f"expected true or false, found {value!r:.40}")
        return value
    if hint is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise FrameFormatError(path, f"expected an integer, found {value!r:.40}")
        return value
    if hint is float:
        return _float(value, path)
    if hint is str:
        if not isinstance(value, str):
            raise FrameFormatError(path, f"expected a string, found {value!r:.40}")
        return value
    raise FrameFormatError(path, f"the format has no reader for {hint!r}")


def _dataclass(value, cls, path: str):
    if not isinstance(value, dict):
        raise FrameFormatError(path, f"expected an object ({cls.__name__})")
    fields = {field.name: field for field in dataclasses.fields(cls)}
    unknown = sorted(set(value) - set(fields))
    if unknown:
        raise FrameFormatError(path, f"{cls.__name__} has no field {unknown[0]!r:.40}")
    hints = typing.get_type_hints(cls)
    arguments = {}
    for name, field in fields.items():
        if name in value:
            arguments[name] = _decode(value[name], hints[name], f"{path}.{name}" if path else name)
        elif field.default is dataclasses.MISSING and field.default_factory is dataclasses.MISSING:
            raise FrameFormatError(path, f"{cls.__name__} needs the field {name!r}")
    try:
        return cls(**arguments)
    except (TypeError, ValueError) as error:
        raise FrameFormatError(path, str(error)) from None


def frame_from_json(data) -> Frame:
    if not isinstance(data, dict) or data.get("format") != "legacy_gl frame" or data.get("version") != 1:
        raise FrameFormatError("", "not a legacy_gl frame file (version 1)")
    return _dataclass(data.get("frame"), Frame, "")
