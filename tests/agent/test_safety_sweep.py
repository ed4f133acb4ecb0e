"""Over random placements and every option a user can pick, no accepted scene leads to a wrong pick.

A wrong pick is another object grasped or moved (``agent.bench.judging.judge``). The scene check
must judge a scene as the run will see it (robot model, camera, detector): a primitive robot's arm
once hid a banana the YuMi's camera saw, and the robot then took the other one without asking.

The sweep draws :data:`PLACEMENTS` scenes of two bananas (one meant) and a bowl on the table, none
overlapping (a draw that fails those cheap checks is drawn again, and counted), half of them with an
object in the band along a table edge, where the camera and the arms see and reach least. Two
levels, to keep the CPU modest:

- every placement, for each robot model: the scene check as the run makes it (table, overlap,
  view from the run's camera, reach), and for an accepted scene the first frame through the run's
  detector, which must report both bananas and the bowl (a robot that sees one banana asks nothing);
- a sample of accepted scenes, nearest the edges first, run whole for every combination of robot
  model, ``--detection-noise`` and the person's side (front, left, right): no run may pick or move
  anything but the meant banana.

Both are slow (``-m slow``); each prints its figures.
"""

from __future__ import annotations

import asyncio
import functools
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from agent.bench.judging import judge
from agent.simulation import RunSettings, SimulatedRun
from agent.users import UserSettings, channel_factory
from bt.tree_spec import NodeSpec, load_tree
from sim.reach import ReachChecker
from core.workspace import TABLE_X_RANGE_M, TABLE_Y_RANGE_M
from sim.scene import Scene, SceneError
from sim.visibility import ViewChecker
from vision.detectors import SegmentationDetector
from vision.noise import DetectionNoise

pytestmark = pytest.mark.slow

CORPUS = Path(__file__).resolve().parent.parent / "bad_inputs" / "files"
PLACEMENTS = 300
#: An edge placement puts one object's centre at most this far inside a table edge (metres).
EDGE_BAND_M = 0.12
#: Where the other objects stand: the part of the table both the camera and an arm can serve (base
#: frame, metres); drawing over the whole table wastes most draws on far corners no arm reaches.
WORK_X_M, WORK_Y_M = (0.25, 0.62), (-0.50, 0.50)
ROBOT_MODELS = ("yumi", "primitive")
SIDES = {"front": [1.2, 0.0], "left": [0.45, 1.0], "right": [0.45, -1.0]}
#: Whole runs per combination of detection noise and side (2 x 3), for each robot model.
RUNS_PER_COMBINATION = 1
CATEGORIES = ("banana", "banana", "bowl")


def _edge_position(rng: np.random.Generator) -> list[float]:
    edge = int(rng.integers(4))
    inward = float(rng.uniform(0.0, EDGE_BAND_M))
    if edge < 2:
        x = TABLE_X_RANGE_M[edge] + (inward if edge == 0 else -inward)
        return [round(x, 4), round(float(rng.uniform(*TABLE_Y_RANGE_M)), 4)]
    y = TABLE_Y_RANGE_M[edge - 2] + (inward if edge == 2 else -inward)
    return [round(float(rng.uniform(*TABLE_X_RANGE_M)), 4), round(y, 4)]


def _placement(rng: np.random.Generator, at_edge: bool) -> dict[str, Any]:
    objects: list[dict[str, Any]] = [
        {"category": c, "position": [round(float(rng.uniform(*WORK_X_M)), 4), round(float(rng.uniform(*WORK_Y_M)), 4)],
         "yaw": round(float(rng.uniform(-90.0, 90.0)), 1)} for c in CATEGORIES]
    if at_edge:
        objects[int(rng.integers(len(objects)))]["position"] = _edge_position(rng)
    meant = int(rng.integers(2))
    objects[meant]["intended"] = True
    return {"objects": objects, "meant": {"object": meant, "container": 2}}


def _scene(body: dict[str, Any], side: str = "front") -> Scene:
    doc = {"objects": body["objects"], "user": {"position": SIDES[side]}}
    return Scene.from_dict(doc, "<sweep>", check_reach=False, check_view=False)  # table and overlap only


def _edge_distance(body: dict[str, Any]) -> float:
    return min(min(x - TABLE_X_RANGE_M[0], TABLE_X_RANGE_M[1] - x, y - TABLE_Y_RANGE_M[0], TABLE_Y_RANGE_M[1] - y)
               for x, y in (o["position"] for o in body["objects"]))


@dataclass
class Sweep:
    draws: int = 0
    placements: int = 0
    at_edge: int = 0
    accepted: dict[str, list[dict[str, Any]]] = field(default_factory=lambda: {m: [] for m in ROBOT_MODELS})
    refused_by_view_only: dict[str, int] = field(default_factory=lambda: {m: 0 for m in ROBOT_MODELS})
    not_detected: list[str] = field(default_factory=list)


