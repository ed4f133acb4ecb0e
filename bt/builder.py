"""Turn a :class:`~bt.tree_spec.NodeSpec` into a py_trees tree bound to an execution context.

Each behaviour is keyed by its node path (``"0"``, ``"0.1"``, ``"0.1.0"``: child indices from the
root), so the statuses of a run can be drawn on the spec's rendering.
"""

from __future__ import annotations

import py_trees

from bt.behaviours.actions import Drop, OpenGripper, Pick, Place
from bt.behaviours.conditions import GripperOpen, InGripper, ObjectRoughlyAt, SceneClear
from bt.behaviours.context import ExecutionContext
from bt.behaviours.disambiguate import Disambiguate
from bt.tree_spec import NodeSpec


def _release_after(root: NodeSpec | None, pick: NodeSpec) -> tuple[str, list[float], list[float]] | None:
    """The drop or place of the same object in the tree: where the picked object goes next."""
    for node in (root or pick).walk():
        if node.kind in ("drop", "place") and node.params["object"] == pick.params["object"]:
            return node.params["frame"], node.params["position"], node.params["orientation"]
    return None


def build_behaviour(spec: NodeSpec, context: ExecutionContext, path: str = "0",
                    index: dict[str, py_trees.behaviour.Behaviour] | None = None,
                    root: NodeSpec | None = None) -> py_trees.behaviour.Behaviour:
    root = root or spec
    p, name = spec.params, spec.label()
    node: py_trees.behaviour.Behaviour
    if spec.kind in ("sequence", "fallback"):
        children = [build_behaviour(c, context, f"{path}.{i}", index, root) for i, c in enumerate(spec.children)]
        composite = py_trees.composites.Sequence if spec.kind == "sequence" else py_trees.composites.Selector
        node = composite(name=name, memory=False, children=children)  # reactive, as in the paper
    elif spec.kind == "scene_clear":
        node = SceneClear(name, context)
    elif spec.kind == "disambiguate":
        node = Disambiguate(name, context)
    elif spec.kind == "gripper_open":
        node = GripperOpen(name, context)
    elif spec.kind == "open_gripper":
        node = OpenGripper(name, context)
    elif spec.kind == "in_gripper":
        node = InGripper(name, context, p["object"])
    elif spec.kind == "object_roughly_at":
        node = ObjectRoughlyAt(name, context, p["object"], p["frame"], p["position"], p["tolerance_m"], p["shape"])
    elif spec.kind == "pick":
        node = Pick(name, context, p["object"], p["position"], p["orientation"], release=_release_after(root, spec))
    elif spec.kind == "drop":
        node = Drop(name, context, p["object"], p["frame"], p["position"], p["orientation"])
    elif spec.kind == "place":
        node = Place(name, context, p["object"], p["frame"], p["position"], p["orientation"])
    else:  # NodeSpec validates kinds, so this is a programming error
        raise ValueError(f"no behaviour for node type {spec.kind!r}")
    if index is not None:
        index[path] = node
    return node


def build_tree(spec: NodeSpec, context: ExecutionContext) -> tuple[py_trees.trees.BehaviourTree,
                                                                   dict[str, py_trees.behaviour.Behaviour]]:
    index: dict[str, py_trees.behaviour.Behaviour] = {}
    root = build_behaviour(spec, context, "0", index)
    return py_trees.trees.BehaviourTree(root), index
