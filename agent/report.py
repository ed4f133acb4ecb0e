"""The run report (DESIGN.md, contract): what happened, in a JSON anyone can check.

``objects`` lists every scene object in the scene file's order with its start and end position
(metres, base frame), so a reader can verify which object ended where without trusting the rest.
"""

from __future__ import annotations

import json
import os
from dataclasses import asdict, dataclass, field
from typing import Any

from core.atomic_io import atomic_write_text


@dataclass(frozen=True)
class QuestionEntry:
    text: str
    candidates: list[str]
    heard: str
    intent: str
    heard_by: str = ""  #: e.g. "microphone: vosk vosk-model-small-en-us-0.15, free pass"


@dataclass(frozen=True)
class ObjectEntry:
    category: str
    start: list[float]
    end: list[float]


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

    def to_json(self) -> str:
        return json.dumps(asdict(self), indent=2)

    def save(self, path: str | os.PathLike[str]) -> None:
        atomic_write_text(path, self.to_json() + "\n")
