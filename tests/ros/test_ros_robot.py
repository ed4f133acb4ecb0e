"""RosRobot against a scripted robot node in this process: results map to the core.robot errors,
and a robot node that goes silent stops everything (docs/ros2.md, "Safety and faults")."""

from __future__ import annotations

import asyncio

import numpy as np
import pytest

from ros.env import require_rclpy

require_rclpy()

from std_msgs.msg import String

from agent.ros.robot import RobotLinkLostError, RosRobot
from core.clock import RealtimeClock
from core.pose import Pose
from core.robot import GraspMissedError
from ros import contract as c
from ros.auth import KEY_BYTES, Authenticator
from ros.bridge import RosBridge


#: The key the nodes of these tests share (one process, one installation).
KEY = bytes(range(KEY_BYTES))
#: A key of another installation (or an attacker's): its messages are forged here.
OTHER_KEY = bytes(KEY_BYTES)


@pytest.fixture(autouse=True)
def own_domain(monkeypatch: pytest.MonkeyPatch, ros_domain: int) -> None:
    monkeypatch.setenv("ROS_DOMAIN_ID", str(ros_domain))
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")


class ScriptedRobotNode:
    """Answers goals with the next scripted (status, error) and beats until told to stop."""

    def __init__(self, bridge: RosBridge, script: list[tuple[str, str | None]]) -> None:
        self.bridge = bridge
        self.script = list(script)
        self.goals: list[c.SkillGoal] = []
        self.beating = True
        self.answering = True
        self.holding = False
        self._state = bridge.signed_publisher(c.ROBOT_STATE)
        self._result = bridge.signed_publisher(c.SKILL_RESULT, "latched")
        bridge.subscribe_signed(c.SKILL_GOAL, self._on_goal, "latched")
        self.t = 0.0

    def state(self) -> c.RobotState:
        self.t += 0.01
        return c.RobotState(self.t, not self.holding, self.holding, False)

    def _on_goal(self, text: str, sender: str) -> None:
        goal = c.SkillGoal.from_json(text)
        self.goals.append(goal)
        if not self.answering:
            return
        status, error = self.script.pop(0)
        if status == c.SUCCEEDED and goal.skill == "pick":
            self.holding = True
        result = c.SkillResult(goal.goal_id, status, error, "closed on nothing" if error else "", self.state())
        self._result.publish(result.to_json())

    async def beat(self) -> None:
        while self.beating:
            self._state.publish(self.state().to_json())
            await asyncio.sleep(0.05)


def _grasp() -> Pose:
    return Pose(np.array([0.4, 0.0, 0.02]), np.array([1.0, 0.0, 0.0, 0.0]))


def _run(script: list[tuple[str, str | None]], body, **robot_options) -> None:
    async def main() -> None:
        loop = asyncio.get_running_loop()
        robot_bridge = RosBridge("scripted_robot", loop, Authenticator(KEY, "scripted_robot"))
        agent_bridge = RosBridge("agent_under_test", loop, Authenticator(KEY, "agent_under_test"))
        intruder = RosBridge("intruder", loop, Authenticator(OTHER_KEY, "intruder"))
        try:
            node = ScriptedRobotNode(robot_bridge, script)
            beating = loop.create_task(node.beat())
            robot = RosRobot(agent_bridge, RealtimeClock(), link_timeout_s=0.5, **robot_options)
            assert await robot.wait_connected(20.0), "the two nodes did not find each other"
            await body(node, robot, intruder)
            node.beating = False
            await beating
        finally:
            intruder.close()
            agent_bridge.close()
            robot_bridge.close()

    asyncio.run(main())


def test_a_pick_succeeds_and_the_state_after_it_is_read_at_once():
    async def body(node: ScriptedRobotNode, robot: RosRobot, intruder: RosBridge) -> None:
        assert robot.gripper_is_open() and not robot.is_holding()
        await asyncio.wait_for(robot.pick(_grasp()), 10.0)
        assert robot.is_holding() and not robot.gripper_is_open()
        assert [g.skill for g in node.goals] == ["pick"]
        assert np.allclose(node.goals[0].pose.position, [0.4, 0.0, 0.02])

    _run([(c.SUCCEEDED, None)], body)


def test_an_aborted_grasp_is_the_core_robot_error_with_its_reason():
    async def body(node: ScriptedRobotNode, robot: RosRobot, intruder: RosBridge) -> None:
        with pytest.raises(GraspMissedError, match="closed on nothing"):
            await asyncio.wait_for(robot.pick(_grasp()), 10.0)

    _run([(c.ABORTED, "grasp_missed")], body)


