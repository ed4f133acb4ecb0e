"""Table objects of COCO categories at real sizes and masses, built procedurally in PyBullet.

Why procedural: no model registry has a banana or a bowl that PyBullet can load without a download,
and primitives keep collisions cheap and robust. A banana is a chain of capsules along an arc
(``createCollisionShapeArray``); a bowl and a cup are a ring of tilted boxes on a base, so what is
dropped into them stays inside.

Frame convention (everyone relies on it): an object's reference frame is its *grasp frame*: the
point a camera looking straight down sees at the grasp point (banana: top surface at the middle of
its arc; bowl: inner bottom at its centre; apple/orange/ball: the top; cup: the rim centre; bottle:
the cap), z up, x along the object's main axis (its yaw). The body's own PyBullet frame sits at
the centre of its footprint on the table; :attr:`CategorySpec.grasp_offset_m` and
:attr:`CategorySpec.com_offset_m` relate the two.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from core.pose import quat_from_rpy

RGBA = tuple[float, float, float, float]


@dataclass(frozen=True)
class CategorySpec:
    """What sim/ needs to know about one category; sizes in metres, mass in kilograms."""

    name: str
    mass_kg: float
    rgba: RGBA
    #: grasp frame origin in the body frame (body frame: footprint centre on the table, x = main axis)
    grasp_offset_m: tuple[float, float, float]
    #: centre of mass in the body frame (PyBullet reports the base at its inertial frame)
    com_offset_m: tuple[float, float, float]
    #: the footprint as circles (x, y, radius) in the body frame, for overlap checks
    footprint: tuple[tuple[float, float, float], ...]
    height_m: float
    #: width between the fingers when grasped across the main axis; None when the gripper cannot hold it
    grasp_width_m: float | None
    #: a container: things dropped within ``opening_radius_m`` of its centre land inside
    opening_radius_m: float = 0.0
    shape: dict[str, float] = field(default_factory=dict)

    @property
    def graspable(self) -> bool:
        return self.grasp_width_m is not None

    @property
    def is_sphere(self) -> bool:
        """A ball (apple, orange, sports ball): wider than the open fingers below its top cap."""
        return set(self.shape) == {"radius"}

    @property
    def rotationally_symmetric(self) -> bool:
        """Turned about its vertical axis it looks the same (one centred footprint circle: bowl, cup,
        apple, bottle). Its frame then has no yaw of its own: vision gives it yaw 0 (vision/grasp.py),
        and so must the ground truth, or a pose learned in its frame turns with a yaw nobody sees."""
        return (len(self.footprint) == 1 and self.footprint[0][:2] == (0.0, 0.0)
                and self.grasp_offset_m[:2] == (0.0, 0.0))


# --- banana ------------------------------------------------------------------------------------
_BANANA_LENGTH = 0.17  # along the arc
_BANANA_RADIUS = 0.018  # 3.6 cm thick
_BANANA_BEND = 0.11  # radius of the arc's centre line
_BANANA_SEGMENTS = 7


def _banana_centres() -> list[tuple[float, float, float]]:
    """Centre, tangent angle of each capsule; the arc's middle at the origin, bulging to +y."""
    total = _BANANA_LENGTH / _BANANA_BEND
    out = []
    for k in range(_BANANA_SEGMENTS):
        a = -total / 2 + total * (k + 0.5) / _BANANA_SEGMENTS
        out.append((_BANANA_BEND * math.sin(a), _BANANA_BEND * (math.cos(a) - 1.0), a))
    return out


def _banana_sagitta() -> float:
    return _BANANA_BEND * (1 - math.cos(_BANANA_LENGTH / _BANANA_BEND / 2))


