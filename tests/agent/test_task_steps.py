"""The report's steps: one entry per object the run moved, with where it went and the questions of
that step (about its object or its container), from the run's events and the scene's start."""

from __future__ import annotations

import numpy as np

from agent.disambiguation.dialogue import QuestionRecord
from agent.runtime import RunOutcome
from agent.report import report_in_scene, task_steps
from bt.behaviours.context import EventKind, ExecutionEvent
from sim.scene import Scene

SCENE = Scene.from_dict({"objects": [
    {"category": "banana", "position": [0.40, -0.10]},
    {"category": "banana", "position": [0.45, 0.10], "intended": True},
    {"category": "bowl", "position": [0.52, 0.28]},
    {"category": "apple", "position": [0.30, 0.05]},
    {"category": "apple", "position": [0.30, -0.25], "intended": True},
    {"category": "cup", "position": [0.50, -0.25]},
]}, "<two steps>", check_reach=False)
START = {i: np.array([o.x_m, o.y_m, 0.0]) for i, o in enumerate(SCENE.objects)}


def _event(at_s: float, kind: EventKind, **detail: object) -> ExecutionEvent:
    return ExecutionEvent(at_s, kind, dict(detail))


def _question(at_s: float, text: str) -> QuestionRecord:
    return QuestionRecord(text, (), "yes", "yes", at_s=at_s)


def test_two_steps_each_with_its_pick_its_container_and_its_questions() -> None:
    events = [
        _event(1.0, EventKind.DISAMBIGUATION_STARTED, category="banana", candidates=["banana_1", "banana_2"]),
        _event(5.0, EventKind.PICK_STARTED, object="banana", instance=2, grasp_in_base=[0.45, 0.10, 0.03]),
        _event(9.0, EventKind.SKILL_FAILED, action="drop banana", reason="lost"),
        _event(12.0, EventKind.PICK_STARTED, object="banana", instance=2, grasp_in_base=[0.47, 0.15, 0.03]),
        _event(15.0, EventKind.DROP_STARTED, object="banana", frame="bowl", instance=3,
               release_in_base=[0.53, 0.28, 0.12]),
        _event(20.0, EventKind.DISAMBIGUATION_STARTED, category="apple", candidates=["apple_1", "apple_2"]),
        _event(25.0, EventKind.PICK_STARTED, object="apple", instance=5, grasp_in_base=[0.30, -0.25, 0.07]),
        _event(30.0, EventKind.DROP_STARTED, object="apple", frame="cup", instance=6,
               release_in_base=[0.50, -0.25, 0.19]),
    ]
    questions = [_question(2.0, "Is the banana on your right?"), _question(21.0, "Is the apple closer to you?"),
                 _question(22.0, "Is it the apple left of the cup?")]
    outcome = RunOutcome(error=None, ticks=10, sim_time_s=31.0, questions=questions, events=events)
    steps = task_steps(SCENE, outcome, START)
    assert [(s.object, s.picked, s.placed_in) for s in steps] == [
        ("banana", "objects[1] (banana)", "objects[2] (bowl)"),  # picked again after the slip: the same step
        ("apple", "objects[4] (apple)", "objects[5] (cup)"),
    ]
    assert steps[0].questions == ["Is the banana on your right?"]
    assert steps[1].questions == ["Is the apple closer to you?", "Is it the apple left of the cup?"]


def test_a_step_never_released_has_no_container() -> None:
    events = [_event(5.0, EventKind.PICK_STARTED, object="banana", instance=2, grasp_in_base=[0.40, -0.10, 0.03])]
    steps = task_steps(SCENE, RunOutcome(error="stopped", ticks=3, sim_time_s=9.0, events=events), START)
    assert [(s.object, s.picked, s.placed_in, s.questions) for s in steps] == [
        ("banana", "objects[0] (banana)", None, [])]


def test_a_report_in_the_scene_names_what_was_picked_and_placed_and_every_objects_end() -> None:
    events = [_event(5.0, EventKind.PICK_STARTED, object="banana", instance=2, grasp_in_base=[0.45, 0.10, 0.03]),
              _event(15.0, EventKind.DROP_STARTED, object="banana", frame="bowl", instance=3,
                     release_in_base=[0.53, 0.28, 0.12])]
    end = dict(START)
    end[1] = np.array([0.521234567, 0.28, 0.05])
    report = report_in_scene(RunOutcome(error=None, ticks=8, sim_time_s=16.0, events=events), 2.5, SCENE, START, end)
    assert (report.success, report.picked, report.placed_in) == (True, "objects[1] (banana)", "objects[2] (bowl)")
    assert [o.category for o in report.objects] == [o.category for o in SCENE.objects]
    assert report.objects[1].start == [0.45, 0.1, 0.0] and report.objects[1].end == [0.5212, 0.28, 0.05]
    # from the scene file alone (the ROS 2 agent): the same judgement, and no object rows to claim
    assert report_in_scene(RunOutcome(error=None, ticks=8, sim_time_s=16.0, events=events), 2.5, SCENE, SCENE.placed_positions_m()).objects == []


def test_the_nearest_scene_object_is_of_the_category_asked_for() -> None:
    assert SCENE.index_at(np.array([0.31, 0.04, 0.0]), START) == 3
    assert SCENE.index_at(np.array([0.31, 0.04, 0.0]), START, "banana") == 1
    assert SCENE.index_at(np.array([0.31, 0.04, 0.0]), {}, "banana") is None
