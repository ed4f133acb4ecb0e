"""The action behaviours (bt/behaviours/actions.py), ticked one by one against a manual robot.

Each test states one behaviour of the lifecycle: ``initialise`` starts the skill as a task,
``update`` is RUNNING while it runs and SUCCESS or FAILURE (with the reason) when it ends,
``terminate`` cancels a skill still running (the robot sees the cancellation). The registry is the
real :class:`~vision.registry.FrameRegistry`, fed detections directly.
"""

from __future__ import annotations

import asyncio
import logging

import numpy as np
import py_trees
import pytest
from py_trees.common import Status

from bt.behaviours.actions import Drop, OpenGripper, Pick, Place
from bt.behaviours.conditions import ObjectRoughlyAt, SceneClear
from bt.behaviours.context import EventKind, RunContext
from bt.builder import build_tree
from bt.node_kinds import NodeKind
from bt.tree_spec import NodeSpec
from core.robot import GraspMissedError, ObjectSlippedError, UnreachableError
from tests.bt.ticking import async_test, context, settle, tick
from tests.fakes import ManualDialogue, ManualRobot, see, sighting
from vision.registry import Detection, FrameRegistry, PendingFrameError

DOWN = [1.0, 0.0, 0.0, 0.0]  # tool z pointing down, fingers closing along the object's -y
BANANA = sighting("banana", 0.40, 0.10, np.pi / 2)
BOWL = sighting("bowl", 0.50, -0.20)


def seen(*detections: Detection, frames: int = 6) -> FrameRegistry:
    registry = FrameRegistry()
    see(registry, list(detections), frames)
    return registry


def pick(ctx: RunContext, position: tuple[float, float, float] = (0.0, 0.0, 0.0),
         release: tuple[str, list[float], list[float]] | None = None) -> Pick:
    return Pick("pick banana", ctx, "banana", list(position), DOWN, release=release)


def drop(ctx: RunContext) -> Drop:
    return Drop("drop banana in bowl", ctx, "banana", "bowl", [0.0, 0.0, 0.05], DOWN)


def holding(ctx: RunContext, robot: ManualRobot, registry: FrameRegistry) -> int:
    """The banana is in the gripper, as a finished pick leaves it."""
    banana = registry.lookup("banana").instance_id
    ctx.state.blackboard.held = banana
    ctx.state.held_from_m = registry.lookup("banana").position.copy()
    robot.holding, robot.gripper_open = True, False
    return banana


# -- construction and setup ---------------------------------------------------------------------


def test_building_and_setting_up_a_tree_starts_no_skill() -> None:
    leaf = {"object": "banana", "position": [0.0, 0.0, 0.0], "orientation": DOWN}
    spec = NodeSpec(NodeKind.SEQUENCE, children=(
        NodeSpec(NodeKind.FALLBACK, children=(NodeSpec(NodeKind.SCENE_CLEAR), NodeSpec(NodeKind.DISAMBIGUATE))),
        NodeSpec(NodeKind.FALLBACK, children=(NodeSpec(NodeKind.GRIPPER_OPEN), NodeSpec(NodeKind.OPEN_GRIPPER))),
        NodeSpec(NodeKind.PICK, leaf),
        NodeSpec(NodeKind.DROP, {**leaf, "frame": "bowl"}),
        NodeSpec(NodeKind.PLACE, {**leaf, "frame": "bowl"}),
    ))
    robot, registry = ManualRobot(), FrameRegistry()
    dialogue = ManualDialogue(registry)
    ctx = context(robot, registry, dialogue)
    tree, index = build_tree(spec, ctx)
    tree.setup()
    assert robot.calls == [] and dialogue.asked == []
    assert {type(b).__name__ for b in index.values()} >= {"Pick", "Drop", "Place", "OpenGripper", "Disambiguate"}
    assert all(b.status == Status.INVALID for b in index.values())


# -- running, success, failure ------------------------------------------------------------------


