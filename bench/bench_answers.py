"""Benchmark of answer understanding on the labelled answer corpus: right, wrong, missed, and time per answer.

Scores every author's file of ``data/answers/corpus`` as the dialogue would act on each answer
(:mod:`agent.disambiguation.answer_corpus`): right (what the person meant), wrong (acts against
it) and missed (asks again). Then times understanding plus weighing, per answer, over
``--repeat`` passes of the whole corpus on one core, and prints the mean and the 99th percentile.

    .venv/bin/python bench/bench_answers.py [--repeat 20] [--show-misses] [--files F.yaml ...]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np


from agent.disambiguation.answer_corpus import load_corpus, load_exclusions, outcome_of, score


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=20, help="timed passes over the corpus (default 20)")
    parser.add_argument("--show-misses", action="store_true", help="list every missed and wrong answer")
    parser.add_argument("--files", nargs="*", type=Path, help="corpus files (default: every author's file)")
    args = parser.parse_args(argv)
    items = load_corpus(args.files)
    exclusions = load_exclusions()
    authors = sorted({i.author for i in items})
    print("| author | answers | excluded | right | wrong | missed | right % |")
    print("|---|---|---|---|---|---|---|")
    for author in [*authors, "all"]:
        part = [i for i in items if author in ("all", i.author)]
        s = score(part, exclusions)
        excluded = sum(1 for i in part if i.id in exclusions)
        print(f"| {author} | {len(part)} | {excluded} | {s.right} | {len(s.wrong)} | {len(s.missed)} | "
              f"{100 * s.right_rate:.1f} |")
        if args.show_misses and author == "all":
            for item, got in (*s.wrong, *s.missed):
                kind = "WRONG" if (item, got) in s.wrong else "miss"
                print(f"  {kind} {item.id}: {item.answer!r} to {item.question!r}: meant {item.meant}, got {got}")
    times = np.zeros((max(1, args.repeat), len(items)))
    for r in range(times.shape[0]):
        for j, item in enumerate(items):
            start = time.perf_counter()
            outcome_of(item)
            times[r, j] = time.perf_counter() - start
    ms = times * 1e3
    # Each answer's least time over the passes is its cost; the others add what the machine's other
    # work took from this process (on a shared machine the p99 of all passes is mostly that).
    least = ms.min(axis=0)
    print(f"\nper answer (understand + weigh, {len(items)} answers x {times.shape[0]} passes, one core): "
          f"mean {ms.mean():.3f} ms, p99 {np.percentile(ms, 99):.3f} ms; each answer's least time: "
          f"median {np.median(least):.3f} ms, max {least.max():.3f} ms (goal <= 5 ms)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
