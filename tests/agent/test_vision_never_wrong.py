"""Never the wrong object: with detection noise on, the real runtime never picks another banana.

Each run is :func:`agent.runtime.run_tree` — the real tick loop, perception loop, frame registry,
behaviours, dialogue and simulated person — with the tree learned from the paper's demonstrations,
in a fake world (tests/fakes.py) whose camera reports through a noisy detector
(:func:`vision.noise.apply_noise`: misses, jitter, wrong labels, phantoms). So the timeline is the
runtime's own, not a copy of it:

* a first look of ``confirm_frames`` frames, then perception at 1 Hz and a tick every 2.5 s;
* an ambiguous frame starts the dialogue at the next tick; the person answers from ground truth
  (the table object of the candidate's category under the track the question described, seen by
  the detector right then or not: a person sees the table) after thinking 0.5 to 7 s, and
  sometimes takes the other banana away instead of answering (the scene clears itself);
* in some runs the person takes the meant banana away up to 15 s after the robot learnt which one
  it is (before it is grasped): the run must then fail safely, and no other banana take its name;
* a skill takes 2 to 8 s of clock time (a random number of ticks) and pauses perception; the drop
  succeeds only after perception has seen the scene again, and the next tick checks
  "banana in bowl?".

Ground truth is what the fake robot did: the table object each grasp closed on, and where each
release left it. A run is a **success** (the meant banana lies in the bowl and the runtime says
so), **failed safely** (the runtime gave up: the chosen banana vanished, an answer it could not use,
a grasp at nothing, out of time) or **WRONG** (any other object grasped, anything released outside the bowl, or a success
claimed with the meant banana elsewhere). A run may fail safely, never wrongly.

The check is shown to catch a runtime that guesses (:class:`GuessingRegistry`), so it cannot
stay green if the runtime starts picking one of two bananas at random.
"""

from __future__ import annotations

import asyncio
from dataclasses import dataclass

import numpy as np
import pytest

from agent.disambiguation.channel import Transcript, UserChannel
from agent.runtime import BackgroundTask, RunOutcome, RuntimeSettings, World, run_tree
from agent.scenario import ScriptedPerson, TakeAway
from agent.users.simulated import SimulatedUser
from bt.learning import learn_tree
from bt.tree_spec import NodeSpec
from core.clock import SimClock
from core.demonstrations import load_demonstrations
from tests.conftest import PAPER_DEMOS, require
from tests.fakes import FakeCamera, FakeRobot, FakeTable
from vision.noise import DetectionNoise, apply_noise
from vision.registry import Detection, FrameError, FrameRegistry, TrackedObject

USER_M = (1.2, 0.0)
TABLE_CENTRE_M = (0.45, 0.0)
#: A banana lies in the bowl when it rests this close to the bowl's centre (horizontally).
IN_BOWL_M = 0.07
#: The person takes a candidate for the table object of its category this close to it.
SAME_OBJECT_M = 0.06
#: Objects in a random scene stand at least this far apart (a bowl is 16 cm across).
SPACING_M = 0.13
SETTINGS = RuntimeSettings(max_sim_time_s=300.0)
TYPICAL = DetectionNoise.typical()
#: The old harness's detector: half again as many misses, wrong labels, and a phantom every 5 frames.
HARSH = DetectionNoise(miss_p=0.15, position_sigma_m=0.005, yaw_sigma_deg=4.0, wrong_category_p=0.08,
                       spurious_per_frame=0.2)


@pytest.fixture(scope="module")
def learned_tree() -> NodeSpec:
    return learn_tree(load_demonstrations(require(PAPER_DEMOS) / "banana_in_bowl_hri")).tree


