"""Registers our shader's Sdr definition (``shader_definitions/``) with a USD build.

The definition is a ``shaderDefs.usda`` with a resource plugin (``plugInfo.json``); USD discovers
shader definitions through C++ discovery plugins, which a resource plugin cannot add, so its
Shader prim is handed to the Sdr registry as a discovery result, the way usdShaders' own
definitions are read. After this, validators (``usdShadeValidators:ShaderSdrCompliance``) check
our shaders' inputs against it.
"""
from __future__ import annotations

from pathlib import Path

from .schema import SHADER_ID

DEFINITIONS = Path(__file__).resolve().parent / "shader_definitions"
_registered: set[str] = set()  # the pxr builds (by package file) this process registered with


def register_shader_definitions(usd) -> None:
    """Idempotent, per build of pxr."""
    key = str(getattr(usd.package, "__file__", usd.package))
    if key in _registered:
        return
    usd.Plug.Registry().RegisterPlugins(str(DEFINITIONS / "plugInfo.json"))
    if usd.Sdr.Registry().GetShaderNodeByIdentifier(SHADER_ID) is None:
        definitions = usd.Usd.Stage.Open(str(DEFINITIONS / "shaderDefs.usda"))
        for prim in definitions.Traverse():
            shader = usd.UsdShade.Shader(prim)
            if not shader:
                continue
            for result in usd.UsdShade.ShaderDefUtils.GetDiscoveryResults(
                    shader, definitions.GetRootLayer().realPath):
                usd.Sdr.Registry().AddDiscoveryResult(result)
        if usd.Sdr.Registry().GetShaderNodeByIdentifier(SHADER_ID) is None:
            raise RuntimeError(f"USD {usd.Usd.GetVersion()} did not take the definition of {SHADER_ID}")
    _registered.add(key)
