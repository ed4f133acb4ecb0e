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

from core.conversation import LISTEN_TIMEOUT_S
from core.errors import BadInputError
from core.robot import GraspMissedError, ObjectSlippedError, SkillError, UnreachableError
from core.inputs import excerpt
from core.pose import Pose
from core.validation import flag, real_number
from core.validation import text as text_value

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
ROBOT_CLOCK = "/clarify/robot/clock"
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
STATUSES = (SUCCEEDED, ABORTED, CANCELED, REJECTED)
#: ``SkillResult.error`` kinds for the core.robot errors: the robot node sends the kind of the error its
#: skill raised (:func:`error_kind`), the agent raises the error of the kind it hears (:func:`skill_error`).
SKILL_ERRORS: dict[str, type[SkillError]] = {"unreachable": UnreachableError, "grasp_missed": GraspMissedError,
                                             "slipped": ObjectSlippedError, "skill": SkillError}
#: Every ``SkillResult.error`` kind: those above, and a goal refused because another runs or it is malformed.
ERROR_KINDS = (*SKILL_ERRORS, "busy", "invalid")


def error_kind(error: BaseException) -> str:
    """The ``SkillResult.error`` kind of a skill's error (``skill`` for any other)."""
    for kind, error_type in SKILL_ERRORS.items():
        if error_type is not SkillError and isinstance(error, error_type):
            return kind
    return "skill"


def skill_error(kind: str | None, reason: str) -> SkillError:
    """The core.robot error a ``SkillResult.error`` kind stands for (``SkillError`` for the others)."""
    return SKILL_ERRORS.get(kind or "", SkillError)(reason)


#: Caps on every string (characters): ids, short names, one human line, a sentence to say.
MAX_ID_CHARS = 64
MAX_NAME_CHARS = 64
MAX_REASON_CHARS = 500
MAX_TEXT_CHARS = 1000
#: At most this many candidates in a question and labels in a segmentation frame.
MAX_CANDIDATES = 32
MAX_LABELS = 256
#: Positions further than this from the base (metres, any axis) are no pose on a table.
MAX_POSITION_M = 10.0
#: How far a quaternion's norm may be from 1 (it is normalised after the check).
UNIT_QUATERNION_TOLERANCE = 1e-3
#: The longest listening timeout a question may carry (seconds, as ``--listen-timeout``).
MAX_LISTEN_TIMEOUT_S = 3600.0
#: Stamps and durations are seconds in [0, this]: a century, beyond any run.
MAX_SECONDS = 3.2e9


class ContractError(BadInputError, ValueError):
    """A message that does not follow docs/ros2.md (a malformed JSON payload)."""


def _loads(text: str, what: str) -> dict[str, Any]:
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise ContractError(f"{what}: not JSON ({exc.msg} at {exc.pos})") from exc
    except RecursionError as exc:
        raise ContractError(f"{what}: nested too deeply") from exc
    if not isinstance(data, dict):
        raise ContractError(f"{what}: expected a JSON object, got {type(data).__name__}")
    return data


_MISSING = object()


class _Fields:
    """One payload's fields, each read with its type, range and size checked (a :class:`ContractError` names it)."""

    def __init__(self, data: Any, what: str) -> None:
        if not isinstance(data, dict):
            raise ContractError(f"{what}: expected a JSON object, got {type(data).__name__}")
        self.data, self.what = data, what

    def _get(self, key: str, default: Any) -> Any:
        if key in self.data:
            return self.data[key]
        if default is _MISSING:
            raise ContractError(f"{self.what}: needs {key!r}")
        return default

    def _check(self, key: str, check: Any, value: Any) -> Any:
        try:
            return check(value)
        except ValueError as exc:
            raise ContractError(f"{self.what}: {key}: {exc}") from None

    def text(self, key: str, max_chars: int, default: Any = _MISSING, *, nonempty: bool = False) -> str:
        value = self._check(key, text_value, self._get(key, default))
        if len(value) > max_chars or (nonempty and not value):
            raise ContractError(f"{self.what}: {key}: expected {'non-empty ' if nonempty else ''}text of at most "
                                f"{max_chars} characters, got {len(value)}")
        return str(value)

    def optional_text(self, key: str, max_chars: int) -> str | None:
        return None if self.data.get(key) is None else self.text(key, max_chars, nonempty=True)

    def number(self, key: str, low: float, high: float, default: Any = _MISSING) -> float:
        value = self._check(key, real_number, self._get(key, default))
        if not low <= value <= high:
            raise ContractError(f"{self.what}: {key}: expected a number in [{low:g}, {high:g}], got {value:g}")
        return float(value)

    def flag(self, key: str) -> bool:
        return bool(self._check(key, flag, self._get(key, _MISSING)))

    def choice(self, key: str, choices: tuple[str | None, ...], default: Any = _MISSING) -> Any:
        value = self._get(key, default)
        if value not in choices:
            shown = ", ".join("null" if v is None else v for v in choices)
            raise ContractError(f"{self.what}: {key}: expected one of {shown}, got {excerpt(value)}")
        return value

    def items(self, key: str, max_items: int, default: Any = _MISSING) -> list[Any]:
        value = self._get(key, default)
        if not isinstance(value, list | tuple) or len(value) > max_items:
            raise ContractError(f"{self.what}: {key}: expected a list of at most {max_items} items")
        return list(value)


