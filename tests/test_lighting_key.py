"""The lighting key: canonical, hashable, and sensitive to exactly what shapes the equation."""
from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from legacy_gl.addon.gl.enums import (GL_AMBIENT_AND_DIFFUSE, GL_DIFFUSE, GL_EMISSION, GL_FRONT, GL_FRONT_AND_BACK,
                                      GL_LIGHT0, GL_LIGHTING, GL_POSITION, GL_SHININESS, GL_SPECULAR)
from legacy_gl.addon.gl.state import GLState, LightingSetup, LightModel, LightSource, Material
from legacy_gl.addon.lighting.key import (ABSENT, COLOR, DIRECTIONAL, POSITIONAL, all_on_key,
                                          contributing_lights, lighting_key)

WHITE = (1.0, 1.0, 1.0, 1.0)


def light_c_setup() -> LightingSetup:
    """examples/light.c's init(), replayed on the GL state machine."""
    gl = GLState()
    gl.glMaterialfv(GL_FRONT, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glMaterialfv(GL_FRONT, GL_SHININESS, (50.0,))
    gl.glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 1.0, 1.0, 0.0))
    gl.glLightfv(GL_LIGHT0, GL_DIFFUSE, (1.0, 1.0, 1.0, 0.0))
    gl.glLightfv(GL_LIGHT0, GL_SPECULAR, (1.0, 1.0, 1.0, 0.0))
    gl.glEnable(GL_LIGHTING)
    gl.glEnable(GL_LIGHT0)
    return gl.lighting_setup()


def base_setup(**changes) -> LightingSetup:
    light = LightSource(diffuse=WHITE, specular=WHITE, ambient=(0.1, 0.1, 0.1, 1.0), enabled=True)
    setup = LightingSetup(lighting=True, lights=(light,) + (LightSource(),) * 7,
                          front=Material(specular=WHITE, shininess=10.0, emission=(0.1, 0, 0, 1)))
    return replace(setup, **changes)


def with_light(setup: LightingSetup, **changes) -> LightingSetup:
    return replace(setup, lights=(replace(setup.lights[0], **changes),) + setup.lights[1:])


def test_light_c_key_is_small_and_printable():
    key = lighting_key(light_c_setup())
    print("light.c key:", key)
    assert key.lighting and len(key.lights) == 1
    light = key.lights[0]
    assert light.kind == DIRECTIONAL and not light.spot and not light.attenuated
    assert (light.ambient, light.diffuse, light.specular) == (False, True, True)  # GL's light 0 ambient is 0
    assert key.front.emission == ABSENT and key.back is None
    assert hash(key) == hash(lighting_key(light_c_setup())) and str(key) == str(lighting_key(light_c_setup()))


def test_values_do_not_change_the_key():
    a = base_setup()
    b = with_light(base_setup(front=replace(a.front, specular=(0.3, 0.2, 0.1, 1.0), shininess=99.0)),
                   diffuse=(0.5, 0.4, 0.3, 1.0), position=(3.0, -1.0, 2.0, 0.0))
    assert lighting_key(a) == lighting_key(b)


