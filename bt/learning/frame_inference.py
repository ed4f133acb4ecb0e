"""Frame inference: in which frame each demonstrated action was meant, and its target there.

The paper's method (Gustavsson et al., kept by Iovino et al.): a pick is made in the frame of the
object nearest the end effector; the place/drop actions of one held object are clustered with
DBSCAN in every candidate frame except the held object's, each cluster scored as
``size / max distance to its mean``; an action takes the best-scoring cluster it belongs to, and
actions sharing a cluster are one equivalent action whose target is their mean in that frame.

eps: 0.2 m (the paper's). 0.08 m, the upstream default, finds no cluster at all for the drop in the
real banana_in_bowl_hri data (its three drops in the bowl frame lie 6.4, 9.4 and 12.5 cm apart,
so no point has two neighbours within 8 cm); 0.2 m clusters it and the tightness score, not eps,
keeps a loose 20 cm cluster in the wrong frame from winning over a tight one.

Scales (our extension): DBSCAN runs at eps/4, eps/2 and eps, and every cluster found at any scale
is a candidate. At 20 cm alone, DBSCAN chains unrelated points onto a tight cluster (with two goals,
"drop in box" demonstrations lie within 20 cm of the bowl cluster in the bowl frame by chance),
the swollen cluster scores low and loses to the wrong frame; the same points clustered at 5 cm
score high and win. A cluster found at several scales is counted once. ``eps_scales=(1.0,)``
gives the paper's single-scale behaviour.

min_samples: 3 for up to three demonstrations, and a quarter of the demonstrations (at least 3) for
more, so a spurious cluster needs many coincidences while a task demonstrated with two or three
different goals still forms one cluster per goal. (The paper's majority rule, ``n // 2 + 1``,
forbids two goals demonstrated equally often.) Override with ``FrameOptions.min_samples``.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field

import numpy as np

from core.demonstrations import DemonstrationError, DemonstrationSet
from core.pose import quat_from_yaw, quat_multiply, rotate

log = logging.getLogger(__name__)

#: The paper's tolerances: a place is accurate (sphere of 3 cm), a drop is not (cylinder of 10 cm).
PAPER_TOLERANCE_M = {"place": 0.03, "drop": 0.10}
SHAPES = {"place": "sphere", "drop": "cylinder"}
MIN_DEMONSTRATIONS = 3


@dataclass(frozen=True)
class FrameOptions:
    """Settings of frame inference; ``tolerance`` is "paper" (fixed) or "spread" (max distance to mean)."""

    eps_m: float = 0.2
    eps_scales: tuple[float, ...] = (0.25, 0.5, 1.0)  # fractions of eps_m tried (see module docstring)
    min_samples: int | None = None  # None: see min_samples_for
    tolerance: str = "paper"
    min_spread_tolerance_m: float = 0.01  # floor for "spread", so 3 identical demos do not give 0


def min_samples_for(n_demos: int) -> int:
    return MIN_DEMONSTRATIONS if n_demos <= MIN_DEMONSTRATIONS else max(MIN_DEMONSTRATIONS, n_demos // 4 + 1)


@dataclass(frozen=True)
class ClusterScore:
    """One DBSCAN cluster found in ``frame``: its size, max distance to mean (m) and score."""

    frame: str
    size: int
    max_dist_m: float
    score: float


@dataclass(frozen=True)
class InferredAction:
    """An equivalent action: its frame, target (mean of its members) and the demos it came from."""

    type: str
    object: str
    frame: str
    position: tuple[float, float, float]
    orientation: tuple[float, float, float, float]
    tolerance_m: float
    shape: str
    members: tuple[tuple[int, int], ...]  # (demonstration index, action index)
    clustered: bool
    spread_m: float  # max distance of a member to the target
    candidates: tuple[ClusterScore, ...] = field(default=())  # every cluster seen, best first

    def describe(self) -> str:
        x, y, z = self.position
        tol = f" ± {self.tolerance_m:.3f} m ({self.shape})" if self.type != "pick" else ""
        note = "" if self.clustered else "  [no cluster: default frame]"
        return (f"{self.type:<5} {self.object:<10} in {self.frame:<20} at ({x:+.3f}, {y:+.3f}, {z:+.3f}){tol}"
                f"  n={len(self.members)} spread={self.spread_m * 100:.1f} cm{note}")


@dataclass(frozen=True)
class FrameInference:
    actions: tuple[InferredAction, ...]
    assignment: dict[tuple[int, int], InferredAction]
    objects: dict[tuple[int, int], str]  # the object each demonstrated action handled


def mean_quaternion(quats: np.ndarray) -> np.ndarray:
    """Markley's average: the principal eigenvector of sum(q q^T); insensitive to the sign of q."""
    q = np.asarray(quats, dtype=float)
    q = q / np.linalg.norm(q, axis=1, keepdims=True)
    _, vectors = np.linalg.eigh(q.T @ q)
    mean = vectors[:, -1]
    if float(mean @ q[0]) < 0:
        mean = -mean
    return mean / np.linalg.norm(mean)


