"""The paper's experiments as ``demo --experiment`` runs them, in the simulator: for each, the
questions asked (and about what), the events, and which object ended where (from ground truth).

The tree is learned from the paper's real demonstrations (shipped in data/); the robot is the
primitive-shape YuMi (same kinematics, faster). Experiments e-remove and a's bounded wait run in
the fast suite; the others are slow.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from agent.experiments import EXPERIMENTS, check, question_categories
from agent.runtime import RuntimeSettings
from agent.simulation import RunSettings, SimulatedRun
from agent.users import UserSettings, channel_factory
from bt.learning import learn_tree
from core.demonstrations import load_demonstrations
from sim.scene import Scene
from tests.conftest import PAPER_DEMOS


@pytest.fixture(scope="module")
def trees():
    demos = load_demonstrations(PAPER_DEMOS / "banana_in_bowl_hri")
    return {True: learn_tree(demos).tree, False: learn_tree(demos, disambiguation=False).tree}


def run(trees, name: str, scene_body: dict | None = None, **runtime: object):
    experiment = EXPERIMENTS[name]
    scene = Scene.from_dict(scene_body or experiment.scene, f"<experiment {name}>")
    settings = RunSettings(runtime=RuntimeSettings(**runtime), robot_model="primitive")  # type: ignore[arg-type]
    sim = SimulatedRun(trees[experiment.disambiguation], scene, settings, channel_factory(UserSettings(kind="sim")))
    import asyncio

    return asyncio.run(sim.run())


def kinds(report) -> list[str]:
    return [e["kind"] for e in report.events]


def ended_in(report, obj: int, container: int) -> bool:
    end, bowl = report.objects[obj].end, report.objects[container].end
    return float(np.hypot(end[0] - bowl[0], end[1] - bowl[1])) < 0.10


def unmoved(report, obj: int) -> bool:
    o = report.objects[obj]
    return float(np.hypot(o.end[0] - o.start[0], o.end[1] - o.start[1])) < 0.03


def test_e_remove_a_banana_taken_away_during_the_bowl_question_leaves_no_banana_question(trees) -> None:
    report = run(trees, "e-remove")
    assert check(EXPERIMENTS["e-remove"], report) == []
    assert question_categories(report, []) == ["bowl"]  # the one question, about the bowl
    assert report.resolved == {"bowl": report.resolved["bowl"]} and "banana" not in report.resolved
    ks = kinds(report)
    assert ks.count("disambiguation_started") == 1 and "disambiguation_cancelled" not in ks
    assert any("takes the banana objects[1] away" in line["text"] for line in report.transcript)
    assert ended_in(report, 0, 2) and unmoved(report, 3)
    assert report.objects[1].end[0] > 2.0  # the person kept it


def test_a_without_the_subtree_says_what_is_ambiguous_within_one_tick_and_gives_up_after_the_wait(trees) -> None:
    body = {k: v for k, v in EXPERIMENTS["a"].scene.items() if k != "events"}  # nobody takes a banana away
    report = run(trees, "a", body, ambiguity_wait_s=20.0)
    assert not report.success
    assert "'banana' stayed ambiguous (banana_1, banana_2) for 20 s" in (report.error or "")
    waiting = [e for e in report.events if e["kind"] == "ambiguous_waiting"]
    assert len(waiting) == 1 and waiting[0]["category"] == "banana"
    assert waiting[0]["candidates"] == ["banana_1", "banana_2"]
    period_s = 1.0 / RuntimeSettings().tick_hz
    first_tick_s = 1.0  # after the first look (confirm_frames frames at 1 Hz)
    assert waiting[0]["t_s"] <= first_tick_s + period_s  # said within one tick
    assert not report.questions and "pick_started" not in kinds(report)  # never picks one
    assert all(unmoved(report, i) for i in range(3))
    assert 20.0 <= report.sim_time_s <= 20.0 + 2 * period_s + first_tick_s


@pytest.mark.slow
def test_a_without_the_subtree_finishes_once_a_banana_is_taken_away(trees) -> None:
    report = run(trees, "a")
    assert check(EXPERIMENTS["a"], report) == [], report.error
    ks = kinds(report)
    assert ks.index("ambiguous_waiting") < ks.index("ambiguity_cleared") < ks.index("pick_started")
    cleared = next(e for e in report.events if e["kind"] == "ambiguity_cleared")
    assert cleared["t_s"] >= 30.0  # only after the person took one away
    assert not report.questions and ended_in(report, 0, 2)


@pytest.mark.slow
def test_a_without_the_subtree_one_banana_succeeds(trees) -> None:
    report = run(trees, "a", EXPERIMENTS["b"].scene)
    assert report.success, report.error
    assert "ambiguous_waiting" not in kinds(report) and ended_in(report, 0, 1)


@pytest.mark.slow
def test_b_unambiguous_no_question_the_banana_in_the_bowl(trees) -> None:
    report = run(trees, "b")
    assert check(EXPERIMENTS["b"], report) == []
    assert not report.questions and "disambiguation_started" not in kinds(report)
    assert ended_in(report, 0, 1)


@pytest.mark.slow
def test_c_ambiguous_pick_one_banana_question_the_meant_banana_in_the_bowl(trees) -> None:
    report = run(trees, "c")
    assert check(EXPERIMENTS["c"], report) == []
    assert set(question_categories(report, [])) == {"banana"} and "banana" in report.resolved
    assert ended_in(report, 1, 2) and unmoved(report, 0) and unmoved(report, 3)
    assert report.beliefs and report.beliefs[0]["belief"] >= 0.999


@pytest.mark.slow
def test_d_ambiguous_drop_one_bowl_question_the_banana_in_the_meant_bowl(trees) -> None:
    report = run(trees, "d")
    assert check(EXPERIMENTS["d"], report) == []
    assert set(question_categories(report, [])) == {"bowl"} and "bowl" in report.resolved
    assert ended_in(report, 0, 2) and not ended_in(report, 0, 1)


@pytest.mark.slow
def test_e_both_ambiguous_the_bowl_is_asked_about_before_the_banana(trees) -> None:
    report = run(trees, "e")
    assert check(EXPERIMENTS["e"], report) == []
    ks = kinds(report)
    resolved = [e["category"] for e in report.events if e["kind"] == "resolved"]
    assert resolved == ["bowl", "banana"] and ks.index("resolved") < ks.index("pick_started")
    assert ended_in(report, 0, 2) and unmoved(report, 1) and unmoved(report, 3)


@pytest.mark.slow
def test_c_with_the_learned_relation_networks_reports_them(trees) -> None:
    report = run(trees, "c", relations="learned")
    assert check(EXPERIMENTS["c"], report) == []
    assert report.relations == "learned"


def test_each_experiment_has_a_valid_scene_and_an_expectation() -> None:
    assert tuple(EXPERIMENTS) == ("a", "b", "c", "d", "e", "e-remove")
    for name, experiment in EXPERIMENTS.items():
        Scene.from_dict(experiment.scene, name)
        assert experiment.disambiguation == (name != "a")
    assert replace(EXPERIMENTS["e"].expect).asked_about == ("bowl", "banana")
