"""Demonstrations in the paper's on-disk format: load with validation, write atomically.

Layout of a task folder::

    info.yaml            frames: [banana, bowl, abb_yumi_base_link]; default_frame: abb_yumi_base_link
    demo1/data_1.yaml    type: pick|place|drop; vec_pos: {frame: [x, y, z]}; vec_quat: {frame: [x, y, z, w]}
    demo1/data_2.yaml    ...

Positions are the end effector's in metres, quaternions in ROS order (x, y, z, w); a gripper
pointing down is a half turn about x, ``[1, 0, 0, 0]`` up to yaw.
"""

from __future__ import annotations

import os
import re
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypeVar

import numpy as np
import yaml

from core.atomic_io import atomic_write_text
from core.errors import BadInputError
from core.inputs import excerpt
from core.pose import Pose
from core.safe_yaml import load_yaml_file
from core.validation import (MAX_NAME_CHARS, frame_name, integer, offset_m, one_line, path_text, real_number,
                             unit_quaternion, unknown_key)

T = TypeVar("T")

ACTION_TYPES = ("pick", "place", "drop")
_DEMO_DIR = re.compile(r"^demo(\d+)$")
_DATA_FILE = re.compile(r"^data_(\d+)\.yaml$")


class DemonstrationError(BadInputError, ValueError):
    """A demonstration folder or file that does not follow the format; the message names it."""


@dataclass(frozen=True)
class DemonstratedAction:
    """One pick/place/drop: the end-effector pose expressed in every candidate frame."""

    type: str
    pose_in_frame: dict[str, Pose]
    source: str = ""  # the file it came from, for error messages

    def position(self, frame: str) -> np.ndarray:
        return self.pose_in_frame[frame].position


@dataclass(frozen=True)
class Demonstration:
    name: str
    actions: tuple[DemonstratedAction, ...]


@dataclass(frozen=True)
class DemonstrationSet:
    frames: tuple[str, ...]
    default_frame: str
    demonstrations: tuple[Demonstration, ...]
    root: str = ""


#: The most demonstrations, actions per demonstration and frames a folder may have.
MAX_DEMONSTRATIONS = 1000
MAX_ACTIONS = 100
MAX_FRAMES = 64


# -- the two documents, checked by plain code ---------------------------------------------------
# Why no schema library: the format is two small mappings, and core stands on stdlib, numpy and
# PyYAML only. The messages are the other formats' (core.validation): ``FILE: PATH: expected …`` for
# the first problem in the document's own order, a missing key after the keys that are there.

Loc = tuple[int | str, ...]
Check = Callable[[object, Loc], Any]


class _DocumentError(Exception):
    """Where in a document ("" when the message says it) and what was expected; one DemonstrationError."""

    def __init__(self, where: str, message: str) -> None:
        super().__init__(f"{where}: {message}" if where else message)


def _at(loc: Loc) -> str:
    return path_text(loc) or "top level"


def _checked(check: Callable[[object], T], value: object, loc: Loc) -> T:
    try:
        return check(value)
    except ValueError as exc:
        raise _DocumentError(_at(loc), str(exc)) from None


def _sized(value: list[Any] | dict[Any, Any], loc: Loc, kind: str, low: int, high: int) -> None:
    if len(value) < low:
        items = "item" if low == 1 else "items"
        raise _DocumentError(_at(loc), f"{kind} should have at least {low} {items}, not {len(value)}, got {excerpt(value)}")
    if len(value) > high:
        raise _DocumentError(_at(loc), f"{kind} should have at most {high} items, not {len(value)}, got {excerpt(value)}")


def _mapping(data: object, loc: Loc, fields: Mapping[str, Check], required: tuple[str, ...]) -> dict[str, Any]:
    """The checked values of a mapping that may hold only the keys of ``fields``, and must hold ``required``."""
    if not isinstance(data, dict):
        raise _DocumentError(_at(loc), f"expected a mapping, got {excerpt(data)}")
    values: dict[str, Any] = {}
    for key, value in data.items():
        if not isinstance(key, str) or key not in fields:
            raise _DocumentError(path_text(loc), unknown_key(key, list(fields)))
        values[key] = fields[key](value, (*loc, key))
    for key in required:
        if key not in data:
            raise _DocumentError(_at(loc), f"missing key {key!r}")
    return values


def _name(value: object, loc: Loc) -> str:
    return _checked(frame_name, value, loc)


def _optional(check: Check) -> Check:
    return lambda value, loc: None if value is None else check(value, loc)


def _names(value: object, loc: Loc) -> tuple[str, ...]:
    if not isinstance(value, list):
        raise _DocumentError(_at(loc), f"expected a list, got {excerpt(value)}")
    _sized(value, loc, "list", 1, MAX_FRAMES)
    return tuple(_name(item, (*loc, k)) for k, item in enumerate(value))