def mean_gripper_orientation(quats: np.ndarray) -> np.ndarray:
    """The mean tool orientation, knowing that a parallel gripper is the same turned half a turn.

    Why: a grasp at yaw θ and at θ + 180° is one grasp. Markley's mean of such a pair is off by 90°
    (the paper's real banana demonstrations grasp at 8°, -159° and -82° in the banana frame, and
    their plain mean closes the fingers along the banana). When every tool points down (z axis
    below -0.9), the yaw is averaged on the doubled circle and the result points straight down;
    otherwise the plain mean is returned.
    """
    q = np.asarray(quats, dtype=float)
    q = q / np.linalg.norm(q, axis=1, keepdims=True)
    tool_z = np.array([rotate(row, np.array([0.0, 0.0, 1.0])) for row in q])
    if not np.all(tool_z[:, 2] < -0.9):
        return mean_quaternion(q)
    tool_x = np.array([rotate(row, np.array([1.0, 0.0, 0.0])) for row in q])
    doubled = 2.0 * np.arctan2(tool_x[:, 1], tool_x[:, 0])
    yaw = 0.5 * float(np.arctan2(np.sin(doubled).sum(), np.cos(doubled).sum()))
    # Pointing down with that yaw: a yaw turn after a half turn about x (the tool's z to -z).
    return quat_multiply(quat_from_yaw(yaw), np.array([1.0, 0.0, 0.0, 0.0]))


def _score(points: np.ndarray) -> tuple[float, float]:
    dist = float(np.max(np.linalg.norm(points - points.mean(axis=0), axis=1)))
    return dist, len(points) / max(dist, 1e-6)


def check_enough(demo_set: DemonstrationSet, min_samples: int | None = None) -> int:
    """The min_samples to use; raises if there are too few demonstrations to form one cluster."""
    n = len(demo_set.demonstrations)
    needed = min_samples if min_samples is not None else min_samples_for(n)
    if n < max(needed, MIN_DEMONSTRATIONS):
        raise DemonstrationError(
            f"{demo_set.root or 'demonstrations'}: {n} demonstration(s), but clustering needs at least "
            f"{max(needed, MIN_DEMONSTRATIONS)} (DBSCAN min_samples={needed}); record more with "
            "`clarify-bt record-demos`"
        )
    return needed


def _handled_objects(demo_set: DemonstrationSet) -> dict[tuple[int, int], str]:
    """Pick: the frame nearest the end effector (never the default frame); place/drop: the held one."""
    candidates = [f for f in demo_set.frames if f != demo_set.default_frame]
    if not candidates:
        raise DemonstrationError(f"{demo_set.root}/info.yaml: frames holds only the default frame")
    objects: dict[tuple[int, int], str] = {}
    for d, demo in enumerate(demo_set.demonstrations):
        held = ""
        for a, action in enumerate(demo.actions):
            if action.type == "pick":
                held = min(candidates, key=lambda f: float(np.linalg.norm(action.position(f))))
            objects[(d, a)] = held
    return objects


def infer_frames(demo_set: DemonstrationSet, options: FrameOptions = FrameOptions()) -> FrameInference:
    """Group the demonstrated actions into equivalent actions, each with its frame and target."""
    min_samples = check_enough(demo_set, options.min_samples)
    objects = _handled_objects(demo_set)
    groups: dict[tuple[str, str], list[tuple[int, int]]] = {}
    for key, obj in objects.items():
        d, a = key
        groups.setdefault((demo_set.demonstrations[d].actions[a].type, obj), []).append(key)

    inferred: list[InferredAction] = []
    for (action_type, obj), members in groups.items():
        if action_type == "pick":
            inferred.append(_make(demo_set, action_type, obj, obj, members, True, (), options))
            continue
        inferred.extend(_cluster_group(demo_set, action_type, obj, members, min_samples, options))

    assignment = {m: ia for ia in inferred for m in ia.members}
    for ia in inferred:
        log.info("inferred %s", ia.describe())
    return FrameInference(tuple(inferred), assignment, objects)


