"""Learning time: 3, 10 and 50 demonstrations; 2 to 6 objects in the scene. Prints a table.

    .venv/bin/python bench/bench_learning.py [--rounds N]

Each row: generated demonstrations (bt.learning.synthetic, 2 cm hand noise per axis), the whole of
learn_tree (frame inference, goals, planning, checking by ticking), median and worst wall time
over the rounds, and how often the tree was built from the right frames with one goal.
"""

from __future__ import annotations

import argparse
import logging
import statistics
import time

import numpy as np


from core.demonstrations import DemonstrationError
from bt.learning import PlanningError, learn_tree
from bt.learning.synthetic import generate, random_task

RIGHT = [("drop", "banana", "bowl"), ("pick", "banana", "banana")]


def measure(n_demos: int, n_objects: int, rounds: int, rng: np.random.Generator) -> tuple[float, float, float]:
    times, right = [], 0
    for _ in range(rounds):
        task, distractors = random_task(rng, n_objects)
        demo_set = generate(rng, task, n_demos, noise_m=0.02, distractors=distractors)
        start = time.perf_counter()
        try:
            learned = learn_tree(demo_set)
        except (DemonstrationError, PlanningError):  # e.g. a mis-grasp left too few alike demos
            times.append(time.perf_counter() - start)
            continue
        times.append(time.perf_counter() - start)
        # The actions the tree is built from (a one-off action, e.g. a mis-grasp, is left out of it).
        used = [a for a in learned.actions if len(a.members) >= 3]
        right += sorted((a.type, a.object, a.frame) for a in used) == RIGHT and len(learned.groups) == 1
    return statistics.median(times) * 1000, max(times) * 1000, right / rounds


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=50)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    logging.basicConfig(level=logging.ERROR)  # a wrong-frame round warns; the table counts it
    rng = np.random.default_rng(args.seed)
    rows = [(n, 2) for n in (3, 10, 50)] + [(3, k) for k in (2, 3, 4, 5, 6)]
    print(f"{'demos':>5} {'objects':>7} {'median ms':>10} {'worst ms':>9} {'tree right':>12}")
    for n_demos, n_objects in rows:
        median, worst, right = measure(n_demos, n_objects, args.rounds, rng)
        print(f"{n_demos:>5} {n_objects:>7} {median:>10.1f} {worst:>9.1f} {right:>11.0%}")


if __name__ == "__main__":
    main()