@async_test
async def test_open_gripper_is_running_while_the_skill_runs_and_succeeds_when_it_ends() -> None:
    robot = ManualRobot(gripper_open=False)
    ctx = context(robot)
    action = OpenGripper("open gripper", ctx)
    assert await tick(action, ctx) == Status.RUNNING
    assert [c.name for c in robot.calls] == ["open_gripper"]
    assert await tick(action, ctx) == Status.RUNNING  # polling starts nothing new
    assert len(robot.calls) == 1
    robot.finish()
    await settle()
    assert await tick(action, ctx) == Status.SUCCESS
    assert robot.gripper_open and ctx.state.running_skills == 0


@async_test
async def test_pick_grasps_at_the_learned_pose_in_the_object_frame_centred_across_the_fingers() -> None:
    registry = seen(BANANA, BOWL)
    robot = ManualRobot()
    ctx = context(robot, registry)
    # 1 cm along the banana, 8 mm across the fingers (demonstration noise), 1 cm down.
    action = pick(ctx, position=(0.01, 0.008, -0.01), release=("bowl", [0.0, 0.0, 0.05], DOWN))
    assert await tick(action, ctx) == Status.RUNNING
    call = robot.current()
    assert call.name == "pick"
    # The banana lies at yaw 90°: its x axis is the base's y axis; the across-fingers offset is gone.
    assert np.allclose(call.position, [0.40, 0.11, 0.018 - 0.01], atol=1e-9)
    assert call.release_hint is not None
    assert np.allclose(call.release_hint.position, [0.50, -0.20, 0.056], atol=1e-9)
    assert [e.kind for e in ctx.state.events] == [EventKind.PICK_STARTED]
    assert ctx.state.events[0].detail["instance"] == registry.lookup("banana").instance_id


@async_test
async def test_pick_pauses_perception_while_it_runs_and_holds_the_banana_when_it_ends() -> None:
    registry = seen(BANANA, BOWL)
    banana = registry.lookup("banana").instance_id
    robot = ManualRobot()
    ctx = context(robot, registry)
    action = pick(ctx)
    assert await tick(action, ctx) == Status.RUNNING
    assert registry.paused
    assert registry.update([BANANA, BOWL], 99.0) is False  # frames while the arm moves are ignored
    robot.finish()
    await settle()
    assert await tick(action, ctx) == Status.SUCCESS
    assert not registry.paused
    assert ctx.state.blackboard.held == banana
    assert ctx.state.events[-1].kind == EventKind.PICKED and ctx.state.events[-1].detail["instance"] == banana


@async_test
async def test_pick_fails_with_the_skills_reason_and_records_it() -> None:
    registry = seen(BANANA, BOWL)
    robot = ManualRobot()
    ctx = context(robot, registry)
    action = pick(ctx)
    assert await tick(action, ctx) == Status.RUNNING
    robot.fail(GraspMissedError("the gripper closed on nothing"))
    await settle()
    assert await tick(action, ctx) == Status.FAILURE
    assert action.feedback_message == "the gripper closed on nothing"
    assert ctx.state.last_failure == "pick banana: the gripper closed on nothing"
    assert ctx.state.events[-1].kind == EventKind.SKILL_FAILED
    assert ctx.state.events[-1].detail == {"action": "pick banana", "reason": "the gripper closed on nothing"}
    assert ctx.state.blackboard.held is None and not registry.paused and ctx.state.running_skills == 0


@async_test
async def test_a_crashed_skill_fails_with_the_exception_named_and_is_logged(caplog: pytest.LogCaptureFixture) -> None:
    registry = seen(BANANA, BOWL)
    robot = ManualRobot()
    ctx = context(robot, registry)
    action = pick(ctx)
    await tick(action, ctx)
    robot.fail(ZeroDivisionError("division by zero"))
    await settle()
    with caplog.at_level(logging.ERROR, logger="bt.behaviours.actions"):
        assert await tick(action, ctx) == Status.FAILURE
    assert ctx.state.last_failure == "pick banana: ZeroDivisionError: division by zero"
    assert any("crashed" in r.message for r in caplog.records)


