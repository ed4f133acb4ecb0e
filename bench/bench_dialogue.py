"""Benchmark of the dialogue: question generation time, questions per round, noisy-user outcomes.

Runs in simulated time (SimClock) with pure-logic simulated users, so hundreds of rounds take
seconds. Prints three tables:

1. question generation time (``QuestionGenerator.describe``) for 2 to 20 objects;
2. questions per round against the number of candidates N, for both policies, truthful user,
   with ceil(log2 N) for comparison;
3. success and wrong-pick rates with a noisy user (answers flipped with probability p,
   "I don't know" now and then), for both policies;
4. the stated risk: at answer noise 0.1, ``--risk-rounds`` rounds per policy (default 3000), the
   wrong-pick rate against the risk the dialogue accepts (``--risk``, default 0.1 %), with the
   mean number of questions beside it and a 95 % upper bound on the rate (Clopper-Pearson).

    .venv/bin/python bench/bench_dialogue.py [--rounds 500] [--risk-rounds 3000] [--risk 0.001] [--seed 0] [--models analytic|torch]
"""

from __future__ import annotations

import argparse
import asyncio
import math
import time

import numpy as np


from core.clock import SimClock
from core.workspace import DEFAULT_USER_POSITION_M
from agent.disambiguation.dialogue import (DEFAULT_RISK, DialogueManager, DisambiguationFailedError,
                                           SceneObject)
from agent.disambiguation.questions import QuestionGenerator
from agent.users.simulated import SimulatedUser

USER = DEFAULT_USER_POSITION_M
LANDMARKS = ("bowl", "cup", "apple", "box", "plate", "mug", "can", "lemon", "pear", "sponge", "spoon", "orange")


def random_scene(rng: np.random.Generator, n: int, n_landmarks: int = 3) -> tuple[list[SceneObject], list[SceneObject]]:
    """N bananas and some landmarks on a 0.45 × 0.8 m table area, 7 cm apart (5 cm when crowded)."""
    total = n + n_landmarks
    gap_m = 0.07 if total <= 12 else 0.05
    for _ in range(10_000):
        pts = rng.uniform([0.25, -0.4], [0.70, 0.4], (total, 2))
        d = np.hypot(*(pts[:, None, :] - pts[None, :, :]).transpose(2, 0, 1))
        if np.all(d[np.triu_indices(total, 1)] > gap_m):
            break
    cands = [SceneObject(f"banana_{i + 1}", "banana", np.array([*pts[i], 0.0])) for i in range(n)]
    others = [SceneObject(LANDMARKS[k], LANDMARKS[k], np.array([*pts[n + k], 0.0])) for k in range(n_landmarks)]
    return cands, others


def one_round(
    rng: np.random.Generator, n: int, policy: str, generator: QuestionGenerator, *,
    flip_p: float = 0.0, unknown_p: float = 0.0, error_rate: float = 0.0, risk: float = DEFAULT_RISK,
) -> tuple[str, int, float]:
    """One disambiguation round: (outcome "ok"/"wrong"/"failed", questions asked, sim seconds)."""
    cands, others = random_scene(rng, n)
    intended = cands[int(rng.integers(n))].name
    clock = SimClock()
    user = SimulatedUser(lambda name: name == intended, clock=clock, delay_s=2.0, flip_p=flip_p,
                         unknown_p=unknown_p, rng=rng, phrasing="varied")
    dm = DialogueManager(user, clock, policy=policy, generator=generator, answer_error_rate=error_rate,
                         risk=risk, announce=False)

    async def main() -> str:
        return await clock.create_task(dm.disambiguate("banana", cands, others, USER), "dialogue")

    try:
        got = asyncio.run(main())
        outcome = "ok" if got == intended else "wrong"
    except DisambiguationFailedError:
        outcome = "failed"
    return outcome, len(dm.records), clock.now()


def table(title: str, header: list[str], rows: list[list[object]]) -> None:
    print(f"\n{title}")
    widths = [max(len(str(x)) for x in [h] + [r[i] for r in rows]) for i, h in enumerate(header)]
    print("  ".join(h.rjust(w) for h, w in zip(header, widths)))
    for r in rows:
        print("  ".join(str(x).rjust(w) for x, w in zip(r, widths)))


