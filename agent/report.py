"""The run report (contract: docs/design.md, 'File formats'): what happened, in a JSON anyone can check,
and how it is built from a run.

``objects`` lists every scene object in the scene file's order with its start and end position
(metres, base frame), so a reader can verify which object ended where without trusting the rest.

Why the building is here too: the simulated run (:mod:`agent.simulation`), the ROS 2 agent and the
ROS 2 sim node all report, each knowing a different part of the truth (the simulator's ground
truth, the scene file's positions, the objects only); each row is written by one function below.
"""

from __future__ import annotations

import json
import logging
import os
from dataclasses import asdict, dataclass, field
from collections.abc import Iterable
from typing import TYPE_CHECKING, Annotated, Any, Literal

import numpy as np
from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, ValidationError

from bt.behaviours.context import RELEASE_STARTED, EventKind

from core.atomic_io import atomic_write_text
from core.errors import BadInputError
from core.inputs import read_input_text
from core.validation import flag, real_number, validate_document

if TYPE_CHECKING:
    from agent.runtime import RunOutcome
    from sim.scene import Scene


log = logging.getLogger(__name__)


@dataclass(frozen=True)
class QuestionEntry:
    text: str
    candidates: list[str]
    heard: str
    intent: str
    heard_by: str = ""  #: e.g. "microphone: vosk vosk-model-small-en-us-0.15, free pass"
    #: the candidates the question described (for which "yes" is the true answer): a reader can
    #: check the question against the scene, and against what the person meant
    about: list[str] = field(default_factory=list)


@dataclass(frozen=True)
class ObjectEntry:
    category: str
    start: list[float]
    end: list[float]


@dataclass(frozen=True)
class StepEntry:
    """One step of the task (one object put somewhere): what was picked, where it went, what was asked.

    ``questions`` are the texts of the questions about this step's object or container, in order.
    """

    object: str  # the category the step moves
    picked: str | None  # as in RunReport.picked: "objects[1] (banana)"
    placed_in: str | None
    questions: list[str] = field(default_factory=list)


@dataclass
class RunReport:
    success: bool
    error: str | None
    questions: list[QuestionEntry] = field(default_factory=list)
    resolved: dict[str, str] = field(default_factory=dict)  # category -> instance name the person chose
    picked: str | None = None  # the scene object picked, as it appears in objects: "objects[1] (banana)"
    placed_in: str | None = None  # the scene object it was dropped or placed in: "objects[2] (bowl)"
    objects: list[ObjectEntry] = field(default_factory=list)
    ticks: int = 0
    sim_time_s: float = 0.0
    wall_s: float = 0.0
    transcript: list[dict[str, Any]] = field(default_factory=list)
    events: list[dict[str, Any]] = field(default_factory=list)
    tree_status: dict[str, str] = field(default_factory=dict)  # node path ("0.1.0") -> its last status
    relations: str = "analytic"  # the relation models the questions came from: analytic or learned
    #: each disambiguation round: {category, chosen, belief, questions}; 1 - belief is the risk taken
    beliefs: list[dict[str, Any]] = field(default_factory=list)
    #: one entry per step of the task, in the order they were done (``picked``/``placed_in`` are the first's)
    steps: list[StepEntry] = field(default_factory=list)

    def to_json(self) -> str:
        return json.dumps(asdict(self), indent=2)

    def save(self, path: str | os.PathLike[str]) -> None:
        """Write the report atomically; it is checked against :class:`ReportFile` first (a report that
        breaks its own schema is a bug of ours: logged, and tests/test_schemas.py keeps the two in step)."""
        body = asdict(self)
        try:
            ReportFile.model_validate(body)
        except ValidationError as exc:  # a bug of ours; the run's result is still written, not lost
            log.error("the report breaks its schema (agent.report.ReportFile): %s", str(exc).splitlines()[0])
        atomic_write_text(path, json.dumps(body, indent=2) + "\n")


class ReportError(BadInputError, ValueError):
    """A report file that does not follow the format."""


class ReportModel(BaseModel):
    """A part of the report: unknown keys refused, nothing coerced, frozen."""

    model_config = ConfigDict(extra="forbid", frozen=True, validate_default=True)


