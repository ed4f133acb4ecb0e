"""Never the wrong object: with detection noise on, the registry never hands the robot another banana.

A light harness of the perception side of a run that keeps the timeline of the runtime's TaskRun
(agent/runtime.py) and the look-ups of the learned tree (bt/behaviours), without the arm:

* a first look of two frames (t = 0 s and 1 s), then perception at 1 Hz from t = 1 s (so two frames
  at t = 1 s) and a tick every 2.5 s from t = 1 s;
* each tick does what the tree does: ``bowl`` and ``banana`` looked up for "banana in bowl?", then
  for the pick (an ambiguous frame starts the dialogue at the next tick, a pending one waits);
* the dialogue lasts 2.5 to 35 s; the simulated person answers from ground truth the way the
  runtime's oracle does (the scene object of the category nearest to the candidate); sometimes the
  other banana is taken away meanwhile;
* the pick pauses perception for two ticks and the drop starts in the tick the pick ends (no frame
  in between, as in the runtime); the drop pauses for three ticks and lowers the banana into the
  bowl from above its rim; resume passes the moved instance and where it went; the drop ends only
  after one perception update, and the next tick checks "banana in bowl?".

Every object the tree would act on is checked against ground truth: the object actually at the
grasp point (or the bowl actually under the release point). Outcomes: "success", "failed safely:
…" (it waits, asks again, or grasps at nothing), "WRONG: …".
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
import pytest

from core.clock import SimClock
from sim.camera import SimCamera
from sim.scene import Scene, SceneError
from sim.world import SimWorld
from vision.detectors import SegmentationDetector
from vision.noise import DetectionNoise, apply_noise
from vision.registry import (AmbiguousFrameError, FrameError, FrameRegistry, LostFrameError, PendingFrameError,
                             TrackedObject, UnknownFrameError)

NOISE = DetectionNoise(miss_p=0.15, position_sigma_m=0.005, yaw_sigma_deg=4.0, wrong_category_p=0.08,
                       spurious_per_frame=0.2)
TICK_S = 2.5
PICK_TICKS, DROP_TICKS = 2, 3  # skill durations as in the runtime (pick about 5 s, drop about 7.5 s)
DROP_IN_BOWL = np.array([0.023, 0.003, 0.056])  # the learned release point in the bowl frame
#: The object meant by a grasp point: the one whose grasp frame is nearest, within this distance
#: (a banana partly hidden by the arm at home is seen with its grasp point up to 5 cm off).
GRASP_NEAR_M = 0.08
MAX_TIME_S = 300.0


def _scene(rng: np.random.Generator) -> Scene:
    for _ in range(200):
        count = int(rng.integers(2, 4))
        objects = [{"category": "banana", "position": [float(rng.uniform(0.25, 0.70)), float(rng.uniform(-0.40, 0.40))],
                    "yaw": float(rng.uniform(-180, 180))} for _ in range(count)]
        objects[int(rng.integers(count))]["intended"] = True
        objects.append({"category": "bowl", "position": [float(rng.uniform(0.30, 0.65)), float(rng.uniform(-0.40, 0.40))]})
        if rng.random() < 0.5:
            objects.append({"category": "apple", "position": [float(rng.uniform(0.25, 0.70)), float(rng.uniform(-0.4, 0.4))]})
        try:
            return Scene.from_dict({"objects": objects}, check_reach=False)
        except SceneError:
            continue
    raise RuntimeError("no scene without overlaps in 200 tries")


class WrongObject(AssertionError):
    """The tree would have acted on another object than the one meant."""


@dataclass
class _Harness:
    seed: int
    #: "proposed": pose-needing look-ups use ``locate`` and resume says where the object went;
    #: "current": what bt/behaviours does today (``lookup`` everywhere, ``resume`` without a place)
    mode: str
    rng: np.random.Generator = field(init=False)
    scene: Scene = field(init=False)
    world: SimWorld = field(init=False)
    reg: FrameRegistry = field(init=False)
    log: list[str] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.rng = np.random.default_rng(self.seed)
        self.detector = SegmentationDetector()
        while True:
            # Only scenes the camera sees whole: an object hidden behind the arm at home (far side of
            # the table, y < -0.3 m) is not there for any detector, noisy or not.
            self.scene = _scene(self.rng)
            self.world = SimWorld.create(self.scene, robot_model="primitive", camera_size=(320, 240), seed=self.seed)
            self.camera = SimCamera(self.world, SimClock())
            self._render()
            if len(self.clean) == len(self.scene.objects):
                break
            self.world.close()
        self.intended = next(o.id for o in self.scene.objects if o.intended)
        self.bowl = next(o.id for o in self.scene.objects if o.category == "bowl")
        bananas = [o.id for o in self.scene.objects if o.category == "banana"]
        self.remove = next(b for b in bananas if b != self.intended) if len(bananas) == 2 and self.rng.random() < 0.3 else None
        self.reg = FrameRegistry()

    # -- the world ---------------------------------------------------------------------------------

    def _render(self) -> None:
        self.clean = self.detector.detect(self.camera.capture_sync())

    def _truth_at(self, position: np.ndarray, category: str | None = None) -> str | None:
        """The scene object whose grasp frame is nearest to ``position`` (of ``category``), if near."""
        frames = self.world.object_frames()
        ids = [o.id for o in self.scene.objects if category is None or o.category == category]
        best = min(ids, key=lambda i: float(np.linalg.norm(frames[i].position - position)))
        return best if float(np.linalg.norm(frames[best].position - position)) <= GRASP_NEAR_M else None

    def _nearest(self, obj: TrackedObject) -> str | None:
        """The person's view of a candidate: the object of its category there (none: not that one)."""
        return self._truth_at(obj.position, obj.category)

    def _meant(self, category: str) -> str:
        return self.intended if category == "banana" else next(o.id for o in self.scene.objects if o.category == category)

    def _lift(self, obj_id: str) -> None:
        """The end of a pick: the banana hangs in the gripper, 20 cm up (worker thread)."""
        pb, cid = self.world.pb, self.world.client
        body = self.world.bodies[obj_id]
        pos, orn = pb.getBasePositionAndOrientation(body, physicsClientId=cid)
        pb.resetBasePositionAndOrientation(body, (pos[0], pos[1], pos[2] + 0.20), orn, physicsClientId=cid)
        self.world.step(0)  # the snapshot (ground truth) follows; no physics step: it is held

    def _into_bowl(self, obj_id: str) -> None:
        """The drop: the banana is released above the bowl's rim and falls in (worker thread)."""
        pb, cid = self.world.pb, self.world.client
        bowl_xy = self.world.object_frames()[self.bowl].position[:2]
        body = self.world.bodies[obj_id]
        _, orn = pb.getBasePositionAndOrientation(body, physicsClientId=cid)
        pb.resetBaseVelocity(body, [0, 0, 0], [0, 0, 0], physicsClientId=cid)
        pb.resetBasePositionAndOrientation(body, (bowl_xy[0], bowl_xy[1], 0.14), orn, physicsClientId=cid)
        self.world.step(480)

    # -- perception and the tree ---------------------------------------------------------------------

    def frame(self, t: float) -> None:
        self.reg.update(apply_noise(self.clean, NOISE, self.rng), t)

    def pose_of(self, name: str) -> TrackedObject:
        return self.reg.locate(name) if self.mode == "proposed" else self.reg.lookup(name)

    def resume(self, instance_id: int, moved_to: np.ndarray) -> None:
        self.reg.resume(moved_instance=instance_id, moved_to=moved_to if self.mode == "proposed" else None)

    def run(self) -> str:
        frames = [0.0, 1.0] + [float(t) for t in range(1, int(MAX_TIME_S) + 1)]
        ticks = [1.0 + TICK_S * k for k in range(int(MAX_TIME_S / TICK_S))]
        fi = 0
        state = "start"
        dialogue: tuple[str, float] | None = None  # category, when the answer comes
        ambiguous: str | None = None
        removed = False
        target: TrackedObject | None = None
        resume_at = 0
        awaiting_from = 0
        grasp_misses = 0
        for k, now in enumerate(ticks):
            while fi < len(frames) and (frames[fi] < now or (frames[fi] == now and now <= 1.0)):
                if not self.reg.paused:
                    self.frame(frames[fi])
                fi += 1
            if state in ("pick", "drop", "holding"):
                if k < resume_at:
                    continue
                assert target is not None
                if state == "pick":  # the pick ends; the drop starts in the same tick
                    self.world.physics.call_sync(self._lift, self._picked)
                    self._render()
                    self.resume(target.instance_id, target.position.copy())
                    state = "holding"
                if state == "holding":
                    try:
                        bowl = self.reg.lookup("bowl")
                    except PendingFrameError as exc:
                        self.log.append(f"{now:.1f}: the drop waits: {exc}")
                        continue  # the drop waits; perception goes on (the banana is in the gripper)
                    except FrameError as exc:
                        return f"failed safely: no bowl to drop in ({exc})"
                    self._check_drop(bowl)
                    self.reg.pause()
                    self.world.physics.call_sync(self._into_bowl, self._picked)
                    self._render()
                    release = bowl.pose_in_base.transform_point(DROP_IN_BOWL)
                    self._drop_release = release
                    state, resume_at = "drop", k + DROP_TICKS
                    continue
                self.resume(target.instance_id, self._drop_release)
                state, awaiting_from = "dropped", self.reg.update_count
                continue
            if state == "dropped" and self.reg.update_count == awaiting_from:
                continue  # the drop waits for one perception update
            if state == "grasp-missed":
                if k < resume_at:
                    continue
                assert target is not None
                self.resume(target.instance_id, self._missed_at)
                state = self._after_miss
                continue
            # Fallback [scene clear?, disambiguate]
            if dialogue is not None:
                category, answer_at = dialogue
                if self.remove and not removed and now >= answer_at - 10:
                    self.world.physics.call_sync(self.world.take_away, self.remove)
                    self._render()
                    removed = True
                if not self.reg.is_ambiguous(category):
                    dialogue = None  # the scene cleared itself: the dialogue is cancelled
                elif now < answer_at:
                    continue
                else:
                    meant = [o for _, o in self.reg.candidates(category) if self._nearest(o) == self._meant(category)]
                    if not meant:
                        return f"failed safely: no candidate is the {category} meant"
                    # The person says yes to the first candidate asked about that is the one meant.
                    self.reg.resolve(category, meant[0].instance_id)
                    dialogue = None
            elif ambiguous is not None:
                if self.reg.is_ambiguous(ambiguous):
                    dialogue = (ambiguous, now + float(self.rng.uniform(TICK_S, 35.0)))
                    ambiguous = None
                    continue
                ambiguous = None
            # "banana in bowl?": bowl first, then banana
            try:
                bowl = self.pose_of("bowl")
                banana = self.pose_of("banana")
            except LostFrameError as exc:
                return f"failed safely: {exc}"
            except AmbiguousFrameError as exc:
                if state == "dropped":
                    return f"failed safely: after the drop {exc}"
                ambiguous = exc.category
                continue
            except FrameError:
                banana = None
            if state == "dropped":
                if banana is None:
                    continue  # pending or unknown: the pick below would wait too
                assert target is not None
                if banana.instance_id != target.instance_id:
                    raise WrongObject(f"after the drop 'banana' is instance {banana.instance_id}, "
                                      f"not the dropped {target.instance_id}")
                offset = bowl.pose_in_base.inverse().transform_point(banana.position) - DROP_IN_BOWL
                if float(np.hypot(offset[0], offset[1])) <= 0.10 and abs(offset[2]) <= 0.10:
                    if self._truth_at(banana.position, "banana") != self.intended:
                        raise WrongObject(f"'banana' in the bowl is {self._truth_at(banana.position)}")
                    return "success"
                # Not in the bowl: the tree would pick it again where the registry says it is.
                got = self._truth_at(banana.position)
                if got is None:
                    grasp_misses += 1
                    if grasp_misses > 3:
                        return "failed safely: keeps grasping at nothing"
                    self.log.append(f"{now:.1f}: grasp at nothing {banana.position.round(3)}")
                    self._missed_at, self._after_miss = banana.position.copy(), state
                    self.reg.pause()
                    state, resume_at = "grasp-missed", k + PICK_TICKS
                    continue
                if got != self.intended:
                    raise WrongObject(f"after the drop the tree would pick {got}, meant {self.intended}")
                return "failed safely: the banana is not in the bowl"
            # pick banana
            try:
                target = self.pose_of("banana")
            except LostFrameError as exc:
                return f"failed safely: {exc}"
            except AmbiguousFrameError as exc:
                ambiguous = exc.category
                continue
            except (PendingFrameError, UnknownFrameError):
                continue
            got = self._truth_at(target.position)
            if got is None:  # nothing there (a banana taken away): the gripper closes on nothing
                grasp_misses += 1
                if grasp_misses > 3:
                    return "failed safely: keeps grasping at nothing"
                self.log.append(f"{now:.1f}: grasp at nothing {target.position.round(3)}")
                self._missed_at, self._after_miss = target.position.copy(), state
                self.reg.pause()
                state, resume_at = "grasp-missed", k + PICK_TICKS
                continue
            if got != self.intended:
                raise WrongObject(f"picked {got} at {target.position.round(3)} (instance {target.instance_id}), meant {self.intended}")
            self.log.append(f"{now:.1f}: pick instance {target.instance_id} = {got}")
            self._picked = got
            self.reg.pause()
            state, resume_at = "pick", k + PICK_TICKS
        return "failed safely: out of time"

    def _check_drop(self, bowl: TrackedObject) -> None:
        if self._truth_at(bowl.position, "bowl") != self.bowl:
            raise WrongObject(f"the drop's bowl at {bowl.position.round(3)} is no bowl")


