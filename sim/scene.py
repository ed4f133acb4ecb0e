"""Scenes: which objects stand where on the table, and where the person stands.

The scene file (contract: docs/design.md, 'File formats') is YAML in metres and degrees in the robot base frame, z from
the table::

    objects:
      - {category: banana, position: [0.40, -0.10], yaw: 30}
      - {category: banana, position: [0.45, 0.12], yaw: -20, intended: true}
      - {category: bowl,   position: [0.50, 0.25]}
    user: {position: [1.2, 0.0]}

Every problem is one :class:`SceneError` (a ``ValueError``) whose message names the file and the
object: malformed YAML, a missing file, an unknown category, overlapping objects, a position off
the table or out of both arms' reach.
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Any

import numpy as np

from core.errors import BadInputError
from core.safe_yaml import load_yaml_file
from core.validation import validate_document
from core.workspace import DEFAULT_USER_POSITION_M, TABLE_X_RANGE_M, TABLE_Y_RANGE_M
from sim.objects import CATEGORIES, footprint_in_table, footprints_overlap

if TYPE_CHECKING:  # sim.visibility imports this module
    from sim.visibility import ViewSettings



class SceneError(BadInputError, ValueError):
    """A scene that cannot be used; the message says which file, which object and why."""


@dataclass(frozen=True)
class PlacedObject:
    """One object as the scene file places it on the table; ``id`` is ``obj<k>`` in scene order.

    ``id`` is the ground-truth key (the dialogue's objects carry registry names instead).
    """

    id: str
    category: str
    x_m: float
    y_m: float
    yaw_deg: float = 0.0
    intended: bool = False

    @property
    def yaw_rad(self) -> float:
        return math.radians(self.yaw_deg)


@dataclass(frozen=True)
class Scene:
    objects: tuple[PlacedObject, ...]
    user_position_m: tuple[float, float] = DEFAULT_USER_POSITION_M
    source: str = "<scene>"
    extra: dict[str, Any] = field(default_factory=dict)

    @staticmethod
    def from_dict(data: object, source: str = "<scene>", check_reach: bool = True,
                  check_view: bool | None = None, view: ViewSettings | None = None) -> Scene:
        """Build and validate a scene from parsed YAML; raises :class:`SceneError`.

        ``check_view`` (default: as ``check_reach``) renders the first camera frame as ``view`` (the
        run's robot model and camera; default the YuMi's) and refuses an object the robot would not
        see (:mod:`sim.visibility`).
        """
        scene = _parse(data, source)
        validate(scene, check_reach=check_reach, check_view=check_view, view=view)
        return scene

    def to_dict(self) -> dict[str, Any]:
        objects = []
        for obj in self.objects:
            entry: dict[str, Any] = {"category": obj.category, "position": [round(obj.x_m, 4), round(obj.y_m, 4)],
                                     "yaw": round(obj.yaw_deg, 2)}
            if obj.intended:
                entry["intended"] = True
            objects.append(entry)
        return {"objects": objects, "user": {"position": list(self.user_position_m)}}

    def with_positions(self, placements: dict[str, tuple[float, float, float]]) -> Scene:
        """The same scene with some objects moved: id -> (x_m, y_m, yaw_deg)."""
        objs = tuple(
            replace(o, x_m=placements[o.id][0], y_m=placements[o.id][1], yaw_deg=placements[o.id][2])
            if o.id in placements else o
            for o in self.objects
        )
        return replace(self, objects=objs)

    def categories(self) -> list[str]:
        return [o.category for o in self.objects]

    def first_of(self, category: str) -> PlacedObject:
        for obj in self.objects:
            if obj.category == category:
                return obj
        raise SceneError(f"{self.source}: no {category} in the scene")

    def placed_positions_m(self) -> dict[int, np.ndarray]:
        """Where the file places each object (base frame, z 0 on the table), by index into ``objects``."""
        return {i: np.array([o.x_m, o.y_m, 0.0]) for i, o in enumerate(self.objects)}

    def index_at(self, position_m: np.ndarray, positions_m: dict[int, np.ndarray],
                 category: str | None = None) -> int | None:
        """The object (index into ``objects``) whose position in ``positions_m`` is nearest to
        ``position_m`` (base frame, compared in x and y), of ``category`` when given."""
        best, best_d = None, float("inf")
        for i, obj in enumerate(self.objects):
            if (category is not None and obj.category != category) or i not in positions_m:
                continue
            d = float(np.linalg.norm(positions_m[i][:2] - np.asarray(position_m)[:2]))
            if d < best_d:
                best, best_d = i, d
        return best


def _parse(data: object, source: str) -> Scene:
    """The document checked against :class:`sim.scene_schema.SceneFile`, then built."""
    from sim.scene_schema import SceneFile

    doc = validate_document(SceneFile, data, source, SceneError)
    objects = tuple(PlacedObject(f"obj{k}", o.category, o.position[0], o.position[1], o.yaw, o.intended)
                    for k, o in enumerate(doc.objects))
    user_xy = doc.user.position if doc.user is not None else DEFAULT_USER_POSITION_M
    extra: dict[str, Any] = {}
    if doc.events is not None:
        for i, event in enumerate(doc.events):
            if event.remove >= len(objects):
                raise SceneError(f"{source}: events[{i}].remove: expected the index of an object "
                                 f"(0..{len(objects) - 1}), got {event.remove}")
        extra["events"] = [e.model_dump(exclude_none=True) for e in doc.events]
    return Scene(objects, (float(user_xy[0]), float(user_xy[1])), source, extra)


def validate(scene: Scene, check_reach: bool = True,
             reach: Callable[[PlacedObject], bool] | None = None, check_view: bool | None = None,
             view: ViewSettings | None = None) -> None:
    """Raise :class:`SceneError` for the first object off the table, overlapping, out of reach, or unseen."""
    src = scene.source
    for obj in scene.objects:
        name = f"{obj.id} ({obj.category})"
        spec = CATEGORIES[obj.category]
        for px, py, r in footprint_in_table(spec, obj.x_m, obj.y_m, obj.yaw_rad):
            if not (TABLE_X_RANGE_M[0] <= px - r and px + r <= TABLE_X_RANGE_M[1]
                    and TABLE_Y_RANGE_M[0] <= py - r and py + r <= TABLE_Y_RANGE_M[1]):
                raise SceneError(
                    f"{src}: {name} at ({obj.x_m:.3f}, {obj.y_m:.3f}) is off the table "
                    f"(x {TABLE_X_RANGE_M[0]}..{TABLE_X_RANGE_M[1]} m, y {TABLE_Y_RANGE_M[0]}..{TABLE_Y_RANGE_M[1]} m)"
                )
    for i, a in enumerate(scene.objects):
        fa = footprint_in_table(CATEGORIES[a.category], a.x_m, a.y_m, a.yaw_rad)
        for b in scene.objects[i + 1:]:
            fb = footprint_in_table(CATEGORIES[b.category], b.x_m, b.y_m, b.yaw_rad)
            if footprints_overlap(fa, fb):
                raise SceneError(
                    f"{src}: {a.id} ({a.category}) at ({a.x_m:.3f}, {a.y_m:.3f}) overlaps "
                    f"{b.id} ({b.category}) at ({b.x_m:.3f}, {b.y_m:.3f})"
                )
    if check_reach:
        _check_reach(scene, reach)
    if check_reach if check_view is None else check_view:
        check_in_view(scene, view)


def check_in_view(scene: Scene, view: ViewSettings | None = None) -> None:
    """Raise :class:`SceneError` for the first object the camera does not see from the home pose."""
    from sim.visibility import unseen_objects

    for miss in unseen_objects(scene, view):
        obj = miss.obj
        raise SceneError(f"{scene.source}: {obj.id} ({obj.category}) at ({obj.x_m:.3f}, {obj.y_m:.3f}) is "
                         f"{miss.reason}; the robot acts only on what it sees")


def _check_reach(scene: Scene, reach: Callable[[PlacedObject], bool] | None) -> None:
    src = scene.source
    if reach is None:
        from sim.reach import ReachChecker

        checker = ReachChecker()
        try:
            for obj in scene.objects:
                if not checker.object_reachable(obj):
                    raise SceneError(
                        f"{src}: {obj.id} ({obj.category}) at ({obj.x_m:.3f}, {obj.y_m:.3f}) is out of both arms' reach"
                    )
        finally:
            checker.close()
        return
    for obj in scene.objects:
        if not reach(obj):
            raise SceneError(
                f"{src}: {obj.id} ({obj.category}) at ({obj.x_m:.3f}, {obj.y_m:.3f}) is out of both arms' reach"
            )


def load_scene(path: str | os.PathLike[str], check_reach: bool = True, check_view: bool | None = None,
               view: ViewSettings | None = None) -> Scene:
    """Read and validate a scene file; raises :class:`SceneError` with a one-line reason.

    The file must be a regular file under the scene size cap, YAML without aliases or repeated
    keys (:mod:`core.safe_yaml`), and match :class:`sim.scene_schema.SceneFile`; then the world's
    checks of :func:`validate` run, the view as ``view`` (the run's configuration) sees it.
    """
    data = load_yaml_file(path, "scene", SceneError)
    return Scene.from_dict(data, os.fspath(path), check_reach=check_reach, check_view=check_view, view=view)


def default_scene() -> Scene:
    """The built-in ambiguous scene: two bananas, a bowl, an apple; the person where they stand by default."""
    return Scene.from_dict(
        {
            "objects": [
                {"category": "banana", "position": [0.40, -0.10], "yaw": 30},
                {"category": "banana", "position": [0.45, 0.12], "yaw": -20, "intended": True},
                {"category": "bowl", "position": [0.50, 0.25]},
                {"category": "apple", "position": [0.35, 0.02]},
            ],
            "user": {"position": list(DEFAULT_USER_POSITION_M)},
        },
        "<default scene>",
        check_reach=False,  # checked once by the tests; keeps start-up fast
    )


#: The built-in demonstration scene (base frame, metres and degrees): the object to move, the target, and
#: one object more, so that learning has a frame to tell the task's frames apart from.
DEMONSTRATION_OBJECT_AT = (0.40, 0.06, 20.0)
DEMONSTRATION_TARGET_AT = (0.47, 0.24)
DEMONSTRATION_OTHER_AT = (0.33, -0.10)
#: A second step's object and target (the first's "one more" place holds its object), and then the one more.
DEMONSTRATION_SECOND_TARGET_AT = (0.47, -0.25)
DEMONSTRATION_SECOND_OTHER_AT = (0.28, 0.24)
#: The object more: the first of these that no step moves or targets.
DEMONSTRATION_OTHERS = ("apple", "banana", "orange", "sports ball")


def demonstration_scene(object_category: str = "banana", target_category: str = "bowl",
                        second_step: tuple[str, str] | None = None) -> Scene:
    """A built-in unambiguous scene to demonstrate in: the object to move, its target, one more object
    (with ``second_step``, that step's object and target too).

    Why built from the task: ``record-demos --object apple --target cup`` must not need a scene
    written by hand; the default is one banana, a bowl and an apple.
    """
    named = [object_category, target_category, *(second_step or ())]
    for category in named:
        if category not in CATEGORIES:
            raise SceneError(f"<demonstration scene>: unknown category {category!r} (known: {', '.join(CATEGORIES)})")
    if len(set(named)) != len(named):
        raise SceneError(f"<demonstration scene>: {', '.join(named)} names a category twice; a demonstration "
                         "needs one of each (give a --scene)")
    other = next(c for c in DEMONSTRATION_OTHERS if c not in named)
    x, y, yaw = DEMONSTRATION_OBJECT_AT
    objects: list[dict[str, Any]] = [
        {"category": object_category, "position": [x, y], "yaw": yaw},
        {"category": target_category, "position": list(DEMONSTRATION_TARGET_AT)},
    ]
    if second_step is not None:
        objects += [{"category": second_step[0], "position": list(DEMONSTRATION_OTHER_AT)},
                    {"category": second_step[1], "position": list(DEMONSTRATION_SECOND_TARGET_AT)},
                    {"category": other, "position": list(DEMONSTRATION_SECOND_OTHER_AT)}]
    else:
        objects.append({"category": other, "position": list(DEMONSTRATION_OTHER_AT)})
    return Scene.from_dict({"objects": objects, "user": {"position": list(DEFAULT_USER_POSITION_M)}},
                           "<demonstration scene>", check_reach=False)
