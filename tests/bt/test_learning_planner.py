"""The backchaining planner on hand-made actions: expansion, conflicts, failure, tick-by-tick checks."""

from __future__ import annotations

import pytest

from bt.learning.conditions import (
    ObjectAt,
    Release,
    SymbolicGripperOpen,
    SymbolicInGripper,
    SymbolicOpenGripper,
    SymbolicPick,
    WorldState,
    apply,
    holds,
    undoes,
)
from bt.learning.planner import Planner, PlanningError, check
from bt.tree_spec import NodeSpec

AT_BOWL = ObjectAt("banana", "bowl", (0.0, 0.0, 0.05), 0.1, "cylinder")
PICK = SymbolicPick("banana", (0.0, 0.0, 0.02), (1.0, 0.0, 0.0, 0.0))
DROP = Release("drop", AT_BOWL, (1.0, 0.0, 0.0, 0.0))
ACTIONS = [SymbolicOpenGripper(), PICK, DROP]
GOAL = (AT_BOWL, SymbolicInGripper("none"), SymbolicGripperOpen())
STARTS = [WorldState(gripper_open=False), WorldState()]


def test_world_model_effects() -> None:
    s = apply(PICK, WorldState())
    assert holds(SymbolicInGripper("banana"), s) and not holds(SymbolicGripperOpen(), s) and not holds(SymbolicInGripper("none"), s)
    s = apply(DROP, s)
    assert holds(AT_BOWL, s) and holds(SymbolicGripperOpen(), s) and holds(SymbolicInGripper("none"), s)
    assert not holds(AT_BOWL, apply(PICK, s))  # picking it again takes it out of the bowl


def test_undoes_is_the_conflict_relation() -> None:
    assert undoes(PICK, SymbolicGripperOpen()) and undoes(PICK, SymbolicInGripper("none")) and undoes(PICK, AT_BOWL)
    assert not undoes(DROP, AT_BOWL) and undoes(DROP, SymbolicInGripper("banana"))
    assert undoes(SymbolicOpenGripper(), SymbolicInGripper("banana")) and not undoes(SymbolicOpenGripper(), SymbolicInGripper("none"))


def test_only_failing_conditions_are_expanded() -> None:
    tree = Planner(ACTIONS).plan(GOAL, STARTS)
    kinds = [c.kind for c in tree.children]
    assert kinds == ["fallback", "in_gripper", "gripper_open"]  # in gripper none / open hold after the drop
    assert [n.kind for n in tree.walk()].count("open_gripper") == 1


def test_tree_succeeds_from_every_start_in_a_bounded_number_of_ticks() -> None:
    tree = Planner(ACTIONS).plan(GOAL, STARTS)
    # An action runs for one tick and finishes on the next, where the following one starts:
    # open, pick, drop take 4 ticks; each action already done saves one.
    assert check(tree, WorldState(gripper_open=False), ACTIONS, GOAL) == 4
    assert check(tree, WorldState(), ACTIONS, GOAL) == 3
    assert check(tree, WorldState(gripper_open=False, holding="banana"), ACTIONS, GOAL) == 2
    assert check(tree, apply(DROP, apply(PICK, WorldState())), ACTIONS, GOAL) == 1


def test_goal_order_that_would_undo_a_condition_is_reordered() -> None:
    """in gripper none? first: the pick would undo it, so the banana subtree moves before it."""
    goal = (SymbolicInGripper("none"), SymbolicGripperOpen(), AT_BOWL)
    tree = Planner(ACTIONS).plan(goal, STARTS)
    assert tree.children[0].kind == "fallback" and tree.children[0].children[0].kind == "object_roughly_at"
    for start in STARTS:
        check(tree, start, ACTIONS, goal)


def test_unreachable_goal_is_an_error() -> None:
    with pytest.raises(PlanningError, match="no demonstrated action achieves 'banana roughly at"):
        Planner([SymbolicOpenGripper(), PICK]).plan(GOAL, STARTS)


def test_a_tree_that_cannot_finish_is_reported() -> None:
    never = NodeSpec("sequence", {}, (AT_BOWL.to_spec(),))
    with pytest.raises(PlanningError, match="fails"):
        check(never, WorldState(), ACTIONS)
