"""The scene file's schema (pydantic): what a scene may say, checked before anything starts.

Why a schema apart from :mod:`sim.scene`'s checks: the schema says what a *document* may hold
(keys, types, finite numbers in physical ranges), the same for every reader, and exports as JSON
Schema (``docs/scene.schema.json``) so editors check a scene as it is written. :mod:`sim.scene`
then checks what the *world* allows (on the table, no overlaps, reachable, seen by the camera).

Keys (metres and degrees, base frame; the person's position defines left and right)::

    objects:   [{category, position: [x, y], yaw: 0, intended: false}, ...]   1 to MAX_OBJECTS
    user:      {position: [x, y]}                                               optional
    events:    [{at_s: S | during_question: N | at_question: N, remove: INDEX}]  optional (agent.scenario)
"""

from __future__ import annotations

import difflib
from typing import Annotated

from pydantic import AfterValidator, BaseModel, BeforeValidator, ConfigDict, Field, model_validator

from core.validation import flag, integer, real_number, text
from core.workspace import DEFAULT_USER_POSITION_M
from sim.objects import CATEGORIES

# The value types (core.validation's checks, run before pydantic's own: no bool as a number, no 1 as true).
FiniteFloat = Annotated[float, BeforeValidator(real_number), Field(allow_inf_nan=False)]
StrictInteger = Annotated[int, BeforeValidator(integer)]
Text = Annotated[str, BeforeValidator(text), Field(max_length=200)]
Flag = Annotated[bool, BeforeValidator(flag)]

#: The moments an event may be tied to (agent.scenario.WHEN_KEYS; exactly one per event).
WHEN_KEYS = ("at_s", "during_question", "at_question")
#: The most objects a scene may have (the table holds about a dozen).
MAX_OBJECTS = 32
#: Coordinates further than this from the base are no scene of ours (metres).
MAX_COORDINATE_M = 5.0
#: The person may stand anywhere in the room, not in another one (metres).
MAX_USER_COORDINATE_M = 20.0


def normal_category(name: str) -> str:
    """``"Sports_Ball "`` -> ``"sports ball"``: how a category is written does not matter."""
    return name.strip().lower().replace("_", " ")


def _known_category(name: str) -> str:
    category = normal_category(name)
    if category not in CATEGORIES:
        guess = difflib.get_close_matches(category, list(CATEGORIES), n=1, cutoff=0.6)
        hint = f"; did you mean {guess[0]!r}?" if guess else ""
        raise ValueError(f"unknown category {name[:40]!r}{hint} (known: {', '.join(sorted(CATEGORIES))})")
    return category


class SceneModel(BaseModel):
    """A part of a scene file: unknown keys refused, nothing coerced, frozen."""

    model_config = ConfigDict(extra="forbid", frozen=True, validate_default=True)


Category = Annotated[Text, AfterValidator(_known_category),
                     Field(description="a COCO category (case and _ for space do not matter): "
                           + ", ".join(sorted(CATEGORIES)), examples=sorted(CATEGORIES))]
Coordinate = Annotated[FiniteFloat, Field(ge=-MAX_COORDINATE_M, le=MAX_COORDINATE_M,
                                          description="metres in the robot base frame")]
UserCoordinate = Annotated[FiniteFloat, Field(ge=-MAX_USER_COORDINATE_M, le=MAX_USER_COORDINATE_M)]
YawDeg = Annotated[FiniteFloat, Field(ge=-360.0, le=360.0, description="degrees about z, counter-clockwise")]


class ObjectSpec(SceneModel):
    """One object on the table."""

    category: Category
    position: tuple[Coordinate, Coordinate] = Field(description="[x, y] in metres, base frame")
    yaw: YawDeg = 0.0
    intended: Flag = Field(False, description="the instance a simulated person means")


class UserSpec(SceneModel):
    """Where the person stands; defines their left, right, front and behind."""

    position: tuple[UserCoordinate, UserCoordinate] = DEFAULT_USER_POSITION_M


class EventSpec(SceneModel):
    """The person takes ``objects[remove]`` away at one moment (agent.scenario): ``at_s`` clock seconds
    into the run, ``during_question`` N (while it is asked, then answers it) or ``at_question`` N
    (instead of answering it); questions count from 1."""

    at_s: Annotated[FiniteFloat, Field(ge=0.0, lt=1e6)] | None = None
    during_question: Annotated[StrictInteger, Field(ge=1, le=1000)] | None = None
    at_question: Annotated[StrictInteger, Field(ge=1, le=1000)] | None = None
    remove: Annotated[StrictInteger, Field(ge=0, lt=MAX_OBJECTS)]

    @model_validator(mode="after")
    def _one_moment(self) -> EventSpec:
        given = [k for k in WHEN_KEYS if getattr(self, k) is not None]
        if len(given) != 1:
            raise ValueError(f"expected exactly one of {', '.join(WHEN_KEYS)}, got "
                             f"{', '.join(given) if given else 'none'}")
        return self


class SceneFile(SceneModel):
    """A scene: objects on the table, where the person stands, what the person does (docs/design.md, 'File formats')."""

    objects: list[ObjectSpec] = Field(min_length=1, max_length=MAX_OBJECTS)
    user: UserSpec | None = None
    events: list[EventSpec] | None = Field(None, max_length=100)