def pose_to_dict(pose: Pose) -> dict[str, list[float]]:
    """A base-frame pose as JSON: ``position`` in metres, ``orientation`` as x, y, z, w."""
    return {"position": [float(v) for v in pose.position], "orientation": [float(v) for v in pose.orientation]}


def pose_from_dict(data: Any, what: str) -> Pose:
    """A pose of finite numbers within :data:`MAX_POSITION_M` and a unit quaternion (normalised)."""
    fields = _Fields(data, what)
    try:
        position = [real_number(v) for v in fields.items("position", 3)]
        orientation = [real_number(v) for v in fields.items("orientation", 4)]
    except ValueError as exc:
        raise ContractError(f"{what}: a pose is 3 finite position values and 4 orientation values ({exc})") from None
    if len(position) != 3 or len(orientation) != 4:
        raise ContractError(f"{what}: a pose needs 3 position values [x, y, z] and 4 orientation values [x, y, z, w]")
    if max(abs(v) for v in position) > MAX_POSITION_M:
        raise ContractError(f"{what}: a position more than {MAX_POSITION_M:g} m from the base")
    q = np.asarray(orientation, dtype=float)
    with np.errstate(over="ignore", invalid="ignore"):
        norm = float(np.sqrt(np.sum(q * q)))
    if not abs(norm - 1.0) <= UNIT_QUATERNION_TOLERANCE:
        raise ContractError(f"{what}: the orientation must be a unit quaternion (norm {norm:.4g})")
    return Pose(np.asarray(position, dtype=float), q / norm)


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
        fields = _Fields(_loads(text, "skill goal"), "skill goal")
        goal_id = fields.text("goal_id", MAX_ID_CHARS, nonempty=True)
        fields.what = f"skill goal {goal_id}"
        skill = fields.choice("skill", SKILLS)
        data = fields.data
        pose = None if data.get("pose") is None else pose_from_dict(data["pose"], f"skill goal {goal_id}: pose")
        if skill in ("pick", "place", "drop") and pose is None:
            raise ContractError(f"skill goal {goal_id}: {skill} needs a 'pose'")
        hint = data.get("release_hint")
        return SkillGoal(goal_id, skill, pose,
                         None if hint is None else pose_from_dict(hint, f"skill goal {goal_id}: release_hint"))


def cancel_json(goal_id: str) -> str:
    """The payload of ``/clarify/skill/cancel``."""
    return json.dumps({"goal_id": goal_id})


def cancelled_goal_id(text: str) -> str:
    return _Fields(_loads(text, "cancel"), "cancel").text("goal_id", MAX_ID_CHARS, nonempty=True)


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
        f = _Fields(data, what)
        return RobotState(f.number("stamp_s", 0.0, MAX_SECONDS), f.flag("gripper_open"), f.flag("holding"),
                          f.flag("occludes_camera"), f.optional_text("busy_goal", MAX_ID_CHARS))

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
        f = _Fields(_loads(text, "skill result"), "skill result")
        goal_id = f.text("goal_id", MAX_ID_CHARS, nonempty=True)
        f.what = f"skill result {goal_id}"
        status = f.choice("status", STATUSES)
        error = f.choice("error", (None,) if status == SUCCEEDED else ERROR_KINDS, None if status == SUCCEEDED else "skill")
        state = f.data.get("state")
        return SkillResult(goal_id, status, error, f.text("reason", MAX_REASON_CHARS, ""),
                           None if state is None else RobotState.from_dict(state, f"skill result {goal_id}: state"),
                           f.number("duration_s", 0.0, MAX_SECONDS, 0.0), f.number("wall_s", 0.0, MAX_SECONDS, 0.0))


