"""The runtime takes its world: the tree learned from the paper's real YuMi demonstrations, run
against a fake robot and a fake camera (tests/fakes.py), with no PyBullet anywhere."""

from __future__ import annotations

import asyncio
import copy
import json
import subprocess
import sys

import numpy as np
import pytest

from agent.disambiguation.channel import Transcript
from agent.experiments import EXPERIMENTS
from agent.runtime import RunOutcome, RuntimeSettings, World, run_tree
from agent.users.simulated import SimulatedUser
from bt.learning import learn_tree
from core.clock import SimClock
from core.demonstrations import load_demonstrations
from tests.conftest import REPO
from tests.fakes import FakeCamera, FakeRobot, FakeTable
from vision.registry import FrameRegistry

USER_M = (1.2, 0.0)
#: Two bananas and a bowl; the person means the one on their left.
TWO_BANANAS = {"objects": [{"category": "banana", "position": [0.40, -0.18], "yaw": 30, "intended": True},
                           {"category": "banana", "position": [0.45, 0.05], "yaw": -20},
                           {"category": "bowl", "position": [0.52, 0.25]}],
               "user": {"position": [1.2, 0.0]}}
TABLE_CENTRE_M = (0.45, 0.0)


@pytest.fixture(scope="module")
def learned_tree(paper_demos_module):
    return learn_tree(load_demonstrations(paper_demos_module / "banana_in_bowl_hri")).tree


@pytest.fixture(scope="module")
def paper_demos_module():
    from tests.conftest import PAPER_DEMOS, require

    return require(PAPER_DEMOS)


def run_fake(tree, scene: dict, settings: RuntimeSettings | None = None) -> tuple[RunOutcome, FakeTable, FakeRobot]:
    table = FakeTable.from_scene(scene)
    clock = SimClock()
    registry = FrameRegistry()

    def is_intended(name: str) -> bool:
        index = table.nearest(registry.lookup(name).position, registry.lookup(name).category)
        return index is not None and table.objects[index].intended

    robot = FakeRobot(table, clock)
    world = World(robot=robot, perception=FakeCamera(table, clock), clock=clock,
                  channel=SimulatedUser(is_intended, clock=clock), user_position_m=USER_M,
                  table_centre_m=TABLE_CENTRE_M)
    outcome = asyncio.run(run_tree(tree, world, settings or RuntimeSettings(), registry=registry,
                                   transcript=Transcript()))
    return outcome, table, robot


def in_bowl(table: FakeTable, banana: int, bowl: int) -> bool:
    return float(np.linalg.norm(table.objects[banana].position[:2] - table.objects[bowl].position[:2])) < 0.06


def test_two_bananas_one_question_and_the_meant_banana_in_the_bowl(learned_tree) -> None:
    scene = TWO_BANANAS
    outcome, table, robot = run_fake(learned_tree, scene)
    assert outcome.success, outcome.error
    assert [q.text for q in outcome.questions] == ["Is it the banana more to your left?"]
    assert [q.intent for q in outcome.questions] == ["yes"]
    picks = [c for c in robot.calls if c[0] == "pick"]
    assert len(picks) == 1
    meant, other, bowl = 0, 1, 2
    assert np.linalg.norm(picks[0][1][:2] - np.asarray(scene["objects"][meant]["position"])) < 0.03
    assert in_bowl(table, meant, bowl)
    assert np.allclose(table.objects[other].position[:2], scene["objects"][other]["position"])
    assert outcome.resolved == {"banana": "banana_1"}
    # the report says which candidate the question described: the one on the person's left
    from agent.report import ReportFile
    from agent.report import report_from_outcome

    body = json.loads(report_from_outcome(outcome, wall_s=0.0).to_json())
    assert [q["about"] for q in body["questions"]] == [["banana_1"]]
    assert ReportFile.model_validate(body).questions[0].about == ["banana_1"]


