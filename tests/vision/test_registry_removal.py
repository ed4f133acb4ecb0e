"""An object taken away leaves no track to ask about: the registry's candidates match the table
within two detection periods, whether it goes between ticks, during a skill or during a dialogue.

Real components: the simulated world, its camera, the segmentation detector, the registry, and
for the skill the simulated YuMi's pick. (The dialogue case through the whole runtime is
experiment e-remove, tests/agent/test_experiments.py.)
"""

from __future__ import annotations

import numpy as np

from core.clock import SimClock
from sim.camera import SimCamera
from sim.robot import SimRobot
from core.workspace import TABLE_X_RANGE_M, TABLE_Y_RANGE_M
from sim.scene import Scene
from sim.world import SimWorld
from tests.sim.harness import grasp_of, run_skills
from vision.detectors import SegmentationDetector
from vision.registry import FrameRegistry, NameChange

OBJECTS = [{"category": "banana", "position": [0.40, -0.12], "yaw": 20},
           {"category": "banana", "position": [0.46, 0.10], "yaw": -30},
           {"category": "bowl", "position": [0.52, 0.28]}]
PERIODS = 2  # what is allowed: the candidates are right within two detection periods


def _world() -> SimWorld:
    return SimWorld.create(Scene.from_dict({"objects": OBJECTS}), robot_model="primitive", camera_size=(320, 240))


def _on_table(world: SimWorld, category: str) -> list[np.ndarray]:
    """Ground truth: where the objects of ``category`` lie on the table (not taken away, not held)."""
    held = world.held_object()
    frames = world.object_frames()
    out = []
    for obj in world.scene.objects:
        p = frames[obj.id].position
        if obj.category == category and obj.id != held and TABLE_X_RANGE_M[0] - 0.1 <= p[0] <= TABLE_X_RANGE_M[1] + 0.1 \
                and TABLE_Y_RANGE_M[0] - 0.1 <= p[1] <= TABLE_Y_RANGE_M[1] + 0.1:
            out.append(p)
    return out


def _assert_candidates_match(reg: FrameRegistry, world: SimWorld, category: str, held_id: int | None = None) -> None:
    truth = _on_table(world, category)
    seen = [o for _, o in reg.candidates(category) if o.instance_id != held_id]
    assert len(seen) == len(truth), (f"{category}: candidates {[n for n, _ in reg.candidates(category)]}, "
                                     f"{len(truth)} on the table")
    for obj in seen:
        assert min(float(np.linalg.norm(obj.position[:2] - p[:2])) for p in truth) < 0.03


class _Perception:
    def __init__(self, world: SimWorld) -> None:
        self.world = world
        self.camera = SimCamera(world, SimClock())
        self.detector = SegmentationDetector()
        self.reg = FrameRegistry()
        self.t = 0.0

    def look(self, frames: int = 1) -> None:
        for _ in range(frames):
            self.reg.update(self.detector.detect(self.camera.capture_sync()), self.t)
            self.t += 1.0


def test_taken_away_between_ticks_the_candidates_match_the_table_within_two_periods() -> None:
    world = _world()
    try:
        p = _Perception(world)
        p.look(5)
        assert p.reg.is_ambiguous("banana")
        changes: list[NameChange] = []
        p.reg.subscribe(changes.append)
        world.physics.call_sync(world.take_away, "obj1")
        p.look(PERIODS)
        _assert_candidates_match(p.reg, world, "banana")
        assert not p.reg.is_ambiguous("banana") and changes and changes[-1].removed == {"banana_1", "banana_2"}
        p.look(10)  # and no phantom comes back later
        _assert_candidates_match(p.reg, world, "banana")
        assert [t.category for t in p.reg.tracks()].count("banana") == 1
    finally:
        world.close()


def test_taken_away_during_a_skill_the_candidates_match_the_table_within_two_periods_after_it() -> None:
    world = _world()
    try:
        p = _Perception(world)
        p.look(5)
        chosen = p.reg.candidates("banana")[0][1].instance_id
        p.reg.resolve("banana", chosen)
        p.reg.pause()  # the pick of objects[0] starts; meanwhile the person takes objects[1] away

        async def take_away_and_pick(robot: SimRobot, clock: SimClock) -> None:
            # Perception is paused for the whole skill, so when in it the object goes makes no
            # difference to the registry: it goes as the arm sets off.
            await world.physics.call(world.take_away, "obj1")
            await robot.pick(grasp_of(world, "obj0"))

        run_skills(world, take_away_and_pick)
        assert world.held_object() == "obj0"
        p.reg.resume(moved_instance=chosen, moved_to=grasp_of(world, "obj0").position, held=True)
        p.look(PERIODS)
        _assert_candidates_match(p.reg, world, "banana", held_id=chosen)
        assert [n for n, _ in p.reg.candidates("banana")] == ["banana"]  # the held one, no phantom
        assert p.reg.lookup("banana").instance_id == chosen
    finally:
        world.close()


def test_taken_away_during_a_dialogue_no_candidate_is_left_to_ask_about() -> None:
    # The dialogue's side: the registry keeps updating while the question is asked; listeners
    # hear the rename within two periods and the dialogue (Disambiguate) then stops.
    world = _world()
    try:
        p = _Perception(world)
        p.look(5)
        asked_about = [n for n, _ in p.reg.candidates("banana")]
        assert asked_about == ["banana_1", "banana_2"]
        heard: list[NameChange] = []
        p.reg.subscribe(heard.append)
        p.look(1)  # the question is being asked
        world.physics.call_sync(world.take_away, "obj0")
        p.look(PERIODS)
        assert heard and set(asked_about) <= heard[-1].removed
        _assert_candidates_match(p.reg, world, "banana")
        assert not p.reg.is_ambiguous("banana")
    finally:
        world.close()
