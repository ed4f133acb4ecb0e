"""Learning on generated demonstrations: random scenes, 2 cm of hand noise, goals, mistakes."""

from __future__ import annotations

import numpy as np
import pytest

from bt.learning import infer_frames, learn_tree
from bt.learning.conditions import ObjectAt, WorldState
from bt.learning.planner import check
from bt.learning.synthetic import BANANA_IN_BOWL, STACK_THREE, Step, SyntheticTask, generate, random_task

BOX = SyntheticTask(("banana", "box"), (Step("banana", "drop", "box", (0.0, 0.0, 0.05)),))


def _frames(demo_set) -> list[tuple[str, str, str]]:
    return sorted((a.type, a.object, a.frame) for a in infer_frames(demo_set).actions)


@pytest.mark.parametrize("n_demos", [3, 10])
def test_banana_in_bowl_frames_and_target(n_demos: int) -> None:
    demo_set = generate(np.random.default_rng(n_demos), BANANA_IN_BOWL, n_demos, distractors=("apple",))
    learned = learn_tree(demo_set)
    drop = next(a for a in learned.actions if a.type == "drop")
    assert _frames(demo_set) == [("drop", "banana", "bowl"), ("pick", "banana", "banana")]
    assert len(drop.members) == n_demos
    truth = np.array(BANANA_IN_BOWL.steps[0].offset_m)
    assert np.linalg.norm(np.array(drop.position) - truth) < 0.04  # the mean of noisy hands
    means = np.mean([demo_set.demonstrations[d].actions[a].position("bowl") for d, a in drop.members], axis=0)
    assert np.linalg.norm(np.array(drop.position) - means) < 0.005


def test_frame_inference_is_right_in_99_percent_of_200_tasks() -> None:
    rng = np.random.default_rng(2022)
    right = 0
    for i in range(200):
        task, distractors = random_task(rng, 2 + i % 4)
        demo_set = generate(rng, task, 3, noise_m=0.02, distractors=distractors)
        right += _frames(demo_set) == [("drop", "banana", "bowl"), ("pick", "banana", "banana")]
    assert right >= 198


def test_two_goals_give_two_trees_under_a_fallback() -> None:
    demo_set = generate(np.random.default_rng(7), BANANA_IN_BOWL, 6, tasks=(BANANA_IN_BOWL, BOX))
    learned = learn_tree(demo_set, disambiguation=False)
    assert len(learned.groups) == 2
    assert {g.demonstrations for g in learned.groups} == {("demo1", "demo3", "demo5"), ("demo2", "demo4", "demo6")}
    assert learned.tree.kind == "fallback" and len(learned.tree.children) == 2
    frames = {g.goal[0].frame for g in learned.groups if isinstance(g.goal[0], ObjectAt)}
    assert frames == {"bowl", "box"}


def test_stacking_orders_a_on_b_before_c_on_a() -> None:
    demo_set = generate(np.random.default_rng(3), STACK_THREE, 10)
    learned = learn_tree(demo_set, disambiguation=False)
    places = {a.object: a for a in learned.actions if a.type == "place"}
    assert places["A"].frame == "B" and places["C"].frame == "A"
    assert places["A"].shape == "sphere" and places["A"].tolerance_m == pytest.approx(0.03)
    # The learned pre-condition: every demonstration had A on B before placing C.
    place_c = next(n for n in learned.tree.walk() if n.kind == "place" and n.params["object"] == "C")
    seq_c = next(n for n in learned.tree.walk() if place_c in n.children)
    guards = [c.children[0] if c.kind == "fallback" else c for c in seq_c.children[:-1]]
    assert any(g.kind == "object_roughly_at" and g.params["object"] == "A" for g in guards)
    # And the tree reaches the goal from an empty-handed start, ticked on the world model.
    assert check(learned.tree, WorldState(gripper_open=False)) > 0


def test_stacking_goal_conditions_in_reverse_order_still_converge() -> None:
    """C-on-A listed first: the A-on-B subtree must run before C is picked (conflict resolution)."""
    from bt.learning.conditions import SymbolicGripperOpen, SymbolicInGripper, SymbolicOpenGripper
    from bt.learning.learn import _to_action
    from bt.learning.planner import Planner

    demo_set = generate(np.random.default_rng(3), STACK_THREE, 3)
    learned = learn_tree(demo_set, disambiguation=False)
    goal = learned.groups[0].goal
    targets = [c for c in goal if isinstance(c, ObjectAt)]
    reversed_goal = (*reversed(targets), SymbolicInGripper("none"), SymbolicGripperOpen())
    actions = [SymbolicOpenGripper()] + [_to_action(a) for a in learned.actions]
    place_c = next(a for a in actions if getattr(a, "object", "") == "C" and a.__class__.__name__ == "Release")
    actions[actions.index(place_c)] = place_c.with_extra_pre((targets[0],))
    tree = Planner(actions).plan(reversed_goal, [WorldState(gripper_open=False), WorldState()])
    assert check(tree, WorldState(gripper_open=False), actions, reversed_goal) > 0


def test_a_wasted_move_does_not_change_the_tree() -> None:
    clean = learn_tree(generate(np.random.default_rng(11), BANANA_IN_BOWL, 3), disambiguation=False)
    demo_set = generate(np.random.default_rng(11), BANANA_IN_BOWL, 3, wasted=(1,), distractors=("apple",))
    assert len(demo_set.demonstrations[1].actions) == 4
    wasted = learn_tree(demo_set, disambiguation=False)
    kinds = lambda t: [n.kind for n in t.walk()]  # noqa: E731
    assert kinds(wasted.tree) == kinds(clean.tree)
    assert [n.kind for n in wasted.tree.walk()].count("place") == 0  # the one-off place is not in the tree
    drop = next(a for a in wasted.actions if a.type == "drop")
    assert drop.frame == "bowl" and len(drop.members) == 3


def test_a_goal_shown_once_adds_no_tree() -> None:
    """Three bowl demonstrations and one stray box one: the stray goal must not become a do-nothing tree."""
    demo_set = generate(np.random.default_rng(4), BANANA_IN_BOWL, 4, tasks=(BANANA_IN_BOWL,) * 3 + (BOX,))
    learned = learn_tree(demo_set, disambiguation=False)
    assert len(learned.groups) == 1 and learned.groups[0].demonstrations == ("demo1", "demo2", "demo3")
    assert learned.tree.kind == "sequence"
