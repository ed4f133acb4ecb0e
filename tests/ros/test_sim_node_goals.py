"""The sim node's goal door: a malformed goal is one line and a ``rejected``/``invalid`` result when its
id can be read (never a traceback, never a motion), and a goal id heard before gets no result at all."""

from __future__ import annotations

import json
import logging

import pytest

from ros.env import require_rclpy

require_rclpy()

from ros import contract as c  # noqa: E402
from ros.auth import KEY_BYTES  # noqa: E402
from sim.sim_node import SimNode, SimNodeSettings  # noqa: E402
from sim.scene import load_scene  # noqa: E402
from tests.conftest import REPO  # noqa: E402


@pytest.fixture
def node(monkeypatch: pytest.MonkeyPatch) -> tuple[SimNode, list[tuple]]:
    """A sim node whose results are recorded instead of published (no world: no goal may start)."""
    sim = SimNode(load_scene(str(REPO / "tests/data/two_bananas_left.yaml")), SimNodeSettings(), bytes(KEY_BYTES))
    results: list[tuple] = []
    monkeypatch.setattr(sim, "_result", lambda goal_id, status, error=None, reason="", *rest: results.append(
        (goal_id, status, error, reason)))
    monkeypatch.setattr(sim.clock, "create_task", lambda *a, **k: pytest.fail("a goal was started"))
    return sim, results


@pytest.mark.parametrize("orientation", [[0, 0, 0, 0], [1e308, 1e308, 0, 0], [float("nan"), 0, 0, 1]])
def test_a_goal_with_no_rotation_is_rejected_as_invalid_in_one_line(node, orientation, caplog):
    sim, results = node
    goal = json.dumps({"goal_id": "bad-1", "skill": "pick",
                       "pose": {"position": [0.4, 0.1, 0.02], "orientation": orientation}})
    with caplog.at_level(logging.WARNING):
        sim._on_goal(goal)
    assert [(r[0], r[1], r[2]) for r in results] == [("bad-1", c.REJECTED, "invalid")]
    assert "orientation" in results[0][3] or "finite" in results[0][3]
    assert all(record.exc_info is None for record in caplog.records)


def test_a_goal_id_heard_before_gets_no_result_and_starts_nothing(node, caplog):
    sim, results = node
    sim._on_goal("not json")  # no id to answer under: dropped
    sim._on_goal(json.dumps({"goal_id": "g-1", "skill": "teleport"}))
    assert results == [("g-1", c.REJECTED, "invalid", results[0][3])]
    with caplog.at_level(logging.WARNING):
        sim._on_goal(c.SkillGoal("g-1", "open_gripper").to_json())  # valid, but its id was used
    assert len(results) == 1 and "used before" in caplog.text
    assert sim._auth.drops["malformed"] == 2
