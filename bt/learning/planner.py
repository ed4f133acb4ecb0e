"""Backchaining planner (PA-BT style): grow a reactive tree from goal conditions, checked by ticking.

Why tick to plan: the tree is grown where it actually fails. Start from a Sequence of the goal
conditions; tick it (real py_trees, reactive composites) on a symbolic world; when it fails,
expand the last failing, not yet expanded condition ``c`` into
``Fallback[c, Sequence[pre-conditions..., action]]`` with the action whose post-condition is
``c``; let running actions change the world; repeat until the tree succeeds. Conditions that
already hold are never expanded, so the tree stays as small as the paper's.

Conflicts: when the new subtree's action undoes a condition checked earlier in the same
Sequence (or an ancestor Sequence), the subtree is moved before that condition, so it runs first
and the earlier condition is achieved after it and stays true: the tree converges.

The planner then re-checks the finished tree from every initial state it was given, without
expanding, and raises :class:`PlanningError` if one does not reach SUCCESS within a tick budget.
"""

from __future__ import annotations

from core.errors import BadInputError
import logging
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

import py_trees

from bt.learning.conditions import (
    Action,
    Condition,
    ObjectAt,
    Release,
    SymbolicGripperOpen,
    SymbolicInGripper,
    SymbolicOpenGripper,
    SymbolicPick,
    WorldState,
    applicable,
    apply,
    holds,
    undoes,
)
from bt.node_kinds import RELEASES, NodeKind, Role
from bt.tree_spec import NodeSpec

log = logging.getLogger(__name__)

#: A planning node that stands for a fixed subtree (Scene Clear?, Disambiguate), kept as it is.
FIXED = "fixed"
MAX_TICKS = 500
MAX_PASSES = 10


class PlanningError(BadInputError, RuntimeError):
    """The demonstrated actions cannot reach the goal, or the grown tree does not converge."""


@dataclass(eq=False)
class _Node:
    """A mutable node while the tree grows; becomes a NodeSpec at the end."""

    kind: NodeKind | Role | str  # a composite's kind, a condition, an action, or FIXED (a fixed subtree)
    children: list[_Node] = field(default_factory=list)
    condition: Condition | None = None
    action: Action | None = None
    spec: NodeSpec | None = None
    parent: _Node | None = None

    def add(self, child: _Node) -> _Node:
        child.parent = self
        self.children.append(child)
        return self

    def to_spec(self) -> NodeSpec:
        if self.kind is NodeKind.SEQUENCE or self.kind is NodeKind.FALLBACK:
            return NodeSpec(self.kind, {}, tuple(c.to_spec() for c in self.children))
        if self.condition is not None:
            return self.condition.to_spec()
        if self.action is not None:
            return self.action.to_spec()
        assert self.spec is not None
        return self.spec


class _World:
    """The mutable holder of the symbolic state the behaviours read and change."""

    def __init__(self, state: WorldState) -> None:
        self.state = state
        self.failed: list[_Node] = []


class _ConditionBehaviour(py_trees.behaviour.Behaviour):
    def __init__(self, node: _Node, world: _World) -> None:
        assert node.condition is not None
        super().__init__(name=node.condition.label())
        self.node, self.world = node, world

    def update(self) -> py_trees.common.Status:
        assert self.node.condition is not None
        if holds(self.node.condition, self.world.state):
            return py_trees.common.Status.SUCCESS
        self.world.failed.append(self.node)
        return py_trees.common.Status.FAILURE


class _ActionBehaviour(py_trees.behaviour.Behaviour):
    """RUNNING for one tick, then applies its effects: a preempted action changes nothing."""

    def __init__(self, node: _Node, world: _World) -> None:
        assert node.action is not None
        super().__init__(name=node.action.label())
        self.node, self.world = node, world
        self._started = False

    def initialise(self) -> None:
        self._started = False

    def update(self) -> py_trees.common.Status:
        action = self.node.action
        assert action is not None
        if not self._started:
            self._started = True
            return py_trees.common.Status.RUNNING
        if not applicable(action, self.world.state):
            raise PlanningError(f"the tree runs '{action.label()}' while its preconditions do not hold")
        self.world.state = apply(action, self.world.state)
        return py_trees.common.Status.SUCCESS


