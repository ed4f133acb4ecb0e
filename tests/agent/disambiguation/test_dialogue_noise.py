"""With a noisy user (10% flipped answers), confirmations keep wrong picks rare and rounds successful."""

from __future__ import annotations

import asyncio

import numpy as np
import pytest

from core.clock import SimClock
from agent.disambiguation.dialogue import DialogueManager, DisambiguationFailedError, SceneObject
from agent.disambiguation.questions import QuestionGenerator
from agent.users.simulated import SimulatedUser

USER = (1.2, 0.0)


def scene(rng: np.random.Generator, n: int) -> tuple[list[SceneObject], list[SceneObject]]:
    while True:
        pts = rng.uniform([0.25, -0.4], [0.7, 0.4], (n + 3, 2))
        d = np.hypot(*(pts[:, None, :] - pts[None, :, :]).transpose(2, 0, 1))
        if np.all(d[np.triu_indices(n + 3, 1)] > 0.07):
            break
    cands = [SceneObject(f"banana_{i + 1}", "banana", np.array([*pts[i], 0.0])) for i in range(n)]
    others = [SceneObject(c, c, np.array([*pts[n + k], 0.0])) for k, c in enumerate(("bowl", "cup", "apple"))]
    return cands, others


@pytest.mark.parametrize("policy", ["paper", "split"])
def test_500_noisy_rounds_under_one_percent_wrong_and_95_percent_success(policy: str) -> None:
    rng = np.random.default_rng(2022)
    generator = QuestionGenerator()
    outcomes = {"ok": 0, "wrong": 0, "failed": 0}
    for _ in range(500):
        n = int(rng.integers(2, 7))
        cands, others = scene(rng, n)
        intended = cands[int(rng.integers(n))].name
        clock = SimClock()
        user = SimulatedUser(lambda name, i=intended: name == i, flip_p=0.1, unknown_p=0.05, rng=rng, phrasing="varied")
        dm = DialogueManager(user, clock, policy=policy, generator=generator, answer_error_rate=0.1, announce=False)

        async def main(dm=dm, cands=cands, others=others, clock=clock) -> str:
            return await clock.create_task(dm.disambiguate("banana", cands, others, USER), "dialogue")

        try:
            outcomes["ok" if asyncio.run(main()) == intended else "wrong"] += 1
        except DisambiguationFailedError:
            outcomes["failed"] += 1
    assert outcomes["wrong"] < 5, outcomes
    assert outcomes["ok"] >= 475, outcomes