@async_test
async def test_a_failed_pick_starts_a_fresh_skill_once_the_banana_is_seen_again() -> None:
    registry = seen(BANANA, BOWL)
    robot = ManualRobot()
    ctx = context(robot, registry)
    action = pick(ctx)
    await tick(action, ctx)
    robot.fail(UnreachableError("no arm reaches (0.40, 0.10)"))
    await settle()
    assert await tick(action, ctx) == Status.FAILURE
    # Initialised again: a retry, but only once the banana (which the arm may have nudged) is seen.
    assert await tick(action, ctx) == Status.RUNNING
    assert len(robot.calls) == 1 and action.feedback_message == "waiting for perception to settle"
    see(registry, [BANANA, BOWL], frames=1)
    assert await tick(action, ctx) == Status.RUNNING
    assert [c.name for c in robot.calls] == ["pick", "pick"] and robot.running is robot.calls[1]


# -- frames that cannot be acted on -------------------------------------------------------------


@async_test
async def test_pick_of_an_ambiguous_banana_fails_without_moving_and_names_the_target() -> None:
    registry = seen(BANANA, sighting("banana", 0.35, -0.25), BOWL)
    robot = ManualRobot()
    ctx = context(robot, registry)
    action = pick(ctx)
    assert await tick(action, ctx) == Status.FAILURE
    assert robot.calls == []
    assert "ambiguous" in (ctx.state.last_failure or "")
    assert ctx.state.blackboard.scene_clear is False and ctx.state.blackboard.target == "banana"


@async_test
async def test_pick_waits_while_the_banana_is_not_settled_and_starts_once_it_is() -> None:
    registry = seen(BANANA, BOWL, frames=2)  # named, but another banana may still turn up
    robot = ManualRobot()
    ctx = context(robot, registry)
    action = pick(ctx)
    assert await tick(action, ctx) == Status.RUNNING
    assert action.feedback_message == "waiting for perception to settle"
    assert robot.calls == [] and not registry.paused
    see(registry, [BANANA, BOWL], frames=4)
    assert await tick(action, ctx) == Status.RUNNING
    assert [c.name for c in robot.calls] == ["pick"] and registry.paused


@async_test
async def test_actions_wait_in_a_tick_where_a_condition_found_a_frame_not_settled() -> None:
    registry = seen(BANANA, BOWL)
    see(registry, [BANANA, BOWL, sighting("bowl", 0.30, -0.35)], frames=1)  # a second bowl, maybe
    robot = ManualRobot()
    ctx = context(robot, registry)
    check = ObjectRoughlyAt("banana in bowl?", ctx, "banana", "bowl", [0.0, 0.0, 0.05], 0.10, "cylinder")
    root = py_trees.composites.Selector("put it there", memory=False, children=[check, pick(ctx)])
    assert registry.settled("banana") and not registry.settled("bowl")
    assert await tick(root, ctx) == Status.RUNNING
    assert ctx.state.pending_frames == {"bowl"}
    assert robot.calls == []  # the banana is settled, yet the pick waits for the bowl
    see(registry, [BANANA, BOWL], frames=7)  # no second bowl after all
    assert await tick(root, ctx) == Status.RUNNING
    assert [c.name for c in robot.calls] == ["pick"]


@async_test
async def test_pick_of_a_chosen_banana_that_vanished_fails_and_takes_no_other() -> None:
    other = sighting("banana", 0.35, -0.25)
    registry = seen(BANANA, other, BOWL)
    chosen = registry.lookup("banana_1").instance_id
    registry.resolve("banana", chosen)
    see(registry, [other, BOWL], frames=8)  # the chosen banana is gone
    robot = ManualRobot()
    ctx = context(robot, registry)
    assert await tick(pick(ctx), ctx) == Status.FAILURE
    assert robot.calls == [] and "no longer seen" in (ctx.state.last_failure or "")
    assert ctx.state.blackboard.scene_clear is True  # not an ambiguity: nothing to ask