def run_once(seed: int, mode: str = "proposed", trace: Callable[[str], None] | None = None) -> str:
    """One run; returns "success", "failed safely: …", or "WRONG: …"."""
    if mode not in ("proposed", "current"):
        raise ValueError(f"mode must be 'proposed' or 'current', got {mode!r}")
    harness = _Harness(seed, mode)
    try:
        outcome = harness.run()
    except WrongObject as exc:
        outcome = f"WRONG: {exc} (seed {seed})"
    finally:
        harness.world.close()
    if trace is not None:
        for line in harness.log:
            trace(line)
    return outcome


def _outcomes(seeds: range) -> list[str]:
    return [run_once(s) for s in seeds]


def test_never_the_wrong_banana_in_30_noisy_runs() -> None:
    outcomes = _outcomes(range(30))
    assert not [o for o in outcomes if o.startswith("WRONG")]
    assert sum(o == "success" for o in outcomes) >= 27, outcomes


@pytest.mark.slow
def test_never_the_wrong_banana_in_200_noisy_runs() -> None:
    outcomes = _outcomes(range(1000, 1200))
    assert not [o for o in outcomes if o.startswith("WRONG")], [o for o in outcomes if o.startswith("WRONG")]
    assert sum(o == "success" for o in outcomes) >= 190, [o for o in outcomes if o != "success"]
