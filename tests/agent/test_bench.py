"""The bench's random scenes, its verdict on a run, and its command line (no long runs here)."""

from __future__ import annotations

from types import SimpleNamespace

import pytest

from agent.bench.judging import judge, markdown_table
from agent.bench.scenes import EXPERIMENT_AXIS, TASKS, meant_steps, random_scene
from agent.report import ObjectEntry, StepEntry
from sim.scene import Scene


@pytest.mark.parametrize("experiment", EXPERIMENT_AXIS)
def test_random_scenes_are_valid_repeatable_and_ambiguous_as_the_experiment_needs(experiment: str) -> None:
    for k in range(5):
        body = random_scene(experiment, seed=3, round_index=k)
        if k < 2:  # the same for every user and policy (each round's generator is seeded alike: two rounds show it)
            assert body == random_scene(experiment, seed=3, round_index=k)
        Scene.from_dict({key: v for key, v in body.items() if key != "meant"})
        cats = [o["category"] for o in body["objects"]]
        bananas, bowls = cats.count("banana"), cats.count("bowl")
        assert {"b": bananas == 1 and bowls == 1, "a": 2 <= bananas <= 6 and bowls == 1, "c": 2 <= bananas <= 6,
                "d": bananas == 1 and 2 <= bowls <= 3, "e": bananas >= 2 and bowls >= 2,
                "e-remove": bananas >= 2 and bowls >= 2}[experiment]
        meant = body["meant"]
        assert cats[meant["object"]] == "banana" and cats[meant["container"]] == "bowl"
        if bananas > 1:
            assert [i for i, o in enumerate(body["objects"]) if o.get("intended") and o["category"] == "banana"] \
                == [meant["object"]]
    assert random_scene("c", 3, 0) != random_scene("c", 3, 1)


@pytest.mark.parametrize("task", [t for t in TASKS if t != "banana-bowl"])
@pytest.mark.parametrize("experiment", ["c", "e"])
def test_every_task_has_its_object_and_container_in_the_parts_of_the_banana_and_the_bowl(task: str, experiment: str) -> None:
    for k in range(3):
        body = random_scene(experiment, seed=3, round_index=k, task=task)
        Scene.from_dict({key: v for key, v in body.items() if key != "meant"})
        cats = [o["category"] for o in body["objects"]]
        meant = meant_steps(body)
        assert len(meant) == len(TASKS[task])
        for step, (thing, container, _) in zip(meant, TASKS[task], strict=True):
            assert cats.count(thing) >= 2, "two or more of each step's object: an ambiguity to ask about in each"
            assert cats[step["object"]] == thing and cats[step["container"]] == container
            assert body["objects"][step["object"]].get("intended")
        first_container = TASKS[task][0][1]
        assert cats.count(first_container) == (2 if experiment == "e" else 1)


@pytest.mark.parametrize("experiment", EXPERIMENT_AXIS)
def test_a_two_step_task_has_a_scene_in_every_experiment(experiment: str) -> None:
    for k in range(5):
        body = random_scene(experiment, seed=0, round_index=k, task="banana-bowl+apple-cup")
        Scene.from_dict({key: v for key, v in body.items() if key != "meant"})


def _report(picked: str | None, moves: dict[int, tuple[float, float]], n: int = 4, success: bool = True):
    objects = [ObjectEntry("x", [0.4, 0.1 * i, 0.0], [0.4 + moves.get(i, (0, 0))[0], 0.1 * i + moves.get(i, (0, 0))[1], 0.0])
               for i in range(n)]
    return SimpleNamespace(picked=picked, objects=objects, success=success)


def test_a_wrong_pick_is_another_object_grasped_or_moved_more_than_3_cm() -> None:
    body = {"meant": {"object": 1, "container": 3},
            "objects": [{"category": c} for c in ("banana", "banana", "apple", "bowl")]}
    into_bowl = {1: (0.0, 0.2)}  # objects[1] ends on objects[3]
    assert judge(body, _report("objects[1] (banana)", into_bowl)) == {"success": True, "wrong_pick": False}
    assert judge(body, _report("objects[0] (banana)", into_bowl))["wrong_pick"]
    assert judge(body, _report("objects[1] (banana)", {**into_bowl, 2: (0.04, 0.0)}))["wrong_pick"]
    assert not judge(body, _report("objects[1] (banana)", {**into_bowl, 2: (0.02, 0.0)}))["wrong_pick"]
    taken = {**body, "events": [{"at_s": 30.0, "remove": 2}]}
    assert not judge(taken, _report("objects[1] (banana)", {**into_bowl, 2: (2.0, 0.0)}))["wrong_pick"]
    assert not judge(body, _report("objects[1] (banana)", {}))["success"]  # not in the bowl


