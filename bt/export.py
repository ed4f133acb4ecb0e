"""Export a tree to the paper's string list and to BehaviorTree.CPP v4 XML (Groot2).

The paper's format (matiov/learn-BTs-from-demo, matiov/disambiguate-BT-execution, ``tree.yaml``):
a YAML list of strings, one node per entry in depth-first order, composites opened by ``s(`` or
``f(`` and closed by ``)``::

    - s(
    - f(
    - clear
    - disambiguate
    - )
    - object_roughly_at banana 0.023 0.003 0.056 0.1 bowl
    - in_gripper banana
    - gripper_state open
    - open_gripper
    - pick banana
    - drop banana 0.023 0.003 0.056 0.1 bowl

The paper's code names the scene condition ``clear``, the gripper condition ``gripper_state open``
and gives a place/drop the tolerance of the condition it achieves; the grasp pose is not in the
string (the paper kept it in a pickle beside the tree), so this export is one way.

BehaviorTree.CPP v4: ``<root BTCPP_format="4">`` with one ``<BehaviorTree ID="MainTree">``; our
reactive composites (py_trees ``memory=False``) are ``ReactiveSequence`` and ``ReactiveFallback``;
every leaf is one node whose parameters are input ports (vectors as ``x;y;z``, BT.CPP's vector
syntax), and a ``<TreeNodesModel>`` declares each leaf type and its ports so Groot2 opens the file.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from typing import Any

import yaml

from bt.node_kinds import NODE_KINDS, NodeKind, Role
from bt.tree_spec import NodeSpec

EXPORT_FORMATS = ("yaml", "paper", "btcpp")

#: Leaf kind -> (BT.CPP ID, its ports with a one-line description).
BTCPP_NODES: dict[NodeKind, tuple[str, dict[str, str]]] = {
    NodeKind.SCENE_CLEAR: ("SceneClear", {}),
    NodeKind.DISAMBIGUATE: ("Disambiguate", {}),
    NodeKind.GRIPPER_OPEN: ("GripperOpen", {}),
    NodeKind.OPEN_GRIPPER: ("OpenGripper", {}),
    NodeKind.IN_GRIPPER: ("InGripper", {"object": "object held, or none"}),
    NodeKind.OBJECT_ROUGHLY_AT: ("ObjectRoughlyAt", {
        "object": "the object's frame name",
        "frame": "reference frame name",
        "position": "x;y;z in metres in the reference frame",
        "tolerance_m": "radius in metres",
        "shape": "sphere (place) or cylinder (drop)",
    }),
    NodeKind.PICK: ("Pick", {
        "object": "the object's frame name",
        "position": "x;y;z of the end effector in metres in the object's frame",
        "orientation": "x;y;z;w quaternion of the end effector in the object's frame",
    }),
    NodeKind.PLACE: ("Place", {
        "object": "the held object",
        "frame": "reference frame name",
        "position": "x;y;z of the end effector in metres in the reference frame",
        "orientation": "x;y;z;w quaternion of the end effector in the reference frame",
    }),
    NodeKind.DROP: ("Drop", {
        "object": "the held object",
        "frame": "reference frame name",
        "position": "x;y;z of the end effector in metres in the reference frame",
        "orientation": "x;y;z;w quaternion of the end effector in the reference frame",
    }),
}
#: The paper's strings for the kinds without parameters (its code says ``clear``, ``gripper_state open``).
PAPER_NAMES: dict[NodeKind, str] = {
    NodeKind.SCENE_CLEAR: "clear",
    NodeKind.DISAMBIGUATE: "disambiguate",
    NodeKind.GRIPPER_OPEN: "gripper_state open",
    NodeKind.OPEN_GRIPPER: "open_gripper",
}
_PORT_TYPES = {"position": "std::vector<double>", "orientation": "std::vector<double>", "tolerance_m": "double"}


def _num(value: Any) -> str:
    return repr(round(float(value), 6))


def _release_tolerance(root: NodeSpec, release: NodeSpec) -> float:
    """The tolerance of the condition a place/drop achieves (same object, frame and position)."""
    p = release.params
    for node in root.walk():
        q = node.params
        if (node.kind is NodeKind.OBJECT_ROUGHLY_AT and q["object"] == p["object"] and q["frame"] == p["frame"]
                and all(abs(float(a) - float(b)) < 1e-6 for a, b in zip(q["position"], p["position"]))):
            return float(q["tolerance_m"])
    return 0.10 if release.kind is NodeKind.DROP else 0.03  # the paper's defaults


def paper_strings(root: NodeSpec) -> list[str]:
    """The tree as the paper's list of node strings."""
    out: list[str] = []

    def visit(node: NodeSpec) -> None:
        p = node.params
        if node.is_composite:
            out.append("s(" if node.kind is NodeKind.SEQUENCE else "f(")
            for child in node.children:
                visit(child)
            out.append(")")
        elif node.kind in PAPER_NAMES:
            out.append(PAPER_NAMES[node.kind])
        elif node.kind is NodeKind.IN_GRIPPER:
            out.append(f"in_gripper {p['object']}")
        elif node.kind is NodeKind.OBJECT_ROUGHLY_AT:
            xyz = " ".join(_num(v) for v in p["position"])
            out.append(f"object_roughly_at {p['object']} {xyz} {_num(p['tolerance_m'])} {p['frame']}")
        elif node.kind is NodeKind.PICK:
            out.append(f"pick {p['object']}")
        else:  # place / drop
            xyz = " ".join(_num(v) for v in p["position"])
            out.append(f"{node.kind.value} {p['object']} {xyz} {_num(_release_tolerance(root, node))} {p['frame']}")

    visit(root)
    return out


