"""Shared test fixtures: where ../shared is, offline switches for model hubs."""

from __future__ import annotations

import os
import shutil
import subprocess
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

os.environ.setdefault("HF_HUB_OFFLINE", "1")
os.environ.setdefault("TRANSFORMERS_OFFLINE", "1")

REPO = Path(__file__).resolve().parents[1]
SHARED = REPO.parent / "shared"
#: The paper's real YuMi demonstrations, shipped with the project (data/paper-demonstrations/README.md).
PAPER_DEMOS = REPO / "data" / "paper-demonstrations"
VOSK_MODEL = SHARED / "models" / "vosk-model-small-en-us-0.15"
SPEECH_COMMANDS = SHARED / "datasets" / "speech-commands-sample"


def require(path: Path) -> Path:
    """Skip the test (with the reason) when a ../shared resource is absent."""
    if not path.exists():
        pytest.skip(f"{path} is not available (it lives in ../shared beside the checkout)")
    return path


@pytest.fixture
def paper_demos() -> Path:
    return PAPER_DEMOS  # shipped: never skipped


def _free_display() -> int:
    for number in range(90, 140):
        if not Path(f"/tmp/.X11-unix/X{number}").exists() and not Path(f"/tmp/.X{number}-lock").exists():
            return number
    raise RuntimeError("no free X display number")


@pytest.fixture
def xvfb(monkeypatch: pytest.MonkeyPatch) -> Iterator[str]:
    """A virtual X display (Xvfb) for PyBullet's window; DISPLAY points at it for the test."""
    if shutil.which("Xvfb") is None:
        pytest.skip("Xvfb is not installed (apt-get install xvfb): PyBullet's window needs a display")
    number = _free_display()
    proc = subprocess.Popen(["Xvfb", f":{number}", "-screen", "0", "1280x1024x24", "-nolisten", "tcp"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        for _ in range(100):
            if Path(f"/tmp/.X11-unix/X{number}").exists():
                break
            if proc.poll() is not None:
                pytest.skip(f"Xvfb :{number} did not start")
            time.sleep(0.05)
        monkeypatch.setenv("DISPLAY", f":{number}")
        yield f":{number}"
    finally:
        proc.terminate()
        proc.wait(timeout=10)


#: The longest tests, longest first (per-test durations of the test command's session, 3 workers). They are
#: collected first so that pytest-xdist, which hands tests out round-robin in collection order, starts them on
#: different workers at the beginning instead of leaving one worker alone with a long test at the end.
LONG_FIRST = (
    "tests/speech/test_speech_held_out.py::test_vosk_on_real_people_it_was_not_tuned_on",
    "tests/speech/test_speech_held_out.py::test_pocketsphinx_on_real_people_at_least_its_untuned_free_decoding",
    "tests/agent/disambiguation/test_relations_models.py::test_full_training_reaches_95_percent_agreement",
    "tests/agent/test_safety_sweep.py::test_every_accepted_placement_is_detected_whole",
    "tests/agent/test_gui_run.py::test_demo_in_the_window_finishes_the_task",
    "tests/agent/test_safety_sweep.py::test_whole_runs_on_scenes_at_the_edges_never_pick_wrong",
    "tests/agent/users/test_microphone_path.py::test_nobody_answers_so_the_robot_asks_again_then_gives_up_without_moving",
    "tests/speech/test_speech_voices.py::test_vosk_understands_every_voice",
    "tests/ros/test_hostile_traffic.py::test_a_hostile_node_moves_nothing_and_the_meant_banana_goes_in_the_bowl",
    "tests/agent/test_vision_never_wrong.py::test_never_the_wrong_banana_in_1000_noisy_runs_of_the_runtime",
    "tests/agent/users/test_microphone_path.py::test_a_person_who_talks_over_the_question_is_asked_again",
    "tests/agent/disambiguation/test_viewpoint_sweep.py::test_no_question_is_true_of_another_candidate_or_false_of_its_own_from_any_side",
    "tests/sim/test_sim_scene_view.py::test_every_reachable_placement_is_seen_on_a_fine_walk",
    "tests/sim/test_sim_skills.py::test_pick_and_drop_succeeds_across_the_workspace",
    "tests/sim/test_sim_transport.py::test_carrying_across_the_table_lands_in_the_bowl",
    "tests/agent/test_detector_choice.py::test_a_local_detr_checkpoint_drives_the_run_and_a_blind_one_fails_safely",
    "tests/ros/test_nodes_across_processes.py::test_the_voice_node_answers_on_the_dialogue_topics",
    "tests/agent/users/test_microphone_path.py::test_a_person_answers_through_the_microphone_and_the_right_banana_ends_in_the_bowl",
    "tests/test_fuzz_parsers.py::test_the_command_line_holds_the_contract_on_many_generated_files",
    "tests/sim/test_sim_demonstrator.py::test_a_placement_the_arms_cannot_demonstrate_is_drawn_again_and_said_so",
    "tests/sim/test_sim_demonstrator.py::test_a_two_step_task_is_recorded_learned_and_run_asking_about_each_step",
    "tests/ros/test_nodes_across_processes.py::test_without_a_voice_node_the_keyboard_still_answers",
    "tests/ros/test_nodes_across_processes.py::test_an_experiment_across_processes_ends_as_the_in_process_run",
    "tests/test_fuzz_parsers.py::test_parsers_hold_the_contract_on_many_generated_inputs",
)


def _long_rank(item: pytest.Item) -> int:
    for rank, prefix in enumerate(LONG_FIRST):
        if item.nodeid.startswith(prefix):
            return rank
    return len(LONG_FIRST)


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """The longest tests first (a stable sort: the rest keep their order); the same on every xdist worker.

    A test that opens PyBullet's window (it uses the ``xvfb`` fixture) is marked ``window``: the test
    command runs those alone, so the window keeps its frame rate for a person's mouse and keys
    (xdotool). One marked ``window_on_simulated_time`` needs no frame rate (simulated time, paced or
    not, and a scripted person) and runs with the others, where a second core is busy.
    """
    for item in items:
        if "xvfb" in getattr(item, "fixturenames", ()) and item.get_closest_marker("window_on_simulated_time") is None:
            item.add_marker(pytest.mark.window)
    items.sort(key=_long_rank)