_Number = Annotated[float, BeforeValidator(real_number), Field(allow_inf_nan=False)]
_Position = Annotated[list[_Number], Field(min_length=2, max_length=3)]
_Count = Annotated[int, Field(ge=0)]
_Seconds = Annotated[_Number, Field(ge=0.0)]


class QuestionRecord(ReportModel):
    text: str
    candidates: list[str]
    heard: str
    intent: str
    heard_by: str = ""
    about: list[str] = []


class ObjectRecord(ReportModel):
    category: str
    start: _Position
    end: _Position


class StepRecord(ReportModel):
    object: str
    picked: str | None
    placed_in: str | None
    questions: list[str] = []


class ReportFile(ReportModel):
    """The report's schema: what ``run --report`` writes and readers may rely on (docs/design.md, 'File formats')."""

    success: Annotated[bool, BeforeValidator(flag)]
    error: str | None
    questions: list[QuestionRecord]
    resolved: dict[str, str]
    picked: str | None
    placed_in: str | None
    objects: list[ObjectRecord]
    ticks: _Count
    sim_time_s: _Seconds
    wall_s: _Seconds
    transcript: list[dict[str, Any]] = []
    events: list[dict[str, Any]] = []
    tree_status: dict[str, str] = {}
    relations: Literal["analytic", "learned"] = "analytic"
    beliefs: list[dict[str, Any]] = []
    steps: list[StepRecord] = []


def load_report(path: str | os.PathLike[str]) -> ReportFile:
    """Read a report written by ``run --report`` (regular JSON file under 64 MiB, checked against the schema)."""
    text = read_input_text(path, "report", error=ReportError)
    try:
        data = json.loads(text)
    except (json.JSONDecodeError, RecursionError) as exc:
        where = f"line {exc.lineno}: " if isinstance(exc, json.JSONDecodeError) else ""
        raise ReportError(f"{os.fspath(path)}: {where}not JSON") from None
    return validate_document(ReportFile, data, os.fspath(path), ReportError)


# -- building a report ----------------------------------------------------------------------------


def report_from_outcome(outcome: RunOutcome, wall_s: float, picked: str | None = None, placed_in: str | None = None,
                        objects: list[ObjectEntry] | None = None, steps: list[StepEntry] | None = None) -> RunReport:
    """The run report of an outcome; what only the scene or ground truth knows is passed in."""
    return RunReport(
        success=outcome.success,
        error=outcome.error,
        questions=[QuestionEntry(r.text, list(r.candidates), r.heard, r.intent, r.heard_by, list(r.about))
                   for r in outcome.questions],
        resolved=outcome.resolved,
        picked=picked,
        placed_in=placed_in,
        objects=objects or [],
        ticks=outcome.ticks,
        sim_time_s=round(outcome.sim_time_s, 3),
        wall_s=round(wall_s, 3),
        transcript=transcript_rows(outcome.transcript),
        events=[{"t_s": round(e.at_s, 2), "kind": e.kind, **_jsonable(e.detail)} for e in outcome.events],
        tree_status=dict(outcome.statuses),
        relations=outcome.relations,
        beliefs=[r.to_dict() for r in outcome.resolutions],
        steps=steps or [],
    )


def report_in_scene(outcome: RunOutcome, wall_s: float, scene: Scene, start: dict[int, np.ndarray],
                    end: dict[int, np.ndarray] | None = None) -> RunReport:
    """The report of a run in ``scene``: which scene objects were picked and placed in, judged from the
    objects' positions at the ``start`` (by index), and every object's row when its ``end`` is known."""
    picked, placed_in = picked_and_placed(scene, outcome, start)
    return report_from_outcome(outcome, wall_s, picked=scene_object_label(scene, picked),
                               placed_in=scene_object_label(scene, placed_in), steps=task_steps(scene, outcome, start),
                               objects=None if end is None else object_entries(scene, start, end))


def objects_report(scene: Scene, start: dict[int, np.ndarray], end: dict[int, np.ndarray], sim_time_s: float,
                   wall_s: float) -> RunReport:
    """The report of a simulator that only served the robot (the ROS 2 sim node): where each object went."""
    return RunReport(success=True, error=None, objects=object_entries(scene, start, end),
                     sim_time_s=round(sim_time_s, 3), wall_s=round(wall_s, 3))