@dataclass(frozen=True)
class QuestionMessage:
    """A question for whoever answers (``/clarify/dialogue/question``)."""

    question_id: str
    text: str
    category: str
    candidates: tuple[str, ...] = ()
    listen_timeout_s: float = LISTEN_TIMEOUT_S

    def to_json(self) -> str:
        return json.dumps({**asdict(self), "candidates": list(self.candidates)})

    @staticmethod
    def from_json(text: str) -> QuestionMessage:
        f = _Fields(_loads(text, "question"), "question")
        question_id = f.text("question_id", MAX_ID_CHARS, nonempty=True)
        candidates = []
        for k, name in enumerate(f.items("candidates", MAX_CANDIDATES, [])):
            candidates.append(_Fields({"name": name}, f"question: candidates[{k}]").text("name", MAX_NAME_CHARS))
        timeout_s = f.number("listen_timeout_s", 0.0, MAX_LISTEN_TIMEOUT_S, LISTEN_TIMEOUT_S)
        if timeout_s <= 0:
            raise ContractError("question: listen_timeout_s: expected a positive number of seconds")
        return QuestionMessage(question_id, f.text("text", MAX_TEXT_CHARS, nonempty=True),
                               f.text("category", MAX_NAME_CHARS, ""), tuple(candidates), timeout_s)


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
        f = _Fields(_loads(text, "answer"), "answer")
        return AnswerMessage(f.text("question_id", MAX_ID_CHARS, nonempty=True), f.text("text", MAX_TEXT_CHARS),
                             f.text("intent", MAX_NAME_CHARS, ""), f.number("confidence", 0.0, 1.0, 1.0),
                             f.text("source", MAX_NAME_CHARS, ""))


def say_json(text: str) -> str:
    """The payload of ``/clarify/dialogue/say``: a sentence needing no answer (cut to :data:`MAX_TEXT_CHARS`)."""
    return json.dumps({"text": text[:MAX_TEXT_CHARS]})


def said_text(text: str) -> str:
    return _Fields(_loads(text, "say"), "say").text("text", MAX_TEXT_CHARS, nonempty=True)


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
        f = _Fields(_loads(text, "segmentation labels"), "segmentation labels")
        stamp_s = f.number("stamp_s", 0.0, MAX_SECONDS)
        raw = f._get("labels", _MISSING)
        if not isinstance(raw, dict) or len(raw) > MAX_LABELS:
            raise ContractError(f"segmentation labels: labels: expected {{id: category}} with at most {MAX_LABELS} ids")
        labels: dict[int, str] = {}
        for key, category in raw.items():
            if not (isinstance(key, str) and key.isdigit() and len(key) <= 9):
                raise ContractError(f"segmentation labels: labels: expected an id of at most 9 digits, got {excerpt(key)}")
            labels[int(key)] = _Fields({"category": category}, f"segmentation labels: labels[{key}]").text(
                "category", MAX_NAME_CHARS, nonempty=True)
        return SegmentationLabels(stamp_s, labels)


@dataclass(frozen=True)
class RobotClock:
    """The robot's clock, signed (``/clarify/robot/clock``): the ``/clock`` an agent may trust.

    ``/clock`` (``rosgraph_msgs/Clock``) cannot carry a signature, so the robot node sends the
    same time here as well; the agent follows this one, from the robot it connected to only.
    """

    stamp_s: float  # the robot node's clock, seconds

    def to_json(self) -> str:
        return json.dumps({"stamp_s": self.stamp_s})

    @staticmethod
    def from_json(text: str) -> RobotClock:
        return RobotClock(_Fields(_loads(text, "robot clock"), "robot clock").number("stamp_s", 0.0, MAX_SECONDS))
