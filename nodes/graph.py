"""A tiny builder for math node graphs that works in shader and geometry node trees.

Values are either node sockets or Python constants (floats, 3-tuples). Constants
fold: multiplying by 0 or adding 0 emits no node, which is how a term the key
says is absent costs nothing. Only nodes both tree types share are used (Math,
Vector Math, Mix), so one generator serves per-pixel and per-vertex shading.
"""
from __future__ import annotations

import bpy

Value = object  # a NodeSocket, a float or a 3-tuple
FLT_MAX = 3.4028234663852886e38

_SOCKET_TYPES = {"FLOAT": "NodeSocketFloat", "VECTOR": "NodeSocketVector", "COLOR": "NodeSocketColor",
                 "GEOMETRY": "NodeSocketGeometry", "MATERIAL": "NodeSocketMaterial"}


def is_const(value) -> bool:
    return isinstance(value, (int, float, tuple))


def _vec(value) -> tuple:
    return tuple(float(v) for v in value) if isinstance(value, tuple) else (float(value),) * 3


class Graph:
    """Emits nodes into ``tree``; group inputs are created on first use."""

    def __init__(self, tree: bpy.types.NodeTree):
        self.tree = tree
        self._row = 0
        self.group_input = tree.nodes.new("NodeGroupInput")
        self.group_input.location = (-400, 0)
        self.group_output = tree.nodes.new("NodeGroupOutput")
        self._inputs: dict[str, bpy.types.NodeSocket] = {}

    # -- interface ------------------------------------------------------------------------
    def input(self, name: str, kind: str = "VECTOR", default=None) -> bpy.types.NodeSocket:
        if name not in self._inputs:
            item = self.tree.interface.new_socket(name, in_out="INPUT", socket_type=_SOCKET_TYPES[kind])
            if default is not None and hasattr(item, "default_value"):
                item.default_value = default
            self._inputs[name] = self.group_input.outputs[name]
        return self._inputs[name]

    def output(self, name: str, value, kind: str = "VECTOR") -> None:
        self.tree.interface.new_socket(name, in_out="OUTPUT", socket_type=_SOCKET_TYPES[kind])
        self.feed(self.group_output.inputs[name], value)

    # -- plumbing -------------------------------------------------------------------------
    def node(self, type_name: str, **settings) -> bpy.types.Node:
        node = self.tree.nodes.new(type_name)
        for name, setting in settings.items():
            setattr(node, name, setting)
        node.location = (200 * (self._row // 12), -160 * (self._row % 12))
        self._row += 1
        return node

    def feed(self, socket: bpy.types.NodeSocket, value) -> None:
        if is_const(value):
            if socket.type in ("VECTOR", "RGBA"):
                socket.default_value = _vec(value) + ((1.0,) if socket.type == "RGBA" else ())
            else:
                socket.default_value = float(value)
        else:
            self.tree.links.new(value, socket)

    # -- scalar math ----------------------------------------------------------------------
    def math(self, operation: str, *operands):
        node = self.node("ShaderNodeMath", operation=operation)
        for socket, value in zip(node.inputs, operands):
            self.feed(socket, value)
        return node.outputs[0]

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
        node = self.node("ShaderNodeMath", operation="COMPARE")
        self.feed(node.inputs[0], a)
        self.feed(node.inputs[1], b)
        node.inputs[2].default_value = 0.0
        return node.outputs[0]

    def mix(self, a, b, factor):
        """a where factor is 0, b where it is 1 (scalars)."""
        if is_const(factor):
            return b if float(factor) == 1 else a
        node = self.node("ShaderNodeMix", data_type="FLOAT", clamp_factor=False)
        self.feed(node.inputs["Factor"], factor)
        self.feed(node.inputs[2], a)
        self.feed(node.inputs[3], b)
        return node.outputs[0]

    # -- vector math ----------------------------------------------------------------------
    def vmath(self, operation: str, *operands, output: str = "Vector"):
        node = self.node("ShaderNodeVectorMath", operation=operation)
        for socket, value in zip(node.inputs[:3], operands):
            self.feed(socket, value)
        return node.outputs[output]

    def vadd(self, a, b):
        if a is None:
            return b
        if is_const(a) and _vec(a) == (0.0,) * 3:
            return b
        if is_const(b) and _vec(b) == (0.0,) * 3:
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
        node = self.node("ShaderNodeVectorMath", operation="SCALE")
        self.feed(node.inputs[0], vector)
        self.feed(node.inputs["Scale"], scalar)
        return node.outputs["Vector"]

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
        node = self.node("ShaderNodeMix", data_type="VECTOR", clamp_factor=False)
        self.feed(node.inputs["Factor"], factor)
        self.feed(node.inputs[4], a)
        self.feed(node.inputs[5], b)
        return node.outputs[1]

    def clamp01(self, vector):
        return self.vmath("MINIMUM", self.vmath("MAXIMUM", vector, (0.0, 0.0, 0.0)), (1.0, 1.0, 1.0))

    def clamp01_scalar(self, value):
        node = self.node("ShaderNodeMath", operation="ADD", use_clamp=True)
        self.feed(node.inputs[0], value)
        node.inputs[1].default_value = 0.0
        return node.outputs[0]


def node_count(tree: bpy.types.NodeTree) -> int:
    """Nodes doing work: everything but the group's input and output nodes."""
    return sum(1 for node in tree.nodes if node.bl_idname not in ("NodeGroupInput", "NodeGroupOutput"))


