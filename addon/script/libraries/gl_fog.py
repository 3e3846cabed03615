"""glFog{i,f}[v]: GL's fog parameters, kept with the attribute group GL_FOG_BIT, and handed
to each primitive drawn while GL_FOG is on (``Primitive.fog``; the evaluation is
``addon/lighting/fog.py``).

The parameters live in the unmodelled state's ``settings`` under ``"fog"`` (only where they
leave GL's defaults), so that glPushAttrib(GL_FOG_BIT)/glPopAttrib save and restore them with
GL_FOG's enable flag, and a display list records the call as it records any other. Values are
checked as Mesa's ``fog.c`` checks them: a mode other than GL_LINEAR, GL_EXP and GL_EXP2 is
GL_INVALID_ENUM, a negative density GL_INVALID_VALUE; the colour is clamped to [0, 1] (integer
colours map onto [-1, 1] first); GL_FOG_INDEX only matters in colour-index mode.
GL_FOG_COORD_SRC = GL_FOG_COORD (the glFogCoord values, which the importer does not record)
is kept and refused at the first fogged draw. (Fog on geometry drawn without the depth test is
modelled: its flattened triangles carry 1 / clip w, see corner_data.interpolation_weights.)
"""
from __future__ import annotations

from dataclasses import replace
from typing import Callable

from ...gl.enums import GL_INVALID_ENUM, GL_INVALID_VALUE
from ...gl.state import FOG_MODE_NAMES, Fog, f32_tuple, round_to_float32
from .declarations import header_constant


def _gl(name: str) -> int:
    return header_constant("gl.h", name)


GL_FOG_MODE, GL_FOG_DENSITY, GL_FOG_START = _gl("GL_FOG_MODE"), _gl("GL_FOG_DENSITY"), _gl("GL_FOG_START")
GL_FOG_END, GL_FOG_INDEX, GL_FOG_COLOR = _gl("GL_FOG_END"), _gl("GL_FOG_INDEX"), _gl("GL_FOG_COLOR")
GL_FOG_COORD_SRC, GL_FOG_COORD, GL_FRAGMENT_DEPTH = 0x8450, 0x8451, 0x8452   # GL 1.4 (GL 1.5 names)
_INT_TO_UNIT = 1.0 / 2147483647.0
FOG_SETTING = "fog"                 # the key in UnmodelledState.settings
FOG_COORD_SETTING = "fog_coord_src"


def fog_in_force(unmodelled) -> Fog:
    setting = unmodelled.settings.get(FOG_SETTING)
    return Fog() if setting is None else setting.value


def fog_functions(unmodelled) -> dict[str, Callable]:
    """The four glFog entry points, for ``UnmodelledState.functions``."""
    library, state = unmodelled.library, unmodelled.state

    def executor(name: str, pname: int, values: tuple, integer: bool) -> None:
        if not state._outside_begin_end(name):
            return
        fog = fog_in_force(unmodelled)
        first = values[0]
        if pname == GL_FOG_MODE:
            mode = int(first)
            if mode not in FOG_MODE_NAMES:
                state._error(GL_INVALID_ENUM, name, f"invalid fog mode {mode:#x}")
                return
            fog = replace(fog, mode=mode)
        elif pname == GL_FOG_DENSITY:
            if first < 0:
                state._error(GL_INVALID_VALUE, name, f"negative fog density {first:g}")
                return
            fog = replace(fog, density=round_to_float32(first))
        elif pname == GL_FOG_START:
            fog = replace(fog, start=round_to_float32(first))
        elif pname == GL_FOG_END:
            fog = replace(fog, end=round_to_float32(first))
        elif pname == GL_FOG_COLOR:
            colour = [v * _INT_TO_UNIT for v in values] if integer else values
            fog = replace(fog, color=f32_tuple([min(max(v, 0.0), 1.0) for v in colour], 4))
        elif pname == GL_FOG_INDEX:
            return  # colour-index mode only
        elif pname == GL_FOG_COORD_SRC:
            source = int(first)
            if source not in (GL_FOG_COORD, GL_FRAGMENT_DEPTH):
                state._error(GL_INVALID_ENUM, name, f"invalid fog coordinate source {source:#x}")
                return
            unmodelled._set(FOG_COORD_SETTING, f"{name}(GL_FOG_COORD_SRC, GL_FOG_COORD)", source,
                            source == GL_FRAGMENT_DEPTH)
            return
        else:
            state._error(GL_INVALID_ENUM, name, f"invalid fog parameter {pname:#x}")
            return
        unmodelled._set(FOG_SETTING, name, fog, fog == Fog())

    def entry(name: str, vector: bool, integer: bool) -> Callable:
        def call(pname, value):
            if vector:
                values = library.load(name, value, 4 if pname == GL_FOG_COLOR else 1, integers=integer)
            else:
                library.check_finite(name, value)
                values = (value,)
            if pname == GL_FOG_COLOR and not vector:
                state._error(GL_INVALID_ENUM, name, "GL_FOG_COLOR needs the vector form")
                return
            library.emit(executor, name, pname, tuple(values), integer)
        return call

    return {"glFogf": entry("glFogf", False, False), "glFogi": entry("glFogi", False, True),
            "glFogfv": entry("glFogfv", True, False), "glFogiv": entry("glFogiv", True, True)}
