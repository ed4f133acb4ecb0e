"""Teaching by demonstration: recorded demos cluster in the frames of the demonstrated task."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from agent.cli import main
from core.demonstrations import load_demonstrations
from sim.demonstrator import DemonstrationTask, record_demonstrations
from sim.scene import SceneError, default_scene, demonstration_scene


def test_three_demos_agree_in_object_and_bowl_frames(tmp_path: Path) -> None:
    demo_set = record_demonstrations(demonstration_scene(), 3, tmp_path / "demos", seed=3)
    assert demo_set.frames == ("banana", "bowl", "apple", "abb_yumi_base_link")
    loaded = load_demonstrations(tmp_path / "demos")
    picks = np.array([d.actions[0].position("banana") for d in loaded.demonstrations])
    drops = np.array([d.actions[1].position("bowl") for d in loaded.demonstrations])
    picks_base = np.array([d.actions[0].position("abb_yumi_base_link") for d in loaded.demonstrations])
    assert [a.type for a in loaded.demonstrations[0].actions] == ["pick", "drop"]
    assert np.ptp(picks, axis=0).max() < 0.02  # the pick agrees in the banana frame ...
    assert np.ptp(picks_base, axis=0)[:2].max() > 0.02  # ... not in the base frame (objects moved)
    assert np.ptp(drops, axis=0).max() < 0.03
    assert abs(picks[:, 2].mean() + 0.01) < 0.005  # about 1 cm below the banana's top, like the paper
    quat = loaded.demonstrations[0].actions[0].pose_in_frame["abb_yumi_base_link"].orientation
    assert abs(quat[0]) > 0.9  # gripper pointing down: [1, 0, 0, 0] up to yaw


def test_learning_finds_the_demonstrated_frames(tmp_path: Path) -> None:
    import bt.learning as learning
    demo_set = record_demonstrations(demonstration_scene(), 3, None, seed=5)
    task = learning.learn_tree(demo_set)
    text = task.describe()
    assert "pick  banana     in banana" in text and "in bowl" in text


def test_ambiguous_scene_is_refused() -> None:
    with pytest.raises(SceneError, match="exactly one banana"):
        record_demonstrations(default_scene(), 1, None)


def test_record_demos_command_writes_paper_format(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["record-demos", "-n", "3", "-o", str(tmp_path / "d"), "--seed", "1"]) == 0
    assert (tmp_path / "d" / "info.yaml").is_file() and (tmp_path / "d" / "demo3" / "data_2.yaml").is_file()


def test_record_demos_gui_without_display_is_bad_input(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                                       capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    assert main(["record-demos", "-o", str(tmp_path / "d"), "--gui"]) == 2
    err = capsys.readouterr().err.strip()
    assert "needs a display" in err and len(err.splitlines()) == 1


# -- any task among the simulator's categories --------------------------------------------------


@pytest.mark.parametrize(("obj", "target", "other"), [("apple", "cup", "banana"), ("carrot", "bowl", "apple"),
                                                      ("banana", "apple", "orange")])
def test_the_built_in_scene_holds_the_named_object_and_target_and_one_more(obj: str, target: str, other: str) -> None:
    scene = demonstration_scene(obj, target)
    assert scene.categories() == [obj, target, other]


def test_an_unknown_category_for_the_built_in_scene_is_refused_naming_the_known_ones() -> None:
    with pytest.raises(SceneError, match="unknown category .teapot. .*known: banana"):
        demonstration_scene("banana", "teapot")


def test_a_scene_without_the_target_says_that_a_scene_or_none_is_needed() -> None:
    with pytest.raises(SceneError, match="exactly one cup .*found 0.*--scene"):
        record_demonstrations(demonstration_scene(), 1, None, task=DemonstrationTask("banana", "cup"))


@pytest.mark.parametrize("robot_model", ["primitive", "yumi"])
def test_apples_into_the_cup_without_a_scene_are_grasped_clear_of_the_open_fingers(
        tmp_path: Path, robot_model: str, caplog: pytest.LogCaptureFixture) -> None:
    """A ball is wider than the open fingers: the demonstrator closes them high on its cap, so the
    pick never falls back on landing the fingers on it."""
    assert main(["record-demos", "--object", "apple", "--target", "cup", "-n", "2", "-o", str(tmp_path / "d"),
                 "--robot-model", robot_model]) == 0
    assert not [r for r in caplog.records if "clears the object" in r.getMessage()]
    loaded = load_demonstrations(tmp_path / "d")
    assert loaded.frames[:2] == ("apple", "cup")
    picks = np.array([d.actions[0].position("apple") for d in loaded.demonstrations])
    assert (picks[:, 2] > 0.0).all(), "the tool point above the apple's top: the pad tips on its cap"


@pytest.mark.slow
@pytest.mark.parametrize("robot_model", ["primitive", "yumi"])
@pytest.mark.parametrize("action", ["drop", "place"])
def test_a_placement_the_arms_cannot_demonstrate_is_drawn_again_and_said_so(
        tmp_path: Path, robot_model: str, action: str, caplog: pytest.LogCaptureFixture) -> None:
    """Seeds 0 to 4 of this scene drew placements no arm could place the carrot at (out of reach by
    millimetres, a wrist that would flip); each such draw is drawn again, with a warning."""
    scene = tmp_path / "carrot.yaml"
    scene.write_text("objects:\n  - {category: carrot, position: [0.40, 0.02], yaw: 10}\n"
                     "  - {category: bowl, position: [0.48, 0.24]}\n  - {category: apple, position: [0.33, -0.14]}\n")
    for seed in range(5):
        assert main(["record-demos", "--scene", str(scene), "--object", "carrot", "--target", "bowl", "--action", action,
                     "-n", "3", "-o", str(tmp_path / f"d{seed}"), "--seed", str(seed), "--robot-model", robot_model]) == 0
        assert len(load_demonstrations(tmp_path / f"d{seed}").demonstrations) == 3
    redrawn = [r for r in caplog.records if "drawing the objects' placement again" in r.getMessage()]
    if action == "place":
        assert redrawn, "seeds 0 to 4 drew placements the place could not reach; if the simulator changed, widen them"


# -- tasks of several steps -----------------------------------------------------------------------


@pytest.mark.parametrize(("options", "says"), [
    (["--step", "banana"], "expected OBJECT:TARGET"),
    (["--step", "banana:bowl:throw"], "drop or place, not 'throw'"),
    (["--step", "banana:bowl", "--object", "apple"], "--step replaces --object"),
    (["--step", "cup:cup"], "would go into itself"),
    (["--step", "banana:bowl", "--step", "apple:cup", "--step", "carrot:bowl"], "two at most; give a --scene"),
])
def test_a_bad_step_is_one_line_exit_2(tmp_path: Path, capsys: pytest.CaptureFixture[str], options: list[str],
                                       says: str) -> None:
    assert main(["record-demos", *options, "-o", str(tmp_path / "d")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and says in err, err


def test_two_steps_are_demonstrated_one_after_the_other_in_every_demonstration() -> None:
    steps = (DemonstrationTask("banana", "bowl"), DemonstrationTask("apple", "cup"))
    demo_set = record_demonstrations(demonstration_scene("banana", "bowl", ("apple", "cup")), 3, None, seed=1,
                                     task=steps)
    assert demo_set.frames[:4] == ("banana", "bowl", "apple", "cup")
    for demo in demo_set.demonstrations:
        assert [a.type for a in demo.actions] == ["pick", "drop", "pick", "drop"]
    import bt.learning as learning

    text = learning.learn_tree(demo_set).describe()
    assert "banana roughly at" in text and "in bowl?" in text and "apple roughly at" in text and "in cup?" in text


@pytest.mark.slow
def test_a_two_step_task_is_recorded_learned_and_run_asking_about_each_step(tmp_path: Path) -> None:
    """The banana into the bowl, then the apple into the cup, with two of each to choose from: a question
    for each step, both meant objects in their containers, and the report's steps say so."""
    import json

    from tests.agent.test_end_to_end import clarify

    demos, tree, report = tmp_path / "demos", tmp_path / "tree.yaml", tmp_path / "report.json"
    assert clarify("record-demos", "--step", "banana:bowl", "--step", "apple:cup", "-o", str(demos),
                   timeout=900).returncode == 0
    assert clarify("learn", str(demos), "-o", str(tree)).returncode == 0
    result = clarify("run", "--tree", str(tree), "--scene", str(Path(__file__).parents[1] / "data" / "two_steps.yaml"),
                     "--user", "sim", "--robot-model", "primitive", "--report", str(report), timeout=900)
    assert result.returncode == 0, result.stdout + result.stderr
    steps = json.loads(report.read_text())["steps"]
    assert [(s["object"], s["picked"], s["placed_in"]) for s in steps] == [
        ("banana", "objects[1] (banana)", "objects[2] (bowl)"), ("apple", "objects[4] (apple)", "objects[5] (cup)")]
    assert all(s["questions"] for s in steps), "each step was ambiguous and asked about"
    assert "picked objects[4] (apple), put in objects[5] (cup)" in result.stdout
