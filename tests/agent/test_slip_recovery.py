"""Recovery after a slip: the object falls out of the gripper in the pick, on the carry or over the
bowl; the reactive tree notices. Fallen on the table (the pick, the carry), it is not in the bowl
and not in the gripper: the tree finds the same chosen banana where it fell (tracking by its last
known pose, not by a name) and picks it up again. Fallen over the bowl, it lies in the bowl: the
goal holds and the run ends, without a second pick and without calling the slip a failure.

Both robot models run every phase; the slip is forced once (``RunSettings.slip_once_in``), so each
test is about the phase it names, not about a seed that happens to slip there.
"""

from __future__ import annotations

import asyncio
from pathlib import Path

import numpy as np
import pytest

from agent.simulation import RunSettings, SimulatedRun
from agent.users import UserSettings, channel_factory
from bt.learning import learn_tree
from core.demonstrations import load_demonstrations
from core.robot import SLIP_PHASES
from sim.scene import load_scene
from sim.skills import SLIP_AT_FRACTION
from tests.conftest import PAPER_DEMOS

SCENE = Path(__file__).resolve().parents[1] / "data" / "two_bananas_right.yaml"
INTENDED, OTHER, BOWL = 1, 0, 2  # indices into the scene's objects
BOWL_RADIUS_M = 0.09
#: An object "moved" when it ended this far from where it stood (the bench's wrong-pick rule), metres.
MOVED_M = 0.03


@pytest.fixture(scope="module")
def tree():
    return learn_tree(load_demonstrations(PAPER_DEMOS / "banana_in_bowl_hri")).tree


def test_every_slip_phase_has_a_place_along_its_transport() -> None:
    assert set(SLIP_AT_FRACTION) == set(SLIP_PHASES)
    assert all(0.0 < f < 1.0 for f in SLIP_AT_FRACTION.values())


@pytest.mark.slow
@pytest.mark.parametrize("robot_model", ["primitive", "yumi"])
@pytest.mark.parametrize("phase", SLIP_PHASES)
def test_a_slip_is_noticed_and_the_same_banana_picked_again(tree, phase: str, robot_model: str) -> None:
    settings = RunSettings(robot_model=robot_model, slip_once_in=phase)
    report = asyncio.run(SimulatedRun(tree, load_scene(SCENE), settings,
                                      channel_factory(UserSettings(kind="sim"))).run())
    slips = [e for e in report.events if e["kind"] == "skill_failed" and "lost" in e["reason"]]
    assert len(slips) == 1, report.events
    assert report.success, report.error
    picks = [e for e in report.events if e["kind"] == "pick_started"]
    if phase == "drop":
        assert len(picks) == 1, "fallen into the bowl: the goal holds, nothing to pick again"
    else:
        assert len(picks) == 2, "picked once, slipped, picked again"
        assert picks[0]["instance"] == picks[1]["instance"], "the same chosen instance, found where it fell"
    assert report.picked == f"objects[{INTENDED}] (banana)"
    objects = report.objects
    bowl = np.array(objects[BOWL].start[:2])
    assert np.linalg.norm(np.array(objects[INTENDED].end[:2]) - bowl) < BOWL_RADIUS_M
    for index in (OTHER, BOWL):
        assert np.linalg.norm(np.array(objects[index].end[:2]) - np.array(objects[index].start[:2])) < MOVED_M
