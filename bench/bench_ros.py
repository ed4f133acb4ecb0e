"""Benchmark of the ROS 2 link: an experiment across processes against the same in-process run.

For each experiment it runs ``clarify-bt run`` (one process) and ``clarify-bt ros sim`` +
``clarify-bt ros agent`` (two processes, discovery on this machine, a fresh ROS_DOMAIN_ID), with
the simulated person, and prints:

1. wall time: from launching the command(s) to the agent's exit, and the run's own ``wall_s``
   (from the world being there to the end, as the report counts it), in and across processes;
2. skill round trips: the agent's goal-to-result wall time, the skill's wall time on the sim node,
   and their difference (the link's overhead);
3. the camera over the wire: complete frames per wall second at the agent and bytes per frame.

    .venv/bin/python bench/bench_ros.py [--experiment e] [--rounds 1] [--tree tree.yaml]
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

from agent.experiments import EXPERIMENTS

REPO = Path(__file__).resolve().parents[1]

DEMOS = REPO.parent / "shared" / "datasets" / "paper-demonstrations" / "banana_in_bowl_hri"


def clarify(*args: str) -> list[str]:
    return [sys.executable, "-m", "agent", *args]


def in_process(tree: Path, scene: Path, out: Path) -> dict:
    started = time.perf_counter()
    result = subprocess.run(clarify("run", "--tree", str(tree), "--scene", str(scene), "--report", str(out)),
                            cwd=REPO, capture_output=True, text=True, timeout=600)
    launch_s = time.perf_counter() - started
    if result.returncode != 0:
        raise SystemExit(f"in-process run failed: {result.stderr.strip()}")
    report = json.loads(out.read_text())
    return {"launch_to_exit_s": launch_s, "run_wall_s": report["wall_s"], "questions": len(report["questions"]),
            "picked": report["picked"], "placed_in": report["placed_in"]}


def across(tree: Path, scene: Path, folder: Path, domain: int) -> dict:
    key = folder / "ros.key"  # the nodes of one run share a key (ros.auth), as an installation's do
    if not key.exists():
        subprocess.run(clarify("ros", "keygen", "-o", str(key)), cwd=REPO, check=True, capture_output=True)
    env = {**os.environ, "ROS_DOMAIN_ID": str(domain), "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST",
           "PYTHONUNBUFFERED": "1", "CLARIFY_BT_ROS_KEY": str(key)}
    started = time.perf_counter()
    sim = subprocess.Popen(clarify("ros", "sim", "--scene", str(scene), "--report", str(folder / "sim.json")),
                           cwd=REPO, env=env, text=True, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
    try:
        agent = subprocess.run(clarify("ros", "agent", "--tree", str(tree), "--user", "sim", "--scene", str(scene),
                                       "--report", str(folder / "agent.json"), "--stats", str(folder / "stats.json")),
                               cwd=REPO, env=env, capture_output=True, text=True, timeout=600)
        launch_s = time.perf_counter() - started
    finally:
        sim.send_signal(signal.SIGINT)
        sim.wait(timeout=60)
    if agent.returncode != 0:
        raise SystemExit(f"run across processes failed: {agent.stderr.strip()}")
    report = json.loads((folder / "agent.json").read_text())
    stats = json.loads((folder / "stats.json").read_text())
    return {"launch_to_exit_s": launch_s, "run_wall_s": report["wall_s"], "questions": len(report["questions"]),
            "picked": report["picked"], "placed_in": report["placed_in"], "stats": stats}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--experiment", default="e", choices=sorted(EXPERIMENTS))
    parser.add_argument("--rounds", type=int, default=1)
    parser.add_argument("--tree", type=Path, help="a learned tree (default: learn from the paper's demonstrations)")
    parser.add_argument("--domain", type=int, default=77, help="first ROS_DOMAIN_ID to use")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="bench-ros-") as tmp:
        folder = Path(tmp)
        tree = args.tree
        if tree is None:
            tree = folder / "tree.yaml"
            subprocess.run(clarify("learn", str(DEMOS), "-o", str(tree)), cwd=REPO, check=True, capture_output=True)
        scene = folder / "scene.yaml"
        scene.write_text(yaml.safe_dump(EXPERIMENTS[args.experiment].scene))
        rows = []
        for k in range(args.rounds):
            local = in_process(tree, scene, folder / f"local{k}.json")
            remote = across(tree, scene, folder, args.domain + k)
            rows.append((local, remote))
    print(f"experiment {args.experiment}, {args.rounds} round(s); wall seconds")
    print(f"{'':>6} {'in-process launch':>18} {'run':>7} {'across launch':>14} {'run':>7} {'same outcome':>13}")
    for k, (local, remote) in enumerate(rows):
        same = all(local[key] == remote[key] for key in ("questions", "picked", "placed_in"))
        print(f"{k:>6} {local['launch_to_exit_s']:>18.1f} {local['run_wall_s']:>7.1f} "
              f"{remote['launch_to_exit_s']:>14.1f} {remote['run_wall_s']:>7.1f} {same!s:>13}")
    print("\nskill round trips (wall s): agent goal->result, on the sim node, overhead")
    for _, remote in rows:
        for trip in remote["stats"]["skills"]:
            print(f"  {trip['skill']:<12} {trip['round_trip_s']:8.3f} {trip['robot_wall_s']:8.3f} {trip['overhead_s']:8.4f}")
    print("\ncamera at the agent: frames, frames per wall s, bytes per frame")
    for _, remote in rows:
        cam = remote["stats"]["camera"]
        print(f"  {cam['frames']:6d} {cam['rate_hz']:8.2f} {cam['bytes_per_frame']:10d}")


if __name__ == "__main__":
    main()
