"""Placements for the pick-and-drop sweeps: a designed set that spans the workspace, and random draws.

The tests run the designed set (corners and edges of each arm's region at both yaw extremes, the centre,
and a few seeded random draws) and require every one to succeed; ``bench/bench_sim.py --sweeps`` runs 50
random draws per sweep and prints the success rates (the 98 % claim), which are too slow for every CI run.
"""

from __future__ import annotations

import numpy as np

from sim.demonstrator import gripper_fits
from sim.scene import Scene, SceneError
from sim.world import SimWorld

#: (banana x, banana |y|, banana yaw, bowl x, bowl |y|): the banana at the corners of its region at both yaw
#: extremes with the bowl at the far corner, then the centre square and diagonal.
_SAME_SIDE = (
    (0.30, 0.02, -90, 0.50, 0.28), (0.30, 0.02, 90, 0.50, 0.28),
    (0.52, 0.02, -90, 0.32, 0.28), (0.52, 0.02, 90, 0.32, 0.28),
    (0.30, 0.28, -90, 0.50, 0.10), (0.30, 0.28, 90, 0.50, 0.10),
    (0.52, 0.28, -90, 0.32, 0.10), (0.52, 0.28, 90, 0.32, 0.10),
    (0.41, 0.15, 0, 0.32, 0.30), (0.41, 0.15, 45, 0.50, 0.30),
)
#: Across the table: the banana at |y| in [0.04, 0.30] on one side, the bowl at |y| in [0.10, 0.30] on the other.
#: The far outer corner is (0.52, 0.28), not (0.55, 0.30): no arm reaches a banana there pointing down (a random
#: draw lands there rarely, which is what the sweep's one allowed failure in 50 was for); and no one arm reaches
#: both a banana at the far outer corner and a bowl at the other side's (no handover), so that pair is not here.
_ACROSS = (
    (0.30, 0.04, -90, 0.56, 0.30), (0.55, 0.04, 90, 0.32, 0.30),
    (0.30, 0.30, 90, 0.56, 0.10), (0.52, 0.28, -90, 0.32, 0.10),
    (0.30, 0.30, -90, 0.32, 0.30), (0.52, 0.28, 90, 0.32, 0.30),
    (0.42, 0.17, 0, 0.44, 0.20), (0.42, 0.17, 45, 0.44, 0.20),
)


def _scene(banana: tuple[float, float, float], bowl: tuple[float, float]) -> Scene:
    return Scene.from_dict({"objects": [
        {"category": "banana", "position": [banana[0], banana[1]], "yaw": banana[2]},
        {"category": "bowl", "position": [bowl[0], bowl[1]]},
    ]}, check_reach=False)


def random_single_banana(rng: np.random.Generator, side: float) -> Scene:
    """A banana anywhere on one arm's side of the workspace, the bowl on the same side."""
    while True:
        try:
            scene = _scene((float(rng.uniform(0.30, 0.52)), float(side * rng.uniform(0.02, 0.28)),
                            float(rng.uniform(-90, 90))),
                           (float(rng.uniform(0.32, 0.50)), float(side * rng.uniform(0.10, 0.30))))
        except SceneError:
            continue
        if gripper_fits(scene, "banana"):  # a bowl rim inside the gripper's housing is a refused pick
            return scene


def opposite_sides(rng: np.random.Generator, side: float) -> Scene:
    """A banana on one side of the table (y sign ``side``), the bowl on the other."""
    while True:
        try:
            return _scene((float(rng.uniform(0.30, 0.55)), float(side * rng.uniform(0.04, 0.30)),
                           float(rng.uniform(-90, 90))),
                          (float(rng.uniform(0.32, 0.56)), float(-side * rng.uniform(0.10, 0.30))))
        except SceneError:
            continue


def designed_single_banana(side: float, seed: int, random_draws: int = 3) -> list[Scene]:
    """The designed same-side set on the ``side`` arm's half, then ``random_draws`` seeded random ones."""
    scenes = [_scene((bx, side * by, yaw), (wx, side * wy)) for bx, by, yaw, wx, wy in _SAME_SIDE]
    rng = np.random.default_rng(seed)
    return scenes + [random_single_banana(rng, side) for _ in range(random_draws)]


def designed_across(seed: int, random_draws: int = 2) -> list[Scene]:
    """The designed across-the-table set, from each side in turn, then seeded random ones."""
    sides = [1.0 if k % 2 == 0 else -1.0 for k in range(len(_ACROSS))]
    scenes = [_scene((bx, side * by, yaw), (wx, -side * wy)) for (bx, by, yaw, wx, wy), side in zip(_ACROSS, sides)]
    rng = np.random.default_rng(seed)
    return scenes + [opposite_sides(rng, 1.0 if k % 2 == 0 else -1.0) for k in range(random_draws)]


def inside_bowl(world: SimWorld, obj_id: str, bowl_id: str) -> bool:
    """Ground truth: the object's centre of mass within the bowl's opening, resting in it.

    Not "below the rim": a 17 cm banana does not fit flat in an 18 cm bowl (its wall slopes
    in to 11 cm at the bottom), so it lies tilted with its centre up to a few centimetres above the rim.
    """
    pose, bowl = world.object_poses()[obj_id], world.object_poses()[bowl_id]
    com = pose.transform_point(np.array(world.specs[obj_id].com_offset_m))
    spec = world.specs[bowl_id]
    return (float(np.linalg.norm(com[:2] - bowl.position[:2])) < spec.opening_radius_m
            and com[2] < bowl.position[2] + spec.height_m + 0.03)