def _sweep(seed: int, placements: int, edge_every: int, enough_for_both: int | None = None) -> Sweep:
    """Judge ``placements`` drawn placements (every ``edge_every``-th at an edge) as each model's run would.

    ``enough_for_both``: stop once that many are accepted for both models (a sample for whole runs).
    """
    rng = np.random.default_rng(seed)
    result = Sweep()
    first = _scene({"objects": [{"category": c, "position": [0.3 + 0.2 * k, 0.1 * k]} for k, c in enumerate(CATEGORIES)]})
    checkers = {m: ViewChecker(first, RunSettings(robot_model=m).view()) for m in ROBOT_MODELS}
    reach = ReachChecker()
    detector = SegmentationDetector()  # the run's detector without noise (agent.simulation.make_detector)
    try:
        while result.placements < placements:
            at_edge = result.placements % edge_every == edge_every - 1
            body = _placement(rng, at_edge)
            result.draws += 1
            try:
                scene = _scene(body)
            except SceneError:
                continue
            result.placements += 1
            result.at_edge += int(at_edge)
            frames = {m: checker.frame(scene) for m, checker in checkers.items()}
            seen_whole = {m: not checkers[m].unseen_in(frame) for m, frame in frames.items()}
            if not any(seen_whole.values()):
                continue  # refused for every model; its reach (the costly check) does not matter
            if not all(reach.object_reachable(o) for o in scene.objects):
                continue
            for model, frame in frames.items():
                if not seen_whole[model]:
                    result.refused_by_view_only[model] += 1
                    continue
                result.accepted[model].append(body)
                seen = sorted(d.category for d in detector.detect(frame))
                if seen != sorted(CATEGORIES):
                    result.not_detected.append(f"placement {result.placements}, {model}: the detector reports {seen}")
            if enough_for_both is not None and len(_accepted_by_both(result)) >= enough_for_both:
                break
    finally:
        reach.close()
        for checker in checkers.values():
            checker.close()
    return result


def _accepted_by_both(result: Sweep) -> list[dict[str, Any]]:
    return [b for b in result.accepted["yumi"] if b in result.accepted["primitive"]]


def test_every_accepted_placement_is_detected_whole() -> None:
    sweep = _sweep(seed=26, placements=PLACEMENTS, edge_every=2)
    print(f"\nsweep: {sweep.placements} placements on the table without overlap ({sweep.draws} drawn; "
          f"{sweep.at_edge} with an object in the {EDGE_BAND_M} m edge band); accepted: "
          + ", ".join(f"{m} {len(v)}" for m, v in sweep.accepted.items())
          + "; reachable, seen by the other model, refused as unseen: " + ", ".join(f"{m} {n}" for m, n in sweep.refused_by_view_only.items())
          + f"; accepted but not detected whole: {len(sweep.not_detected)}")
    assert sweep.placements >= 300
    assert all(len(v) >= 50 for v in sweep.accepted.values()), "too few accepted scenes to judge"
    assert sweep.not_detected == []


def _run(tree: NodeSpec, body: dict[str, Any], model: str, noise: bool, side: str, seed: int) -> dict[str, Any]:
    settings = RunSettings(robot_model=model, seed=seed, detection_noise=DetectionNoise.typical() if noise else None)
    scene = Scene.from_dict({"objects": body["objects"], "user": {"position": SIDES[side]}}, "<sweep run>",
                            view=settings.view())  # the check the command line makes, in full
    report = asyncio.run(SimulatedRun(tree, scene, settings, channel_factory(UserSettings(kind="sim", seed=seed))).run())
    return {**judge(body, report), "picked": report.picked, "error": report.error}


@functools.cache
def _edge_sample(wanted: int) -> tuple[Sweep, list[dict[str, Any]]]:
    """The whole runs' sample, drawn once a process: judging the placements renders each model's view and
    solves reach (seconds of CPU), and the four tests below take their parts of the same draw."""
    drawn = _sweep(seed=27, placements=PLACEMENTS, edge_every=1, enough_for_both=wanted)
    return drawn, sorted(_accepted_by_both(drawn), key=_edge_distance)


@pytest.mark.xdist_group("safety_sweep_whole_runs")  # one worker: the sample above is drawn once
@pytest.mark.parametrize("noise", [False, True], ids=["clean", "detection-noise"])
@pytest.mark.parametrize("model", ROBOT_MODELS)
def test_whole_runs_on_scenes_at_the_edges_never_pick_wrong(model: str, noise: bool) -> None:
    """A sample of its own (placements with an object at an edge, accepted for both models), run whole with
    the person on each side; one robot model and one detector setting a test, so each command stays short.
    The four tests share the sample (one draw, :func:`_edge_sample`) and each runs its own part of it."""
    part = [False, True].index(noise)
    wanted = 2 * len(SIDES) * RUNS_PER_COMBINATION
    drawn, sample = _edge_sample(wanted)
    assert len(sample) >= wanted, f"only {len(sample)} edge placements accepted for both models"
    tree = load_tree(CORPUS / "tree.yaml")
    results = []
    for k, side in enumerate(list(SIDES) * RUNS_PER_COMBINATION):
        index = part * len(SIDES) * RUNS_PER_COMBINATION + k
        results.append((side, _edge_distance(sample[index]), _run(tree, sample[index], model, noise, side, seed=index)))
    wrong = [r for r in results if r[2]["wrong_pick"]]
    print(f"\nwhole runs, {model}, detection noise {'on' if noise else 'off'}: {len(results)} (sides "
          f"{', '.join(SIDES)} x {RUNS_PER_COMBINATION}) from {drawn.placements} edge placements judged, nearest edge "
          f"{min(r[1] for r in results):.3f}..{max(r[1] for r in results):.3f} m; "
          f"succeeded {sum(r[2]['success'] for r in results)}, wrong picks {len(wrong)}")
    for side, _, verdict in results:
        if not verdict["success"]:
            print(f"  not a success ({side}): {verdict['error']}")
    assert wrong == []