def test_a_task_of_two_steps_is_judged_step_by_step() -> None:
    """banana (1) into the bowl (3), then apple (4) into the cup (5); objects[0] a banana, [2] an apple."""
    body = {"meant": {"steps": [{"object": 1, "container": 3}, {"object": 4, "container": 5}]},
            "objects": [{"category": c} for c in ("banana", "banana", "apple", "bowl", "apple", "cup")]}
    both = {1: (0.0, 0.2), 4: (0.0, 0.1)}  # each ends on its container

    def report(picks: tuple[str, str], moves: dict[int, tuple[float, float]], success: bool = True):
        r = _report(picks[0], moves, n=6, success=success)
        r.steps = [StepEntry("banana", picks[0], "objects[3] (bowl)"), StepEntry("apple", picks[1], "objects[5] (cup)")]
        return r

    right = ("objects[1] (banana)", "objects[4] (apple)")
    assert judge(body, report(right, both)) == {"success": True, "wrong_pick": False}
    assert judge(body, report(("objects[1] (banana)", "objects[2] (apple)"), both))["wrong_pick"]  # the other apple
    assert not judge(body, report(right, {1: (0.0, 0.2), 4: (0.0, -0.2)}))["success"]  # the apple missed the cup
    assert judge(body, report(right, {**both, 2: (0.05, 0.0)}))["wrong_pick"]  # the other apple knocked 5 cm


def test_the_table_has_a_row_per_combination() -> None:
    row = {"task": "apple-cup", "experiment": "c", "user": "sim", "policy": "split", "relations": "learned", "noise": 0.1, "rounds": 20,
           "success_rate": 1.0, "wrong_pick_rate": 0.0, "questions_mean": 1.5, "sim_s_mean": 22.0, "wall_s_mean": 9.0}
    assert markdown_table([row]).splitlines()[-1] == "| apple-cup | c | sim | split | learned | 0.1 | 20 | 100% | 0% | 1.50 | 22.0 | 9.0 |"


@pytest.mark.parametrize("option", [["--task", "tea-cup"], ["--experiment", "z"], ["--policy", "greedy"], ["--noise", "x"], ["--jobs", "0"]])
def test_a_bad_axis_is_exit_2_with_one_line(option: list[str], capsys: pytest.CaptureFixture[str]) -> None:
    from agent.cli import main

    assert main(["bench", *option]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err


@pytest.fixture(scope="module")
def learned_trees():
    """The bench's banana-bowl trees: three scripted demonstrations in the demonstration scene, seed 0."""
    from agent.bench.runs import learned_trees as bench_trees

    return bench_trees("banana-bowl", seed=0, robot_model="yumi")


@pytest.mark.slow
@pytest.mark.xdist_group("bench_trees")  # one worker records the demonstrations once (15 s), not one per round
@pytest.mark.parametrize(("experiment", "round_index"), [
    ("b", 14),  # the fingers slammed shut, one went into the banana: closed on nothing, the banana tipped over
    ("c", 7),   # released over the bowl, the banana was flung 24 cm out of it: "no longer seen"
    ("d", 1),   # flung out of the bowl too, then picked again where no arm reaches
])
def test_bench_rounds_that_missed_now_succeed(learned_trees, experiment: str, round_index: int) -> None:
    from agent.bench.runs import run_one

    job = {"task": "banana-bowl", "experiment": experiment, "user": "sim", "policy": "paper", "relations": "analytic", "noise": 0.0,
           "round": round_index, "scene": random_scene(experiment, 0, round_index),
           "tree": learned_trees[experiment != "a"], "seed": round_index, "robot_model": "yumi"}
    result = run_one(job)
    assert result["success"] and not result["wrong_pick"], result["error"]


@pytest.mark.slow
@pytest.mark.parametrize(("task", "round_index"), [
    ("apple-cup", 12),   # let go 2.5 cm off the cup's middle, the apple bounced off the rim and the table
    ("carrot-bowl", 2),  # picked with the arm that could not place it; then waited out the 900 s
])
def test_task_rounds_that_missed_now_succeed(task: str, round_index: int) -> None:
    from agent.bench.runs import learned_trees as bench_trees, run_one

    trees = bench_trees(task, seed=0, robot_model="primitive")
    job = {"task": task, "experiment": "c", "user": "sim", "policy": "paper", "relations": "analytic", "noise": 0.0,
           "round": round_index, "scene": random_scene("c", 0, round_index, task), "tree": trees[True],
           "seed": round_index, "robot_model": "primitive"}
    result = run_one(job)
    assert result["success"] and not result["wrong_pick"], result["error"]