def _count(value: object, loc: Loc) -> int:
    count = _checked(integer, value, loc)
    if count < 1:
        raise _DocumentError(_at(loc), f"expected greater than or equal to 1, got {count}")
    if count > MAX_DEMONSTRATIONS:
        raise _DocumentError(_at(loc), f"expected less than or equal to {MAX_DEMONSTRATIONS}, got {count}")
    return count


def _action_type(value: object, loc: Loc) -> str:
    if not isinstance(value, str) or value not in ACTION_TYPES:
        raise _DocumentError(_at(loc), f"expected 'pick', 'place' or 'drop', got {excerpt(value)}")
    return value


def _vectors(size: int, number: Callable[[object], float]) -> Check:
    """A mapping frame name -> ``size`` numbers checked by ``number`` (a position, or a quaternion)."""

    def vector(value: object, loc: Loc) -> tuple[float, ...]:
        if not isinstance(value, list | tuple):
            raise _DocumentError(_at(loc), f"expected a list, got {excerpt(value)}")
        if len(value) > size:
            raise _DocumentError(_at(loc), f"tuple should have at most {size} items, not {len(value)}, got {excerpt(value)}")
        if len(value) < size:
            raise _DocumentError(_at(loc), f"too few items (item [{len(value)}] is missing)")
        return tuple(_checked(number, item, (*loc, k)) for k, item in enumerate(value))

    def vectors(value: object, loc: Loc) -> dict[str, tuple[float, ...]]:
        if not isinstance(value, dict):
            raise _DocumentError(_at(loc), f"expected a mapping, got {excerpt(value)}")
        _sized(value, loc, "dictionary", 0, MAX_FRAMES)
        checked: dict[str, tuple[float, ...]] = {}
        for frame, given in value.items():
            try:
                frame_name(frame)
            except ValueError:
                raise _DocumentError(_at(loc), f"{excerpt(frame)} is not a frame name (expected text of 1 to "
                                         f"{MAX_NAME_CHARS} characters, no line break)") from None
            checked[frame] = vector(given, (*loc, frame))
        return checked

    return vectors


@dataclass(frozen=True)
class InfoFile:
    """``info.yaml``: the candidate frames; ``demonstrations`` (written by clarify-bt) is how many demoN
    folders belong to the set, so a folder mixed from two recordings is refused."""

    frames: tuple[str, ...]
    default_frame: str | None = None
    demonstrations: int | None = None

    @staticmethod
    def check(data: object) -> InfoFile:
        return InfoFile(**_mapping(data, (), {"frames": _names, "default_frame": _optional(_name),
                                              "demonstrations": _optional(_count)}, ("frames",)))


@dataclass(frozen=True)
class ActionFile:
    """``demoN/data_K.yaml``: one action, the end effector in every frame (metres; x, y, z, w)."""

    type: str
    vec_pos: dict[str, tuple[float, ...]]
    vec_quat: dict[str, tuple[float, ...]]

    @staticmethod
    def check(data: object) -> ActionFile:
        return ActionFile(**_mapping(data, (), {"type": _action_type, "vec_pos": _vectors(3, offset_m),
                                                "vec_quat": _vectors(4, real_number)}, ("type", "vec_pos", "vec_quat")))


def _read_yaml(path: Path, check: Callable[[object], T]) -> T:
    data = load_yaml_file(path, "demonstration", DemonstrationError)
    if data is None:
        raise DemonstrationError(f"{path}: the document is empty; expected a mapping")
    try:
        return check(data)
    except _DocumentError as exc:
        raise DemonstrationError(one_line(f"{path}: {exc}")) from None


def load_action(path: Path, frames: Iterable[str]) -> DemonstratedAction:
    data = _read_yaml(path, ActionFile.check)
    wanted = list(frames)
    poses: dict[str, Pose] = {}
    for field_name, given in (("vec_pos", data.vec_pos), ("vec_quat", data.vec_quat)):
        missing = [f for f in wanted if f not in given]
        if missing:
            raise DemonstrationError(f"{path}: {field_name}: frame {missing[0]!r} of info.yaml is missing")
        extra = [f for f in given if f not in wanted]
        if extra:
            raise DemonstrationError(f"{path}: {field_name}: {excerpt(extra[0])} is a frame info.yaml does not list "
                                     f"(frames: {', '.join(wanted)})")
    for frame in wanted:
        try:
            quat = np.array(unit_quaternion(data.vec_quat[frame]))
        except ValueError as exc:
            raise DemonstrationError(f"{path}: vec_quat.{frame}: {exc}") from None
        poses[frame] = Pose(np.array(data.vec_pos[frame]), quat)
    return DemonstratedAction(data.type, poses, str(path))