class _Always(py_trees.behaviour.Behaviour):
    """Stands for fixed subtrees (scene clear?, disambiguate) that succeed in an unambiguous world."""

    def update(self) -> py_trees.common.Status:
        return py_trees.common.Status.SUCCESS


def _build(node: _Node, world: _World) -> py_trees.behaviour.Behaviour:
    if node.kind is NodeKind.SEQUENCE:
        return py_trees.composites.Sequence("Sequence", memory=False, children=[_build(c, world) for c in node.children])
    if node.kind is NodeKind.FALLBACK:
        return py_trees.composites.Selector("Fallback", memory=False, children=[_build(c, world) for c in node.children])
    if node.kind is Role.CONDITION:
        return _ConditionBehaviour(node, world)
    if node.kind is Role.ACTION:
        return _ActionBehaviour(node, world)
    return _Always(name=node.spec.label() if node.spec else "fixed")


def _is_expanded(node: _Node) -> bool:
    parent = node.parent
    return parent is not None and parent.kind is NodeKind.FALLBACK and parent.children[0] is node


def _guard(child: _Node) -> Condition | None:
    """The condition a Sequence child stands for: a bare condition or an expanded Fallback's first child."""
    if child.kind is Role.CONDITION:
        return child.condition
    if child.kind is NodeKind.FALLBACK and child.children and child.children[0].kind is Role.CONDITION:
        return child.children[0].condition
    return None


class Planner:
    """Grows the tree for one goal with a fixed set of available actions."""

    def __init__(self, actions: Iterable[Action]) -> None:
        self.actions = list(actions)

    def achiever(self, condition: Condition) -> Action | None:
        """The action whose post-conditions contain ``condition``; the simplest one when several do."""
        found = [a for a in self.actions if condition in a.postconditions]
        if not found:
            return None
        # Prefer what needs least: opening the gripper releases anything, a drop releases one object.
        return min(found, key=lambda a: (len(a.preconditions), not isinstance(a, SymbolicOpenGripper)))

    def plan(self, goal: Sequence[Condition], initial_states: Sequence[WorldState]) -> NodeSpec:
        root = _Node(NodeKind.SEQUENCE)
        for c in goal:
            root.add(_Node(Role.CONDITION, condition=c))
        # Grow from every start until a whole pass adds nothing: a subtree moved by conflict
        # resolution may meet, from another start, conditions that held where it was grown.
        for _ in range(MAX_PASSES):
            if sum(self._grow(root, state) for state in initial_states) == 0:
                break
        else:
            raise PlanningError(f"the tree still grows after {MAX_PASSES} passes over the start states")
        for state in initial_states:
            check(root.to_spec(), state, self.actions, goal)
        return root.to_spec()

    def _grow(self, root: _Node, state: WorldState) -> int:
        """Tick from ``state``, expanding where the tree fails, until it succeeds; the expansions made."""
        world = _World(state)
        tree = _build(root, world)
        expansions = 0
        for _ in range(MAX_TICKS):
            world.failed.clear()
            tree.tick_once()
            if tree.status == py_trees.common.Status.SUCCESS:
                return expansions
            if tree.status == py_trees.common.Status.RUNNING:
                continue  # the same behaviours tick on, so the running action completes
            culprit = next((n for n in reversed(world.failed) if not _is_expanded(n)), None)
            if culprit is None:
                raise PlanningError("the tree fails but no condition is left to expand")
            self._expand(culprit)
            expansions += 1
            tree = _build(root, world)
        raise PlanningError(f"the tree did not succeed within {MAX_TICKS} ticks ({expansions} expansions)")

    def _expand(self, node: _Node) -> None:
        assert node.condition is not None
        action = self.achiever(node.condition)
        if action is None:
            raise PlanningError(f"no demonstrated action achieves '{node.condition.label()}'")
        log.debug("expand %s with %s", node.condition.label(), action.label())
        parent = node.parent
        assert parent is not None
        index = parent.children.index(node)
        fallback = _Node(NodeKind.FALLBACK, parent=parent)
        node.parent = None
        fallback.add(node)
        if action.preconditions:
            seq = _Node(NodeKind.SEQUENCE)
            for pre in action.preconditions:
                seq.add(_Node(Role.CONDITION, condition=pre))
            seq.add(_Node(Role.ACTION, action=action))
            fallback.add(seq)
        else:
            fallback.add(_Node(Role.ACTION, action=action))
        parent.children[index] = fallback
        self._resolve_conflicts(fallback, action)

    @staticmethod
    def _resolve_conflicts(subtree: _Node, action: Action) -> None:
        """Move ``subtree`` (or the branch holding it) before any earlier condition its action undoes."""
        branch = subtree
        while branch.parent is not None:
            seq = branch.parent
            if seq.kind is NodeKind.SEQUENCE:
                index = seq.children.index(branch)
                clash = next((i for i, c in enumerate(seq.children[:index])
                              if (g := _guard(c)) is not None and undoes(action, g)), None)
                if clash is not None:
                    seq.children.insert(clash, seq.children.pop(index))
                    log.debug("conflict: '%s' moved before '%s'", action.label(), _guard(seq.children[clash + 1]))
            branch = seq