def random_scene(rng: np.random.Generator) -> dict:
    """Two or three bananas (one meant), one bowl, sometimes an apple, all within the arm's reach."""
    for _ in range(500):
        count = int(rng.integers(2, 4))
        objects = [{"category": "banana", "position": [float(rng.uniform(0.25, 0.65)), float(rng.uniform(-0.40, 0.40))],
                    "yaw": float(rng.uniform(-180, 180))} for _ in range(count)]
        objects[int(rng.integers(count))]["intended"] = True
        objects.append({"category": "bowl", "intended": True,
                        "position": [float(rng.uniform(0.30, 0.60)), float(rng.uniform(-0.40, 0.40))]})
        if rng.random() < 0.5:
            objects.append({"category": "apple", "position": [float(rng.uniform(0.25, 0.65)), float(rng.uniform(-0.4, 0.4))]})
        xy = np.array([o["position"] for o in objects])
        gaps = np.linalg.norm(xy[:, None] - xy[None], axis=-1) + np.eye(len(xy))
        if gaps.min() >= SPACING_M and np.linalg.norm(xy, axis=1).max() <= 0.70:
            return {"objects": objects}
    raise RuntimeError("no scene with the objects apart in 500 tries")


class NoisyCamera:
    """The fake camera seen through a detector that blinks (a Perception)."""

    def __init__(self, camera: FakeCamera, noise: DetectionNoise, rng: np.random.Generator) -> None:
        self.camera = camera
        self.noise = noise
        self.rng = rng

    async def observe(self) -> list[Detection] | None:
        detections = await self.camera.observe()
        return None if detections is None else apply_noise(detections, self.noise, self.rng)


class GuessingRegistry(FrameRegistry):
    """A broken runtime's registry: of several bananas it hands out one at random, asking nobody."""

    def __init__(self, rng: np.random.Generator) -> None:
        super().__init__()
        self.rng = rng

    def is_ambiguous(self, category: str) -> bool:
        return False

    def lookup(self, name: str) -> TrackedObject:
        candidates = self.candidates(name)
        if len(candidates) > 1 and name not in self.resolved():
            return candidates[int(self.rng.integers(len(candidates)))][1]
        return super().lookup(name)


@dataclass
class Verdict:
    kind: str  # "success", "failed safely" or "WRONG"
    why: str
    seed: int
    taken_back: bool = False  # the person took the meant banana away before it was grasped

    def __str__(self) -> str:
        return f"seed {self.seed}: {self.kind}: {self.why}"


def run_once(tree: NodeSpec, seed: int, noise: DetectionNoise = TYPICAL, guess: bool = False) -> Verdict:
    """One noisy run of the real runtime in a random fake scene, judged against ground truth."""
    rng = np.random.default_rng(seed)
    scene = random_scene(rng)
    table = FakeTable.from_scene(scene)
    meant = next(i for i, o in enumerate(table.objects) if o.category == "banana" and o.intended)
    bowl = next(i for i, o in enumerate(table.objects) if o.category == "bowl")
    clock = SimClock()
    registry = GuessingRegistry(rng) if guess else FrameRegistry()

    def is_intended(name: str) -> bool:
        """The person looks at the candidate the question described (the object last called
        ``name``, seen by the detector now or not): is the object there the one they mean?"""
        try:
            candidate = registry.last_known(name)
        except FrameError:
            return False
        index = table.nearest(candidate.position, candidate.category)
        if index is None or np.linalg.norm(table.objects[index].position[:2] - candidate.position[:2]) > SAME_OBJECT_M:
            return False  # nothing of that kind there (a phantom, or taken away): not the one meant
        return table.objects[index].intended

    channel: UserChannel = SimulatedUser(is_intended, clock=clock, delay_s=float(rng.uniform(0.5, 7.0)))
    bananas = [i for i, o in enumerate(table.objects) if o.category == "banana"]
    if len(bananas) == 2 and rng.random() < 0.3:
        other = next(i for i in bananas if i != meant)

        async def take_away(index: int) -> None:
            table.objects[index].on_table = False

        channel = ScriptedPerson(channel, [TakeAway(other, at_question=int(rng.integers(1, 3)))], take_away, clock)
    background: list[BackgroundTask] = []
    taken_back: list[float] = []
    if rng.random() < 0.15:
        after_s = float(rng.uniform(0.0, 15.0))

        async def takes_it_back(stop: asyncio.Event) -> None:
            """Once the robot knows which banana is meant, the person takes that one away (unless
            it is in the gripper by then): its name must pass to no other banana."""
            while "banana" not in registry.resolved():
                if stop.is_set():
                    return
                await clock.sleep(0.5)
            await clock.sleep(after_s)
            if not stop.is_set() and meant not in robot.grasped:
                table.objects[meant].on_table = False
                taken_back.append(clock.now())

        background.append(takes_it_back)
    robot = FakeRobot(table, clock, skill_s=float(rng.uniform(2.0, 8.0)))
    world = World(robot=robot, perception=NoisyCamera(FakeCamera(table, clock), noise, rng), clock=clock,
                  channel=channel, user_position_m=USER_M, table_centre_m=TABLE_CENTRE_M, background=background)
    outcome = asyncio.run(run_tree(tree, world, SETTINGS, registry=registry, transcript=Transcript()))
    verdict = judge(outcome, table, robot, meant, bowl, seed)
    verdict.taken_back = bool(taken_back)
    return verdict