def _box_ring(radius_bottom: float, radius_top: float, height: float, base_z: float, count: int) -> list[dict]:
    """Tilted wall boxes of a bowl/cup: position, orientation, half extents."""
    parts = []
    tilt = math.atan2(radius_top - radius_bottom, height)
    slant = math.hypot(height, radius_top - radius_bottom)
    mid_r = (radius_top + radius_bottom) / 2
    half_width = math.pi * max(radius_top, radius_bottom) / count * 1.15
    for k in range(count):
        phi = 2 * math.pi * k / count
        # wall box: local x tangential, y radial thickness, z along the slant (tilted outward)
        orientation = tuple(quat_from_rpy(-tilt, 0.0, phi - math.pi / 2))
        parts.append(
            {
                "position": (mid_r * math.cos(phi), mid_r * math.sin(phi), base_z + height / 2),
                "orientation": orientation,
                "half_extents": (half_width, 0.003, slant / 2),
            }
        )
    return parts


CATEGORIES: dict[str, CategorySpec] = {}


def _add(spec: CategorySpec) -> None:
    CATEGORIES[spec.name] = spec


_sag = _banana_sagitta()
_add(CategorySpec(
    name="banana", mass_kg=0.12, rgba=(0.95, 0.82, 0.18, 1.0),
    grasp_offset_m=(0.0, 0.0, 2 * _BANANA_RADIUS), com_offset_m=(0.0, -_sag / 2, _BANANA_RADIUS),
    footprint=tuple((x, y, _BANANA_RADIUS) for x, y, _ in _banana_centres()),
    height_m=2 * _BANANA_RADIUS, grasp_width_m=2 * _BANANA_RADIUS,
))
_add(CategorySpec(
    name="bowl", mass_kg=0.35, rgba=(0.25, 0.45, 0.85, 1.0),
    grasp_offset_m=(0.0, 0.0, 0.008), com_offset_m=(0.0, 0.0, 0.02),
    footprint=((0.0, 0.0, 0.09),), height_m=0.07, grasp_width_m=None, opening_radius_m=0.08,
    shape={"radius_bottom": 0.055, "radius_top": 0.09, "base": 0.008},
))
_add(CategorySpec(
    name="cup", mass_kg=0.25, rgba=(0.93, 0.93, 0.9, 1.0),
    grasp_offset_m=(0.0, 0.0, 0.095), com_offset_m=(0.0, 0.0, 0.035),
    footprint=((0.0, 0.0, 0.042),), height_m=0.095, grasp_width_m=None, opening_radius_m=0.035,
    shape={"radius_bottom": 0.035, "radius_top": 0.042, "base": 0.008},
))
_add(CategorySpec(
    name="apple", mass_kg=0.18, rgba=(0.75, 0.08, 0.08, 1.0),
    grasp_offset_m=(0.0, 0.0, 0.074), com_offset_m=(0.0, 0.0, 0.037),
    footprint=((0.0, 0.0, 0.037),), height_m=0.074, grasp_width_m=None, shape={"radius": 0.037},
))
_add(CategorySpec(
    name="orange", mass_kg=0.2, rgba=(1.0, 0.55, 0.05, 1.0),
    grasp_offset_m=(0.0, 0.0, 0.076), com_offset_m=(0.0, 0.0, 0.038),
    footprint=((0.0, 0.0, 0.038),), height_m=0.076, grasp_width_m=None, shape={"radius": 0.038},
))
_add(CategorySpec(
    name="sports ball", mass_kg=0.058, rgba=(0.8, 0.9, 0.15, 1.0),
    grasp_offset_m=(0.0, 0.0, 0.067), com_offset_m=(0.0, 0.0, 0.0335),
    footprint=((0.0, 0.0, 0.0335),), height_m=0.067, grasp_width_m=None, shape={"radius": 0.0335},
))
_add(CategorySpec(
    name="bottle", mass_kg=0.3, rgba=(0.3, 0.7, 0.75, 1.0),
    grasp_offset_m=(0.0, 0.0, 0.23), com_offset_m=(0.0, 0.0, 0.09),
    footprint=((0.0, 0.0, 0.033),), height_m=0.23, grasp_width_m=0.028,
    shape={"radius": 0.033, "body": 0.18, "neck_radius": 0.014, "neck": 0.05},
))
_add(CategorySpec(
    name="carrot", mass_kg=0.07, rgba=(0.95, 0.45, 0.1, 1.0),
    grasp_offset_m=(0.0, 0.0, 0.03), com_offset_m=(0.0, 0.0, 0.015),
    footprint=((-0.06, 0.0, 0.015), (0.0, 0.0, 0.015), (0.06, 0.0, 0.015)), height_m=0.03,
    grasp_width_m=0.03, shape={"radius": 0.015, "length": 0.15},
))
_add(CategorySpec(
    name="cell phone", mass_kg=0.17, rgba=(0.08, 0.08, 0.1, 1.0),
    grasp_offset_m=(0.0, 0.0, 0.009), com_offset_m=(0.0, 0.0, 0.0045),
    footprint=((-0.05, 0.0, 0.036), (0.0, 0.0, 0.036), (0.05, 0.0, 0.036)), height_m=0.009,
    grasp_width_m=None, shape={"length": 0.15, "width": 0.072, "height": 0.009},
))
_add(CategorySpec(
    name="book", mass_kg=0.4, rgba=(0.15, 0.25, 0.5, 1.0),
    grasp_offset_m=(0.0, 0.0, 0.03), com_offset_m=(0.0, 0.0, 0.015),
    footprint=tuple((x, y, 0.055) for x in (-0.06, 0.0, 0.06) for y in (-0.04, 0.04)), height_m=0.03,
    grasp_width_m=None, shape={"length": 0.23, "width": 0.15, "height": 0.03},
))