def check(spec: NodeSpec, state: WorldState, actions: Sequence[Action] | None = None,
          goal: Sequence[Condition] = (), max_ticks: int = MAX_TICKS) -> int:
    """Tick ``spec`` (reactive py_trees) on the symbolic world from ``state`` until SUCCESS.

    Returns the number of ticks; raises :class:`PlanningError` when it fails, does not finish, or
    finishes with a goal condition false.
    """
    root = _from_spec(spec, actions or [])
    world = _World(state)
    tree = _build(root, world)
    for tick in range(1, max_ticks + 1):
        tree.tick_once()
        if tree.status == py_trees.common.Status.SUCCESS:
            unmet = [c.label() for c in goal if not holds(c, world.state)]
            if unmet:
                raise PlanningError(f"the tree succeeds with goal conditions false: {', '.join(unmet)}")
            return tick
        if tree.status == py_trees.common.Status.FAILURE:
            raise PlanningError(f"the tree fails from {state} after {tick} ticks")
    raise PlanningError(f"the tree does not finish from {state} within {max_ticks} ticks")


def _from_spec(spec: NodeSpec, actions: Sequence[Action]) -> _Node:
    """Rebuild planning nodes from a NodeSpec, so a saved tree can be checked too."""
    targets = {_key(c.params): c for c in spec.walk() if c.kind is NodeKind.OBJECT_ROUGHLY_AT}
    return _node_from_spec(spec, actions, targets)


def _key(p: dict) -> tuple:
    return (str(p["object"]), str(p["frame"]), tuple(round(float(v), 5) for v in p["position"]))


def _condition_at(p: dict) -> ObjectAt:
    return ObjectAt(str(p["object"]), str(p["frame"]), tuple(float(v) for v in p["position"]),  # type: ignore[arg-type]
                    float(p["tolerance_m"]), str(p["shape"]))


def _node_from_spec(spec: NodeSpec, actions: Sequence[Action], targets: dict[tuple, NodeSpec]) -> _Node:
    if spec.is_composite:
        node = _Node(spec.kind)
        for c in spec.children:
            node.add(_node_from_spec(c, actions, targets))
        return node
    p = spec.params
    if spec.kind is NodeKind.GRIPPER_OPEN:
        return _Node(Role.CONDITION, condition=SymbolicGripperOpen())
    if spec.kind is NodeKind.IN_GRIPPER:
        return _Node(Role.CONDITION, condition=SymbolicInGripper(str(p["object"])))
    if spec.kind is NodeKind.OBJECT_ROUGHLY_AT:
        return _Node(Role.CONDITION, condition=_condition_at(p))
    if spec.kind is NodeKind.OPEN_GRIPPER:
        return _Node(Role.ACTION, action=SymbolicOpenGripper())
    if spec.kind is NodeKind.PICK:
        return _Node(Role.ACTION, action=SymbolicPick(str(p["object"]), tuple(p["position"]), tuple(p["orientation"])))
    if spec.kind in RELEASES:
        match = next((a for a in actions if isinstance(a, Release) and a.to_spec() == spec), None)
        if match is None:  # a tree loaded from file: the target is the condition naming the same place
            cond = targets.get(_key(p))
            target = _condition_at(cond.params) if cond else ObjectAt(str(p["object"]), str(p["frame"]),
                                                                     tuple(p["position"]), 0.0, "")
            match = Release(spec.kind, target, tuple(p["orientation"]))
        return _Node(Role.ACTION, action=match)
    return _Node(FIXED, spec=spec)
