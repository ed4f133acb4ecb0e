"""Question policies: which question to ask next, given what the answers so far say.

Why a belief: people (and recognisers) get answers wrong now and then. The dialogue keeps a
probability per candidate and updates it with each answer, trusting an answer with probability
``1 - error_rate``. With ``error_rate = 0`` this is exactly the paper's logic (a "yes" settles it,
a "no" removes the candidate, the last one standing is inferred); with noise, the same rule asks
for confirmation until one candidate is clearly ahead, and asks again on contradiction.

* :class:`PaperPolicy` (``paper``): one candidate per question, the most likely first, in order
  of how informative its description is; the same candidate again (in other words) while it is
  the most likely one.
* :class:`SplitPolicy` (``split``): questions about groups ("Is it one of the two bananas on your
  left?") chosen for the most expected information: about log2 N questions for N candidates.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Protocol

from agent.disambiguation.channel import Question
from agent.disambiguation.questions import Description, QuestionGenerator, number_word, plural
from agent.disambiguation.relations import SceneObject

#: Candidates less likely than this take no further part in questions.
LIVE_BELIEF = 1e-4


@dataclass
class DialogueState:
    """What one disambiguation round knows: candidates, descriptions, beliefs, questions asked."""

    category: str
    candidates: tuple[SceneObject, ...]
    others: tuple[SceneObject, ...]
    user_position_m: tuple[float, ...]
    descriptions: dict[str, list[Description]]
    order: tuple[str, ...]  # candidate names, most informative description first
    belief: dict[str, float]
    error_rate: float
    asked: set[str] = field(default_factory=set)  # question texts asked this round
    questions: int = 0  # questions asked so far this round
    answers: int = 0  # answers the belief was updated with this round
    last_question: Question | None = None  # the question the last of them answered

    def live(self) -> list[SceneObject]:
        """Candidates still in play, in informativeness order."""
        by_name = {c.name: c for c in self.candidates}
        return [by_name[n] for n in self.order if self.belief[n] > LIVE_BELIEF]

    def ranked(self) -> list[str]:
        """Candidate names, most likely first; ties keep informativeness order."""
        return sorted(self.order, key=lambda n: (-round(self.belief[n], 9), self.order.index(n)))


class Policy(Protocol):
    """Which question to ask next (``--policy``): the one choice the dialogue leaves open.

    Why an interface: the paper asks about one candidate at a time; asking about groups needs fewer
    questions (about log2 N). Both run in the same dialogue, with the same belief, risk bound and
    answer understanding, so the bench compares only the choice of question. An implementation:

    * reads the round's state (candidates, their beliefs and descriptions, the question texts
      asked) and returns a :class:`~agent.disambiguation.channel.Question` whose ``about`` names
      the candidates for which "yes" is the true answer, worded by ``generator`` (robust
      descriptions only, so the person can answer it as the robot means it);
    * never repeats a text in ``state.asked``, and returns None when nothing is left to ask (the
      dialogue then clears ``asked`` and asks again, since a repeated noisy answer still tells
      something, and fails rather than guess when there is still nothing);
    * is pure and deterministic: no I/O, no clock, no randomness, and it changes no state (the
      dialogue updates the belief and records what was asked);
    * has a ``name``, the key it is chosen by in :data:`POLICIES`.
    """

    name: str

    def next_question(self, state: DialogueState, generator: QuestionGenerator) -> Question | None:
        """The next question to ask, or None when every question left was asked already."""


def _entropy(p: float) -> float:
    if p <= 0.0 or p >= 1.0:
        return 0.0
    return -(p * math.log2(p) + (1 - p) * math.log2(1 - p))


def expected_information(p_members: float, error_rate: float) -> float:
    """Bits an answer about a group is expected to give: I(target; answer) for a noisy yes/no."""
    p_yes = (1 - error_rate) * p_members + error_rate * (1 - p_members)
    return _entropy(p_yes) - _entropy(error_rate)


class PaperPolicy:
    """The paper's policy: ask about the most likely candidate, best description first."""

    name = "paper"

    def next_question(self, state: DialogueState, generator: QuestionGenerator) -> Question | None:
        for name in state.ranked():
            if state.belief[name] <= LIVE_BELIEF:
                break
            descs = state.descriptions[name]
            texts = [(d.question_text(state.category), d) for d in descs]
            texts += [(t, descs[0]) for t in descs[0].confirmation_texts(state.category)]
            for text, d in texts:
                if text not in state.asked:
                    return generator.question(d, state.candidates, text=text)
        return None


class SplitPolicy:
    """Group questions chosen for the most expected information (ties: lateral, then depth, then single)."""

    name = "split"

    def next_question(self, state: DialogueState, generator: QuestionGenerator) -> Question | None:
        live = state.live()
        if not live:
            return None
        context = ""
        if len(live) < len(state.candidates) and len(live) > 1:
            context = f"Of the {number_word(len(live))} {plural(state.category.replace('_', ' '))} still possible, "
        total = sum(state.belief[c.name] for c in live)
        best: tuple[float, int] | None = None
        chosen = None
        for idx, group in enumerate(generator.groups(live, state.candidates, state.others, state.user_position_m, context)):
            if group.text in state.asked:
                continue
            p = sum(state.belief[m] for m in group.members) / total
            gain = round(expected_information(p, state.error_rate), 9)
            if best is None or gain > best[0]:
                best, chosen = (gain, idx), group
        if chosen is None:
            return None
        return Question(
            text=chosen.text,
            category=state.category,
            about=chosen.members,
            candidates=tuple(c.name for c in state.candidates),
            relation=chosen.relation,
            landmark=chosen.landmark,
        )


POLICIES: dict[str, type[PaperPolicy] | type[SplitPolicy]] = {"paper": PaperPolicy, "split": SplitPolicy}


def make_policy(name: str) -> Policy:
    """The policy called ``name`` (``paper`` or ``split``); ValueError with the choices otherwise."""
    try:
        return POLICIES[name]()
    except KeyError:
        raise ValueError(f"unknown policy {name!r} (choose from {', '.join(POLICIES)})") from None


def order_by_informativeness(names: Sequence[str], descriptions: dict[str, list[Description]]) -> tuple[str, ...]:
    """Candidates whose best description is most informative first (the paper's question order)."""
    return tuple(sorted(names, key=lambda n: -(descriptions[n][0].score if descriptions[n] else 0.0)))