#: Categories whose instances are picked in the demonstrations and tests.
GRASPABLE = tuple(name for name, spec in CATEGORIES.items() if spec.graspable)


def footprint_in_table(spec: CategorySpec, x: float, y: float, yaw_rad: float) -> list[tuple[float, float, float]]:
    """The category's footprint circles placed at (x, y, yaw) in the base frame."""
    c, s = math.cos(yaw_rad), math.sin(yaw_rad)
    return [(x + c * px - s * py, y + s * px + c * py, r) for px, py, r in spec.footprint]


def footprints_overlap(a: list[tuple[float, float, float]], b: list[tuple[float, float, float]],
                       clearance_m: float = 0.005) -> bool:
    return any(math.hypot(ax - bx, ay - by) < ar + br + clearance_m for ax, ay, ar in a for bx, by, br in b)


def build(pb: object, client: int, spec: CategorySpec, x: float, y: float, yaw_rad: float) -> int:
    """Create one object of ``spec`` standing on the table (z = 0) at (x, y, yaw); returns its body id.

    ``pb`` is the pybullet module; call only from the thread that owns ``client``.
    """
    shapes = _shapes(pb, client, spec)
    com = np.array(spec.com_offset_m)
    col = pb.createCollisionShapeArray(  # type: ignore[attr-defined]
        shapeTypes=[s["type"] for s in shapes],
        radii=[s.get("radius", 0.0) for s in shapes],
        halfExtents=[s.get("half_extents", (0.0, 0.0, 0.0)) for s in shapes],
        lengths=[s.get("length", 0.0) for s in shapes],
        collisionFramePositions=[tuple(np.array(s["position"]) - com) for s in shapes],
        collisionFrameOrientations=[s["orientation"] for s in shapes],
        physicsClientId=client,
    )
    vis = pb.createVisualShapeArray(  # type: ignore[attr-defined]
        shapeTypes=[s["type"] for s in shapes],
        radii=[s.get("radius", 0.0) for s in shapes],
        halfExtents=[s.get("half_extents", (0.0, 0.0, 0.0)) for s in shapes],
        lengths=[s.get("length", 0.0) for s in shapes],
        rgbaColors=[spec.rgba for _ in shapes],
        visualFramePositions=[tuple(np.array(s["position"]) - com) for s in shapes],
        visualFrameOrientations=[s["orientation"] for s in shapes],
        physicsClientId=client,
    )
    c, s_ = math.cos(yaw_rad), math.sin(yaw_rad)
    world_com = (x + c * com[0] - s_ * com[1], y + s_ * com[0] + c * com[1], com[2] + 0.0005)
    body = pb.createMultiBody(  # type: ignore[attr-defined]
        baseMass=spec.mass_kg,
        baseCollisionShapeIndex=col,
        baseVisualShapeIndex=vis,
        basePosition=world_com,
        baseOrientation=tuple(quat_from_rpy(0.0, 0.0, yaw_rad)),
        physicsClientId=client,
    )
    pb.changeDynamics(body, -1, lateralFriction=0.8, rollingFriction=0.001, spinningFriction=0.001,  # type: ignore[attr-defined]
                      physicsClientId=client)
    return int(body)