# -- preemption ---------------------------------------------------------------------------------


@async_test
async def test_terminate_cancels_the_running_skill_and_the_robot_sees_the_cancellation() -> None:
    registry = seen(BANANA, BOWL)
    robot = ManualRobot()
    ctx = context(robot, registry)
    action = pick(ctx)
    assert await tick(action, ctx) == Status.RUNNING
    action.stop(Status.INVALID)
    await settle()
    assert robot.cancelled == ["pick"]
    assert action.status == Status.INVALID and ctx.state.running_skills == 0
    assert not registry.paused  # perception looks again at once
    # The banana may have been touched: its pose is trusted again only once it is seen.
    with pytest.raises(PendingFrameError):
        registry.locate("banana")
    see(registry, [BANANA, BOWL], frames=2)
    assert registry.locate("banana").instance_id == registry.lookup("banana").instance_id


@async_test
async def test_a_reactive_sequence_preempts_its_running_pick_when_an_ambiguity_appears() -> None:
    registry = seen(BANANA, BOWL)
    robot = ManualRobot()
    ctx = context(robot, registry)
    action = pick(ctx)
    root = py_trees.composites.Sequence("pick if clear", memory=False, children=[SceneClear("scene clear?", ctx), action])
    assert await tick(root, ctx) == Status.RUNNING
    assert await tick(root, ctx) == Status.RUNNING
    ctx.state.report_ambiguity("banana")  # a condition elsewhere found a second banana
    assert await tick(root, ctx) == Status.FAILURE
    assert robot.cancelled == ["pick"] and action.status == Status.INVALID
    assert ctx.state.blackboard.held is None and not registry.paused


@async_test
async def test_terminating_after_the_skill_ended_cancels_nothing() -> None:
    registry = seen(BANANA, BOWL)
    robot = ManualRobot()
    ctx = context(robot, registry)
    action = pick(ctx)
    await tick(action, ctx)
    robot.fail(GraspMissedError("the gripper closed on nothing"))
    await settle()
    action.stop(Status.INVALID)  # the run ends before the failure was polled
    await settle()
    assert robot.cancelled == [] and ctx.state.running_skills == 0 and not registry.paused


# -- drop and place -----------------------------------------------------------------------------


@async_test
async def test_drop_fails_when_the_gripper_holds_nothing() -> None:
    registry = seen(BANANA, BOWL)
    robot = ManualRobot()
    ctx = context(robot, registry)
    action = drop(ctx)
    assert await tick(action, ctx) == Status.FAILURE
    assert robot.calls == [] and ctx.state.last_failure == "drop banana in bowl: nothing in the gripper to drop"


@async_test
async def test_drop_succeeds_only_once_perception_has_seen_where_the_banana_went() -> None:
    registry = seen(BANANA, BOWL)
    robot = ManualRobot()
    ctx = context(robot, registry)
    banana = holding(ctx, robot, registry)
    action = drop(ctx)
    assert await tick(action, ctx) == Status.RUNNING
    call = robot.current()
    assert call.name == "drop" and np.allclose(call.position, [0.50, -0.20, 0.056])
    assert registry.paused
    robot.finish()
    await settle()
    assert await tick(action, ctx) == Status.RUNNING  # dropped, not seen yet
    assert await tick(action, ctx) == Status.RUNNING
    assert ctx.state.blackboard.held is None and ctx.state.events[-1].kind == EventKind.DROPPED
    assert ctx.state.events[-1].detail["held"] == banana
    see(registry, [sighting("banana", 0.50, -0.20), BOWL], frames=1)
    assert await tick(action, ctx) == Status.SUCCESS