def test_a_silent_robot_node_fails_the_pending_skill_and_no_goal_follows():
    async def body(node: ScriptedRobotNode, robot: RosRobot, intruder: RosBridge) -> None:
        stop = asyncio.Event()
        watchdog = asyncio.get_running_loop().create_task(robot.watch(stop))
        node.answering = False
        picking = asyncio.get_running_loop().create_task(robot.pick(_grasp()))
        await asyncio.sleep(0.3)
        node.beating = False  # the robot node dies mid-pick
        with pytest.raises(RobotLinkLostError, match="went silent during pick"):
            await asyncio.wait_for(picking, 10.0)
        assert robot.lost.is_set()
        with pytest.raises(RobotLinkLostError):
            await robot.drop(_grasp())
        await asyncio.sleep(0.2)
        assert [g.skill for g in node.goals] == ["pick"]  # the drop was never sent
        stop.set()
        await watchdog

    _run([], body)


def test_a_forged_result_and_a_result_for_no_goal_of_ours_are_dropped_and_counted():
    async def body(node: ScriptedRobotNode, robot: RosRobot, intruder: RosBridge) -> None:
        stop = asyncio.Event()
        watchdog = asyncio.get_running_loop().create_task(robot.watch(stop))
        node.answering = False
        forged = intruder.signed_publisher(c.SKILL_RESULT, "latched")
        unsigned = intruder.publisher(String, c.SKILL_RESULT, "latched")
        picking = asyncio.get_running_loop().create_task(robot.pick(_grasp()))
        while not node.goals:
            await asyncio.sleep(0.02)
        goal_id = node.goals[0].goal_id
        done = c.SkillResult(goal_id, c.SUCCEEDED).to_json()
        forged.publish(done)  # a wrong key
        unsigned.publish(String(data=done))  # no envelope at all
        node._result.publish(c.SkillResult("someone-else-1", c.SUCCEEDED).to_json())  # authentic, not ours
        drops = robot._bridge.auth.drops
        for _ in range(200):
            if drops["forged"] and drops["unsigned"] and drops["foreign"]:
                break
            await asyncio.sleep(0.02)
        assert (drops["forged"], drops["unsigned"], drops["foreign"]) == (1, 1, 1)
        assert not picking.done()  # still waiting for the robot's own result
        node._result.publish(c.SkillResult(goal_id, c.SUCCEEDED, state=node.state()).to_json())
        await asyncio.wait_for(picking, 10.0)
        stop.set()
        await watchdog

    _run([], body)


def test_heartbeats_from_another_node_do_not_keep_a_dead_robot_alive():
    async def body(node: ScriptedRobotNode, robot: RosRobot, intruder: RosBridge) -> None:
        stop = asyncio.Event()
        watchdog = asyncio.get_running_loop().create_task(robot.watch(stop))
        # An impostor with the key (another robot node) beats after the real one died: not the bound robot.
        impostor = RosBridge("impostor", asyncio.get_running_loop(), Authenticator(KEY, "impostor"))
        try:
            beats = impostor.signed_publisher(c.ROBOT_STATE)
            node.beating = False
            for _ in range(40):
                beats.publish(c.RobotState(1e3, True, False, False).to_json())
                await asyncio.sleep(0.05)
                if robot.lost.is_set():
                    break
            assert robot.lost.is_set() and "went silent" in (robot.lost_reason or "")
            assert robot._bridge.auth.drops["foreign"] > 0
        finally:
            impostor.close()
        stop.set()
        await watchdog

    _run([], body)


def test_a_skill_that_keeps_failing_without_progress_ends_the_run():
    async def body(node: ScriptedRobotNode, robot: RosRobot, intruder: RosBridge) -> None:
        for _ in range(2):
            await asyncio.wait_for(robot.open_gripper(), 10.0)
            with pytest.raises(GraspMissedError):
                await asyncio.wait_for(robot.pick(_grasp()), 10.0)
        await asyncio.wait_for(robot.open_gripper(), 10.0)
        with pytest.raises(GraspMissedError):
            await asyncio.wait_for(robot.pick(_grasp()), 10.0)
        assert robot.lost.is_set() and "3 skills failed in a row without progress" in (robot.lost_reason or "")
        with pytest.raises(RobotLinkLostError):
            await robot.open_gripper()
        assert [g.skill for g in node.goals].count("pick") == 3

    script = [(c.SUCCEEDED, None), (c.ABORTED, "grasp_missed")] * 3
    _run(script, body, max_failures=3)


def test_a_goal_without_a_result_is_cancelled_after_the_skill_timeout():
    async def body(node: ScriptedRobotNode, robot: RosRobot, intruder: RosBridge) -> None:
        node.answering = False
        with pytest.raises(RobotLinkLostError, match="did not finish pick within 1 s"):
            await asyncio.wait_for(robot.pick(_grasp()), 10.0)
        assert robot.lost.is_set()

    _run([], body, skill_timeout_s=1.0)