def _shapes(pb: object, client: int, spec: CategorySpec) -> list[dict]:
    """Primitive parts of a category in its body frame."""
    ident = (0.0, 0.0, 0.0, 1.0)
    bullet = pb  # untyped: PyBullet has no stubs
    if spec.name == "banana":
        seg = _BANANA_LENGTH / _BANANA_SEGMENTS
        parts = []
        for cx, cy, a in _banana_centres():
            # capsule axis is z: lay it along the arc tangent (x rotated by a)
            orientation = tuple(quat_from_rpy(0.0, math.pi / 2, a))
            parts.append({"type": bullet.GEOM_CAPSULE, "radius": _BANANA_RADIUS, "length": seg * 0.9,  # type: ignore[attr-defined]
                          "position": (cx, cy, _BANANA_RADIUS), "orientation": orientation})
        return parts
    if spec.name in ("bowl", "cup"):
        base = spec.shape["base"]
        # the base: two square plates turned 45 degrees (an octagon); PyBullet's visual shape arrays
        # crash when cylinders and boxes are mixed
        half = spec.shape["radius_bottom"] * 0.93
        parts = [{"type": bullet.GEOM_BOX, "half_extents": (half, half, base / 2),  # type: ignore[attr-defined]
                  "position": (0.0, 0.0, base / 2), "orientation": tuple(quat_from_rpy(0.0, 0.0, turn))}
                 for turn in (0.0, math.pi / 4)]
        # at most 16 parts: PyBullet crashes on visual shape arrays with colours beyond that
        for wall in _box_ring(spec.shape["radius_bottom"], spec.shape["radius_top"], spec.height_m - base, base, 14):
            parts.append({"type": bullet.GEOM_BOX, "half_extents": wall["half_extents"],  # type: ignore[attr-defined]
                          "position": wall["position"], "orientation": wall["orientation"]})
        return parts
    if spec.name in ("apple", "orange", "sports ball"):
        r = spec.shape["radius"]
        return [{"type": bullet.GEOM_SPHERE, "radius": r, "position": (0.0, 0.0, r), "orientation": ident}]  # type: ignore[attr-defined]
    if spec.name == "bottle":
        r, body_h, nr, neck = (spec.shape[k] for k in ("radius", "body", "neck_radius", "neck"))
        return [
            {"type": bullet.GEOM_CYLINDER, "radius": r, "length": body_h, "position": (0.0, 0.0, body_h / 2),  # type: ignore[attr-defined]
             "orientation": ident},
            {"type": bullet.GEOM_CYLINDER, "radius": nr, "length": neck, "position": (0.0, 0.0, body_h + neck / 2),  # type: ignore[attr-defined]
             "orientation": ident},
        ]
    if spec.name == "carrot":
        r, length = spec.shape["radius"], spec.shape["length"]
        orientation = tuple(quat_from_rpy(0.0, math.pi / 2, 0.0))
        return [{"type": bullet.GEOM_CAPSULE, "radius": r, "length": length - 2 * r, "position": (0.0, 0.0, r),  # type: ignore[attr-defined]
                 "orientation": orientation}]
    if spec.name in ("cell phone", "book"):
        hx, hy, hz = spec.shape["length"] / 2, spec.shape["width"] / 2, spec.shape["height"] / 2
        return [{"type": bullet.GEOM_BOX, "half_extents": (hx, hy, hz), "position": (0.0, 0.0, hz),  # type: ignore[attr-defined]
                 "orientation": ident}]
    raise KeyError(spec.name)
