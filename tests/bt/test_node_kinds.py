"""Every node kind of bt.node_kinds reaches every module that switches on kinds, and files keep plain strings."""

from __future__ import annotations

import pytest
import py_trees
import yaml

from bt.builder import build_behaviour
from bt.behaviours.context import RunContext, RunServices
from bt.export import export_tree, paper_strings
from bt.node_kinds import NODE_KINDS, NodeKind, Role
from bt.render import ascii_status_tree
from bt.tree_spec import NodeSpec, TreeFileError, dump_tree, load_tree, save_tree
from core.clock import SimClock
from vision.registry import FrameRegistry

#: One example value per parameter any kind needs.
_VALUES = {"object": "banana", "frame": "bowl", "position": [0.01, 0.02, 0.05], "tolerance_m": 0.1,
           "shape": "cylinder", "orientation": [1.0, 0.0, 0.0, 0.0]}


def _example(kind: NodeKind) -> NodeSpec:
    params = {p: _VALUES[p] for p in NODE_KINDS[kind].params}
    children = (NodeSpec(NodeKind.GRIPPER_OPEN),) if NODE_KINDS[kind].role is Role.COMPOSITE else ()
    return NodeSpec(kind, params, children)


def _every_kind() -> NodeSpec:
    leaves = tuple(_example(k) for k in NodeKind if NODE_KINDS[k].role is not Role.COMPOSITE)
    return NodeSpec(NodeKind.SEQUENCE, {}, (NodeSpec(NodeKind.FALLBACK, {}, leaves),))


def test_the_table_covers_every_kind() -> None:
    assert set(NODE_KINDS) == set(NodeKind)


@pytest.mark.parametrize("kind", list(NodeKind))
def test_a_node_of_each_kind_is_built_into_a_behaviour(kind: NodeKind) -> None:
    services = RunServices(robot=None, registry=FrameRegistry(), clock=SimClock(),  # type: ignore[arg-type]
                           disambiguator=None)  # type: ignore[arg-type]
    context = RunContext(services)
    behaviour = build_behaviour(_example(kind), context)
    assert isinstance(behaviour, py_trees.behaviour.Behaviour)
    assert behaviour.name == _example(kind).label()


def test_every_kind_exports_renders_and_round_trips(tmp_path) -> None:
    tree = _every_kind()
    strings = paper_strings(tree)
    assert len(strings) == len(list(tree.walk())) + 2  # one string per node, one ")" per composite
    xml = export_tree(tree, "btcpp")
    assert xml.count("<Action ") + xml.count("<Condition ") == len(NodeKind) - 2
    assert len(ascii_status_tree(tree, colour=False).splitlines()) == len(list(tree.walk()))
    path = tmp_path / "tree.yaml"
    save_tree(tree, path)
    loaded = load_tree(path)
    assert loaded == tree
    raw = yaml.safe_load(path.read_text())
    assert type(raw["root"]["type"]) is str and raw["root"]["type"] == "sequence"
    assert dump_tree(loaded) == path.read_text()


def test_a_kind_is_read_from_its_plain_string() -> None:
    node = NodeSpec("in_gripper", {"object": "none"})  # type: ignore[arg-type]
    assert node.kind is NodeKind.IN_GRIPPER
    with pytest.raises(TreeFileError, match="unknown node type 'grasp'"):
        NodeSpec("grasp")  # type: ignore[arg-type]
    with pytest.raises(TreeFileError, match="node 'pick' lacks object"):
        NodeSpec(NodeKind.PICK, {"position": [0, 0, 0], "orientation": [0, 0, 0, 1]})
