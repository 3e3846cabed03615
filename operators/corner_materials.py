"""Kept only while ``nodes/equation_group.py`` imports the per-corner material attribute
names from here (it will read ``addon/blender_contract.py``); the planning itself is
``addon/scene/corner_materials.py``. Delete once nothing imports it."""
from __future__ import annotations

from ..addon.blender_contract import corner_material_attribute as attribute_name  # noqa: F401
