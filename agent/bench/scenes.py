"""The bench's tasks and its random scenes: what is taught, and the tables it is run on.

Why a module of its own: a scene depends only on the task, the experiment, the round and the seed,
so every user, policy, relation model and noise level meets the same scenes; the runs and their
judging (:mod:`agent.bench.judging`) read the ground truth written here (``meant``, ``intended``).

A random scene of an experiment: positions, yaw, distractors from the COCO objects the simulator
has, 2 to 6 instances of the ambiguous category (bowls: 2 to 3, they are large; in e, 2 to 3
bananas and 2 bowls), which one is meant. Each task's object plays the banana's part and its
container the bowl's; in a task of several steps, each step's (an ambiguity in each step).
"""

from __future__ import annotations

import math
import zlib
from typing import Any

import numpy as np

from core.workspace import DEFAULT_USER_POSITION_M

EXPERIMENT_AXIS = ("a", "b", "c", "d", "e", "e-remove")
#: One step of a task: the object to move, the container it goes in, drop or place.
Step = tuple[str, str, str]
#: The tasks taught and run: name -> its steps, done in this order. In every experiment each step's
#: object plays the banana's part and its container the bowl's.
TASKS: dict[str, tuple[Step, ...]] = {
    "banana-bowl": (("banana", "bowl", "drop"),),
    "apple-cup": (("apple", "cup", "drop"),),
    "carrot-bowl": (("carrot", "bowl", "place"),),
    "banana-bowl+apple-cup": (("banana", "bowl", "drop"), ("apple", "cup", "drop")),
}
TASK_AXIS = tuple(TASKS)
#: In a task of several steps, at most this many of each step's object and of its container (the
#: first step's container; the later steps' have one), and two of each object beside two containers:
#: two steps' worth of them fit within the arms' reach.
MULTI_STEP_MAX = (3, 2)
#: The COCO objects of the simulator that stand around as distractors (not the tall bottle).
DISTRACTORS = ("cup", "apple", "orange", "sports ball", "carrot", "cell phone", "book")


def _counts(experiment: str, rng: np.random.Generator) -> tuple[int, int]:
    """(bananas, bowls) of a random scene of ``experiment``."""
    if experiment == "b":
        return 1, 1
    if experiment in ("a", "c"):
        return int(rng.integers(2, 7)), 1
    if experiment == "d":
        return 1, int(rng.integers(2, 4))
    return int(rng.integers(2, 4)), 2  # e, e-remove: two bowls and two or three bananas fit in reach


def random_scene(experiment: str, seed: int, round_index: int, task: str = "banana-bowl") -> dict[str, Any]:
    """A valid, reachable random scene of ``experiment`` for ``task`` (the same for the same seed and round).

    ``meant`` names the meant object and container (indices into ``objects``); a task of several
    steps has them per step (``meant["steps"]``). banana-bowl's generator leaves the task's name out
    of its seed, so its scenes are those of the experiments' rows in the README.
    """
    from sim.scene import Scene, SceneError

    steps = TASKS[task]
    containers = {container for _, container, _ in steps}
    streams = [seed, zlib.crc32(experiment.encode()), round_index]
    rng = np.random.default_rng(streams if task == "banana-bowl" else [*streams, zlib.crc32(task.encode())])
    distractors = [d for d in DISTRACTORS if all(d not in (thing, container) for thing, container, _ in steps)]
    for _ in range(500):
        counts = [_counts(experiment, rng) for _ in steps]
        if len(steps) > 1:
            most_things, most_containers = MULTI_STEP_MAX
            capped = [min(m, most_containers if k == 0 else 1) for k, (_, m) in enumerate(counts)]
            counts = [(min(n, most_things if max(capped) < 2 else 2), m) for (n, _), m in zip(counts, capped, strict=True)]
        objects: list[dict[str, Any]] = []

        def put(category: str, x_range: tuple[float, float], y_half: float, yaw: bool = True,
                objects: list[dict[str, Any]] = objects) -> None:
            """One object away from the others (centres: containers 15 cm, the rest 10 cm), 50 tries."""
            for _ in range(50):
                xy = [float(rng.uniform(*x_range)), float(rng.uniform(-y_half, y_half))]
                gap = [0.15 if {category, o["category"]} & containers else 0.10 for o in objects]
                if all(math.dist(xy, o["position"]) >= g for o, g in zip(objects, gap, strict=True)):
                    objects.append({"category": category, "position": xy,
                                    **({"yaw": float(rng.uniform(-90, 90))} if yaw else {})})
                    return

        for (_, container, _), (_, bowls) in zip(steps, counts, strict=True):
            for _ in range(bowls):
                put(container, (0.38, 0.56), 0.30, yaw=False)
        for (thing, _, _), (bananas, _) in zip(steps, counts, strict=True):
            for _ in range(bananas):
                # where both the learned grasp and the drop are in an arm's reach (x 0.34-0.50 m, |y| <= 0.25 m)
                put(thing, (0.34, 0.50), 0.25)
        for name in rng.choice(distractors, size=int(rng.integers(0, 3)), replace=False):
            put(str(name), (0.28, 0.62), 0.35)
        cats = [o["category"] for o in objects]
        if any(cats.count(thing) != bananas or cats.count(container) != bowls
               for (thing, container, _), (bananas, bowls) in zip(steps, counts, strict=True)):
            continue
        meant, others = [], []
        for thing, container, _ in steps:
            banana_idx = [i for i, c in enumerate(cats) if c == thing]
            bowl_idx = [i for i, c in enumerate(cats) if c == container]
            meant_banana = int(rng.choice(banana_idx))
            meant_bowl = int(rng.choice(bowl_idx))
            if len(banana_idx) > 1 or experiment == "a":
                objects[meant_banana]["intended"] = True
            if len(bowl_idx) > 1:
                objects[meant_bowl]["intended"] = True
            meant.append({"object": meant_banana, "container": meant_bowl})
            others.append([i for i in banana_idx if i != meant_banana])
        body: dict[str, Any] = {"objects": objects, "user": {"position": list(DEFAULT_USER_POSITION_M)}}
        if experiment == "a":
            body["events"] = [{"at_s": 30.0, "remove": i} for step_others in others for i in step_others]
        elif experiment == "e-remove":
            body["events"] = [{"during_question": 1, "remove": int(rng.choice(others[0]))}]
        try:
            Scene.from_dict(body, f"<bench {task} {experiment} round {round_index}>")
        except SceneError:
            continue
        body["meant"] = meant[0] if len(steps) == 1 else {"steps": meant}
        return body
    raise RuntimeError(f"could not draw a valid random scene for {task} experiment {experiment} in 500 tries")


def meant_steps(body: dict[str, Any]) -> list[dict[str, int]]:
    """The meant object and container of each step of a bench scene, in order."""
    meant = body["meant"]
    return list(meant["steps"]) if "steps" in meant else [meant]
