"""Learning a task from demonstrations: frames, goals, conditions, then one planned tree per goal.

Why in this order: frame inference turns each demonstrated action into an equivalent action with a
target; replaying the demonstrations symbolically with those actions gives each demonstration's
goal (the state at its end) and the placements that always held before an action (its learned
pre-conditions, which order e.g. "A on B" before "C on A"); the planner grows one reactive tree
per distinct goal, combined under a Fallback; the disambiguation subtree goes in front.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field

from core.demonstrations import DemonstrationError, DemonstrationSet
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
    apply,
)
from bt.learning.frame_inference import MIN_DEMONSTRATIONS, FrameInference, FrameOptions, InferredAction, infer_frames
from bt.learning.planner import Planner, check
from bt.node_kinds import NodeKind
from bt.tree_spec import NodeSpec

log = logging.getLogger(__name__)

#: A goal shown fewer times than this is treated as a stray demonstration, not a goal.
MIN_GOAL_DEMONSTRATIONS = MIN_DEMONSTRATIONS
#: The planner grows the tree from both gripper states, so "gripper open?" before a pick is expanded.
INITIAL_STATES = (WorldState(gripper_open=False), WorldState(gripper_open=True))


@dataclass(frozen=True)
class LearningOptions:
    frames: FrameOptions = field(default_factory=FrameOptions)
    disambiguation: bool = True


@dataclass(frozen=True)
class GoalGroup:
    """Demonstrations that ended in the same state, and the tree learned for them."""

    goal: tuple[Condition, ...]
    demonstrations: tuple[str, ...]
    tree: NodeSpec


@dataclass(frozen=True)
class LearnedTask:
    """What learning produced: the tree, the inferred actions (frames and targets) and the goals."""

    tree: NodeSpec
    actions: tuple[InferredAction, ...]
    groups: tuple[GoalGroup, ...]
    inference: FrameInference

    def describe(self) -> str:
        """The inferred frames and targets, and the goals, as the CLI prints them."""
        lines = ["inferred actions:"]
        lines += [f"  {a.describe()}" for a in self.actions]
        for i, g in enumerate(self.groups, start=1):
            lines.append(f"goal {i} (from {', '.join(g.demonstrations)}):")
            lines += [f"  {c.label()}" for c in g.goal]
        return "\n".join(lines)


def _to_action(ia: InferredAction) -> Action:
    if ia.type == "pick":
        return SymbolicPick(ia.object, ia.position, ia.orientation)
    return Release(NodeKind(ia.type), ObjectAt(ia.object, ia.frame, ia.position, ia.tolerance_m, ia.shape), ia.orientation)


def learn_tree(demo_set: DemonstrationSet, *, disambiguation: bool = True,
               options: LearningOptions | None = None) -> LearnedTask:
    """Learn the task's Behavior Tree from ``demo_set``.

    Raises DemonstrationError (too few demonstrations) or PlanningError (no tree reaches the goal).
    """
    options = options or LearningOptions()
    inference = infer_frames(demo_set, options.frames)
    to_action = {ia: _to_action(ia) for ia in inference.actions}

    # Replay each demonstration symbolically: goals and the placements holding before each release.
    goals: list[tuple[Condition, ...]] = []
    before: dict[InferredAction, set[ObjectAt] | None] = {}
    for d, demo in enumerate(demo_set.demonstrations):
        state = WorldState()
        placed: list[str] = []
        for a in range(len(demo.actions)):
            ia = inference.assignment[(d, a)]
            action = to_action[ia]
            if isinstance(action, Release):
                held = {loc for obj, loc in state.locations if obj != ia.object and _is_target(loc, inference)}
                prev = before.get(ia)
                before[ia] = held if prev is None else prev & held
                placed = [o for o in placed if o != ia.object] + [ia.object]
            state = apply(action, state)
        final = [loc for obj in placed if (loc := state.location(obj)) is not None and _is_target(loc, inference)]
        for obj in placed:
            loc = state.location(obj)
            if loc is not None and not _is_target(loc, inference):
                log.warning("%s: %s ends where no other demonstration put it; left out of the goal", demo.name, obj)
        goals.append((*final, SymbolicInGripper("none"), SymbolicGripperOpen()))

    actions: list[Action] = [SymbolicOpenGripper()]
    for ia, action in to_action.items():
        if isinstance(action, Release):
            if not ia.clustered:
                continue
            extra = tuple(sorted(before.get(ia) or set(), key=lambda c: (c.object, c.frame)))
            action = action.with_extra_pre(extra)
        actions.append(action)

    grouped: dict[frozenset[Condition], list[int]] = {}
    for d, goal in enumerate(goals):
        grouped.setdefault(frozenset(goal), []).append(d)
    # A goal must be shown as often as a cluster needs, and must move something: an odd
    # demonstration (a mis-grasp, a stray move) must not add a tree that "succeeds" doing nothing.
    needed = min(MIN_GOAL_DEMONSTRATIONS, len(demo_set.demonstrations))
    for key, members in list(grouped.items()):
        names = ", ".join(demo_set.demonstrations[d].name for d in members)
        if len(members) < needed or not any(isinstance(c, ObjectAt) for c in key):
            log.warning("goal of %s left out: shown %d time(s), moves %s", names, len(members),
                        "something" if any(isinstance(c, ObjectAt) for c in key) else "nothing")
            del grouped[key]
    if not grouped:
        raise DemonstrationError(
            f"{demo_set.root or 'demonstrations'}: no goal was demonstrated {needed} times "
            "(each demonstration must put the objects in the same place)")
    planner = Planner(actions)
    groups = []
    for members in sorted(grouped.values(), key=lambda m: (-len(m), m[0])):
        goal = goals[members[0]]
        tree = planner.plan(goal, INITIAL_STATES)
        groups.append(GoalGroup(goal, tuple(demo_set.demonstrations[d].name for d in members), tree))

    learned = groups[0].tree if len(groups) == 1 else NodeSpec(NodeKind.FALLBACK, {}, tuple(g.tree for g in groups))
    use_disambiguation = disambiguation and options.disambiguation
    tree = attach_disambiguation(learned) if use_disambiguation else learned
    for state in INITIAL_STATES:
        check(tree, state, actions, groups[0].goal)
    return LearnedTask(tree, inference.actions, tuple(groups), inference)


def attach_disambiguation(learned: NodeSpec) -> NodeSpec:
    """``Sequence[Fallback[Scene Clear?, Disambiguate], learned]`` (docs/design.md, 'The learned tree')."""
    guard = NodeSpec(NodeKind.FALLBACK, {}, (NodeSpec(NodeKind.SCENE_CLEAR), NodeSpec(NodeKind.DISAMBIGUATE)))
    return NodeSpec(NodeKind.SEQUENCE, {}, (guard, learned))


def _is_target(loc: ObjectAt, inference: FrameInference) -> bool:
    """Whether ``loc`` is a clustered target (not a one-off placement in the default frame)."""
    return any(ia.clustered and ia.type != "pick" and ia.object == loc.object and ia.frame == loc.frame
               and ia.position == loc.position for ia in inference.actions)
