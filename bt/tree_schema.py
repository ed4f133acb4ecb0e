"""The tree file's schema (pydantic): every node kind with exactly its parameters, checked on load.

Why: a tree file is edited by people and exported to other tools; unchecked, a pick position
given as a string, an all-zero orientation or a negative tolerance would surface as a crash after
the simulator had started, and an unknown parameter would be silently ignored. Each node kind is one model
(``type`` picks it: a discriminated union), with finite numbers in physical ranges; the models
export as ``docs/tree.schema.json`` for editors.

Format (``format: clarify-bt-tree/1``; ``children`` only on ``sequence`` and ``fallback``)::

    root: {type: sequence, children: [{type: fallback, children: [{type: scene_clear}, ...]}, ...]}
"""

from __future__ import annotations

from typing import Annotated, Literal, Union

from pydantic import AfterValidator, BaseModel, BeforeValidator, ConfigDict, Field

from core.validation import MAX_NAME_CHARS, MAX_OFFSET_M, frame_name, real_number, text, unit_quaternion

FORMAT = "clarify-bt-tree/1"
#: A composite's most children (learned trees have a handful).
MAX_CHILDREN = 256


def _quaternion(value: tuple[float, float, float, float]) -> tuple[float, float, float, float]:
    unit_quaternion(value)
    return value


class TreeModel(BaseModel):
    """A part of a tree file: unknown keys refused, nothing coerced, frozen."""

    model_config = ConfigDict(extra="forbid", frozen=True, validate_default=True)


# The value types (core.validation's checks, run before pydantic's own: no string as a number).
FiniteFloat = Annotated[float, BeforeValidator(real_number), Field(allow_inf_nan=False)]
Text = Annotated[str, BeforeValidator(text), Field(max_length=200)]
Name = Annotated[Text, AfterValidator(frame_name), Field(max_length=MAX_NAME_CHARS)]
Offset = Annotated[FiniteFloat, Field(ge=-MAX_OFFSET_M, le=MAX_OFFSET_M)]
Position = Annotated[tuple[Offset, Offset, Offset],
                     Field(description="[x, y, z] in metres in the node's frame")]
Orientation = Annotated[tuple[FiniteFloat, FiniteFloat, FiniteFloat, FiniteFloat], AfterValidator(_quaternion),
                        Field(description="[x, y, z, w] unit quaternion of the end effector")]
Tolerance = Annotated[FiniteFloat, Field(gt=0.0, le=1.0, description="radius in metres")]


class SequenceNode(TreeModel):
    """Ticks its children in order (reactive: memory=False); fails at the first failure."""

    type: Literal["sequence"]
    children: list[Node] = Field(min_length=1, max_length=MAX_CHILDREN)


class FallbackNode(TreeModel):
    """Ticks its children in order; succeeds at the first success."""

    type: Literal["fallback"]
    children: list[Node] = Field(min_length=1, max_length=MAX_CHILDREN)


class SceneClearNode(TreeModel):
    type: Literal["scene_clear"]


class DisambiguateNode(TreeModel):
    type: Literal["disambiguate"]


class GripperOpenNode(TreeModel):
    type: Literal["gripper_open"]


class OpenGripperNode(TreeModel):
    type: Literal["open_gripper"]


class InGripperNode(TreeModel):
    """``object: none`` means the gripper holds nothing."""

    type: Literal["in_gripper"]
    object: Name


class ObjectRoughlyAtNode(TreeModel):
    type: Literal["object_roughly_at"]
    object: Name
    frame: Name
    position: Position
    tolerance_m: Tolerance
    shape: Literal["sphere", "cylinder"]


class PickNode(TreeModel):
    type: Literal["pick"]
    object: Name
    position: Position
    orientation: Orientation


class PlaceNode(TreeModel):
    type: Literal["place"]
    object: Name
    frame: Name
    position: Position
    orientation: Orientation


class DropNode(TreeModel):
    type: Literal["drop"]
    object: Name
    frame: Name
    position: Position
    orientation: Orientation


Node = Annotated[
    Union[SequenceNode, FallbackNode, SceneClearNode, DisambiguateNode, GripperOpenNode, OpenGripperNode,
          InGripperNode, ObjectRoughlyAtNode, PickNode, PlaceNode, DropNode],
    Field(discriminator="type"),
]

SequenceNode.model_rebuild()
FallbackNode.model_rebuild()


class TreeFile(TreeModel):
    """A learned tree as ``clarify-bt learn`` saves it."""

    format: Literal["clarify-bt-tree/1"]
    root: Node


class NodeDocument(TreeModel):
    """One node on its own (``NodeSpec.from_dict``)."""

    node: Node