@async_test
async def test_place_releases_the_banana_at_the_pose_in_the_reference_frame() -> None:
    registry = seen(BANANA, BOWL)
    robot = ManualRobot()
    ctx = context(robot, registry)
    holding(ctx, robot, registry)
    action = Place("place banana on bowl", ctx, "banana", "bowl", [0.02, 0.0, 0.04], [0.0, 0.0, 0.0, 1.0])
    assert await tick(action, ctx) == Status.RUNNING
    assert robot.current().name == "place" and np.allclose(robot.current().position, [0.52, -0.20, 0.046])
    robot.finish()
    await settle()
    await tick(action, ctx)
    see(registry, [sighting("banana", 0.52, -0.20), BOWL], frames=1)
    assert await tick(action, ctx) == Status.SUCCESS
    assert [e.kind for e in ctx.state.events] == [EventKind.PLACE_STARTED, EventKind.PLACED]


@async_test
async def test_a_banana_that_slipped_on_the_way_is_found_under_the_path_it_was_carried_along() -> None:
    start, bowl = sighting("banana", 0.30, -0.30), sighting("bowl", 0.50, 0.30)
    registry = seen(start, bowl)
    robot = ManualRobot()
    ctx = context(robot, registry)
    banana = holding(ctx, robot, registry)
    action = drop(ctx)
    await tick(action, ctx)
    robot.fail(ObjectSlippedError("the banana fell"))
    await settle()
    assert await tick(action, ctx) == Status.FAILURE
    # It fell half-way: 32 cm from where it was picked and from the release point.
    see(registry, [sighting("banana", 0.40, 0.00), bowl], frames=3)
    assert registry.locate("banana").instance_id == banana
    assert np.allclose(registry.locate("banana").position[:2], [0.40, 0.00])


@async_test
async def test_a_drop_preempted_while_it_runs_is_cancelled_on_the_robot() -> None:
    registry = seen(BANANA, BOWL)
    robot = ManualRobot()
    ctx = context(robot, registry)
    holding(ctx, robot, registry)
    action = drop(ctx)
    await tick(action, ctx)
    action.stop(Status.INVALID)
    await settle()
    assert robot.cancelled == ["drop"] and not registry.paused
    assert not [t for t in asyncio.all_tasks() if t is not asyncio.current_task()]


# -- bounded attempts ---------------------------------------------------------------------------


@async_test
async def test_an_action_runs_its_skill_at_most_max_attempts_times_then_stops_the_run_naming_its_goal() -> None:
    """A goal the skills never reach: each pick succeeds and is asked for again; the fourth is not
    started, and the run is stopped with the goal that still does not hold."""
    registry = seen(BANANA, BOWL)
    robot = ManualRobot()
    ctx = context(robot, registry, max_attempts=3)
    goal = ObjectRoughlyAt("banana roughly at (0, 0, 0) ± 0.03 in bowl?", ctx, "banana", "bowl", [0.0, 0.0, 0.0],
                           0.03, "sphere")
    action = pick(ctx)
    fallback = py_trees.composites.Selector("goal", memory=False, children=[goal, action])
    for attempt in range(3):
        assert await tick(fallback, ctx) == Status.RUNNING
        assert len(robot.calls) == attempt + 1
        robot.finish()
        robot.holding, robot.gripper_open = False, True  # the banana is back where it was: the goal fails again
        await settle()
        assert await tick(fallback, ctx) == Status.SUCCESS  # the skill succeeded
        see(registry, [BANANA, BOWL], frames=2)
        assert ctx.state.abort_reason is None
    assert await tick(fallback, ctx) == Status.FAILURE
    assert len(robot.calls) == 3, "no fourth attempt"
    assert ctx.state.abort_reason is not None
    assert "pick banana: tried 3 times" in ctx.state.abort_reason and "--max-attempts 3" in ctx.state.abort_reason
    assert "'banana roughly at (0, 0, 0) ± 0.03 in bowl?' still does not hold" in ctx.state.abort_reason