def _cluster_group(demo_set: DemonstrationSet, action_type: str, obj: str, members: list[tuple[int, int]],
                   min_samples: int, options: FrameOptions) -> list[InferredAction]:
    def pos(m: tuple[int, int], frame: str) -> np.ndarray:
        return demo_set.demonstrations[m[0]].actions[m[1]].position(frame)

    # Imported here, not at module import: sklearn (with scipy) costs ~2 s of CPU, and every
    # `clarify-bt` start imports this module through the learn command's options.
    from sklearn.cluster import DBSCAN

    clusters: list[tuple[ClusterScore, list[tuple[int, int]]]] = []
    for frame in demo_set.frames:
        if frame == obj:
            continue  # the held object moves with the hand: it is never the reference
        points = np.array([pos(m, frame) for m in members])
        if len(points) < min_samples:
            continue
        seen: set[tuple[int, ...]] = set()
        for scale in options.eps_scales:
            # kd_tree: the same clusters as "auto", about 5x faster on a handful of points.
            dbscan = DBSCAN(eps=options.eps_m * scale, min_samples=min_samples, algorithm="kd_tree")
            labels = dbscan.fit_predict(points)
            for label in sorted(set(labels) - {-1}):
                idx = np.flatnonzero(labels == label)
                if tuple(idx) in seen:
                    continue
                seen.add(tuple(idx))
                dist, score = _score(points[idx])
                clusters.append((ClusterScore(frame, len(idx), dist, score), [members[i] for i in idx]))
    clusters.sort(key=lambda c: -c[0].score)
    candidates = tuple(c[0] for c in clusters)

    chosen: dict[int, list[tuple[int, int]]] = {}
    leftover: list[tuple[int, int]] = []
    for m in members:
        best = next((i for i, (_, ms) in enumerate(clusters) if m in ms), None)
        if best is None:
            leftover.append(m)
        else:
            chosen.setdefault(best, []).append(m)

    # Clusters nest across scales: actions whose best clusters lie inside one larger cluster of the
    # same frame are one action (a tight core and its looser rim), not two slightly different ones.
    merged: dict[int, list[tuple[int, int]]] = {}
    for i, ms in sorted(chosen.items()):
        frame = clusters[i][0].frame
        root = max((j for j, (c, cms) in enumerate(clusters) if c.frame == frame and set(ms) <= set(cms)),
                   key=lambda j: clusters[j][0].size)
        merged.setdefault(root, []).extend(ms)
    out = [_make(demo_set, action_type, obj, clusters[i][0].frame, ms, True, candidates, options)
           for i, ms in sorted(merged.items())]
    if leftover and not chosen:
        if len(members) >= min_samples:  # fewer is a one-off action: no cluster was possible
            log.warning("%s of %s: no cluster in any frame; using the default frame %s",
                        action_type, obj, demo_set.default_frame)
        out.append(_make(demo_set, action_type, obj, demo_set.default_frame, leftover, False, candidates, options))
    else:
        for m in leftover:  # an outlier (e.g. a wasted action): its own action in the default frame
            out.append(_make(demo_set, action_type, obj, demo_set.default_frame, [m], False, candidates, options))
    return out


def _make(demo_set: DemonstrationSet, action_type: str, obj: str, frame: str, members: list[tuple[int, int]],
          clustered: bool, candidates: tuple[ClusterScore, ...], options: FrameOptions) -> InferredAction:
    poses = [demo_set.demonstrations[d].actions[a].pose_in_frame[frame] for d, a in members]
    points = np.array([p.position for p in poses])
    mean = points.mean(axis=0)
    spread = float(np.max(np.linalg.norm(points - mean, axis=1)))
    quat = mean_gripper_orientation(np.array([p.orientation for p in poses]))
    if action_type == "pick":
        tolerance, shape = 0.0, ""
    elif options.tolerance == "spread":
        tolerance, shape = max(spread, options.min_spread_tolerance_m), SHAPES[action_type]
    else:
        tolerance, shape = PAPER_TOLERANCE_M[action_type], SHAPES[action_type]
    return InferredAction(
        type=action_type,
        object=obj,
        frame=frame,
        position=tuple(round(float(v), 6) for v in mean),  # type: ignore[arg-type]
        orientation=tuple(round(float(v), 6) for v in quat),  # type: ignore[arg-type]
        tolerance_m=float(tolerance),
        shape=shape,
        members=tuple(sorted(members)),
        clustered=clustered,
        spread_m=spread,
        candidates=candidates,
    )
