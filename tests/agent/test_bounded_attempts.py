"""A goal the skills cannot reach stops the run with its reason after a bounded number of attempts.

The run of the carrot tree (learned with a place pose at the bowl's bottom, where a 15 cm carrot
never rests) in a scene of two carrots: the person is asked which carrot, the right one is put in
the bowl, and the goal "carrot ± 0.03 in bowl" still does not hold. Unbounded, it picked and placed
the carrot over and over (thirty times, shoving the bowl 11 cm); now each action runs its skill at
most ``--max-attempts`` times, then the run ends (exit 1) naming the goal that does not hold.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from tests.agent.test_end_to_end import clarify

DATA = Path(__file__).resolve().parents[1] / "data"
OTHER, INTENDED, BOWL = 0, 1, 2  # indices into two_carrots.yaml's objects
#: A container "pushed out of place" beyond this, metres (the bench's rule for a moved object).
MOVED_M = 0.03


@pytest.mark.slow
@pytest.mark.parametrize("max_attempts", [2, 3])
def test_the_carrot_that_never_rests_in_the_goal_is_tried_max_attempts_times_then_the_run_stops(
        tmp_path: Path, max_attempts: int) -> None:
    report_path = tmp_path / "report.json"
    result = clarify("run", "--tree", str(DATA / "carrot_in_bowl_tree.yaml"), "--scene", str(DATA / "two_carrots.yaml"),
                     "--user", "sim", "--robot-model", "primitive", "--max-attempts", str(max_attempts),
                     "--report", str(report_path))
    assert result.returncode == 1, result.stdout + result.stderr
    last = result.stderr.strip().splitlines()[-1]
    assert f"tried {max_attempts} times" in last and "'carrot roughly at" in last and "still does not hold" in last
    report = json.loads(report_path.read_text())
    assert report["questions"], "two carrots: the person is asked which one"
    picks = [e for e in report["events"] if e["kind"] == "pick_started"]
    places = [e for e in report["events"] if e["kind"] == "placed_started"]
    assert len(picks) == max_attempts and len(places) == max_attempts
    assert report["picked"] == f"objects[{INTENDED}] (carrot)" and report["placed_in"] == f"objects[{BOWL}] (bowl)"
    objects = report["objects"]
    for index in (OTHER, BOWL):
        moved = np.linalg.norm(np.array(objects[index]["end"][:2]) - np.array(objects[index]["start"][:2]))
        assert moved < MOVED_M, f"objects[{index}] moved {moved * 100:.1f} cm"
    bowl = np.array(objects[BOWL]["end"][:2])
    assert np.linalg.norm(np.array(objects[INTENDED]["end"][:2]) - bowl) < 0.09, "the carrot is in the bowl"
