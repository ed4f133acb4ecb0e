"""The run report (contract: docs/design.md, 'File formats'): what happened, in a JSON anyone can check.

``objects`` lists every scene object in the scene file's order with its start and end position
(metres, base frame), so a reader can verify which object ended where without trusting the rest.
"""

from __future__ import annotations

import json
import logging
import os
from dataclasses import asdict, dataclass, field
from typing import Annotated, Any, Literal

from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, ValidationError

from core.atomic_io import atomic_write_text
from core.errors import BadInputError
from core.inputs import read_input_text
from core.validation import flag, real_number, validate_document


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
