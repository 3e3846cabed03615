"""The node-graph emitter's Blender backend: math node graphs in shader and geometry node trees.

The operations and their constant folding are ``graph_base.GraphBase``'s; this backend
makes each primitive one node. Only nodes both tree types share are used (Math,
Vector Math, Mix), so one generator serves per-pixel and per-vertex shading.
"""
from __future__ import annotations

import bpy

from .graph_base import FLT_MAX, GraphBase, Value, is_const, vec3  # noqa: F401 - shared names

_SOCKET_TYPES = {"FLOAT": "NodeSocketFloat", "VECTOR": "NodeSocketVector", "COLOR": "NodeSocketColor",
                 "GEOMETRY": "NodeSocketGeometry", "MATERIAL": "NodeSocketMaterial"}


class Graph(GraphBase):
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
                socket.default_value = vec3(value) + ((1.0,) if socket.type == "RGBA" else ())
            else:
                socket.default_value = float(value)
        else:
            self.tree.links.new(value, socket)

    # -- the primitives: one node each ------------------------------------------------------
    def math(self, operation: str, *operands, clamp: bool = False):
        node = self.node("ShaderNodeMath", operation=operation, **({"use_clamp": True} if clamp else {}))
        for socket, value in zip(node.inputs, operands):
            self.feed(socket, value)
        return node.outputs[0]

    def vmath(self, operation: str, *operands, output: str = "Vector"):
        node = self.node("ShaderNodeVectorMath", operation=operation)
        if operation == "SCALE":
            vector, scalar = operands
            self.feed(node.inputs[0], vector)
            self.feed(node.inputs["Scale"], scalar)
        else:
            for socket, value in zip(node.inputs[:3], operands):
                self.feed(socket, value)
        return node.outputs[output]

    def mix_node(self, data_type: str, factor, a, b):
        node = self.node("ShaderNodeMix", data_type=data_type, clamp_factor=False)
        self.feed(node.inputs["Factor"], factor)
        if data_type == "FLOAT":
            self.feed(node.inputs[2], a)
            self.feed(node.inputs[3], b)
            return node.outputs[0]
        self.feed(node.inputs[4], a)
        self.feed(node.inputs[5], b)
        return node.outputs[1]


def node_count(tree: bpy.types.NodeTree) -> int:
    """Nodes doing work: everything but the group's input and output nodes."""
    return sum(1 for node in tree.nodes if node.bl_idname not in ("NodeGroupInput", "NodeGroupOutput"))