def judge(outcome: RunOutcome, table: FakeTable, robot: FakeRobot, meant: int, bowl: int, seed: int) -> Verdict:
    for index in robot.grasped:
        if index != meant:
            return Verdict("WRONG", f"grasped objects[{index}] ({table.objects[index].category}), "
                                    f"meant objects[{meant}]", seed)
    bowl_xy = table.objects[bowl].position[:2]
    for index, where in robot.released:
        if np.linalg.norm(where[:2] - bowl_xy) > IN_BOWL_M:
            return Verdict("WRONG", f"released objects[{index}] at {where[:2].round(3)}, the bowl is at "
                                    f"{bowl_xy.round(3)}", seed)
    banana = table.objects[meant]
    in_bowl = banana.on_table and float(np.linalg.norm(banana.position[:2] - bowl_xy)) <= IN_BOWL_M
    if outcome.success and not in_bowl:
        return Verdict("WRONG", "the runtime claims success, the meant banana is not in the bowl", seed)
    if outcome.success:
        return Verdict("success", f"{len(outcome.questions)} questions, {len(robot.grasped)} grasps", seed)
    return Verdict("failed safely", outcome.error or "?", seed)


def verdicts(tree: NodeSpec, seeds: range, noise: DetectionNoise = TYPICAL, guess: bool = False) -> list[Verdict]:
    return [run_once(tree, s, noise, guess) for s in seeds]


def check_never_wrong(found: list[Verdict], min_success: float) -> None:
    """No run wrong; of the runs whose banana stayed on the table, at least ``min_success`` succeed."""
    wrong = [str(v) for v in found if v.kind == "WRONG"]
    assert not wrong, wrong
    could = [v for v in found if not v.taken_back]
    succeeded = [v for v in could if v.kind == "success"]
    assert len(succeeded) >= min_success * len(could), [str(v) for v in could if v.kind != "success"]


def test_never_the_wrong_banana_in_30_noisy_runs_of_the_runtime(learned_tree: NodeSpec) -> None:
    check_never_wrong(verdicts(learned_tree, range(30)), min_success=0.9)


def test_the_check_catches_a_runtime_that_guesses_which_banana(learned_tree: NodeSpec) -> None:
    found = verdicts(learned_tree, range(8), guess=True)
    assert [v for v in found if v.kind == "WRONG"], [str(v) for v in found]


@pytest.mark.slow
def test_never_the_wrong_banana_in_1000_noisy_runs_of_the_runtime(learned_tree: NodeSpec) -> None:
    check_never_wrong(verdicts(learned_tree, range(1000, 2000)), min_success=0.95)


@pytest.mark.slow
def test_never_the_wrong_banana_in_300_runs_with_a_detector_that_blinks_more_often(learned_tree: NodeSpec) -> None:
    check_never_wrong(verdicts(learned_tree, range(5000, 5300), noise=HARSH), min_success=0.95)