def load_demonstrations(root: str | os.PathLike[str]) -> DemonstrationSet:
    """Load and validate a task folder; raises :class:`DemonstrationError` naming file and field.

    Hidden entries (``.data_1.yaml.x.tmp`` from an interrupted atomic write, ``.DIR.part`` from an
    interrupted recording) are ignored; the demoN folders must be numbered 1..N without a gap and,
    when info.yaml says ``demonstrations: N``, be exactly N.
    """
    root_path = Path(root)
    if not root_path.is_dir():
        raise DemonstrationError(f"{root_path}: not a folder of demonstrations")
    info = _read_yaml(root_path / "info.yaml", InfoFile.check)
    frames = tuple(info.frames)
    duplicated = sorted({f for f in frames if frames.count(f) > 1})
    if duplicated:
        raise DemonstrationError(f"{root_path / 'info.yaml'}: frames lists {', '.join(duplicated)} more than once")
    default_frame = info.default_frame if info.default_frame is not None else frames[-1]
    if default_frame not in frames:
        raise DemonstrationError(f"{root_path / 'info.yaml'}: default_frame {default_frame!r} is not in frames")
    try:
        entries = sorted(p for p in root_path.iterdir() if not p.name.startswith("."))
    except OSError as exc:
        raise DemonstrationError(f"{root_path}: cannot list ({exc.__class__.__name__})") from exc
    demo_dirs = sorted((int(m.group(1)), p) for p in entries if p.is_dir() and (m := _DEMO_DIR.match(p.name)))
    if len(demo_dirs) > MAX_DEMONSTRATIONS:
        raise DemonstrationError(f"{root_path}: more than {MAX_DEMONSTRATIONS} demoN folders")
    numbers = [k for k, _ in demo_dirs]
    if numbers and numbers != list(range(1, len(numbers) + 1)):
        gap = next(k for k in range(1, len(numbers) + 2) if k not in numbers)
        raise DemonstrationError(f"{root_path}: demo{gap} is missing (demonstrations are numbered from 1)")
    if info.demonstrations is not None and info.demonstrations != len(demo_dirs):
        raise DemonstrationError(f"{root_path}: info.yaml says {info.demonstrations} demonstrations, the folder "
                                 f"holds {len(demo_dirs)}; it mixes two recordings (record again into a new folder)")
    demos = []
    for _, demo_dir in demo_dirs:
        files = sorted((int(m.group(1)), p) for p in demo_dir.iterdir()
                       if not p.name.startswith(".") and (m := _DATA_FILE.match(p.name)))
        if not files:
            raise DemonstrationError(f"{demo_dir}: no data_K.yaml files")
        if len(files) > MAX_ACTIONS:
            raise DemonstrationError(f"{demo_dir}: more than {MAX_ACTIONS} actions")
        missing = sorted(set(range(1, files[-1][0] + 1)) - {k for k, _ in files})
        if missing:
            raise DemonstrationError(f"{demo_dir}: data_{missing[0]}.yaml is missing (actions are numbered from 1)")
        actions = tuple(load_action(p, frames) for _, p in files)
        _check_sequence(demo_dir, actions)
        demos.append(Demonstration(demo_dir.name, actions))
    if not demos:
        raise DemonstrationError(f"{root_path}: no demoN folders")
    return DemonstrationSet(frames, default_frame, tuple(demos), str(root_path))


def _check_sequence(demo_dir: Path, actions: tuple[DemonstratedAction, ...]) -> None:
    holding = False
    for action in actions:
        if action.type == "pick":
            if holding:
                raise DemonstrationError(f"{action.source}: pick while already holding an object")
            holding = True
        else:
            if not holding:
                raise DemonstrationError(f"{action.source}: {action.type} with nothing picked before it")
            holding = False
    if holding:
        raise DemonstrationError(f"{demo_dir}: a pick with no later place or drop")


def write_demonstrations(demo_set: DemonstrationSet, root: str | os.PathLike[str]) -> None:
    """Write a task folder in the paper's format; each file atomically, info.yaml last."""
    root_path = Path(root)
    for index, demo in enumerate(demo_set.demonstrations, start=1):
        for k, action in enumerate(demo.actions, start=1):
            body = {
                "type": action.type,
                "vec_pos": {f: [round(float(v), 6) for v in action.pose_in_frame[f].position] for f in demo_set.frames},
                "vec_quat": {
                    f: [round(float(v), 9) for v in action.pose_in_frame[f].orientation] for f in demo_set.frames
                },
            }
            atomic_write_text(root_path / f"demo{index}" / f"data_{k}.yaml", yaml.safe_dump(body, sort_keys=False))
    info = {"default_frame": demo_set.default_frame, "frames": list(demo_set.frames),
            "demonstrations": len(demo_set.demonstrations)}
    atomic_write_text(root_path / "info.yaml", yaml.safe_dump(info, sort_keys=False))