def test_experiment_e_asks_about_the_bowl_first_then_the_banana(learned_tree) -> None:
    scene = EXPERIMENTS["e"].scene
    outcome, table, robot = run_fake(learned_tree, scene)
    assert outcome.success, outcome.error
    asked = [q.text for q in outcome.questions]
    assert len(asked) == 2 and "bowl" in asked[0] and "banana" in asked[1], asked
    assert set(outcome.resolved) == {"bowl", "banana"}
    assert in_bowl(table, 0, 2)  # the meant banana in the meant bowl
    for i in (1, 3):  # the other banana and the other bowl never moved
        assert np.allclose(table.objects[i].position[:2], scene["objects"][i]["position"])
    assert [c[0] for c in robot.calls].count("pick") == 1
    kinds = [e.kind for e in outcome.events]
    assert kinds.index("resolved") < kinds.index("pick_started")


def test_a_person_who_means_the_other_banana_gets_the_other_banana(learned_tree) -> None:
    scene = copy.deepcopy(TWO_BANANAS)
    scene["objects"][0]["intended"], scene["objects"][1]["intended"] = False, True
    outcome, table, _ = run_fake(learned_tree, scene)
    assert outcome.success, outcome.error
    assert [q.intent for q in outcome.questions] == ["no"]
    assert in_bowl(table, 1, 2) and not in_bowl(table, 0, 2)


def test_an_unreachable_banana_fails_the_run_with_the_skill_reason(learned_tree) -> None:
    scene = {"objects": [{"category": "banana", "position": [0.9, 0.2]}, {"category": "bowl", "position": [0.5, 0.2]}],
             "user": {"position": list(USER_M)}}
    outcome, _, robot = run_fake(learned_tree, scene, RuntimeSettings(max_failed_ticks=2))
    assert not outcome.success
    assert "no arm reaches" in (outcome.error or "")
    assert not outcome.questions


class _BuggyChannel:
    """A person's channel with a bug in it: every question raises ZeroDivisionError."""

    async def say(self, text: str) -> None:
        pass

    async def ask(self, question, listen_timeout_s: float):
        raise ZeroDivisionError("a bug in the channel")

    async def close(self) -> None:
        pass


def test_a_bug_in_the_dialogue_reaches_the_caller_instead_of_a_task_failure(learned_tree) -> None:
    """run_tree raises it, so the command line reports an internal error (exit 3), not exit 1."""
    table = FakeTable.from_scene(TWO_BANANAS)
    clock = SimClock()
    world = World(robot=FakeRobot(table, clock), perception=FakeCamera(table, clock), clock=clock,
                  channel=_BuggyChannel(), user_position_m=USER_M, table_centre_m=TABLE_CENTRE_M)
    with pytest.raises(ZeroDivisionError, match="a bug in the channel"):
        asyncio.run(run_tree(learned_tree, world, RuntimeSettings()))


def test_the_runtime_and_its_world_import_no_pybullet() -> None:
    code = ("import sys, agent.runtime, tests.fakes, agent.users.simulated, bt.learning; "
            "print(__import__('json').dumps(sorted(m for m in sys.modules if m.startswith('pybullet') or m == 'sim')))")
    out = subprocess.run([sys.executable, "-c", code], cwd=REPO, capture_output=True, text=True, check=True)
    assert json.loads(out.stdout) == []


def test_a_release_that_fails_before_moving_is_tried_max_attempts_times_then_the_run_stops(learned_tree) -> None:
    """The drop fails with the banana still in the gripper (no arm reaches over the bowl): the goal
    "banana in bowl" is false while it is held, so the drop is tried again, and the run ends naming
    the drop once it ran out of attempts, not after the whole time limit spent waiting to see where
    the held banana went."""
    scene = {"objects": [{"category": "banana", "position": [0.40, -0.18], "yaw": 30},
                         {"category": "bowl", "position": [0.45, 0.62]}],  # beyond the fake's 0.75 m reach
             "user": {"position": list(USER_M)}}
    settings = RuntimeSettings(max_attempts=2)
    outcome, _, robot = run_fake(learned_tree, scene, settings)
    assert not outcome.success
    assert "tried 2 times" in (outcome.error or "") and "drop" in (outcome.error or ""), outcome.error
    assert outcome.sim_time_s < settings.max_sim_time_s / 4, outcome.sim_time_s
    assert [c[0] for c in robot.calls].count("pick") == 1  # the banana never left the gripper
