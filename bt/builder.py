"""Turn a :class:`~bt.tree_spec.NodeSpec` into a py_trees tree bound to an execution context.

Each behaviour is keyed by its node path (``"0"``, ``"0.1"``, ``"0.1.0"``: child indices from the
root), so the statuses of a run can be drawn on the spec's rendering.
"""

from __future__ import annotations

import py_trees

from bt.behaviours.actions import Drop, OpenGripper, Pick, Place
from bt.behaviours.conditions import GripperOpen, InGripper, ObjectRoughlyAt, SceneClear
from bt.behaviours.context import RunContext
from bt.behaviours.disambiguate import Disambiguate
from bt.node_kinds import RELEASES, NodeKind
from bt.tree_spec import NodeSpec


def _release_after(root: NodeSpec | None, pick: NodeSpec) -> tuple[str, list[float], list[float]] | None:
    """The drop or place of the same object in the tree: where the picked object goes next."""
    for node in (root or pick).walk():
        if node.kind in RELEASES and node.params["object"] == pick.params["object"]:
            return node.params["frame"], node.params["position"], node.params["orientation"]
    return None


def build_behaviour(spec: NodeSpec, context: RunContext, path: str = "0",
                    index: dict[str, py_trees.behaviour.Behaviour] | None = None,
                    root: NodeSpec | None = None) -> py_trees.behaviour.Behaviour:
    root = root or spec
    p, name = spec.params, spec.label()
    kind = spec.kind
    node: py_trees.behaviour.Behaviour
    if spec.is_composite:
        children = [build_behaviour(c, context, f"{path}.{i}", index, root) for i, c in enumerate(spec.children)]
        composite = py_trees.composites.Sequence if kind is NodeKind.SEQUENCE else py_trees.composites.Selector
        node = composite(name=name, memory=False, children=children)  # reactive, as in the paper
    elif kind is NodeKind.SCENE_CLEAR:
        node = SceneClear(name, context)
    elif kind is NodeKind.DISAMBIGUATE:
        node = Disambiguate(name, context)
    elif kind is NodeKind.GRIPPER_OPEN:
        node = GripperOpen(name, context)
    elif kind is NodeKind.OPEN_GRIPPER:
        node = OpenGripper(name, context)
    elif kind is NodeKind.IN_GRIPPER:
        node = InGripper(name, context, p["object"])
    elif kind is NodeKind.OBJECT_ROUGHLY_AT:
        node = ObjectRoughlyAt(name, context, p["object"], p["frame"], p["position"], p["tolerance_m"], p["shape"])
    elif kind is NodeKind.PICK:
        node = Pick(name, context, p["object"], p["position"], p["orientation"], release=_release_after(root, spec))
    elif kind is NodeKind.DROP:
        node = Drop(name, context, p["object"], p["frame"], p["position"], p["orientation"])
    elif kind is NodeKind.PLACE:
        node = Place(name, context, p["object"], p["frame"], p["position"], p["orientation"])
    else:  # NodeSpec validates kinds: a kind added to bt.node_kinds without a behaviour
        raise ValueError(f"no behaviour for node type {kind.value!r}")
    if index is not None:
        index[path] = node
    return node


def build_tree(spec: NodeSpec, context: RunContext) -> tuple[py_trees.trees.BehaviourTree,
                                                                   dict[str, py_trees.behaviour.Behaviour]]:
    index: dict[str, py_trees.behaviour.Behaviour] = {}
    root = build_behaviour(spec, context, "0", index)
    return py_trees.trees.BehaviourTree(root), index
