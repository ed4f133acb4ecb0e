"""The condition behaviours (bt/behaviours/conditions.py): instantaneous reads of the registry and
the robot, ticked one by one.

A condition never starts work; what it finds that an action must not act on is left in the
execution context: an ambiguous frame (``scene_clear`` False, ``target`` set), a frame not settled
yet (``pending_frames``). While a skill runs, conditions see the gripper as it was when the skill
began (the "frozen state" rule), so a reactive tree does not preempt its own pick.
"""

from __future__ import annotations

import numpy as np
import py_trees
from py_trees.common import Status

from bt.behaviours.actions import Pick
from bt.behaviours.conditions import GripperOpen, InGripper, ObjectRoughlyAt, SceneClear
from bt.behaviours.context import RunContext
from tests.bt.ticking import async_test, context, settle, tick
from tests.fakes import ManualRobot, see, sighting
from vision.registry import Detection, FrameRegistry

BANANA = sighting("banana", 0.40, 0.10)
BOWL = sighting("bowl", 0.50, -0.20)
IN_BOWL = [0.0, 0.0, 0.05]  # the learned release point in the bowl frame


def seen(*detections: Detection, frames: int = 6) -> FrameRegistry:
    registry = FrameRegistry()
    see(registry, list(detections), frames)
    return registry


def banana_in_bowl(ctx: RunContext, shape: str = "cylinder", tolerance_m: float = 0.10) -> ObjectRoughlyAt:
    return ObjectRoughlyAt("banana in bowl?", ctx, "banana", "bowl", IN_BOWL, tolerance_m, shape)


# -- scene clear? and the ambiguity it reads ----------------------------------------------------


@async_test
async def test_scene_clear_succeeds_until_a_condition_reports_an_ambiguity() -> None:
    ctx = context()
    condition = SceneClear("scene clear?", ctx)
    assert await tick(condition, ctx) == Status.SUCCESS
    ctx.state.report_ambiguity("banana")
    assert await tick(condition, ctx) == Status.FAILURE


@async_test
async def test_an_ambiguous_banana_fails_the_condition_and_names_the_target_on_the_blackboard() -> None:
    ctx = context(registry=seen(BANANA, sighting("banana", 0.35, -0.25), BOWL))
    condition = banana_in_bowl(ctx)
    assert await tick(condition, ctx) == Status.FAILURE
    assert "ambiguous" in condition.feedback_message
    assert ctx.state.blackboard.scene_clear is False and ctx.state.blackboard.target == "banana"


@async_test
async def test_the_reference_frame_is_looked_up_first_so_the_bowl_is_asked_about_first() -> None:
    registry = seen(BANANA, sighting("banana", 0.35, -0.25), BOWL, sighting("bowl", 0.30, 0.30))
    ctx = context(registry=registry)
    assert await tick(banana_in_bowl(ctx), ctx) == Status.FAILURE
    assert ctx.state.blackboard.target == "bowl"


@async_test
async def test_the_first_ambiguity_found_stays_the_target_until_it_is_resolved() -> None:
    registry = seen(BANANA, sighting("banana", 0.35, -0.25), BOWL, sighting("apple", 0.6, 0.3),
                    sighting("apple", 0.3, 0.35))
    ctx = context(registry=registry)
    await tick(banana_in_bowl(ctx), ctx)
    await tick(ObjectRoughlyAt("apple in bowl?", ctx, "apple", "bowl", IN_BOWL, 0.1, "cylinder"), ctx)
    assert ctx.state.blackboard.target == "banana"


@async_test
async def test_a_frame_not_settled_fails_the_condition_and_is_noted_for_this_tick_only() -> None:
    ctx = context(registry=seen(BANANA, BOWL, frames=2))
    condition = banana_in_bowl(ctx)
    assert await tick(condition, ctx) == Status.FAILURE
    assert "not settled" in condition.feedback_message
    assert ctx.state.pending_frames == {"bowl"}
    assert ctx.state.blackboard.scene_clear is True  # nothing to ask: wait
    ctx.state.begin_tick()
    assert ctx.state.pending_frames == set()


@async_test
async def test_a_chosen_banana_that_vanished_fails_the_condition_and_no_other_banana_takes_its_name() -> None:
    other = sighting("banana", 0.35, -0.25)
    registry = seen(BANANA, other, BOWL)
    registry.resolve("banana", registry.lookup("banana_1").instance_id)
    see(registry, [other, BOWL], frames=8)
    ctx = context(ManualRobot(gripper_open=False, holding=True), registry)
    ctx.state.blackboard.held = registry.lookup("banana_2").instance_id
    condition = banana_in_bowl(ctx)
    assert await tick(condition, ctx) == Status.FAILURE
    assert "no longer seen" in condition.feedback_message
    assert ctx.state.blackboard.scene_clear is True and ctx.state.pending_frames == set()
    assert await tick(InGripper("in gripper banana?", ctx, "banana"), ctx) == Status.FAILURE


# -- object roughly at? -------------------------------------------------------------------------


@async_test
async def test_a_banana_lying_inside_the_cylinder_above_the_bowl_is_in_the_bowl() -> None:
    # Released 5 cm above the bowl's frame, it rests 8 cm off the release axis, 3.8 cm lower.
    ctx = context(registry=seen(sighting("banana", 0.58, -0.20), BOWL))
    assert await tick(banana_in_bowl(ctx), ctx) == Status.SUCCESS


