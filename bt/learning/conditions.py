"""Symbolic conditions and actions: what the planner reasons with and the world model ticks.

Why symbolic: backchaining needs to know which action achieves which condition and which it
undoes, and the planner checks its tree by ticking it on a world of tokens, with no robot or
geometry. A location is the learned target itself (object, frame, position), so "banana roughly
at the bowl target" holds exactly when the last drop of the banana was that drop.

Pre/post-conditions (the paper's):

    open_gripper            ()                        -> gripper open, in gripper none
    pick  o                 gripper open              -> o in gripper
    place/drop o at t in f  o in gripper (+ learned)  -> gripper open, in gripper none, o roughly at t in f
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

from bt.node_kinds import NodeKind
from bt.tree_spec import NodeSpec

Vec3 = tuple[float, float, float]
Quat = tuple[float, float, float, float]


@dataclass(frozen=True)
class SymbolicGripperOpen:
    def label(self) -> str:
        return "gripper open?"

    def to_spec(self) -> NodeSpec:
        return NodeSpec(NodeKind.GRIPPER_OPEN)


@dataclass(frozen=True)
class SymbolicInGripper:
    """``object`` held; ``"none"``: the gripper holds nothing."""

    object: str

    def label(self) -> str:
        return f"in gripper {self.object}?"

    def to_spec(self) -> NodeSpec:
        return NodeSpec(NodeKind.IN_GRIPPER, {"object": self.object})


@dataclass(frozen=True)
class ObjectAt:
    """``object`` roughly at ``position`` (metres, in ``frame``) within ``tolerance_m``."""

    object: str
    frame: str
    position: Vec3
    tolerance_m: float
    shape: str  # "sphere" (place) or "cylinder" (drop)

    def label(self) -> str:
        x, y, z = self.position
        return f"{self.object} roughly at ({x:.3f}, {y:.3f}, {z:.3f}) ± {self.tolerance_m:.2f} in {self.frame}?"

    def to_spec(self) -> NodeSpec:
        return NodeSpec(
            NodeKind.OBJECT_ROUGHLY_AT,
            {
                "object": self.object,
                "frame": self.frame,
                "position": [float(v) for v in self.position],
                "tolerance_m": float(self.tolerance_m),
                "shape": self.shape,
            },
        )


Condition = SymbolicGripperOpen | SymbolicInGripper | ObjectAt


@dataclass(frozen=True)
class SymbolicOpenGripper:
    def label(self) -> str:
        return "open gripper"

    @property
    def preconditions(self) -> tuple[Condition, ...]:
        return ()

    @property
    def postconditions(self) -> tuple[Condition, ...]:
        return (SymbolicGripperOpen(), SymbolicInGripper("none"))

    def to_spec(self) -> NodeSpec:
        return NodeSpec(NodeKind.OPEN_GRIPPER)


@dataclass(frozen=True)
class SymbolicPick:
    """Grasp ``object`` with the end effector at ``position``/``orientation`` in the object's frame."""

    object: str
    position: Vec3
    orientation: Quat

    def label(self) -> str:
        return f"pick {self.object}"

    @property
    def preconditions(self) -> tuple[Condition, ...]:
        return (SymbolicGripperOpen(),)

    @property
    def postconditions(self) -> tuple[Condition, ...]:
        return (SymbolicInGripper(self.object),)

    def to_spec(self) -> NodeSpec:
        return NodeSpec(
            NodeKind.PICK,
            {"object": self.object, "position": list(self.position), "orientation": list(self.orientation)},
        )


@dataclass(frozen=True)
class Release:
    """A place or a drop (``kind``) of the held ``object`` at ``target``; ``extra_pre`` learned from demos."""

    kind: NodeKind  # one of bt.node_kinds.RELEASES
    target: ObjectAt
    orientation: Quat
    extra_pre: tuple[Condition, ...] = field(default=())

    @property
    def object(self) -> str:
        return self.target.object

    def label(self) -> str:
        x, y, z = self.target.position
        return f"{self.kind} {self.object} at ({x:.3f}, {y:.3f}, {z:.3f}) in {self.target.frame}"

    @property
    def preconditions(self) -> tuple[Condition, ...]:
        return (SymbolicInGripper(self.object), *self.extra_pre)

    @property
    def postconditions(self) -> tuple[Condition, ...]:
        return (self.target, SymbolicGripperOpen(), SymbolicInGripper("none"))

    def with_extra_pre(self, extra: tuple[Condition, ...]) -> Release:
        return replace(self, extra_pre=extra)

    def to_spec(self) -> NodeSpec:
        t = self.target
        return NodeSpec(
            self.kind,
            {
                "object": t.object,
                "frame": t.frame,
                "position": [float(v) for v in t.position],
                "orientation": list(self.orientation),
            },
        )


Action = SymbolicOpenGripper | SymbolicPick | Release


@dataclass(frozen=True)
class WorldState:
    """The symbolic world: gripper, held object, and each object's last learned location (or none)."""

    gripper_open: bool = True
    holding: str | None = None
    locations: tuple[tuple[str, ObjectAt], ...] = ()

    def location(self, obj: str) -> ObjectAt | None:
        return dict(self.locations).get(obj)

    def with_location(self, obj: str, where: ObjectAt | None) -> WorldState:
        locs = {k: v for k, v in self.locations if k != obj}
        if where is not None:
            locs[obj] = where
        return replace(self, locations=tuple(sorted(locs.items())))


def holds(condition: Condition, state: WorldState) -> bool:
    if isinstance(condition, SymbolicGripperOpen):
        return state.gripper_open
    if isinstance(condition, SymbolicInGripper):
        return state.holding is None if condition.object == "none" else state.holding == condition.object
    return state.location(condition.object) == condition


def applicable(action: Action, state: WorldState) -> bool:
    return all(holds(c, state) for c in action.preconditions)


def apply(action: Action, state: WorldState) -> WorldState:
    """The state after ``action`` (its preconditions are assumed to hold)."""
    if isinstance(action, SymbolicOpenGripper):
        # Opening releases whatever is held, somewhere no learned target names.
        dropped = state.with_location(state.holding, None) if state.holding else state
        return replace(dropped, gripper_open=True, holding=None)
    if isinstance(action, SymbolicPick):
        return replace(state.with_location(action.object, None), gripper_open=False, holding=action.object)
    return replace(state.with_location(action.object, action.target), gripper_open=True, holding=None)


def undoes(action: Action, condition: Condition) -> bool:
    """Whether ``action`` can make ``condition`` false (the planner's conflict test)."""
    if isinstance(action, SymbolicOpenGripper):
        return isinstance(condition, SymbolicInGripper) and condition.object != "none"
    if isinstance(action, SymbolicPick):
        if isinstance(condition, SymbolicGripperOpen):
            return True
        if isinstance(condition, SymbolicInGripper):
            return condition.object != action.object
        return condition.object == action.object
    if isinstance(condition, SymbolicInGripper):
        return condition.object == action.object
    return isinstance(condition, ObjectAt) and condition.object == action.object and condition != action.target
