"""Runs every validator a USD build registers on a file (``pxr.UsdValidation``), with our
shader's definition registered first so that ``ShaderSdrCompliance`` knows it."""
from __future__ import annotations

from pathlib import Path

from .shader_registry import register_shader_definitions


def _site(site) -> str:
    if site.IsProperty():
        return str(site.GetProperty().GetPath())
    if site.IsPrim():
        return str(site.GetPrim().GetPath())
    return str(site.GetLayer().identifier) if site.GetLayer() else "the stage"


def validation_errors(usd, path: Path) -> list[str]:
    """Each error (and warning) as ``validator: message at sites``; [] for a valid file."""
    from importlib import import_module
    validation = import_module(f"{usd.package.__name__}.UsdValidation")
    register_shader_definitions(usd)
    stage = usd.Usd.Stage.Open(str(path))
    registry = validation.ValidationRegistry()
    validators = registry.GetOrLoadAllValidators()
    context = validation.ValidationContext(validators)
    problems = []
    for error in context.Validate(stage):
        if error.GetType() == validation.ValidationErrorType.None_:
            continue
        sites = ", ".join(_site(site) for site in error.GetSites())
        problems.append(f"{error.GetValidator().GetMetadata().name if error.GetValidator() else '?'}: "
                        f"{error.GetType()}: {error.GetMessage()} at {sites}")
    return problems