def to_paper(root: NodeSpec) -> str:
    """The paper's ``tree.yaml``: a YAML list of node strings, one per line."""
    return yaml.safe_dump(paper_strings(root), width=10_000, default_flow_style=False)


def _port_value(value: Any) -> str:
    if isinstance(value, list | tuple):
        return ";".join(_num(v) for v in value)
    if isinstance(value, float):
        return _num(value)
    return str(value)


def to_btcpp(root: NodeSpec, tree_id: str = "MainTree") -> str:
    """BehaviorTree.CPP v4 XML, with a TreeNodesModel so Groot2 can open and edit it."""
    xml_root = ET.Element("root", {"BTCPP_format": "4", "main_tree_to_execute": tree_id})
    tree = ET.SubElement(xml_root, "BehaviorTree", {"ID": tree_id})

    def visit(node: NodeSpec, parent: ET.Element) -> None:
        if node.is_composite:
            tag = "ReactiveSequence" if node.kind is NodeKind.SEQUENCE else "ReactiveFallback"
            element = ET.SubElement(parent, tag)
            for child in node.children:
                visit(child, element)
            return
        node_id, ports = BTCPP_NODES[node.kind]
        attrs = {"name": node.label()}
        attrs.update({k: _port_value(node.params[k]) for k in ports})
        ET.SubElement(parent, node_id, attrs)

    visit(root, tree)
    model = ET.SubElement(xml_root, "TreeNodesModel")
    used = sorted({n.kind for n in root.walk() if not n.is_composite}, key=list(BTCPP_NODES).index)
    for kind in used:
        node_id, ports = BTCPP_NODES[kind]
        role = "Action" if NODE_KINDS[kind].role is Role.ACTION else "Condition"
        element = ET.SubElement(model, role, {"ID": node_id})
        for port, description in ports.items():
            ET.SubElement(element, "input_port", {"name": port, "type": _PORT_TYPES.get(port, "std::string")}
                          ).text = description
    ET.indent(xml_root, space="  ")
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(xml_root, encoding="unicode") + "\n"


def export_tree(root: NodeSpec, fmt: str) -> str:
    """The tree as text in ``fmt`` (one of :data:`EXPORT_FORMATS`)."""
    if fmt == "yaml":
        from bt.tree_spec import dump_tree

        return dump_tree(root)
    if fmt == "paper":
        return to_paper(root)
    if fmt == "btcpp":
        return to_btcpp(root)
    raise ValueError(f"unknown export format {fmt!r} (use {', '.join(EXPORT_FORMATS)})")