# Every switch that shapes the equation must change the key (and so the group).
TOGGLES = {
    "lighting off": lambda s: replace(s, lighting=False),
    "positional": lambda s: with_light(s, position=(0.0, 1.0, 2.0, 1.0)),
    "spot": lambda s: with_light(s, spot_cutoff=30.0),
    "attenuation": lambda s: with_light(with_light(s, position=(0.0, 1.0, 2.0, 1.0)), linear_attenuation=0.5),
    "light ambient zero": lambda s: with_light(s, ambient=(0.0, 0.0, 0.0, 1.0)),
    "light specular zero": lambda s: with_light(s, specular=(0.0, 0.0, 0.0, 1.0)),
    "light off": lambda s: with_light(s, enabled=False),
    "second light": lambda s: replace(s, lights=s.lights[:1] + (replace(s.lights[0], diffuse=WHITE),) + s.lights[2:]),
    "emission zero": lambda s: replace(s, front=replace(s.front, emission=(0.0, 0.0, 0.0, 1.0))),
    "shininess zero": lambda s: replace(s, front=replace(s.front, shininess=0.0)),
    "local viewer": lambda s: replace(s, model=replace(s.model, local_viewer=True)),
    "two-sided": lambda s: replace(s, model=replace(s.model, two_side=True)),
    "separate specular": lambda s: replace(s, model=replace(s.model, separate_specular=True)),
    "scene ambient zero": lambda s: replace(s, model=replace(s.model, ambient=(0.0, 0.0, 0.0, 1.0))),
    "colour material": lambda s: replace(s, color_material=(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE)),
    "colour material emission": lambda s: replace(s, color_material=(GL_FRONT, GL_EMISSION)),
    "normalize": lambda s: replace(s, normalize=True),
}


@pytest.mark.parametrize("name", sorted(TOGGLES))
def test_every_feature_changes_the_key(name):
    before, after = lighting_key(base_setup()), lighting_key(TOGGLES[name](base_setup()))
    assert before != after and str(before) != str(after), name


def test_switches_that_cannot_matter_are_dropped():
    no_specular = base_setup(front=replace(base_setup().front, specular=(0.0, 0.0, 0.0, 1.0)))
    # Without any specular term the viewer and the secondary colour change nothing.
    for change in ("local_viewer", "separate_specular"):
        changed = replace(no_specular, model=replace(no_specular.model, **{change: True}))
        assert lighting_key(changed) == lighting_key(no_specular), change
    # A light whose every term is zero is not in the key; rescale is baked into gl_normal.
    dark = replace(base_setup(), lights=base_setup().lights[:1] + (LightSource(enabled=True),) + base_setup().lights[2:])
    assert lighting_key(dark) == lighting_key(base_setup()) and contributing_lights(dark) == [0]
    # Attenuation of a directional light is never applied.
    assert lighting_key(with_light(base_setup(), linear_attenuation=2.0)) == lighting_key(base_setup())
    assert str(lighting_key(replace(base_setup(), lighting=False))) == "unlit"


def test_colour_material_marks_tracked_terms():
    key = lighting_key(base_setup(color_material=(GL_FRONT, GL_DIFFUSE), model=LightModel(two_side=True)))
    assert key.front.diffuse == COLOR and key.front.alpha == COLOR
    assert key.back.diffuse != COLOR and key.back.alpha != COLOR


def test_contributing_lights_keep_slot_order():
    lights = list(base_setup().lights)
    lights[5] = replace(lights[0], position=(1.0, 2.0, 3.0, 1.0))
    lights[2] = replace(lights[0])
    setup = base_setup(lights=tuple(lights))
    key = lighting_key(setup)
    assert contributing_lights(setup) == [0, 2, 5]
    assert [light.kind for light in key.lights] == [DIRECTIONAL, DIRECTIONAL, POSITIONAL]


def test_random_setups_give_short_distinct_names():
    rng = np.random.default_rng(4)
    names = {}
    for _ in range(300):
        lights = tuple(LightSource(ambient=tuple(rng.integers(0, 2, 4) * 1.0), diffuse=tuple(rng.integers(0, 2, 4) * 1.0),
                                   specular=tuple(rng.integers(0, 2, 4) * 1.0),
                                   position=(1.0, 2.0, 3.0, float(rng.integers(0, 2))),
                                   spot_cutoff=float(rng.choice([180.0, 45.0])), enabled=bool(rng.integers(0, 2)))
                       for _ in range(8))
        setup = base_setup(lights=lights, model=LightModel(two_side=bool(rng.integers(0, 2))))
        key = lighting_key(setup)
        token = key.name_token()
        assert len(token) <= 40
        assert names.setdefault(token, key) == key  # one name, one key
    assert str(all_on_key()) == "all-on"
