"""Generated demonstrations: random scenes, noisy hands, the paper's file format.

Why: three real demonstration sets cannot show that frame inference holds across scenes, numbers
of demonstrations, goals and mistakes. A task is a list of steps (pick one object, place or drop
it at an offset in a reference frame); each demonstration draws fresh object poses on the table,
adds Gaussian noise to every end-effector position, and records the end effector in every frame
the way the paper's recorder does: frames are the objects' poses at the time of the action, so a
placed object's frame is where it was put.

The random generator is passed in (``numpy.random.Generator``); nothing here is global.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from core.demonstrations import Demonstration, DemonstratedAction, DemonstrationSet
from core.pose import Pose, quat_from_yaw, quat_multiply

DEFAULT_FRAME = "abb_yumi_base_link"
GRIPPER_DOWN = np.array([1.0, 0.0, 0.0, 0.0])  # half turn about x: (x, y, z, w)
#: Where objects are drawn on the table, metres in the base frame (YuMi's reachable strip).
TABLE_X_M = (0.30, 0.60)
TABLE_Y_M = (-0.30, 0.30)
MIN_SEPARATION_M = 0.10


@dataclass(frozen=True)
class Step:
    """Pick ``obj`` and ``release`` ("place" or "drop") it with the hand at ``offset_m`` in ``frame``."""

    obj: str
    release: str
    frame: str
    offset_m: tuple[float, float, float]


@dataclass(frozen=True)
class SyntheticTask:
    objects: tuple[str, ...]
    steps: tuple[Step, ...]
    grasp_m: dict[str, tuple[float, float, float]] = field(default_factory=dict)  # EE in the object's frame

    def grasp(self, obj: str) -> np.ndarray:
        return np.array(self.grasp_m.get(obj, (0.0, 0.0, 0.02)))


BANANA_IN_BOWL = SyntheticTask(("banana", "bowl"), (Step("banana", "drop", "bowl", (0.02, 0.0, 0.06)),))
#: Stack A on B, then C on A: the second step's frame only exists where the first step put it.
STACK_THREE = SyntheticTask(
    ("A", "B", "C"),
    (Step("A", "place", "B", (0.0, 0.0, 0.06)), Step("C", "place", "A", (0.0, 0.0, 0.06))),
)


def _hand(yaw: float) -> np.ndarray:
    return quat_multiply(quat_from_yaw(yaw), GRIPPER_DOWN)


def _random_poses(rng: np.random.Generator, objects: Sequence[str]) -> dict[str, Pose]:
    for _ in range(1000):
        xy = np.column_stack([rng.uniform(*TABLE_X_M, len(objects)), rng.uniform(*TABLE_Y_M, len(objects))])
        gaps = [np.linalg.norm(xy[i] - xy[j]) for i in range(len(xy)) for j in range(i)]
        if not gaps or min(gaps) >= MIN_SEPARATION_M:
            return {o: Pose.from_xyz_yaw(x, y, 0.0, rng.uniform(-math.pi, math.pi)) for o, (x, y) in zip(objects, xy)}
    raise ValueError(f"cannot place {len(objects)} objects {MIN_SEPARATION_M} m apart on the table")


class _Recorder:
    """One demonstration in progress: object poses, the held object, the recorded actions."""

    def __init__(self, rng: np.random.Generator, task: SyntheticTask, frames: Sequence[str], noise_m: float,
                 poses: dict[str, Pose]) -> None:
        self.rng, self.task, self.frames, self.noise_m = rng, task, frames, noise_m
        self.poses = poses
        self.held: tuple[str, Pose] | None = None  # object and its pose in the hand
        self.actions: list[DemonstratedAction] = []

    def _record(self, action_type: str, hand: Pose) -> None:
        noisy = Pose(hand.position + self.rng.normal(0.0, self.noise_m, 3), hand.orientation)
        in_frame = {f: (noisy if f == DEFAULT_FRAME else noisy.relative_to(self.poses[f])) for f in self.frames}
        self.actions.append(DemonstratedAction(action_type, in_frame, f"synthetic:{action_type}"))
        if action_type == "pick":
            return
        assert self.held is not None
        obj, in_hand = self.held
        self.poses[obj] = noisy.compose(in_hand)  # the object stays where it was let go
        self.held = None

    def pick(self, obj: str) -> None:
        hand = self.poses[obj].compose(Pose(self.task.grasp(obj), _hand(self.rng.uniform(-0.3, 0.3))))
        self._record("pick", hand)
        self.held = (obj, self.actions[-1].pose_in_frame[DEFAULT_FRAME].inverse().compose(self.poses[obj]))

    def release(self, kind: str, frame: str, offset: Sequence[float]) -> None:
        reference = self.poses[frame] if frame != DEFAULT_FRAME else Pose()
        self._record(kind, reference.compose(Pose(np.asarray(offset, float), _hand(self.rng.uniform(-math.pi, math.pi)))))

    def waste(self, obj: str) -> None:
        """A needless move: pick ``obj`` and put it down somewhere else on the table."""
        self.pick(obj)
        others = [p.position[:2] for o, p in self.poses.items() if o != obj]
        for _ in range(1000):
            spot = np.array([self.rng.uniform(*TABLE_X_M), self.rng.uniform(*TABLE_Y_M)])
            if all(np.linalg.norm(spot - o) >= MIN_SEPARATION_M for o in others):
                break
        self.release("place", DEFAULT_FRAME, (spot[0], spot[1], 0.02))


def generate(rng: np.random.Generator, task: SyntheticTask, n_demos: int, *, noise_m: float = 0.02,
             distractors: Sequence[str] = (), wasted: Sequence[int] = (), tasks: Sequence[SyntheticTask] = (),
             name: str = "synthetic") -> DemonstrationSet:
    """``n_demos`` demonstrations of ``task`` (or of ``tasks``, round robin: several goals).

    ``noise_m`` is the standard deviation, per axis, of the end effector's position; ``wasted``
    lists demonstrations (0-based) that begin with a needless pick-and-place of the first object.
    """
    variants = list(tasks) or [task]
    objects = sorted({o for t in variants for o in t.objects} | set(distractors))
    frames = (*objects, DEFAULT_FRAME)
    demos = []
    for d in range(n_demos):
        current = variants[d % len(variants)]
        rec = _Recorder(rng, current, frames, noise_m, _random_poses(rng, objects))
        if d in wasted:
            rec.waste(current.steps[0].obj)
        for step in current.steps:
            rec.pick(step.obj)
            rec.release(step.release, step.frame, step.offset_m)
        demos.append(Demonstration(f"demo{d + 1}", tuple(rec.actions)))
    return DemonstrationSet(frames, DEFAULT_FRAME, tuple(demos), name)


def random_task(rng: np.random.Generator, n_objects: int = 2) -> tuple[SyntheticTask, tuple[str, ...]]:
    """A banana-in-container task with ``n_objects - 2`` distractors and a random drop offset."""
    names = ("banana", "bowl", "apple", "cup", "box", "lemon", "fork", "mug")
    offset = (rng.uniform(-0.03, 0.03), rng.uniform(-0.03, 0.03), rng.uniform(0.03, 0.08))
    task = SyntheticTask(("banana", "bowl"), (Step("banana", "drop", "bowl", offset),))
    return task, names[2:n_objects]
