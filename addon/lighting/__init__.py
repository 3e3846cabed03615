"""The GL 1.x fixed-function lighting equation, vectorised with numpy."""
from .equation import LitColors, eye_normals, eye_positions, light_vertices, shade_primitive  # noqa: F401