def bench_generation(generator: QuestionGenerator, rng: np.random.Generator) -> None:
    rows = []
    for n_objects in (2, 4, 6, 8, 10, 15, 20):
        n = max(2, n_objects // 2)
        times = []
        for _ in range(30):
            cands, others = random_scene(rng, n, n_objects - n)
            t0 = time.perf_counter()
            generator.describe(cands, others, USER)
            times.append(time.perf_counter() - t0)
        rows.append([n_objects, n, f"{1e3 * np.median(times):.2f}", f"{1e3 * np.max(times):.2f}"])
    table("Question generation (describe every candidate)", ["objects", "candidates", "median ms", "max ms"], rows)


def bench_questions(generator: QuestionGenerator, rng: np.random.Generator, rounds: int) -> None:
    rows = []
    for n in range(2, 7):
        row: list[object] = [n, math.ceil(math.log2(n))]
        for policy in ("paper", "split"):
            counts, ok = [], 0
            for _ in range(rounds):
                outcome, q, _ = one_round(rng, n, policy, generator)
                counts.append(q)
                ok += outcome == "ok"
            row += [f"{np.mean(counts):.2f}", max(counts), f"{ok / rounds:.0%}"]
        rows.append(row)
    table(f"Questions per round, truthful user ({rounds} rounds per N)",
          ["N", "ceil(log2 N)", "paper mean", "paper max", "paper ok", "split mean", "split max", "split ok"], rows)


def bench_noise(generator: QuestionGenerator, rng: np.random.Generator, rounds: int) -> None:
    rows = []
    for flip_p in (0.05, 0.1, 0.2):
        for policy in ("paper", "split"):
            outcomes, counts, sim_s = [], [], []
            for _ in range(rounds):
                n = int(rng.integers(2, 7))
                outcome, q, t = one_round(rng, n, policy, generator, flip_p=flip_p, unknown_p=0.05,
                                          error_rate=max(flip_p, 0.1))
                outcomes.append(outcome)
                counts.append(q)
                sim_s.append(t)
            rows.append([flip_p, policy, rounds, f"{outcomes.count('ok') / rounds:.1%}",
                         f"{outcomes.count('wrong') / rounds:.2%}", f"{outcomes.count('failed') / rounds:.1%}",
                         f"{np.mean(counts):.2f}", f"{np.mean(sim_s):.1f}"])
    table("Noisy user (flip p, 5% \"I don't know\"), N = 2..6, assumed error rate max(p, 0.1)",
          ["p", "policy", "rounds", "success", "wrong pick", "failed", "questions", "sim s"], rows)


def upper_bound_95(failures: int, trials: int) -> float:
    """One-sided 95 % Clopper-Pearson upper bound on a rate seen ``failures`` times in ``trials``."""
    if failures >= trials:
        return 1.0
    from scipy.stats import beta

    return float(beta.ppf(0.95, failures + 1, trials - failures))


def bench_risk(generator: QuestionGenerator, rng: np.random.Generator, rounds: int, risk: float,
               flip_p: float = 0.1) -> list[dict[str, object]]:
    """Wrong picks against the stated risk at answer noise ``flip_p`` (the dialogue assumes that rate)."""
    rows, out = [], []
    for policy in ("paper", "split"):
        outcomes, counts = [], []
        for _ in range(rounds):
            n = int(rng.integers(2, 7))
            outcome, q, _ = one_round(rng, n, policy, generator, flip_p=flip_p, unknown_p=0.05,
                                      error_rate=flip_p, risk=risk)
            outcomes.append(outcome)
            counts.append(q)
        wrong = outcomes.count("wrong")
        rate = wrong / rounds
        row = {"policy": policy, "rounds": rounds, "noise": flip_p, "risk": risk, "wrong": wrong,
               "wrong_pick_rate": rate, "wrong_pick_upper_95": upper_bound_95(wrong, rounds),
               "success_rate": outcomes.count("ok") / rounds, "failed_rate": outcomes.count("failed") / rounds,
               "questions_mean": float(np.mean(counts))}
        out.append(row)
        rows.append([policy, rounds, f"{rate:.3%}", f"{row['wrong_pick_upper_95']:.3%}", f"{risk:.3%}",
                     "yes" if rate <= risk else "NO", f"{row['success_rate']:.1%}", f"{row['failed_rate']:.1%}",
                     f"{row['questions_mean']:.2f}"])
    table(f"Stated risk: answers flipped with p = {flip_p} (5% \"I don't know\"), N = 2..6, the dialogue acts at "
          f"belief >= {1 - risk:.3%}", ["policy", "rounds", "wrong pick", "95% bound", "risk", "within",
                                        "success", "failed", "questions"], rows)
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=500, help="rounds per noisy configuration")
    parser.add_argument("--risk-rounds", type=int, default=3000, help="rounds per policy for the stated-risk table")
    parser.add_argument("--risk", type=float, default=DEFAULT_RISK, help="the risk the dialogue accepts (0.001)")
    parser.add_argument("--json", metavar="F", help="write the stated-risk rows here")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--models", choices=("analytic", "torch"), default="analytic")
    args = parser.parse_args(argv)
    if args.models == "torch":
        from agent.disambiguation.models import load_informativeness, load_presence

        generator = QuestionGenerator(load_presence(), load_informativeness())
    else:
        generator = QuestionGenerator()
    rng = np.random.default_rng(args.seed)
    t0 = time.perf_counter()
    bench_generation(generator, rng)
    bench_questions(generator, rng, max(20, args.rounds // 5))
    bench_noise(generator, rng, args.rounds)
    risk_rows = bench_risk(generator, rng, args.risk_rounds, args.risk)
    if args.json:
        import json

        from core.atomic_io import atomic_write_text

        atomic_write_text(args.json, json.dumps({"risk": risk_rows}, indent=2) + "\n")
    print(f"\nwall time {time.perf_counter() - t0:.1f} s ({args.models} models)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
