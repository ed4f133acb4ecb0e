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
from ros.bridge import RosBridge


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
        self._state = bridge.publisher(String, c.ROBOT_STATE)
        self._result = bridge.publisher(String, c.SKILL_RESULT, "latched")
        bridge.subscribe(String, c.SKILL_GOAL, self._on_goal, "latched")
        self.t = 0.0

    def state(self) -> c.RobotState:
        self.t += 0.01
        return c.RobotState(self.t, not self.holding, self.holding, False)

    def _on_goal(self, msg: String) -> None:
        goal = c.SkillGoal.from_json(msg.data)
        self.goals.append(goal)
        if not self.answering:
            return
        status, error = self.script.pop(0)
        if status == c.SUCCEEDED and goal.skill == "pick":
            self.holding = True
        result = c.SkillResult(goal.goal_id, status, error, "closed on nothing" if error else "", self.state())
        self._result.publish(String(data=result.to_json()))

    async def beat(self) -> None:
        while self.beating:
            self._state.publish(String(data=self.state().to_json()))
            await asyncio.sleep(0.05)


def _grasp() -> Pose:
    return Pose(np.array([0.4, 0.0, 0.02]), np.array([1.0, 0.0, 0.0, 0.0]))


def _run(script: list[tuple[str, str | None]], body) -> None:
    async def main() -> None:
        loop = asyncio.get_running_loop()
        robot_bridge, agent_bridge = RosBridge("scripted_robot", loop), RosBridge("agent_under_test", loop)
        try:
            node = ScriptedRobotNode(robot_bridge, script)
            beating = loop.create_task(node.beat())
            robot = RosRobot(agent_bridge, RealtimeClock(), link_timeout_s=0.5)
            assert await robot.wait_connected(20.0), "the two nodes did not find each other"
            await body(node, robot)
            node.beating = False
            await beating
        finally:
            agent_bridge.close()
            robot_bridge.close()

    asyncio.run(main())


def test_a_pick_succeeds_and_the_state_after_it_is_read_at_once():
    async def body(node: ScriptedRobotNode, robot: RosRobot) -> None:
        assert robot.gripper_is_open() and not robot.is_holding()
        await asyncio.wait_for(robot.pick(_grasp()), 10.0)
        assert robot.is_holding() and not robot.gripper_is_open()
        assert [g.skill for g in node.goals] == ["pick"]
        assert np.allclose(node.goals[0].pose.position, [0.4, 0.0, 0.02])

    _run([(c.SUCCEEDED, None)], body)


def test_an_aborted_grasp_is_the_core_robot_error_with_its_reason():
    async def body(node: ScriptedRobotNode, robot: RosRobot) -> None:
        with pytest.raises(GraspMissedError, match="closed on nothing"):
            await asyncio.wait_for(robot.pick(_grasp()), 10.0)

    _run([(c.ABORTED, "grasp_missed")], body)


def test_a_silent_robot_node_fails_the_pending_skill_and_no_goal_follows():
    async def body(node: ScriptedRobotNode, robot: RosRobot) -> None:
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
