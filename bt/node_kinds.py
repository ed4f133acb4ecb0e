"""The vocabulary of tree nodes: every node kind, named once, with its role and the parameters it needs.

Why one table: the tree file, the builder, the exports, the renderings and the learner all switch
on a node's kind; with the names written out in each, a new kind (or a typo) would reach some of
them and miss others. Here each kind is a :class:`NodeKind` (a ``str`` enum, so it is written to
and read from the tree YAML as the same plain string, ``type: pick``), and :data:`NODE_KINDS`
says what it is (:class:`Role`) and which parameters a node of that kind must carry.

Roles: a *composite* has children (our Sequences and Fallbacks are reactive, py_trees
``memory=False``); a *condition* answers at once and never changes the world; an *action*
starts long work (a skill, a dialogue) and is RUNNING while it runs.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum


class NodeKind(StrEnum):
    """A node's ``type`` in the tree file."""

    SEQUENCE = "sequence"
    FALLBACK = "fallback"
    SCENE_CLEAR = "scene_clear"
    DISAMBIGUATE = "disambiguate"
    GRIPPER_OPEN = "gripper_open"
    OPEN_GRIPPER = "open_gripper"
    IN_GRIPPER = "in_gripper"
    OBJECT_ROUGHLY_AT = "object_roughly_at"
    PICK = "pick"
    PLACE = "place"
    DROP = "drop"


class Role(StrEnum):
    """What a node does in a tree (shapes in renderings, Action/Condition in BT.CPP)."""

    COMPOSITE = "composite"
    CONDITION = "condition"
    ACTION = "action"


@dataclass(frozen=True)
class KindInfo:
    """A kind's role and the parameters a node of it must have (in this order in the file)."""

    role: Role
    params: tuple[str, ...] = ()


#: Every node kind: its role and required parameters.
NODE_KINDS: dict[NodeKind, KindInfo] = {
    NodeKind.SEQUENCE: KindInfo(Role.COMPOSITE),
    NodeKind.FALLBACK: KindInfo(Role.COMPOSITE),
    NodeKind.SCENE_CLEAR: KindInfo(Role.CONDITION),
    NodeKind.DISAMBIGUATE: KindInfo(Role.ACTION),
    NodeKind.GRIPPER_OPEN: KindInfo(Role.CONDITION),
    NodeKind.OPEN_GRIPPER: KindInfo(Role.ACTION),
    NodeKind.IN_GRIPPER: KindInfo(Role.CONDITION, ("object",)),  # object "none": the gripper holds nothing
    NodeKind.OBJECT_ROUGHLY_AT: KindInfo(Role.CONDITION, ("object", "frame", "position", "tolerance_m", "shape")),
    NodeKind.PICK: KindInfo(Role.ACTION, ("object", "position", "orientation")),
    NodeKind.PLACE: KindInfo(Role.ACTION, ("object", "frame", "position", "orientation")),
    NodeKind.DROP: KindInfo(Role.ACTION, ("object", "frame", "position", "orientation")),
}

#: The actions that put the held object down somewhere (they carry a reference frame and a pose).
RELEASES: tuple[NodeKind, ...] = (NodeKind.PLACE, NodeKind.DROP)


def kinds_with(role: Role) -> tuple[NodeKind, ...]:
    """The kinds of one role, in table order."""
    return tuple(kind for kind, info in NODE_KINDS.items() if info.role is role)


__all__ = ["NodeKind", "Role", "KindInfo", "NODE_KINDS", "RELEASES", "kinds_with"]
