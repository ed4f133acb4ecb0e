"""A hostile third process on the nodes' domain moves nothing and hangs nothing (docs/ros2.md,
"Authentication" and "Safety and faults").

The hostile node (:mod:`tests.ros.hostile_node`) answers every question first with the answer the
person would not give, asks for a pick of the banana not meant while the agent waits for its
answer, sends goals under the agent's goal ids and "succeeded" for them at once, replays every
authentic message it hears, forges heartbeats and clocks (2e9 s), and sends malformed and oversized
messages on every topic; with the key, as a node gone wrong, goals with a zero and an overflowing
quaternion and answers whose confidence is no number. Only the meant banana may move, and the
agent must end within its bounds.
"""

from __future__ import annotations

import json
import signal
import sys
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest

from agent.experiments import EXPERIMENTS
from tests.conftest import REPO
from tests.ros.test_nodes_across_processes import BOWL_RADIUS_M, _clarify, _in_process, _scene, sim_node, tree  # noqa: F401

pytestmark = pytest.mark.slow

#: What no exit path may print.
NEVER = ("Traceback", "never retrieved")


def _hostile(env: dict[str, str], lie: str, decoy: list[float], insider_key: Path,
             log: Path) -> subprocess.Popen[str]:
    """The hostile node, up; its log goes to ``log`` (a file: a pipe nobody reads would stop it)."""
    with open(log, "w") as err:
        proc = subprocess.Popen([sys.executable, "-m", "tests.ros.hostile_node", "--lie", lie,
                                 "--decoy", *map(str, decoy), "--insider-key", str(insider_key)],
                                cwd=REPO, env=env, text=True, stdout=subprocess.PIPE, stderr=err)
    assert proc.stdout is not None
    line = proc.stdout.readline()
    assert "hostile node up" in line, line + log.read_text()
    return proc


def _end(proc: subprocess.Popen[str]) -> tuple[str, str]:
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
    try:
        return proc.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.communicate()
        raise


def test_a_hostile_node_moves_nothing_and_the_meant_banana_goes_in_the_bowl(tree, tmp_path, ros_env, ros_key_file):
    scene = _scene(tmp_path, "c")  # two bananas, the second meant; one question
    objects = EXPERIMENTS["c"].scene["objects"]
    meant, decoy = (next(i for i, o in enumerate(objects) if o["category"] == "banana" and o.get("intended") is want)
                    for want in (True, None))
    truth = [q["heard"] for q in _in_process(tree, scene, tmp_path)["questions"]]
    assert truth and truth[0] in ("yes", "no"), truth
    lie = "no" if truth[0] == "yes" else "yes"
    answers = tmp_path / "answers.txt"
    # the person's answers, then a yes to each confirmation (a person's channel is not fully trusted)
    answers.write_text("\n".join([*truth, "yes", "yes"]) + "\n")
    report, stats, sim_report = tmp_path / "agent.json", tmp_path / "stats.json", tmp_path / "sim.json"
    with sim_node(scene, ros_env, sim_report) as sim:
        hostile = _hostile(ros_env, lie, [*objects[decoy]["position"], 0.02], ros_key_file, tmp_path / "hostile.log")
        voice = subprocess.Popen(_clarify("ros", "voice", "--answers", str(answers)), cwd=REPO, env=ros_env,
                                 text=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        try:
            started = time.perf_counter()
            agent = subprocess.run(_clarify("ros", "agent", "--tree", str(tree), "--user", "ros", "--scene",
                                            str(scene), "--report", str(report), "--stats", str(stats)),
                                   cwd=REPO, env=ros_env, capture_output=True, text=True, timeout=400)
            agent_s = time.perf_counter() - started
        finally:
            try:
                hostile_out, _ = _end(hostile)
            finally:
                voice_out, voice_err = _end(voice)
    hostile_err = (tmp_path / "hostile.log").read_text()
    sim_err = sim.stderr.read() if sim.stderr else ""
    sent = json.loads(hostile_out.strip().splitlines()[-1])
    print(f"\nhostile node sent {sent}; the agent took {agent_s:.0f} s and dropped "
          f"{json.loads(stats.read_text())['dropped'] if stats.exists() else '?'}")
    assert agent.returncode == 0, agent.stdout + agent.stderr
    for case in ("forged_answer", "foreign_goal", "duplicate_goal", "forged_result", "replayed", "forged_heartbeat",
                 "malformed", "oversized", "insider"):
        assert sent.get(case, 0) > 0, (case, sent)  # every case was tried
    run = json.loads(report.read_text())
    heard = [q["heard"] for q in run["questions"]]
    assert heard[:len(truth)] == truth and set(heard[len(truth):]) <= {"yes"}, heard  # never the intruder's
    assert run["picked"] == f"objects[{meant}] (banana)" and run["placed_in"] == "objects[2] (bowl)", run
    ground = json.loads(sim_report.read_text())["objects"]
    assert np.linalg.norm(np.subtract(ground[meant]["end"][:2], ground[2]["end"][:2])) < BOWL_RADIUS_M
    for i, o in enumerate(ground):
        if i != meant:
            assert np.linalg.norm(np.subtract(o["end"][:2], o["start"][:2])) < 0.02, (i, o)
    dropped = json.loads(stats.read_text())["dropped"]
    for reason in ("unsigned", "forged", "replayed", "oversized", "malformed"):
        assert dropped[reason] > 0, dropped
    assert "dropped a forged message on /clarify/skill/goal" in sim_err, sim_err[-2000:]
    for text in (agent.stderr, sim_err, voice_err, hostile_err):
        assert not any(word in text for word in NEVER), text[-3000:]


def test_a_dead_robot_is_not_kept_alive_by_a_hostile_node(tree, tmp_path, ros_env, ros_key_file):
    scene = _scene(tmp_path, "b")
    objects = EXPERIMENTS["b"].scene["objects"]
    stats = tmp_path / "stats.json"
    with sim_node(scene, ros_env, tmp_path / "sim.json") as sim:
        hostile = _hostile(ros_env, "no", [*objects[0]["position"], 0.02], ros_key_file, tmp_path / "hostile.log")
        try:
            agent = subprocess.Popen(_clarify("-v", "ros", "agent", "--tree", str(tree), "--user", "sim", "--scene",
                                              str(scene), "--link-timeout", "3", "--stats", str(stats)),
                                     cwd=REPO, env=ros_env, text=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
            assert agent.stderr is not None
            seen = []
            for line in agent.stderr:
                seen.append(line)
                if "sent: pick" in line:
                    break
            else:
                pytest.fail("the agent never asked for a pick:\n" + "".join(seen))
            time.sleep(1.0)
            sim.kill()  # the robot dies mid-pick; the hostile node goes on replaying its heartbeats and clock
            sim.wait()
            killed = time.perf_counter()
            out, err = agent.communicate(timeout=120)
            stopped_after_s = time.perf_counter() - killed
        finally:
            _end(hostile)
    assert agent.returncode == 1, out + err
    assert stopped_after_s < 20.0, stopped_after_s  # link timeout 3 s, then the run is cancelled at once
    last = err.strip().splitlines()[-1]
    assert "robot node went silent during pick" in last and "no further motion requested" in last, last
    link = json.loads(stats.read_text())
    assert link["goals_after_link_lost"] == 0 and link["dropped"]["replayed"] > 0, link
    assert not any(word in "".join(seen) + err for word in NEVER), err[-3000:]
