"""Demonstrations in the paper's on-disk format: load with validation, write atomically.

Layout of a task folder::

    info.yaml            frames: [banana, bowl, abb_yumi_base_link]; default_frame: abb_yumi_base_link
    demo1/data_1.yaml    type: pick|place|drop; vec_pos: {frame: [x, y, z]}; vec_quat: {frame: [x, y, z, w]}
    demo1/data_2.yaml    ...

Positions are the end effector's in metres, quaternions in ROS order (x, y, z, w); a gripper
pointing down is a half turn about x, ``[1, 0, 0, 0]`` up to yaw.
"""

from __future__ import annotations

from core.errors import BadInputError
import os
import re
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from core.atomic_io import atomic_write_text
from core.pose import Pose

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


def _read_yaml(path: Path) -> object:
    try:
        with path.open("r", encoding="utf-8") as handle:
            return yaml.safe_load(handle)
    except FileNotFoundError as exc:
        raise DemonstrationError(f"{path}: file not found") from exc
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" (line {mark.line + 1})" if mark is not None else ""
        raise DemonstrationError(f"{path}: malformed YAML{where}") from exc
    except (OSError, UnicodeDecodeError) as exc:
        raise DemonstrationError(f"{path}: cannot read ({exc.__class__.__name__})") from exc


def _vector(path: Path, field: str, frame: str, value: object, length: int) -> np.ndarray:
    if not isinstance(value, list | tuple) or len(value) != length:
        raise DemonstrationError(f"{path}: {field}[{frame}] must be a list of {length} numbers")
    try:
        vec = np.array([float(v) for v in value])
    except (TypeError, ValueError) as exc:
        raise DemonstrationError(f"{path}: {field}[{frame}] must be a list of {length} numbers") from exc
    if not np.all(np.isfinite(vec)):
        raise DemonstrationError(f"{path}: {field}[{frame}] holds a non-finite number")
    return vec


def load_action(path: Path, frames: Iterable[str]) -> DemonstratedAction:
    data = _read_yaml(path)
    if not isinstance(data, dict):
        raise DemonstrationError(f"{path}: expected a mapping with type, vec_pos, vec_quat")
    action_type = data.get("type")
    if action_type not in ACTION_TYPES:
        raise DemonstrationError(f"{path}: type must be one of {', '.join(ACTION_TYPES)}, got {action_type!r}")
    for field in ("vec_pos", "vec_quat"):
        if not isinstance(data.get(field), dict):
            raise DemonstrationError(f"{path}: missing field {field} (a mapping frame -> vector)")
    poses: dict[str, Pose] = {}
    for frame in frames:
        if frame not in data["vec_pos"]:
            raise DemonstrationError(f"{path}: frame {frame!r} missing from vec_pos")
        if frame not in data["vec_quat"]:
            raise DemonstrationError(f"{path}: frame {frame!r} missing from vec_quat")
        position = _vector(path, "vec_pos", frame, data["vec_pos"][frame], 3)
        quat = _vector(path, "vec_quat", frame, data["vec_quat"][frame], 4)
        if np.linalg.norm(quat) < 1e-6:
            raise DemonstrationError(f"{path}: vec_quat[{frame}] has zero length")
        poses[frame] = Pose(position, quat)
    return DemonstratedAction(str(action_type), poses, str(path))


def load_demonstrations(root: str | os.PathLike[str]) -> DemonstrationSet:
    """Load and validate a task folder; raises :class:`DemonstrationError` naming file and field."""
    root_path = Path(root)
    if not root_path.is_dir():
        raise DemonstrationError(f"{root_path}: not a folder of demonstrations")
    info = _read_yaml(root_path / "info.yaml")
    if not isinstance(info, dict) or not isinstance(info.get("frames"), list) or not info["frames"]:
        raise DemonstrationError(f"{root_path / 'info.yaml'}: missing field frames (a list of frame names)")
    frames = tuple(str(f) for f in info["frames"])
    duplicated = sorted({f for f in frames if frames.count(f) > 1})
    if duplicated:
        raise DemonstrationError(f"{root_path / 'info.yaml'}: frames lists {', '.join(duplicated)} more than once")
    default_frame = str(info.get("default_frame", frames[-1]))
    if default_frame not in frames:
        raise DemonstrationError(f"{root_path / 'info.yaml'}: default_frame {default_frame!r} is not in frames")
    demo_dirs = sorted(
        (int(m.group(1)), p) for p in root_path.iterdir() if p.is_dir() and (m := _DEMO_DIR.match(p.name))
    )
    demos = []
    for _, demo_dir in demo_dirs:
        files = sorted((int(m.group(1)), p) for p in demo_dir.iterdir() if (m := _DATA_FILE.match(p.name)))
        if not files:
            raise DemonstrationError(f"{demo_dir}: no data_K.yaml files")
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
    info = {"default_frame": demo_set.default_frame, "frames": list(demo_set.frames)}
    atomic_write_text(root_path / "info.yaml", yaml.safe_dump(info, sort_keys=False))
