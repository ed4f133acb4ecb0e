"""Detection noise: the rates and spreads it is given, reproducible from the seed; and the registry survives it."""

from __future__ import annotations

import numpy as np
import pytest

from core.pose import Pose
from vision.noise import DetectionNoise, NoisyDetector, apply_noise
from vision.registry import Detection, FrameRegistry
from vision.detectors import SegmentationDetector

CLEAN = [Detection("banana", Pose.from_xyz_yaw(0.4, -0.1, 0.03)), Detection("bowl", Pose.from_xyz_yaw(0.5, 0.25, 0.01))]


def test_noise_has_the_rates_and_spread_it_was_given() -> None:
    noise = DetectionNoise(miss_p=0.2, position_sigma_m=0.005, wrong_category_p=0.1)
    rng = np.random.default_rng(1)
    frames = [apply_noise(CLEAN, noise, rng) for _ in range(3000)]
    seen = sum(len(f) for f in frames) / (2 * len(frames))
    assert seen == pytest.approx(0.8, abs=0.02)
    wrong = [d for f in frames for d in f if d.category not in ("banana", "bowl")] + \
        [d for f in frames for d in f if d.category == "bowl" and d.pose_in_base.position[0] < 0.45]
    assert len(wrong) / sum(len(f) for f in frames) == pytest.approx(0.1, abs=0.02)
    xs = [d.pose_in_base.position[0] - 0.4 for f in frames for d in f if abs(d.pose_in_base.position[1] + 0.1) < 0.05]
    assert np.std(xs) == pytest.approx(0.005, rel=0.1)


def test_the_same_seed_gives_the_same_noise_and_no_noise_changes_nothing() -> None:
    noise = DetectionNoise.typical()
    a = apply_noise(CLEAN, noise, np.random.default_rng(7))
    b = apply_noise(CLEAN, noise, np.random.default_rng(7))
    assert [(d.category, *d.pose_in_base.position) for d in a] == [(d.category, *d.pose_in_base.position) for d in b]
    assert apply_noise(CLEAN, DetectionNoise(), np.random.default_rng(0)) == CLEAN


@pytest.mark.parametrize("bad", [{"miss_p": 1.5}, {"wrong_category_p": -0.1}, {"position_sigma_m": -1.0}])
def test_bad_noise_settings_are_refused(bad) -> None:
    with pytest.raises(ValueError):
        DetectionNoise(**bad)


def test_a_noise_model_without_a_seeded_generator_is_refused() -> None:
    with pytest.raises(ValueError, match="Generator"):
        SegmentationDetector(noise=DetectionNoise.typical())


def test_noisy_detector_wraps_any_detector() -> None:
    class Fixed:
        def detect(self, frame):
            return list(CLEAN)

    noisy = NoisyDetector(Fixed(), DetectionNoise(miss_p=1.0), np.random.default_rng(0))
    assert noisy.detect(None) == []  # type: ignore[arg-type]


def test_the_registry_keeps_exactly_the_real_objects_through_long_noisy_runs() -> None:
    noise = DetectionNoise(miss_p=0.15, position_sigma_m=0.006, wrong_category_p=0.08, spurious_per_frame=0.2)
    scene = [*CLEAN, Detection("banana", Pose.from_xyz_yaw(0.45, 0.12, 0.03))]
    rng = np.random.default_rng(3)
    # A detector that misses 15 % of frames needs more misses before an object counts as taken away;
    # over 2000 frames the names must never change, so 7 here (0.15 ** 7: once in 4 million frames).
    reg = FrameRegistry(absent_frames=7)
    for t in range(2):
        reg.update(scene, float(t))
    names = reg.name_map()
    for t in range(2, 2000):
        reg.update(apply_noise(scene, noise, rng), float(t))
        assert reg.name_map() == names, f"frame {t}"
    for name, truth in (("banana_1", scene[0]), ("banana_2", scene[2])):
        assert np.linalg.norm(reg.lookup(name).position - truth.pose_in_base.position) < 0.008
