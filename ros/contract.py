"""The ROS 2 interface of clarify-bt (docs/ros2.md, contract): names, frames and JSON payloads.

Why JSON in ``std_msgs/String``: a skill is a long goal with a result, an error reason and a
cancel — a ROS action. Action and service types of our own would need the rosidl build tools,
which do not install as wheels; so the goal, result and cancel travel as small JSON documents on
three topics with a goal id, as the action protocol does, and everything else uses standard
messages (``sensor_msgs``, ``geometry_msgs``, ``rosgraph_msgs``, ``visualization_msgs``).
Every payload here is a frozen dataclass with one encoder and one decoder, round-trip tested.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from core.errors import BadInputError
from core.pose import Pose

# -- frames ---------------------------------------------------------------------------------------
#: The robot base frame: x away from the robot, z up from the table (metres), as the scene file.
BASE_FRAME = "base"
#: The camera's optical frame: x right, y down, z forward (REP 103's *_optical_frame).
CAMERA_FRAME = "camera_color_optical_frame"

# -- topics ---------------------------------------------------------------------------------------
CLOCK = "/clock"
JOINT_STATES = "/joint_states"
COLOR_IMAGE = "/camera/color/image_raw"
DEPTH_IMAGE = "/camera/depth/image_raw"
CAMERA_INFO = "/camera/color/camera_info"
CAMERA_POSE = "/camera/pose"
SEGMENTATION_IMAGE = "/camera/segmentation/image_raw"
SEGMENTATION_LABELS = "/camera/segmentation/labels"
ROBOT_STATE = "/clarify/robot/state"
SKILL_GOAL = "/clarify/skill/goal"
SKILL_CANCEL = "/clarify/skill/cancel"
SKILL_RESULT = "/clarify/skill/result"
TREE_STATUS = "/clarify/tree/status"
FRAME_MARKERS = "/clarify/frames/markers"
FRAME_POSES = "/clarify/frames/poses"
FRAME_NAMES = "/clarify/frames/names"
QUESTION = "/clarify/dialogue/question"
ANSWER = "/clarify/dialogue/answer"
SAY = "/clarify/dialogue/say"

#: The skills a robot node executes (``SkillGoal.skill``).
SKILLS = ("open_gripper", "close_gripper", "pick", "place", "drop")
#: ``SkillResult.status`` values, after action_msgs/GoalStatus.
SUCCEEDED, ABORTED, CANCELED, REJECTED = "succeeded", "aborted", "canceled", "rejected"
#: ``SkillResult.error`` kinds, one per core.robot error.
ERROR_KINDS = ("unreachable", "grasp_missed", "slipped", "skill", "busy", "invalid")


class ContractError(BadInputError, ValueError):
    """A message that does not follow docs/ros2.md (a malformed JSON payload)."""


def _loads(text: str, what: str) -> dict[str, Any]:
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise ContractError(f"{what}: not JSON ({exc.msg} at {exc.pos})") from exc
    if not isinstance(data, dict):
        raise ContractError(f"{what}: expected a JSON object, got {type(data).__name__}")
    return data


def pose_to_dict(pose: Pose) -> dict[str, list[float]]:
    """A base-frame pose as JSON: ``position`` in metres, ``orientation`` as x, y, z, w."""
    return {"position": [float(v) for v in pose.position], "orientation": [float(v) for v in pose.orientation]}


def pose_from_dict(data: Any, what: str) -> Pose:
    try:
        position = np.asarray(data["position"], dtype=float)
        orientation = np.asarray(data["orientation"], dtype=float)
    except (KeyError, TypeError, ValueError) as exc:
        raise ContractError(f"{what}: a pose needs 'position' [x, y, z] and 'orientation' [x, y, z, w]") from exc
    if position.shape != (3,) or orientation.shape != (4,) or not np.all(np.isfinite(position)):
        raise ContractError(f"{what}: a pose needs 3 finite position values and 4 orientation values")
    return Pose(position, orientation)


@dataclass(frozen=True)
class SkillGoal:
    """A request to run one skill (``/clarify/skill/goal``); poses in the base frame."""

    goal_id: str
    skill: str
    pose: Pose | None = None  # pick: the grasp; place/drop: the release; none for the gripper
    release_hint: Pose | None = None  # pick: where the object goes next, when known

    def to_json(self) -> str:
        return json.dumps({"goal_id": self.goal_id, "skill": self.skill,
                           "pose": None if self.pose is None else pose_to_dict(self.pose),
                           "release_hint": None if self.release_hint is None else pose_to_dict(self.release_hint)})

    @staticmethod
    def from_json(text: str) -> SkillGoal:
        data = _loads(text, "skill goal")
        goal_id, skill = data.get("goal_id"), data.get("skill")
        if not isinstance(goal_id, str) or not goal_id:
            raise ContractError("skill goal: 'goal_id' must be a non-empty string")
        if skill not in SKILLS:
            raise ContractError(f"skill goal {goal_id}: unknown skill {skill!r} (one of {', '.join(SKILLS)})")
        pose = None if data.get("pose") is None else pose_from_dict(data["pose"], f"skill goal {goal_id}")
        if skill in ("pick", "place", "drop") and pose is None:
            raise ContractError(f"skill goal {goal_id}: {skill} needs a 'pose'")
        hint = data.get("release_hint")
        return SkillGoal(goal_id, skill, pose, None if hint is None else pose_from_dict(hint, f"skill goal {goal_id}"))


def cancel_json(goal_id: str) -> str:
    """The payload of ``/clarify/skill/cancel``."""
    return json.dumps({"goal_id": goal_id})


def cancelled_goal_id(text: str) -> str:
    data = _loads(text, "cancel")
    if not isinstance(data.get("goal_id"), str):
        raise ContractError("cancel: needs 'goal_id'")
    return data["goal_id"]


@dataclass(frozen=True)
class RobotState:
    """What a tick reads instantly (``/clarify/robot/state``, and inside every result)."""

    stamp_s: float  # the robot node's clock (simulated seconds under /clock)
    gripper_open: bool
    holding: bool
    occludes_camera: bool
    busy_goal: str | None = None  # the goal running now, if any

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    def to_json(self) -> str:
        return json.dumps(self.to_dict())

    @staticmethod
    def from_dict(data: Any, what: str = "robot state") -> RobotState:
        try:
            return RobotState(float(data["stamp_s"]), bool(data["gripper_open"]), bool(data["holding"]),
                              bool(data["occludes_camera"]), data.get("busy_goal"))
        except (KeyError, TypeError, ValueError) as exc:
            raise ContractError(f"{what}: needs stamp_s, gripper_open, holding, occludes_camera") from exc

    @staticmethod
    def from_json(text: str) -> RobotState:
        return RobotState.from_dict(_loads(text, "robot state"))


@dataclass(frozen=True)
class SkillResult:
    """How a goal ended (``/clarify/skill/result``): its status, the error kind and reason."""

    goal_id: str
    status: str  # succeeded | aborted | canceled | rejected
    error: str | None = None  # one of ERROR_KINDS when not succeeded
    reason: str = ""
    state: RobotState | None = None  # the robot right after the goal ended
    duration_s: float = 0.0  # the robot node's clock time the skill took
    wall_s: float = 0.0  # the wall time it took there (the agent's round trip less this is the link's cost)

    def to_json(self) -> str:
        return json.dumps({"goal_id": self.goal_id, "status": self.status, "error": self.error,
                           "reason": self.reason, "duration_s": self.duration_s, "wall_s": self.wall_s,
                           "state": None if self.state is None else self.state.to_dict()})

    @staticmethod
    def from_json(text: str) -> SkillResult:
        data = _loads(text, "skill result")
        if not isinstance(data.get("goal_id"), str) or data.get("status") not in (SUCCEEDED, ABORTED, CANCELED, REJECTED):
            raise ContractError("skill result: needs 'goal_id' and a 'status' of succeeded|aborted|canceled|rejected")
        state = data.get("state")
        return SkillResult(data["goal_id"], data["status"], data.get("error"), str(data.get("reason", "")),
                           None if state is None else RobotState.from_dict(state, "skill result state"),
                           float(data.get("duration_s", 0.0)), float(data.get("wall_s", 0.0)))


@dataclass(frozen=True)
class QuestionMessage:
    """A question for whoever answers (``/clarify/dialogue/question``)."""

    question_id: str
    text: str
    category: str
    candidates: tuple[str, ...] = ()
    listen_timeout_s: float = 8.0

    def to_json(self) -> str:
        return json.dumps({**asdict(self), "candidates": list(self.candidates)})

    @staticmethod
    def from_json(text: str) -> QuestionMessage:
        data = _loads(text, "question")
        if not isinstance(data.get("question_id"), str) or not isinstance(data.get("text"), str):
            raise ContractError("question: needs 'question_id' and 'text'")
        return QuestionMessage(data["question_id"], data["text"], str(data.get("category", "")),
                               tuple(str(c) for c in data.get("candidates", ())),
                               float(data.get("listen_timeout_s", 8.0)))


@dataclass(frozen=True)
class AnswerMessage:
    """What the person answered (``/clarify/dialogue/answer``): text as heard, and its intent."""

    question_id: str
    text: str
    intent: str = ""  # one of agent.disambiguation.intents.INTENTS (the agent re-reads text)
    confidence: float = 1.0
    source: str = ""  # who answered: "voice", "keyboard", a node name

    def to_json(self) -> str:
        return json.dumps(asdict(self))

    @staticmethod
    def from_json(text: str) -> AnswerMessage:
        data = _loads(text, "answer")
        if not isinstance(data.get("question_id"), str) or not isinstance(data.get("text"), str):
            raise ContractError("answer: needs 'question_id' and 'text'")
        return AnswerMessage(data["question_id"], data["text"], str(data.get("intent", "")),
                             float(data.get("confidence", 1.0)), str(data.get("source", "")))


@dataclass(frozen=True)
class SegmentationLabels:
    """Which category each id of the segmentation image stands for (``/camera/segmentation/labels``).

    ``stamp_s`` equals the images' header stamp, so the agent pairs labels with their frame.
    """

    stamp_s: float
    labels: dict[int, str] = field(default_factory=dict)

    def to_json(self) -> str:
        return json.dumps({"stamp_s": self.stamp_s, "labels": {str(k): v for k, v in self.labels.items()}})

    @staticmethod
    def from_json(text: str) -> SegmentationLabels:
        data = _loads(text, "segmentation labels")
        try:
            return SegmentationLabels(float(data["stamp_s"]), {int(k): str(v) for k, v in data["labels"].items()})
        except (KeyError, TypeError, ValueError, AttributeError) as exc:
            raise ContractError("segmentation labels: needs 'stamp_s' and 'labels' {id: category}") from exc
