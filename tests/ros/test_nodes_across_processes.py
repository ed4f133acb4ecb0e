"""The sim and agent nodes in two processes, as the paper's system ran: experiments c and e end
as the in-process run does, and the faults end safely (docs/ros2.md).

Discovery stays on this machine (``ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST``) and every test has
its own ``ROS_DOMAIN_ID`` (the ``ros_env`` fixture), so tests running side by side never hear each other.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import pytest
import yaml

from agent.experiments import EXPERIMENTS
from tests.conftest import PAPER_DEMOS, REPO, require

pytestmark = pytest.mark.slow

BOWL_RADIUS_M = 0.09

class Listener:
    """A plain rclpy node in the test process that records what the agent shows (status, frames)."""

    def __init__(self, env: dict[str, str]) -> None:
        import threading

        from ros.env import require_rclpy

        old = {k: os.environ.get(k) for k in ("ROS_DOMAIN_ID", "ROS_AUTOMATIC_DISCOVERY_RANGE")}
        os.environ.update({k: env[k] for k in old})
        try:
            rclpy = require_rclpy()
            from rclpy.context import Context
            from rclpy.executors import SingleThreadedExecutor
            from std_msgs.msg import String
            from visualization_msgs.msg import MarkerArray

            self.context = Context()
            rclpy.init(context=self.context)
        finally:
            for k, v in old.items():
                if v is None:
                    os.environ.pop(k, None)
                else:
                    os.environ[k] = v
        self.node = rclpy.create_node("test_listener", context=self.context)
        self.statuses: list[dict] = []
        self.names: list[list[str]] = []
        self.markers: list[list[str]] = []
        self.node.create_subscription(String, "/clarify/tree/status", lambda m: self.statuses.append(json.loads(m.data)), 10)
        from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

        from agent.ros.agent_node import NAMINGS_KEPT

        # Latched: the namings sent before discovery found the agent (a loaded machine: seconds) still arrive.
        latched = QoSProfile(depth=NAMINGS_KEPT, reliability=ReliabilityPolicy.RELIABLE,
                             durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self.node.create_subscription(String, "/clarify/frames/names",
                                      lambda m: self.names.append(json.loads(m.data)), latched)
        self.node.create_subscription(MarkerArray, "/clarify/frames/markers",
                                      lambda m: self.markers.append([k.text for k in m.markers if k.text]), 10)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self._running = True
        self.thread = threading.Thread(target=self._spin, daemon=True)
        self.thread.start()

    def _spin(self) -> None:
        while self._running:
            self.executor.spin_once(timeout_sec=0.05)

    def close(self) -> None:
        self._running = False
        self.thread.join(timeout=5)
        self.executor.shutdown()
        self.node.destroy_node()
        self.context.try_shutdown()


def _clarify(*args: str) -> list[str]:
    return [sys.executable, "-m", "agent", *args]


@pytest.fixture(scope="module")
def tree(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("tree") / "tree.yaml"
    result = subprocess.run(_clarify("learn", str(require(PAPER_DEMOS / "banana_in_bowl_hri")), "-o", str(out)),
                            cwd=REPO, capture_output=True, text=True, timeout=240)
    assert result.returncode == 0, result.stderr
    return out


def _scene(tmp_path: Path, name: str) -> Path:
    path = tmp_path / f"experiment_{name}.yaml"
    path.write_text(yaml.safe_dump(EXPERIMENTS[name].scene))
    return path


@contextmanager
def sim_node(scene: Path, env: dict[str, str], report: Path, *extra: str,
             verbose: bool = False) -> Iterator[subprocess.Popen[str]]:
    """The sim node in its own process, up (it printed so) when the block starts; ended with SIGINT."""
    proc = subprocess.Popen(_clarify(*(["-v"] if verbose else []), "ros", "sim", "--scene", str(scene),
                                     "--report", str(report), *extra),
                            cwd=REPO, env=env, text=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        assert proc.stdout is not None
        line = proc.stdout.readline()
        assert "sim node up" in line, line + proc.stderr.read() if proc.stderr else line
        yield proc
    finally:
        if proc.poll() is None:
            proc.send_signal(signal.SIGINT)
            try:
                proc.wait(timeout=60)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()


def _in_process(tree: Path, scene: Path, tmp_path: Path) -> dict:
    report = tmp_path / "in_process.json"
    result = subprocess.run(_clarify("run", "--tree", str(tree), "--scene", str(scene), "--user", "sim",
                                     "--report", str(report)), cwd=REPO, capture_output=True, text=True, timeout=400)
    assert result.returncode == 0, result.stderr
    return json.loads(report.read_text())


@pytest.mark.parametrize("experiment", ["b", "c", "e"])
def test_an_experiment_across_processes_ends_as_the_in_process_run(tree, tmp_path, experiment, ros_env):
    scene = _scene(tmp_path, experiment)
    env = ros_env
    sim_report, agent_report, stats = tmp_path / "sim.json", tmp_path / "agent.json", tmp_path / "stats.json"
    listener = Listener(env)
    try:
        with sim_node(scene, env, sim_report):
            started = time.perf_counter()
            agent = subprocess.run(_clarify("ros", "agent", "--tree", str(tree), "--user", "sim", "--scene",
                                            str(scene), "--report", str(agent_report), "--stats", str(stats)),
                                   cwd=REPO, env=env, capture_output=True, text=True, timeout=400)
            across_s = time.perf_counter() - started
    finally:
        listener.close()
    assert agent.returncode == 0, agent.stdout + agent.stderr
    # What the agent showed while it ran: its status every tick, the frames by name, before and after.
    root = [next(n for n in status["nodes"] if n["path"] == "0") for status in listener.statuses]
    assert root and root[-1]["status"] == "SUCCESS" and "RUNNING" in {r["status"] for r in root}
    scene_objects = EXPERIMENTS[experiment].scene["objects"]
    bananas = sum(o["category"] == "banana" for o in scene_objects)
    shown = set().union(*map(set, listener.names))
    assert ({"banana_1", "banana_2"} if bananas > 1 else {"banana"}) <= shown, listener.names[:3]
    assert "banana" in set().union(*map(set, listener.markers))
    ros_run, objects = json.loads(agent_report.read_text()), json.loads(sim_report.read_text())["objects"]
    local = _in_process(tree, scene, tmp_path)
    assert [q["text"] for q in ros_run["questions"]] == [q["text"] for q in local["questions"]]
    assert ros_run["resolved"] == local["resolved"]
    assert (ros_run["picked"], ros_run["placed_in"]) == (local["picked"], local["placed_in"])
    # The sim node's ground truth: the meant object ended in the meant container, the others stayed.
    meant = {o["category"]: i for i, o in enumerate(scene_objects) if o.get("intended")}
    banana = meant.get("banana", next(i for i, o in enumerate(objects) if o["category"] == "banana"))
    bowl = meant.get("bowl", next(i for i, o in enumerate(objects) if o["category"] == "bowl"))
    assert np.linalg.norm(np.subtract(objects[banana]["end"][:2], objects[bowl]["end"][:2])) < BOWL_RADIUS_M
    for i, o in enumerate(objects):
        if i != banana:
            assert np.linalg.norm(np.subtract(o["end"][:2], o["start"][:2])) < 0.02, (i, o)
    assert [o["category"] for o in objects] == [o["category"] for o in EXPERIMENTS[experiment].scene["objects"]]
    link = json.loads(stats.read_text())
    assert link["clock"] == "ros" and link["camera"]["frames"] > 0
    print(f"\nexperiment {experiment}: across processes {across_s:.1f} s wall (agent {link['wall_s']:.1f} s), "
          f"in-process {local['wall_s']:.1f} s; camera {link['camera']['rate_hz']:.1f} Hz, "
          f"{link['camera']['bytes_per_frame'] / 1e3:.0f} kB/frame; skill overheads "
          f"{[s['overhead_s'] for s in link['skills']]} s")


def test_the_sim_node_killed_during_a_pick_stops_the_agent_safely(tree, tmp_path, ros_env):
    scene = _scene(tmp_path, "b")
    env = ros_env
    stats = tmp_path / "stats.json"
    with sim_node(scene, env, tmp_path / "sim.json") as sim:
        agent = subprocess.Popen(_clarify("-v", "ros", "agent", "--tree", str(tree), "--user", "sim", "--scene",
                                          str(scene), "--link-timeout", "3", "--stats", str(stats)),
                                 cwd=REPO, env=env, text=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        assert agent.stderr is not None
        seen = []
        for line in agent.stderr:
            seen.append(line)
            if "sent: pick" in line:
                break
        else:
            pytest.fail("the agent never asked for a pick:\n" + "".join(seen))
        time.sleep(1.0)  # the arm is on its way
        sim.kill()
        sim.wait()
        killed = time.perf_counter()
        out, err = agent.communicate(timeout=120)
        stopped_after_s = time.perf_counter() - killed
    assert agent.returncode == 1, out + err
    assert stopped_after_s < 20.0, stopped_after_s  # link timeout 3 s, then the run is cancelled at once
    last = err.strip().splitlines()[-1]
    assert "robot node went silent during pick" in last and "no further motion requested" in last, last
    link = json.loads(stats.read_text())
    assert link["goals_after_link_lost"] == 0
    assert [s["skill"] for s in link["skills"]] == []  # the pick never finished, nothing came after it


def test_a_camera_that_stops_publishing_gets_no_question_about_a_stale_scene(tree, tmp_path, ros_env):
    scene = _scene(tmp_path, "e")  # the bowl is asked about first, the banana one tick later
    env = ros_env
    report, stats = tmp_path / "agent.json", tmp_path / "stats.json"
    with sim_node(scene, env, tmp_path / "sim.json", "--camera-frames", "6"):
        agent = subprocess.run(_clarify("ros", "agent", "--tree", str(tree), "--user", "sim", "--scene", str(scene),
                                        "--report", str(report), "--stats", str(stats)),
                               cwd=REPO, env=env, capture_output=True, text=True, timeout=400)
    assert agent.returncode == 1, agent.stdout + agent.stderr
    run = json.loads(report.read_text())
    # Stale frames stop the run; when the six frames ended before the scene was confirmed, the tree
    # stops on a scene with nothing in it instead. Either way: nothing asked about, nothing moved.
    assert "camera has sent nothing" in run["error"] or "(known: none)" in run["error"], run["error"]
    # A silent camera ends the run within its bound (AgentNodeSettings.camera_silent_s), not at the run's time limit.
    assert run["sim_time_s"] < 60, run
    # At most the question asked while the frames were fresh; none about the banana afterwards.
    assert all("banana" not in q["text"] for q in run["questions"]), run["questions"]
    assert json.loads(stats.read_text())["goals_sent"] == 0


def test_without_a_voice_node_the_keyboard_still_answers(tree, tmp_path, ros_env):
    scene = _scene(tmp_path, "c")  # two bananas: one question
    env = ros_env
    report = tmp_path / "agent.json"
    with sim_node(scene, env, tmp_path / "sim.json"):
        agent = subprocess.run(_clarify("ros", "agent", "--tree", str(tree), "--user", "text", "--scene", str(scene),
                                        "--report", str(report)),
                               cwd=REPO, env=env, capture_output=True, text=True, timeout=400, input="yes\nyes\n")
    assert agent.returncode == 0, agent.stdout + agent.stderr
    run = json.loads(report.read_text())
    # A person may be wrong: after the first "yes" the robot confirms in other words before it acts.
    assert [q["heard"] for q in run["questions"]] == ["yes", "yes"]
    assert run["questions"][1]["text"].startswith("I will use the banana")
    # "yes" to the question chose the banana it described; it went into the only bowl.
    assert run["picked"] in ("objects[0] (banana)", "objects[1] (banana)") and run["placed_in"] == "objects[2] (bowl)"


def test_the_voice_node_answers_on_the_dialogue_topics(tree, tmp_path, ros_env):
    scene = _scene(tmp_path, "c")  # two bananas: one question
    env = ros_env
    answers = tmp_path / "answers.txt"
    answers.write_text("yes\nyes\nyes\n")  # a spoken answer is trusted less: a question and two confirmations
    report = tmp_path / "agent.json"
    with sim_node(scene, env, tmp_path / "sim.json"):
        voice = subprocess.Popen(_clarify("ros", "voice", "--answers", str(answers)), cwd=REPO, env=env, text=True,
                                 stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        try:
            agent = subprocess.run(_clarify("ros", "agent", "--tree", str(tree), "--user", "ros", "--scene",
                                            str(scene), "--report", str(report)),
                                   cwd=REPO, env=env, capture_output=True, text=True, timeout=400)
        finally:
            voice.send_signal(signal.SIGINT)
            voice_out, voice_err = voice.communicate(timeout=60)
    assert agent.returncode == 0, agent.stdout + agent.stderr
    run = json.loads(report.read_text())
    assert [(q["heard"], q["intent"]) for q in run["questions"]] == [("yes", "yes")] * 3
    assert "3 answer(s) published" in voice_out, voice_out + voice_err


def test_ctrl_c_during_a_pick_cancels_it_and_ends_with_one_line(tree, tmp_path, ros_env):
    scene = _scene(tmp_path, "b")
    with sim_node(scene, ros_env, tmp_path / "sim.json", verbose=True) as sim:
        agent = subprocess.Popen(_clarify("-v", "ros", "agent", "--tree", str(tree), "--user", "sim", "--scene",
                                          str(scene)),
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
        agent.send_signal(signal.SIGINT)
        out, err = agent.communicate(timeout=60)
        sim.send_signal(signal.SIGINT)
        sim_out, sim_err = sim.communicate(timeout=60)
    assert agent.returncode == 130, out + err
    assert err.strip().splitlines()[-1] == "clarify-bt ros: interrupted", err[-2000:]
    assert "Traceback" not in err and "never retrieved" not in err, err[-3000:]
    assert "canceled on request" in sim_err, sim_err[-2000:]  # the pick was cancelled, not left running
