"""One way to add a named, placed node to a shader tree, for the material stages."""
from __future__ import annotations


def labelled_node(tree, type_name: str, label: str, location, **settings):
    """A new node of ``type_name`` named and labelled ``label`` at ``location``, with ``settings``
    set as attributes (the material stages find their nodes again by these names)."""
    node = tree.nodes.new(type_name)
    node.name = node.label = label
    node.location = location
    for attribute, value in settings.items():
        setattr(node, attribute, value)
    return node
