"""Never the wrong object: with detection noise on, the registry never hands the robot another banana.

A light harness of the perception side of a run (the runtime's TaskRun does the same with the
tree): perception at 1 Hz on sim renders through a noisy detector, a tick every 3 s that looks up
``banana``, a simulated person who answers from ground truth after a while, sometimes a banana
taken away during the dialogue, then a pick (paused perception, the banana moved into the bowl)
and the drop's look-up after resume. The scene is static between events, so each state is
rendered once and the noise is drawn afresh for every perception frame.
"""

from __future__ import annotations

import numpy as np
import pytest

from agent.clock import SimClock
from sim.camera import SimCamera
from sim.scene import Scene, SceneError
from sim.world import SimWorld
from vision.detectors import SegmentationDetector
from vision.noise import DetectionNoise, apply_noise
from vision.registry import AmbiguousFrameError, FrameRegistry, PendingFrameError, UnknownFrameError

NOISE = DetectionNoise(miss_p=0.15, position_sigma_m=0.005, yaw_sigma_deg=4.0, wrong_category_p=0.08,
                       spurious_per_frame=0.2)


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


def _nearest(world: SimWorld, scene: Scene, position: np.ndarray, category: str) -> str:
    truth = world.object_frames()
    ids = [o.id for o in scene.objects if o.category == category and np.linalg.norm(truth[o.id].position[:2]) < 2.0]
    return min(ids, key=lambda i: float(np.linalg.norm(truth[i].position[:2] - position[:2])))


def run_once(seed: int) -> str:
    """One run; returns "success", "failed safely: …", or "WRONG: …"."""
    rng = np.random.default_rng(seed)
    scene = _scene(rng)
    intended = next(o.id for o in scene.objects if o.intended)
    bowl = next(o.id for o in scene.objects if o.category == "bowl")
    remove = len([o for o in scene.objects if o.category == "banana"]) == 2 and rng.random() < 0.3
    world = SimWorld.create(scene, robot_model="primitive", camera_size=(320, 240), seed=seed)
    try:
        camera = SimCamera(world, SimClock())
        detector = SegmentationDetector()
        clean = detector.detect(camera.capture_sync())
        reg = FrameRegistry()
        dialogue_end: float | None = None
        removed_at: float | None = None
        for t in range(0, 400):
            reg.update(apply_noise(clean, NOISE, rng), float(t))
            if t % 3:
                continue
            if dialogue_end is not None:  # the dialogue runs
                if remove and removed_at is None and t >= dialogue_end - 10:
                    other = next(o.id for o in scene.objects if o.category == "banana" and o.id != intended)
                    world.physics.call_sync(world.take_away, other)
                    clean = detector.detect(camera.capture_sync())
                    removed_at = t
                if not reg.is_ambiguous("banana"):
                    dialogue_end = None  # the scene cleared itself: no answer needed
                    continue
                if t < dialogue_end:
                    continue
                meant = [o for _, o in reg.candidates("banana") if _nearest(world, scene, o.position, "banana") == intended]
                if len(meant) == 1:
                    reg.resolve("banana", meant[0].instance_id)
                    dialogue_end = None
                else:
                    dialogue_end = t + 15  # the person's answer fits none: ask again
                continue
            try:
                target = reg.lookup("banana")
            except AmbiguousFrameError:
                dialogue_end = t + int(rng.integers(15, 35))
                continue
            except (UnknownFrameError, PendingFrameError):
                continue  # wait for perception
            picked = _nearest(world, scene, target.position, "banana")
            if picked != intended:
                return f"WRONG: picked {picked}, meant {intended} (seed {seed})"
            # pick and drop: the arm hides the scene; the banana ends in the bowl
            reg.pause()
            bowl_xy = world.object_frames()[bowl].position[:2]
            body = world.bodies[picked]

            def into_bowl() -> None:
                _, orn = world.pb.getBasePositionAndOrientation(body, physicsClientId=world.client)
                world.pb.resetBasePositionAndOrientation(body, (bowl_xy[0], bowl_xy[1], 0.04), orn,
                                                         physicsClientId=world.client)

            world.physics.call_sync(into_bowl)
            world.step(120)
            clean = detector.detect(camera.capture_sync())
            reg.resume(moved_instance=target.instance_id)
            for k in range(1, 4):
                reg.update(apply_noise(clean, NOISE, rng), float(t + k))
            try:
                after = reg.lookup("banana")
            except (AmbiguousFrameError, UnknownFrameError, PendingFrameError) as exc:
                return f"failed safely: after the drop {exc}"
            seen_again = after.last_seen_s > t
            if after.instance_id != target.instance_id or (seen_again and _nearest(world, scene, after.position, "banana") != intended):
                return f"WRONG: after the drop 'banana' is {_nearest(world, scene, after.position, 'banana')} (seed {seed})"
            return "success"
        return "failed safely: out of time"
    finally:
        world.close()


def _outcomes(seeds: range) -> list[str]:
    return [run_once(s) for s in seeds]


def test_never_the_wrong_banana_in_30_noisy_runs() -> None:
    outcomes = _outcomes(range(30))
    assert not [o for o in outcomes if o.startswith("WRONG")]
    assert sum(o == "success" for o in outcomes) >= 27, outcomes


@pytest.mark.slow
def test_never_the_wrong_banana_in_200_noisy_runs() -> None:
    outcomes = _outcomes(range(1000, 1200))
    assert not [o for o in outcomes if o.startswith("WRONG")]
    assert sum(o == "success" for o in outcomes) >= 190, [o for o in outcomes if o != "success"]
