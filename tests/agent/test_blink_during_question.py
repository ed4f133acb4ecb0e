"""A track that blinks at the worst moment never makes the robot pick a banana nobody confirmed.

The real runtime (:func:`agent.runtime.run_tree`) in the fake world (tests/fakes.py), with a camera
that hides chosen objects on cue: the detector misses the banana the person is being asked about
for three frames while they think (so its track is *absent*, unnamed, when the answer comes), or
a banana the robot had not seen is put down while a question is open. The person answers about
the object the question described — a real person sees the table, not the robot's detector — and
the robot must then act on the person's banana, or on none: never infer one from a stale set
(the moments seeds 1149 and 5017 of the noisy sweeps in test_vision_never_wrong.py meet by chance).
"""

from __future__ import annotations

import asyncio

import numpy as np
import pytest

from agent.disambiguation.channel import Heard, Question, Transcript, UserChannel
from agent.runtime import RunOutcome, RuntimeSettings, World, run_tree
from agent.users.simulated import SimulatedUser
from bt.learning import learn_tree
from bt.tree_spec import NodeSpec
from core.clock import SimClock
from core.demonstrations import load_demonstrations
from tests.conftest import PAPER_DEMOS, require
from tests.fakes import FakeCamera, FakeRobot, FakeTable
from vision.registry import Detection, FrameRegistry, TrackedObject

USER_M = (1.2, 0.0)
TABLE_CENTRE_M = (0.45, 0.0)
#: Three bananas and a bowl: with one of them absent the category stays ambiguous, so the round goes on.
THREE_BANANAS = {"objects": [{"category": "banana", "position": [0.35, -0.25], "yaw": 30},
                             {"category": "banana", "position": [0.50, -0.02], "yaw": -20},
                             {"category": "banana", "position": [0.40, 0.20], "yaw": 70},
                             {"category": "bowl", "position": [0.58, 0.28]}]}
BOWL = 3
#: The person thinks this long before answering; the detector misses the banana asked about for
#: BLINK_FRAMES frames from the question on, so its track is absent (absent_frames = 2) when the
#: answer comes and at the next tick, and seen again (the same track: miss_limit = 6) after.
THINK_S = 3.5
BLINK_FRAMES = 5


@pytest.fixture(scope="module")
def learned_tree() -> NodeSpec:
    return learn_tree(load_demonstrations(require(PAPER_DEMOS) / "banana_in_bowl_hri")).tree


class CuedCamera:
    """The fake camera, blind to the objects a test names: for some frames, or until told."""

    def __init__(self, camera: FakeCamera) -> None:
        self.camera = camera
        self.hidden: dict[int, int | None] = {}  # table index -> frames left hidden (None: until shown)

    def hide(self, index: int, frames: int | None = None) -> None:
        self.hidden[index] = frames

    def show(self, index: int) -> None:
        self.hidden.pop(index, None)

    async def observe(self) -> list[Detection] | None:
        detections = await self.camera.observe()
        if detections is None:
            return None
        table = self.camera.table.objects
        on_table = [i for i, o in enumerate(table) if o.on_table]
        seen = [d for i, d in zip(on_table, detections, strict=True) if i not in self.hidden]
        for index, left in list(self.hidden.items()):
            if left is not None:
                if left <= 1:
                    del self.hidden[index]
                else:
                    self.hidden[index] = left - 1
        return seen


def person_oracle(table: FakeTable, registry: FrameRegistry, radius_m: float = 0.06):
    """Is the object the robot calls ``name`` the one the person means? Answered from the table.

    The robot's name stands for a track (``banana_k``: the track numbered k of its category, as
    the robot said it, whether or not its detector sees it right now); the person looks at the
    table where that track last was.
    """

    def track_for(name: str) -> TrackedObject | None:
        category, _, number = name.rpartition("_")
        tracks = [t for t in registry.tracks() if t.confirmed]
        if number.isdigit():
            found = [t for t in tracks if t.category == category and t.ordinal == int(number)]
        else:
            found = [t for t in tracks if t.category == name and registry.name_map().get(name) == t.instance_id]
        return found[0] if found else None

    def is_intended(name: str) -> bool:
        track = track_for(name)
        if track is None:
            return False
        index = table.nearest(track.position, track.category)
        if index is None or np.linalg.norm(table.objects[index].position[:2] - track.position[:2]) > radius_m:
            return False
        return table.objects[index].intended

    return is_intended


class BlinksWhileThinking:
    """The person's channel; while they think about the first question about a banana, the camera misses it."""

    def __init__(self, inner: UserChannel, camera: CuedCamera, described) -> None:
        self.inner = inner
        self.camera = camera
        self.described = described  # Question -> the table indices it describes
        self.blinked: list[int] = []

    async def say(self, text: str) -> None:
        await self.inner.say(text)

    async def ask(self, question: Question, listen_timeout_s: float) -> Heard:
        for index in self.described(question) - set(self.blinked):  # each banana blinks once
            self.camera.hide(index, BLINK_FRAMES)
            self.blinked.append(index)
        return await self.inner.ask(question, listen_timeout_s)

    async def close(self) -> None:
        await self.inner.close()


