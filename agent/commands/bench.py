"""``clarify-bt bench``: the whole task, many times, in simulated time — and how fast it runs.

Each round is a fresh random ambiguous scene (two to three bananas, a bowl, sometimes an apple);
a simulated user means one banana. A row per round, and figures over all rounds:

    {"rows": [{round, policy, candidates, success, wrong_pick, questions, ticks, sim_time_s, wall_s}],
     "figures": {rounds, success_rate, wrong_pick_rate, mean_questions, mean_sim_time_s,
                 mean_wall_s, speedup_vs_realtime, learn_s}}
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import time
from typing import Any

import numpy as np

from core.errors import BadInputError
from core.atomic_io import atomic_write_text


def random_scene(rng: np.random.Generator) -> dict[str, Any]:
    """A reachable, non-overlapping ambiguous scene; the intended banana chosen at random."""
    from sim.scene import Scene, SceneError

    for _ in range(200):
        n = int(rng.integers(2, 4))
        objects: list[dict[str, Any]] = [{"category": "bowl", "position": [float(rng.uniform(0.45, 0.55)),
                                                                         float(rng.choice([-1, 1]) * rng.uniform(0.18, 0.28))]}]
        for _ in range(n):
            objects.append({"category": "banana", "position": [float(rng.uniform(0.35, 0.50)), float(rng.uniform(-0.25, 0.25))],
                            "yaw": float(rng.uniform(-60, 60))})
        if rng.random() < 0.5:
            objects.append({"category": "apple", "position": [float(rng.uniform(0.30, 0.40)), float(rng.uniform(-0.3, 0.3))]})
        objects[1 + int(rng.integers(0, n))]["intended"] = True
        body = {"objects": objects, "user": {"position": [1.2, 0.0]}}
        try:
            Scene.from_dict(body, "<bench>")
        except SceneError:
            continue
        return body
    raise RuntimeError("could not draw a valid random scene in 200 tries")


def handle(args: argparse.Namespace) -> int:
    from agent.runtime import RuntimeSettings
    from agent.simulation import RunSettings, run_task
    from agent.users import UserSettings, channel_factory
    from bt.learning import learn_tree
    from sim.demonstrator import record_demonstrations
    from sim.scene import Scene, demonstration_scene

    if args.rounds < 1:
        raise BadInputError(f"--rounds must be at least 1, got {args.rounds}")
    rng = np.random.default_rng(args.seed)
    started = time.perf_counter()
    tree = learn_tree(record_demonstrations(demonstration_scene(), n=3, out_dir=None, seed=args.seed)).tree
    learn_s = time.perf_counter() - started
    rows = []
    print(f"{'round':>5} {'policy':>6} {'cands':>5} {'ok':>3} {'questions':>9} {'ticks':>5} {'sim s':>7} {'wall s':>7}")
    for k in range(args.rounds):
        body = random_scene(rng)
        scene = Scene.from_dict(body, f"<bench round {k}>")
        settings = RunSettings(runtime=RuntimeSettings(policy=args.policy), robot_model=args.robot_model,
                               seed=args.seed + k)
        report = run_task(tree, scene, settings, channel_factory(UserSettings(kind="sim", seed=args.seed + k)))
        intended = next(i for i, o in enumerate(body["objects"]) if o.get("intended"))
        picked_ok = report.picked == f"objects[{intended}] (banana)"
        row = {"round": k, "policy": args.policy, "candidates": sum(o["category"] == "banana" for o in body["objects"]),
               "success": report.success, "wrong_pick": report.picked is not None and not picked_ok,
               "questions": len(report.questions), "ticks": report.ticks, "sim_time_s": report.sim_time_s,
               "wall_s": report.wall_s}
        rows.append(row)
        print(f"{k:>5} {args.policy:>6} {row['candidates']:>5} {'yes' if row['success'] else 'NO':>3} "
              f"{row['questions']:>9} {row['ticks']:>5} {row['sim_time_s']:>7.1f} {row['wall_s']:>7.2f}")
    sim_total = sum(r["sim_time_s"] for r in rows)
    wall_total = sum(r["wall_s"] for r in rows)
    figures = {
        "rounds": len(rows),
        "success_rate": sum(r["success"] for r in rows) / len(rows),
        "wrong_pick_rate": sum(r["wrong_pick"] for r in rows) / len(rows),
        "mean_questions": statistics.fmean(r["questions"] for r in rows),
        "mean_sim_time_s": statistics.fmean(r["sim_time_s"] for r in rows),
        "mean_wall_s": statistics.fmean(r["wall_s"] for r in rows),
        "speedup_vs_realtime": sim_total / wall_total if wall_total > 0 else math.inf,
        "learn_s": round(learn_s, 3),
    }
    print("figures: " + ", ".join(f"{k}={v:.3g}" if isinstance(v, float) else f"{k}={v}" for k, v in figures.items()))
    if args.json:
        atomic_write_text(args.json, json.dumps({"rows": rows, "figures": figures}, indent=2) + "\n")
    if args.plot:
        plot(rows, args.plot)
    return 0


def plot(rows: list[dict[str, Any]], path: str) -> None:
    import io

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (left, right) = plt.subplots(1, 2, figsize=(9, 3.5))
    left.scatter([r["sim_time_s"] for r in rows], [r["wall_s"] for r in rows], c=["g" if r["success"] else "r" for r in rows])
    left.set_xlabel("simulated s per round")
    left.set_ylabel("wall s per round")
    counts = [r["questions"] for r in rows]
    right.hist(counts, bins=range(0, max(counts) + 2), align="left", rwidth=0.8)
    right.set_xlabel("questions per round")
    fig.tight_layout()
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=110)
    plt.close(fig)
    from core.atomic_io import atomic_write_bytes

    atomic_write_bytes(path, buffer.getvalue())


def register(sub: argparse._SubParsersAction) -> None:
    parser = sub.add_parser("bench", help="run the whole task many times and print how it went", description=__doc__,
                            formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--rounds", type=int, default=5, help="random scenes to run (default 5)")
    parser.add_argument("--policy", choices=("paper", "split"), default="paper")
    parser.add_argument("--robot-model", choices=("yumi", "primitive"), default="yumi")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--json", metavar="F", help='write {"rows": [...], "figures": {...}} here')
    parser.add_argument("--plot", metavar="F.png", help="draw wall time and questions per round")
    parser.set_defaults(handler=handle)
