"""The snapshot's object poses: the body frame from PyBullet's centre-of-mass pose, as the pose algebra says."""

from __future__ import annotations

import numpy as np

from core.pose import Pose, quat_from_rpy
from sim.objects import CATEGORIES
from sim.world import _body_frame


def test_the_body_frame_is_the_centre_of_mass_pose_moved_back_by_the_rotated_offset() -> None:
    rng = np.random.default_rng(5)
    for spec in CATEGORIES.values():
        for _ in range(20):
            com = Pose(rng.uniform(-0.5, 0.5, 3), quat_from_rpy(*rng.uniform(-np.pi, np.pi, 3)))
            expected = com.compose(Pose(-np.array(spec.com_offset_m)))
            got = _body_frame(tuple(com.position), tuple(com.orientation), spec.com_offset_m)
            assert np.allclose(got.position, expected.position, atol=1e-12)
            assert np.allclose(got.orientation, expected.orientation, atol=1e-12)