def run(tree: NodeSpec, meant: int, wrap, clock: SimClock | None = None, camera_setup=None
        ) -> tuple[RunOutcome, FakeTable, FakeRobot, UserChannel]:
    scene = {"objects": [dict(o, intended=(i == meant)) for i, o in enumerate(THREE_BANANAS["objects"])]}
    table = FakeTable.from_scene(scene)
    clock = clock or SimClock()
    registry = FrameRegistry()
    camera = CuedCamera(FakeCamera(table, clock))
    if camera_setup is not None:
        camera_setup(camera)
    user = SimulatedUser(person_oracle(table, registry), clock=clock, delay_s=THINK_S)
    channel = wrap(user, camera, table, registry, clock)
    robot = FakeRobot(table, clock, skill_s=3.0)
    world = World(robot=robot, perception=camera, clock=clock, channel=channel, user_position_m=USER_M,
                  table_centre_m=TABLE_CENTRE_M)
    outcome = asyncio.run(run_tree(tree, world, RuntimeSettings(max_sim_time_s=300.0), registry=registry,
                                   transcript=Transcript()))
    return outcome, table, robot, channel


def described_by(table: FakeTable, registry: FrameRegistry, oracle_radius_m: float = 0.06):
    """The table objects a question's ``about`` names stand for (as the person sees them)."""

    def indices(question: Question) -> set[int]:
        found = set()
        for name in question.about:
            for name_now, obj in registry.candidates(question.category):
                if name_now == name:
                    index = table.nearest(obj.position, obj.category)
                    if index is not None:
                        found.add(index)
        return found

    return indices


def assert_meant_in_bowl(outcome: RunOutcome, table: FakeTable, robot: FakeRobot, meant: int) -> None:
    assert robot.grasped == [meant], (robot.grasped, outcome.error, [q.text + " " + q.intent for q in outcome.questions])
    assert outcome.success, outcome.error
    bowl_xy = table.objects[BOWL].position[:2]
    assert float(np.linalg.norm(table.objects[meant].position[:2] - bowl_xy)) < 0.07


@pytest.mark.parametrize("meant", [0, 1, 2])
def test_a_banana_missed_while_the_person_thinks_about_it_keeps_its_answer_and_the_meant_one_is_picked(
        learned_tree: NodeSpec, meant: int) -> None:
    """Each banana a question describes blinks while the person thinks: a "yes" about it is not
    lost (the robot waits for the track to come back), a "no" about it rules out only that one."""

    def wrap(user, camera, table, registry, clock):
        return BlinksWhileThinking(user, camera, described_by(table, registry))

    outcome, table, robot, channel = run(learned_tree, meant, wrap)
    assert_meant_in_bowl(outcome, table, robot, meant)
    assert isinstance(channel, BlinksWhileThinking)
    assert channel.blinked, "no question was answered while its banana was unseen"


class PutsABananaDown:
    """While the first question is open, the person puts down a banana the robot had not seen."""

    def __init__(self, inner: UserChannel, camera: CuedCamera, index: int) -> None:
        self.inner = inner
        self.camera = camera
        self.index = index
        self.asked = 0

    async def say(self, text: str) -> None:
        await self.inner.say(text)

    async def ask(self, question: Question, listen_timeout_s: float) -> Heard:
        self.asked += 1
        if self.asked == 1:
            self.camera.show(self.index)
        return await self.inner.ask(question, listen_timeout_s)

    async def close(self) -> None:
        await self.inner.close()


@pytest.mark.parametrize("meant", [0, 1, 2])
def test_a_banana_put_down_during_a_question_is_asked_about_not_ruled_out_by_elimination(
        learned_tree: NodeSpec, meant: int) -> None:
    """Two bananas seen when the round starts; the one the person means appears while they think
    about the first question. Its "no" rules out one of the two: the other must not follow."""
    late = meant

    def wrap(user, camera, table, registry, clock):
        return PutsABananaDown(user, camera, late)

    outcome, table, robot, _ = run(learned_tree, meant, wrap, camera_setup=lambda cam: cam.hide(late))
    assert_meant_in_bowl(outcome, table, robot, meant)
    asked = [set(q.candidates) for q in outcome.questions]
    assert len(asked[0]) == 2 and any(len(c) == 3 for c in asked), asked


def test_the_simulators_person_answers_about_a_banana_its_detector_misses_right_now() -> None:
    """agent.simulation's oracle (``run``/``demo --user sim``, the ROS agent): the name a question used
    stands for the object last called so, absent track or not; a forgotten one is nobody's."""
    from agent.users.oracle import is_intended_in
    from sim.scene import Scene
    from tests.fakes import see, sighting

    objects = [dict(o, intended=(i == 1)) for i, o in enumerate(THREE_BANANAS["objects"])]
    scene = Scene.from_dict({"objects": objects}, check_reach=False, check_view=False)
    positions = {i: np.array([*o["position"], 0.0]) for i, o in enumerate(objects)}
    seen = [sighting(o["category"], *o["position"]) for o in objects]
    registry = FrameRegistry()
    see(registry, seen)
    meant = next(n for n, o in registry.candidates("banana")
                 if np.linalg.norm(o.position[:2] - positions[1][:2]) < 0.01)
    see(registry, [d for i, d in enumerate(seen) if i != 1], frames=3)  # missed 3 frames: absent, unnamed
    assert meant not in registry.name_map()
    assert is_intended_in(scene, registry, positions, meant)
    assert not any(is_intended_in(scene, registry, positions, n) for n, _ in registry.candidates("banana"))
    see(registry, [d for i, d in enumerate(seen) if i != 1], frames=6)  # gone for good: forgotten
    assert not is_intended_in(scene, registry, positions, meant)
