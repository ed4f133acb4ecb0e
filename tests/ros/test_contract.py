"""The JSON payloads of docs/ros2.md: each round-trips, and a malformed one is a ContractError."""

from __future__ import annotations

import numpy as np
import pytest

from core.pose import Pose
from core.robot import GraspMissedError, ObjectSlippedError, SkillError, UnreachableError
from ros import contract as c


def _pose() -> Pose:
    return Pose(np.array([0.4, -0.1, 0.05]), np.array([1.0, 0.0, 0.0, 0.0]))


def test_a_pick_goal_round_trips_with_its_poses():
    goal = c.SkillGoal("g-1", "pick", _pose(), Pose(np.array([0.5, 0.2, 0.1]), np.array([0.0, 0.0, 0.0, 1.0])))
    back = c.SkillGoal.from_json(goal.to_json())
    assert back.goal_id == "g-1" and back.skill == "pick"
    assert np.allclose(back.pose.position, goal.pose.position)
    assert np.allclose(back.release_hint.orientation, [0, 0, 0, 1])


def test_a_gripper_goal_needs_no_pose_but_a_drop_does():
    assert c.SkillGoal.from_json(c.SkillGoal("g", "open_gripper").to_json()).pose is None
    with pytest.raises(c.ContractError, match="drop needs a 'pose'"):
        c.SkillGoal.from_json('{"goal_id": "g", "skill": "drop"}')


@pytest.mark.parametrize("text, words", [
    ("not json", "not JSON"),
    ("[1, 2]", "JSON object"),
    ('{"goal_id": "g", "skill": "teleport"}', "skill: expected one of open_gripper"),
    ('{"goal_id": "", "skill": "pick"}', "goal_id"),
    ('{"goal_id": 7, "skill": "pick"}', "goal_id: expected text"),
    ('{"goal_id": "' + "g" * 65 + '", "skill": "pick"}', "at most 64 characters"),
    ('{"goal_id": "g", "skill": "pick", "pose": {"position": [1, 2]}}', "needs 'orientation'"),
    ('{"goal_id": "g", "skill": "pick", "pose": {"position": [1, 2], "orientation": [0, 0, 0, 1]}}', "3 position"),
    ('{"goal_id": "g", "skill": "pick", "pose": {"position": [0.4, 0, 0], "orientation": [0, 0, 0, 0]}}',
     "unit quaternion"),
    ('{"goal_id": "g", "skill": "pick", "pose": {"position": [0.4, 0, 0], "orientation": [1e308, 1e308, 0, 0]}}',
     "unit quaternion"),
    ('{"goal_id": "g", "skill": "pick", "pose": {"position": [0.4, NaN, 0], "orientation": [0, 0, 0, 1]}}',
     "finite"),
    ('{"goal_id": "g", "skill": "pick", "pose": {"position": [40, 0, 0], "orientation": [0, 0, 0, 1]}}',
     "more than 10 m"),
    ('{"goal_id": "g", "skill": "pick", "pose": {"position": [true, 0, 0], "orientation": [0, 0, 0, 1]}}',
     "expected a number"),
    ('[' * 100000 + ']' * 100000, "nested too deeply|not JSON"),
])
def test_malformed_goals_say_what_is_wrong(text, words):
    with pytest.raises(c.ContractError, match=words):
        c.SkillGoal.from_json(text)


def test_a_result_round_trips_with_the_state_after_the_skill():
    state = c.RobotState(12.5, gripper_open=False, holding=True, occludes_camera=False)
    result = c.SkillResult("g-2", c.ABORTED, "grasp_missed", "closed on nothing", state, 3.25, 1.5)
    back = c.SkillResult.from_json(result.to_json())
    assert back == result


def test_questions_answers_labels_and_cancels_round_trip():
    q = c.QuestionMessage("q-1", "Is it the banana more to your left?", "banana", ("banana_1", "banana_2"), 6.0)
    assert c.QuestionMessage.from_json(q.to_json()) == q
    a = c.AnswerMessage("q-1", "yes", "yes", 0.9, "voice")
    assert c.AnswerMessage.from_json(a.to_json()) == a
    labels = c.SegmentationLabels(3.5, {0: "banana", 2: "bowl"})
    assert c.SegmentationLabels.from_json(labels.to_json()) == labels
    assert c.cancelled_goal_id(c.cancel_json("g-9")) == "g-9"
    with pytest.raises(c.ContractError):
        c.AnswerMessage.from_json('{"text": "yes"}')


@pytest.mark.parametrize("confidence", ['"abc"', "[1]", "{}", "1.5", "-0.1", "NaN", "true"])
def test_an_answer_with_a_confidence_that_is_no_probability_is_refused(confidence):
    with pytest.raises(c.ContractError, match="confidence"):
        c.AnswerMessage.from_json('{"question_id": "q", "text": "yes", "confidence": ' + confidence + '}')


def test_every_string_has_a_cap():
    with pytest.raises(c.ContractError, match="text: expected text of at most 1000 characters"):
        c.AnswerMessage.from_json(c.AnswerMessage("q", "yes " * 300).to_json())
    with pytest.raises(c.ContractError, match="reason"):
        c.SkillResult.from_json(c.SkillResult("g", c.ABORTED, "skill", "x" * 501).to_json())
    with pytest.raises(c.ContractError, match="candidates"):
        c.QuestionMessage.from_json(c.QuestionMessage("q", "Which?", "banana", ("b",) * 33).to_json())
    with pytest.raises(c.ContractError, match="labels"):
        c.SegmentationLabels.from_json(c.SegmentationLabels(1.0, {0: "b" * 65}).to_json())


@pytest.mark.parametrize("text, words", [
    ('{"goal_id": "g", "status": "succeeded", "error": "busy"}', "error: expected one of null"),
    ('{"goal_id": "g", "status": "aborted", "error": "oops"}', "error: expected one of unreachable"),
    ('{"goal_id": "g", "status": "won"}', "status"),
    ('{"goal_id": "g", "status": "succeeded", "state": {"stamp_s": 1, "gripper_open": 1, "holding": false, '
     '"occludes_camera": false}}', "gripper_open: expected true or false"),
    ('{"goal_id": "g", "status": "succeeded", "duration_s": -1}', "duration_s"),
])
def test_malformed_results_and_states_say_what_is_wrong(text, words):
    with pytest.raises(c.ContractError, match=words):
        c.SkillResult.from_json(text)


def test_the_robot_clock_round_trips_and_refuses_a_time_that_is_no_time():
    assert c.RobotClock.from_json(c.RobotClock(21.5).to_json()) == c.RobotClock(21.5)
    for bad in ('{"stamp_s": -1}', '{"stamp_s": 1e300}', '{"stamp_s": "now"}', "{}"):
        with pytest.raises(c.ContractError, match="robot clock"):
            c.RobotClock.from_json(bad)


@pytest.mark.parametrize("error", [UnreachableError("too far"), GraspMissedError("closed on nothing"),
                                   ObjectSlippedError("fell"), SkillError("other")])
def test_a_skill_error_crosses_the_link_as_the_same_error_type(error):
    kind = c.error_kind(error)
    assert kind in c.ERROR_KINDS
    back = c.skill_error(kind, str(error))
    assert type(back) is type(error) and str(back) == str(error)


def test_an_error_of_no_skill_kind_is_a_plain_skill_error_both_ways():
    assert c.error_kind(RuntimeError("crash")) == "skill"
    assert type(c.skill_error("busy", "another goal runs")) is SkillError
    assert type(c.skill_error(None, "aborted")) is SkillError
