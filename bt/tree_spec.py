"""A learned tree as plain data: what learning produces, files store, and the runtime builds.

The node kinds, their roles and required parameters are :mod:`bt.node_kinds`.

Why a spec separate from py_trees behaviours: a tree must be saved, reloaded, exported and rendered
with no robot around; the runtime turns a spec into behaviours bound to a robot and a registry.

YAML (one mapping per node; ``children`` only on composites)::

    format: clarify-bt-tree/1
    root:
      type: sequence
      children:
        - type: fallback
          children:
            - {type: scene_clear}
            - {type: disambiguate}
        - ...
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any

import yaml

from bt.node_kinds import NODE_KINDS, NodeKind, Role
from core.atomic_io import atomic_write_text
from core.errors import BadInputError
from core.inputs import excerpt
from core.safe_yaml import load_yaml_file
from core.validation import validate_document

FORMAT = "clarify-bt-tree/1"


class TreeFileError(BadInputError, ValueError):
    """A tree file that cannot be read as a clarify-bt tree; the message names the node."""


#: The labels of the kinds that have no parameters.
_FIXED_LABELS: dict[NodeKind, str] = {
    NodeKind.SEQUENCE: "Sequence",
    NodeKind.FALLBACK: "Fallback",
    NodeKind.SCENE_CLEAR: "Scene Clear?",
    NodeKind.DISAMBIGUATE: "Disambiguate",
    NodeKind.GRIPPER_OPEN: "gripper open?",
    NodeKind.OPEN_GRIPPER: "open gripper",
}


def parse_kind(name: str) -> NodeKind:
    """The node kind a tree file's ``type`` names; a clear error for any other."""
    try:
        return NodeKind(name)
    except ValueError:
        raise TreeFileError(f"unknown node type {name!r} (known: {', '.join(NODE_KINDS)})") from None


@dataclass(frozen=True)
class NodeSpec:
    """One node: ``kind`` (:class:`~bt.node_kinds.NodeKind`, or its string), parameters, children for composites."""

    kind: NodeKind
    params: dict[str, Any] = field(default_factory=dict)
    children: tuple[NodeSpec, ...] = ()

    def __post_init__(self) -> None:
        kind = parse_kind(self.kind)
        object.__setattr__(self, "kind", kind)
        missing = [p for p in NODE_KINDS[kind].params if p not in self.params]
        if missing:
            raise TreeFileError(f"node {kind.value!r} lacks {', '.join(missing)}")
        if self.children and not self.is_composite:
            raise TreeFileError(f"node {kind.value!r} cannot have children")

    @property
    def role(self) -> Role:
        return NODE_KINDS[self.kind].role

    @property
    def is_composite(self) -> bool:
        return self.role is Role.COMPOSITE

    def label(self) -> str:
        """The human-readable name used in renderings and printed trees."""
        p = self.params
        kind = self.kind
        if kind in _FIXED_LABELS:
            return _FIXED_LABELS[kind]
        if kind is NodeKind.IN_GRIPPER:
            return f"in gripper {p['object']}?"
        if kind is NodeKind.OBJECT_ROUGHLY_AT:
            x, y, z = p["position"]
            return f"{p['object']} roughly at ({x:.3f}, {y:.3f}, {z:.3f}) ± {p['tolerance_m']:.2f} in {p['frame']}?"
        if kind is NodeKind.PICK:
            return f"pick {p['object']}"
        x, y, z = p["position"]  # a release
        return f"{kind.value} {p['object']} at ({x:.3f}, {y:.3f}, {z:.3f}) in {p['frame']}"

    def walk(self) -> Iterator[NodeSpec]:
        """Depth-first, parents before children."""
        yield self
        for child in self.children:
            yield from child.walk()

    def to_dict(self) -> dict[str, Any]:
        body: dict[str, Any] = {"type": self.kind.value}
        body.update({k: _plain(v) for k, v in self.params.items()})
        if self.is_composite:
            body["children"] = [c.to_dict() for c in self.children]
        return body

    @staticmethod
    def from_dict(body: Any, path: str = "root") -> NodeSpec:
        """A node checked against :mod:`bt.tree_schema` (raises :class:`TreeFileError`)."""
        from bt.tree_schema import NodeDocument

        doc = validate_document(NodeDocument, {"node": body}, "node", TreeFileError)
        return _from_model(doc.node)


def _from_model(model: Any) -> NodeSpec:
    """A validated schema node as a :class:`NodeSpec` (params as plain lists, like learning makes them)."""
    params = {k: (list(v) if isinstance(v, tuple) else v) for k, v in model.model_dump().items()
              if k not in ("type", "children")}
    children = tuple(_from_model(c) for c in getattr(model, "children", ()))
    return NodeSpec(parse_kind(model.type), params, children)


def _plain(value: Any) -> Any:
    """Numbers and lists as YAML writes them readably (no numpy scalars)."""
    if hasattr(value, "tolist"):
        value = value.tolist()
    if isinstance(value, list | tuple):
        return [_plain(v) for v in value]
    if isinstance(value, float):
        return round(value, 6)
    return value


class _TreeDumper(yaml.SafeDumper):
    """Writes lists of numbers on one line (``position: [0.023, 0.003, 0.056]``), the rest as blocks."""


def _represent_list(dumper: yaml.SafeDumper, data: list[Any]) -> yaml.Node:
    flow = all(isinstance(v, int | float | str) for v in data)
    return dumper.represent_sequence("tag:yaml.org,2002:seq", data, flow_style=flow)


_TreeDumper.add_representer(list, _represent_list)


def dump_tree(root: NodeSpec) -> str:
    return yaml.dump({"format": FORMAT, "root": root.to_dict()}, Dumper=_TreeDumper, sort_keys=False, width=100)


def check_tree(root: NodeSpec, source: str = "the tree") -> None:
    """Refuse (:class:`TreeFileError`) a tree that :func:`load_tree` would refuse once written.

    Why: a file is written only when the next command (``run``, ``export``) can read it back.
    """
    from bt.tree_schema import TreeFile

    validate_document(TreeFile, {"format": FORMAT, "root": root.to_dict()}, source, TreeFileError)


def save_tree(root: NodeSpec, path: str | os.PathLike[str]) -> None:
    """Write ``root`` atomically, after checking it against the tree schema (the earlier file is kept)."""
    check_tree(root, f"the tree for {os.fspath(path)}")
    atomic_write_text(path, dump_tree(root))


def load_tree(path: str | os.PathLike[str]) -> NodeSpec:
    """Read a tree file: a regular file under the size cap, strict YAML, :class:`bt.tree_schema.TreeFile`."""
    from bt.tree_schema import TreeFile

    data = load_yaml_file(path, "tree", TreeFileError)
    if isinstance(data, dict) and data.get("format") != FORMAT and "format" in data:
        raise TreeFileError(f"{os.fspath(path)}: format: expected {FORMAT!r}, got {excerpt(data.get('format'))}")
    doc = validate_document(TreeFile, data, os.fspath(path), TreeFileError)
    return _from_model(doc.root)


def ascii_tree(root: NodeSpec) -> str:
    """The tree as indented text with box-drawing branches, as the README draws it."""
    lines = [root.label()]

    def visit(node: NodeSpec, prefix: str) -> None:
        for i, child in enumerate(node.children):
            last = i == len(node.children) - 1
            lines.append(f"{prefix}{'└── ' if last else '├── '}{child.label()}")
            visit(child, prefix + ("    " if last else "│   "))

    visit(root, "")
    return "\n".join(lines)