def failed_before_running(error: str | None, wall_s: float, transcript: Iterable[tuple[float, str, str]]) -> RunReport:
    """The report of a run that ended before the tree ran (no robot found, interrupted while connecting)."""
    return RunReport(success=False, error=error, wall_s=round(wall_s, 3), transcript=transcript_rows(transcript))


def transcript_rows(lines: Iterable[tuple[float, str, str]]) -> list[dict[str, Any]]:
    """The report's transcript: (clock seconds, speaker, text) lines as rows."""
    return [{"t_s": round(t, 2), "speaker": who, "text": text} for t, who, text in lines]


def object_entries(scene: Scene, start: dict[int, np.ndarray], end: dict[int, np.ndarray]) -> list[ObjectEntry]:
    """One row per scene object, in the scene's order: its start and end position (metres, base frame)."""
    return [ObjectEntry(o.category, [round(float(v), 4) for v in start[i]], [round(float(v), 4) for v in end[i]])
            for i, o in enumerate(scene.objects)]


def picked_and_placed(scene: Scene, outcome: RunOutcome, start: dict[int, np.ndarray]) -> tuple[int | None, int | None]:
    """Which scene objects (indices) were picked and released into, from the run's events and the
    objects' start positions: the first pick and the first release (a re-pick takes the same object)."""
    picked = placed_in = None
    for event in outcome.events:
        if event.kind == EventKind.PICK_STARTED and picked is None:
            picked = scene.index_at(np.asarray(event.detail["grasp_in_base"]), start, event.detail["object"])
        elif event.kind in RELEASE_STARTED and placed_in is None:
            poses = {i: p for i, p in start.items() if i != picked}
            placed_in = scene.index_at(np.asarray(event.detail["release_in_base"]), poses,
                                       event.detail["frame"])
    return picked, placed_in


def task_steps(scene: Scene, outcome: RunOutcome, start: dict[int, np.ndarray]) -> list[StepEntry]:
    """One entry per object category the run moved, in the order first picked: which scene object was
    picked, where it was released, and the questions of the rounds about its category or its container's.

    Why by category: a step of a learned task moves one category into one frame; a re-pick after a slip
    is the same step.
    """
    picks: dict[str, int | None] = {}
    releases: dict[str, tuple[int | None, str]] = {}
    for event in outcome.events:
        category = str(event.detail.get("object", ""))
        if event.kind == EventKind.PICK_STARTED and category not in picks:
            picks[category] = scene.index_at(np.asarray(event.detail["grasp_in_base"]), start, category)
        elif event.kind in RELEASE_STARTED and category not in releases:
            poses = {i: p for i, p in start.items() if i != picks.get(category)}
            releases[category] = (scene.index_at(np.asarray(event.detail["release_in_base"]), poses,
                                                 event.detail["frame"]), str(event.detail["frame"]))
    rounds = [(e.at_s, str(e.detail["category"])) for e in outcome.events if e.kind == EventKind.DISAMBIGUATION_STARTED]

    def about(at_s: float) -> str | None:
        earlier = [category for started, category in rounds if started <= at_s]
        return earlier[-1] if earlier else None

    steps = []
    for category, picked in picks.items():
        placed, frame = releases.get(category, (None, ""))
        mine = {category, frame}
        steps.append(StepEntry(category, scene_object_label(scene, picked), scene_object_label(scene, placed),
                               [q.text for q in outcome.questions if about(q.at_s) in mine]))
    return steps


def scene_object_label(scene: Scene, index: int | None) -> str | None:
    """A scene object as the report names it: ``objects[1] (banana)``."""
    return None if index is None else f"objects[{index}] ({scene.objects[index].category})"


def _jsonable(detail: dict[str, Any]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in detail.items():
        if isinstance(value, np.ndarray):
            value = value.tolist()
        if isinstance(value, list):
            value = [round(v, 4) if isinstance(v, float) else v for v in value]
        out[key] = value
    return out
