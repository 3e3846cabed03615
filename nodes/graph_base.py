"""What every backend of the node-graph emitter shares: constant folding and the compound operations.

Values are a backend's own (node sockets in ``graph.Graph``, float32 arrays in
``numpy_graph.NumpyGraph``) or Python constants (floats, 3-tuples). Constants fold:
multiplying by 0 or adding 0 emits nothing, which is how a term the key says is absent
costs nothing. Every method here reduces to four primitives a backend implements, each
one Blender node that shader and geometry node trees share (Math, Vector Math, Mix):

* ``input(name, kind, default)``: a group input (created on first use);
* ``math(operation, *operands, clamp=False)``: a Math node (``clamp``: its use_clamp);
* ``vmath(operation, *operands, output="Vector")``: a Vector Math node; SCALE takes
  (vector, scalar), DOT_PRODUCT and LENGTH give their "Value" output;
* ``mix_node(data_type, factor, a, b)``: a Mix node ("FLOAT" or "VECTOR", factor not clamped).

Because the folding lives here, both backends evaluate the very same nodes for a key.
No bpy here.
"""
from __future__ import annotations

Value = object  # a backend's value, a float or a 3-tuple
FLT_MAX = 3.4028234663852886e38
FLT_EPSILON = 1.1920928955078125e-07  # what COMPARE's epsilon is raised to at least


def is_const(value) -> bool:
    return isinstance(value, (int, float, tuple))


def vec3(value) -> tuple:
    """A constant as a 3-tuple of floats (a scalar repeated)."""
    return tuple(float(v) for v in value) if isinstance(value, tuple) else (float(value),) * 3


class GraphBase:
    """The emitter's operations over a backend's four primitives (see the module docstring)."""

    # -- primitives (a backend's) ----------------------------------------------------------
    def input(self, name: str, kind: str = "VECTOR", default=None):
        raise NotImplementedError

    def math(self, operation: str, *operands, clamp: bool = False):
        raise NotImplementedError

    def vmath(self, operation: str, *operands, output: str = "Vector"):
        raise NotImplementedError

    def mix_node(self, data_type: str, factor, a, b):
        raise NotImplementedError

    def input_of(self, entry):
        """The group input of one table entry (``group_inputs.GroupInput``)."""
        return self.input(entry.name, entry.kind.socket, entry.kind.default)

    # -- scalar math ----------------------------------------------------------------------
    def add(self, a, b):
        if is_const(a) and is_const(b):
            return float(a) + float(b)
        if is_const(a) and float(a) == 0:
            return b
        if is_const(b) and float(b) == 0:
            return a
        return self.math("ADD", a, b)

    def sub(self, a, b):
        if is_const(b) and float(b) == 0:
            return a
        return self.math("SUBTRACT", a, b)

    def mul(self, a, b):
        for x, y in ((a, b), (b, a)):
            if is_const(x) and float(x) == 0:
                return 0.0
            if is_const(x) and float(x) == 1:
                return y
        return self.math("MULTIPLY", a, b)

    def div(self, a, b):
        return self.math("DIVIDE", a, b)

    def maximum(self, a, b):
        return self.math("MAXIMUM", a, b)

    def minimum(self, a, b):
        return self.math("MINIMUM", a, b)

    def power(self, a, b):
        return self.math("POWER", a, b)

    def greater(self, a, b):
        """1 where a > b, else 0."""
        return self.math("GREATER_THAN", a, b)

    def equal(self, a, b):
        """1 where a and b are within COMPARE's epsilon (0, raised to FLT_EPSILON), else 0."""
        return self.math("COMPARE", a, b, 0.0)

    def mix(self, a, b, factor):
        """a where factor is 0, b where it is 1 (scalars)."""
        if is_const(factor):
            return b if float(factor) == 1 else a
        return self.mix_node("FLOAT", factor, a, b)

    # -- vector math ----------------------------------------------------------------------
    def vadd(self, a, b):
        if a is None:
            return b
        if is_const(a) and vec3(a) == (0.0,) * 3:
            return b
        if is_const(b) and vec3(b) == (0.0,) * 3:
            return a
        return self.vmath("ADD", a, b)

    def vsub(self, a, b):
        return self.vmath("SUBTRACT", a, b)

    def vmul(self, a, b):
        """Component-wise product; None (an absent term) absorbs."""
        if a is None or b is None:
            return None
        return self.vmath("MULTIPLY", a, b)

    def scale(self, vector, scalar):
        if vector is None:
            return None
        if is_const(scalar):
            if float(scalar) == 1:
                return vector
            if float(scalar) == 0:
                return None
        return self.vmath("SCALE", vector, scalar)

    def dot(self, a, b):
        return self.vmath("DOT_PRODUCT", a, b, output="Value")

    def length(self, a):
        return self.vmath("LENGTH", a, output="Value")

    def normalize(self, a):
        """Unit vector; Blender's normalize leaves a zero vector zero, as GL's core needs."""
        return self.vmath("NORMALIZE", a)

    def vmix(self, a, b, factor):
        if is_const(factor):
            return b if float(factor) == 1 else a
        return self.mix_node("VECTOR", factor, a, b)

    def clamp01(self, vector):
        return self.vmath("MINIMUM", self.vmath("MAXIMUM", vector, (0.0, 0.0, 0.0)), (1.0, 1.0, 1.0))

    def clamp01_scalar(self, value):
        return self.math("ADD", value, 0.0, clamp=True)
