"""The simulated person's oracle: which of the robot's names stands for the object the scene marks ``intended``.

Why its own module: the simulated person answers truthfully only if it knows what the robot's
names (``banana_1``, ``banana_2``) refer to on the table. The simulated run asks with the
simulator's ground truth, the ROS 2 agent with the positions in the scene file (no ground truth
crosses ROS); both ask the same question here.
"""

from __future__ import annotations

import numpy as np

from sim.scene import Scene
from vision.registry import FrameError, FrameRegistry

#: How far a registry instance may be from a scene object to stand for it, metres.
SAME_OBJECT_RADIUS_M = 0.10


def is_intended_in(scene: Scene, registry: FrameRegistry, positions_m: dict[int, np.ndarray], instance_name: str,
                   radius_m: float = SAME_OBJECT_RADIUS_M) -> bool:
    """Does the registry instance ``instance_name`` stand for the scene object marked ``intended``,
    given where the scene objects are (``positions_m``, by index)?

    The name is the one the question used: it stands for the object last called so
    (:meth:`~vision.registry.FrameRegistry.last_known`), even while the detector misses it — a
    person sees the table, not our detector. An object the registry no longer knows is not meant.
    """
    try:
        obj = registry.last_known(instance_name)
    except FrameError:
        return False
    index = scene.index_at(obj.position, positions_m, obj.category)
    if index is None or np.linalg.norm(positions_m[index][:2] - obj.position[:2]) > radius_m:
        return False  # e.g. the object was taken away: nobody means what is no longer there
    return bool(scene.objects[index].intended)
