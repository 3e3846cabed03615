"""The five winding rules: which winding numbers a rule keeps inside."""
from __future__ import annotations

WINDING_ODD, WINDING_NONZERO, WINDING_POSITIVE, WINDING_NEGATIVE, WINDING_ABS_GEQ_TWO = (
    100130, 100131, 100132, 100133, 100134)


def is_winding_inside(rule: int, winding: int) -> bool:
    if rule == WINDING_ODD:
        return winding & 1 == 1
    if rule == WINDING_NONZERO:
        return winding != 0
    if rule == WINDING_POSITIVE:
        return winding > 0
    if rule == WINDING_NEGATIVE:
        return winding < 0
    return winding >= 2 or winding <= -2