@async_test
async def test_a_banana_outside_the_cylinder_is_not_in_the_bowl() -> None:
    ctx = context(registry=seen(sighting("banana", 0.61, -0.20), BOWL))
    assert await tick(banana_in_bowl(ctx), ctx) == Status.FAILURE


@async_test
async def test_a_sphere_tolerance_counts_height_too() -> None:
    # 8 cm across and 3.8 cm below the point (8.9 cm away): inside an 8.5 cm cylinder, outside the sphere.
    ctx = context(registry=seen(sighting("banana", 0.58, -0.20), BOWL))
    assert await tick(banana_in_bowl(ctx, "cylinder", 0.085), ctx) == Status.SUCCESS
    assert await tick(banana_in_bowl(ctx, "sphere", 0.085), ctx) == Status.FAILURE


@async_test
async def test_a_banana_still_in_the_gripper_is_not_at_its_place_yet() -> None:
    registry = seen(sighting("banana", 0.50, -0.20), BOWL)
    robot = ManualRobot(gripper_open=False, holding=True)
    ctx = context(robot, registry)
    ctx.state.blackboard.held = registry.lookup("banana").instance_id
    assert await tick(banana_in_bowl(ctx), ctx) == Status.FAILURE
    robot.holding = False
    assert await tick(banana_in_bowl(ctx), ctx) == Status.SUCCESS


# -- in gripper? gripper open? ------------------------------------------------------------------


@async_test
async def test_in_gripper_none_succeeds_only_while_the_gripper_holds_nothing() -> None:
    robot = ManualRobot()
    ctx = context(robot)
    condition = InGripper("in gripper none?", ctx, "none")
    assert await tick(condition, ctx) == Status.SUCCESS
    robot.holding = True
    assert await tick(condition, ctx) == Status.FAILURE


@async_test
async def test_in_gripper_banana_checks_the_held_instance_is_the_banana_meant() -> None:
    other = sighting("banana", 0.35, -0.25)
    registry = seen(BANANA, other, BOWL)
    chosen, not_chosen = registry.lookup("banana_1").instance_id, registry.lookup("banana_2").instance_id
    registry.resolve("banana", chosen)
    robot = ManualRobot(gripper_open=False, holding=True)
    ctx = context(robot, registry)
    condition = InGripper("in gripper banana?", ctx, "banana")
    ctx.state.blackboard.held = not_chosen
    assert await tick(condition, ctx) == Status.FAILURE
    ctx.state.blackboard.held = chosen
    assert await tick(condition, ctx) == Status.SUCCESS
    robot.holding = False  # it fell out
    assert await tick(condition, ctx) == Status.FAILURE


@async_test
async def test_gripper_open_reads_the_robot_between_skills() -> None:
    robot = ManualRobot(gripper_open=False)
    ctx = context(robot)
    condition = GripperOpen("gripper open?", ctx)
    assert await tick(condition, ctx) == Status.FAILURE
    robot.gripper_open = True
    assert await tick(condition, ctx) == Status.SUCCESS


# -- the frozen state ---------------------------------------------------------------------------


@async_test
async def test_conditions_see_the_gripper_as_it_was_when_the_running_skill_began() -> None:
    registry = seen(BANANA, BOWL)
    robot = ManualRobot(gripper_open=True)
    ctx = context(robot, registry)
    gripper_open = GripperOpen("gripper open?", ctx)
    nothing_held = InGripper("in gripper none?", ctx, "none")
    pick = Pick("pick banana", ctx, "banana", [0.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0])
    assert await tick(pick, ctx) == Status.RUNNING
    robot.gripper_open, robot.holding = False, True  # the fingers close at the end of the grasp
    assert await tick(gripper_open, ctx) == Status.SUCCESS
    assert await tick(nothing_held, ctx) == Status.SUCCESS
    robot.finish()
    await settle()
    assert await tick(pick, ctx) == Status.SUCCESS  # the skill ended: conditions see the robot again
    assert await tick(gripper_open, ctx) == Status.FAILURE
    assert await tick(nothing_held, ctx) == Status.FAILURE


@async_test
async def test_a_reactive_tree_does_not_preempt_its_own_pick_when_the_fingers_close() -> None:
    registry = seen(BANANA, BOWL)
    robot = ManualRobot(gripper_open=True)
    ctx = context(robot, registry)
    pick = Pick("pick banana", ctx, "banana", [0.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0])
    root = py_trees.composites.Sequence("pick", memory=False, children=[GripperOpen("gripper open?", ctx), pick])
    assert await tick(root, ctx) == Status.RUNNING
    robot.gripper_open = False  # closing on the banana, the skill not over yet
    assert await tick(root, ctx) == Status.RUNNING
    assert robot.cancelled == [] and pick.status == Status.RUNNING
    robot.finish()
    await settle()
    assert await tick(root, ctx) == Status.SUCCESS
    assert await tick(root, ctx) == Status.FAILURE  # next time round the gripper is really closed
    assert ctx.state.blackboard.held == registry.lookup("banana").instance_id
    assert np.allclose(robot.calls[0].position[:2], [0.40, 0.10])
