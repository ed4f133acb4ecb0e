"""The dialogue manager: one disambiguation round, in the event loop and in Clock time.

Why: the Disambiguate behaviour starts :meth:`DialogueManager.disambiguate` as a task and polls
it. The round asks questions (a policy chooses them), listens with a timeout, understands the
answer (:mod:`agent.disambiguation.intents`), updates its belief in each candidate, and ends when one candidate
is likely enough: the chance that it is not the one meant is at most ``risk`` (default 0.1 %), under
the stated answer error rate. Why a risk and not a count of questions: a misheard "yes" is as
likely on the first question as on the last; the belief says how sure the robot is, whatever the
order of the answers, and the bench (bench/bench_dialogue.py) checks the wrong-pick rate stays
under it. Each resolution is kept (:attr:`DialogueManager.resolutions`) with the belief it acted
on, for the run report. It never guesses: when answers stay unclear, contradict each other beyond
repair, or the questions run out, it raises :class:`DisambiguationFailedError` with a one-line
reason, after telling the person why the robot will not move.

Stale evidence: in a run the candidates are tracks, and a detector blinks. Given a
``watch`` (what the candidates are now), the round's belief is about the objects it started with,
by track identity (a state's names are bound to ``instance_id``; a rename is a change). It never
acts — on a "yes" or by elimination — while a candidate it holds a belief about is unseen: it waits
up to ``blink_wait_s`` for the track to come back (a blink keeps the identity). When the candidates
change for real (one gone, a new one, a rename), the answers so far were about another set: it asks
again from the current candidates, never infers. ``commit`` is called with the chosen candidate
right after that last look, with no await between, so nobody acts on a set that changed meanwhile.

It blocks only on the channel, awaited in its own task (the channel keeps its listen timeout
in clock time), so under :class:`core.clock.SimClock` a round with a simulated user takes
simulated seconds and a recogniser's thread work takes none. Cancelling
the task (the scene became unambiguous) cancels the question in flight and leaves nothing
running; the transcript notes it.
"""

from __future__ import annotations

import asyncio
import enum
import logging
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from agent.disambiguation.channel import ChannelClosedError, Heard, Question, Transcript, UserChannel
from core.clock import Clock
from core.conversation import LISTEN_TIMEOUT_S
from agent.disambiguation.evidence import Evidence, Outcome, weigh
from agent.disambiguation.intents import understand
from agent.disambiguation.policies import DialogueState, Policy, make_policy, order_by_informativeness
from agent.disambiguation.questions import QuestionGenerator
from agent.disambiguation.relations import RelationError, SceneObject
from core.errors import TaskFailedError

__all__ = ["DEFAULT_RISK", "Commit", "DialogueManager", "DisambiguationFailedError", "QuestionRecord", "Resolution",
           "SceneObject", "SceneWatch"]

#: The chance of acting on the wrong candidate the dialogue accepts by default (0.1 %).
DEFAULT_RISK = 0.001

log = logging.getLogger(__name__)

class CandidateChange(enum.Enum):
    """How the candidates in view differ from those a round holds a belief about."""

    SAME = "same"  #: every candidate in view, under the same name
    UNSEEN = "unseen"  #: some are only missing (a blink, perhaps): wait before acting
    CHANGED = "changed"  #: one gone, a new one or a rename: the answers were about another set


#: What the candidates and the other objects are now (a frame registry's present objects).
SceneWatch = Callable[[], tuple[Sequence[SceneObject], Sequence[SceneObject]]]
#: Acts on the chosen candidate (the runtime resolves it in the registry); called with no await
#: after the dialogue's last look at the scene. A :class:`TaskFailedError` it raises fails the round.
Commit = Callable[[SceneObject], None]


def _heard_line(heard: Heard) -> str:
    """The person's turn as the transcript shows it; a recognised answer says who heard it, how surely."""
    text = heard.text or "(silence)"
    if heard.engine:
        return f"{text}  [heard by {heard.engine}, confidence {heard.confidence:.2f}]"
    return text


class DisambiguationFailedError(TaskFailedError, RuntimeError):
    """The round ended without a candidate the robot may act on; ``reason`` is one line."""

    def __init__(self, reason: str) -> None:
        super().__init__(reason)
        self.reason = reason


@dataclass(frozen=True)
class QuestionRecord:
    """One question of a round and its answer, as the report lists it."""

    text: str
    candidates: tuple[str, ...]
    heard: str
    intent: str
    about: tuple[str, ...] = ()
    at_s: float = 0.0  # clock time the question was asked
    heard_by: str = ""  # where the answer came from and, for speech, which engine, model and pass decided


@dataclass(frozen=True)
class Resolution:
    """One round's outcome: the candidate acted on and the belief in it (1 - belief: the risk taken)."""

    category: str
    chosen: str
    belief: float
    questions: int

    def to_dict(self) -> dict[str, object]:
        return {"category": self.category, "chosen": self.chosen, "belief": round(self.belief, 6),
                "questions": self.questions}


class DialogueManager:
    """Asks yes/no questions until one candidate is the one the person means.

    ``answer_error_rate`` is how often an answer is assumed wrong (0: the paper's trusting logic;
    0.1 for a noisy user); a candidate is accepted when its belief reaches ``1 - risk``.
    ``max_unclear`` unclear answers in a row (silence, "I don't know", gibberish, "repeat") are
    tolerated per question; one more fails the round. ``speak_allowance_s`` bounds the time the
    channel may take to say a question, on top of ``listen_timeout_s``. ``blink_wait_s`` (clock
    seconds) is how long a round with a ``watch`` waits for an unseen candidate before it asks
    again from the candidates in view, looking every ``watch_poll_s``.
    """

    def __init__(
        self,
        channel: UserChannel,
        clock: Clock,
        *,
        policy: str = "paper",
        generator: QuestionGenerator | None = None,
        listen_timeout_s: float = LISTEN_TIMEOUT_S,
        max_unclear: int = 2,
        transcript: Transcript | None = None,
        answer_error_rate: float = 0.0,
        risk: float = DEFAULT_RISK,
        max_questions: int = 25,
        speak_allowance_s: float = 30.0,
        announce: bool = True,
        blink_wait_s: float = 10.0,
        watch_poll_s: float = 0.5,
    ) -> None:
        if not 0.0 <= answer_error_rate < 0.5:
            raise ValueError(f"answer_error_rate must be in [0, 0.5), got {answer_error_rate}")
        if not 0.0 <= risk < 0.5:
            raise ValueError(f"risk must be in [0, 0.5), got {risk}")
        if listen_timeout_s <= 0 or max_unclear < 0 or max_questions < 1:
            raise ValueError("listen_timeout_s must be > 0, max_unclear >= 0 and max_questions >= 1")
        if blink_wait_s < 0 or watch_poll_s <= 0:
            raise ValueError("blink_wait_s must be >= 0 and watch_poll_s > 0")
        self.channel = channel
        self.clock = clock
        self.policy: Policy = make_policy(policy)
        self.generator = generator or QuestionGenerator()
        self.listen_timeout_s = listen_timeout_s
        self.max_unclear = max_unclear
        self.transcript = transcript if transcript is not None else Transcript()
        self.answer_error_rate = answer_error_rate
        self.risk = risk
        self.accept_belief = 1.0 - risk
        self.resolutions: list[Resolution] = []
        self.max_questions = max_questions
        self.speak_allowance_s = speak_allowance_s
        self.announce = announce
        self.blink_wait_s = blink_wait_s
        self.watch_poll_s = watch_poll_s
        self.records: list[QuestionRecord] = []

    # -- the round ---------------------------------------------------------------------------

    async def disambiguate(
        self,
        category: str,
        candidates: Sequence[SceneObject],
        others: Sequence[SceneObject],
        user_position_m: Sequence[float],
        *,
        watch: SceneWatch | None = None,
        commit: Commit | None = None,
    ) -> str:
        """The name of the candidate the person means; raises :class:`DisambiguationFailedError`.

        ``watch`` tells what the candidates are now (see the module docstring): without one the
        candidates are taken to stay as given. ``commit`` acts on the choice before the round
        thanks the person.
        """
        if watch is None or candidates:
            self._check_candidates(category, candidates)
        if len(candidates) == 1 and watch is None:
            if commit is not None:
                self._commit(commit, candidates[0])
            self.resolutions.append(Resolution(category, candidates[0].name, 1.0, 0))
            return candidates[0].name
        try:
            if len(candidates) < 2:
                assert watch is not None
                candidates, others = await self._two_in_view(category, watch)
            state = self._state_for(category, candidates, others, user_position_m)
            log.info("disambiguating %s among %s (%s policy)", category, ", ".join(state.order), self.policy.name)
            state, chosen = await self._run(state, watch)
        except asyncio.CancelledError:
            self._note("dialogue cancelled")
            log.info("dialogue about %s cancelled", category)
            raise
        except DisambiguationFailedError as exc:
            self._note(f"failed: {exc.reason}")
            await self._say(f"Sorry, I could not tell which {category.replace('_', ' ')} you mean, so I will not move.")
            raise
        # No await from the last look at the scene (in _run) to the commit: nothing changes between.
        if commit is not None:
            self._commit(commit, next(c for c in state.candidates if c.name == chosen))
        belief = state.belief[chosen]
        self.resolutions.append(Resolution(category, chosen, belief, state.questions))
        self._note(f"resolved {category} as {chosen} (belief {belief:.4%})")
        if self.announce:
            await self._say(f"Thank you. I will use that {category.replace('_', ' ')}.")
        return chosen

    @staticmethod
    def _check_candidates(category: str, candidates: Sequence[SceneObject]) -> None:
        if not candidates:
            raise DisambiguationFailedError(f"no {category} in the scene to choose from")
        if any(c.category != category for c in candidates):
            raise DisambiguationFailedError(f"candidates for {category!r} include other categories")
        if len({c.name for c in candidates}) != len(candidates):
            raise DisambiguationFailedError(f"candidate names for {category!r} repeat")

    def _commit(self, commit: Commit, chosen: SceneObject) -> None:
        try:
            commit(chosen)
        except TaskFailedError as exc:
            self._note(f"could not act on {chosen.name}: {exc}")
            raise DisambiguationFailedError(f"the chosen {chosen.category} cannot be used: {exc}") from exc

    async def _run(self, state: DialogueState, watch: SceneWatch | None) -> tuple[DialogueState, str]:
        restarted = False
        asked_count = 0
        while True:
            best = max(state.order, key=lambda n: state.belief[n])
            state.questions = asked_count
            if state.belief[best] >= self.accept_belief - 1e-12:
                if watch is None:
                    return state, best
                fresh = await self._look_again(state, watch)
                if fresh is None:
                    return state, best  # every candidate in view, as when asked: act now (no await)
                state, restarted = fresh, False
                continue
            if asked_count >= self.max_questions:
                raise DisambiguationFailedError(
                    f"still unsure which {state.category} after {asked_count} questions"
                )
            if watch is not None:
                fresh = await self._if_changed(state, watch)
                if fresh is not None:
                    state, restarted = fresh, False
                    continue
            question = self._confirmation(state, best) or self.policy.next_question(state, self.generator)
            if question is None and state.asked:
                # Every wording was asked and the belief is still short of 1 - risk: ask them again
                # (a noisy answer repeated independently still tells something), within max_questions.
                state.asked.clear()
                question = self.policy.next_question(state, self.generator)
            if question is None:
                raise DisambiguationFailedError(f"no questions left to tell the {state.category} candidates apart")
            state.asked.add(question.text)
            asked_count += 1
            evidence, confidence = await self._ask_until_clear(question, state)
            if watch is not None:
                fresh = await self._if_changed(state, watch)
                if fresh is not None:  # the answer was about a set of candidates that is gone
                    state, restarted = fresh, False
                    state.questions = asked_count
                    continue
            state.last_question = question
            if not self._update(state, evidence, confidence):
                if restarted:
                    raise DisambiguationFailedError(f"the answers contradict each other about every {state.category}")
                restarted = True
                self._note("answers contradict each other: starting over")
                await self._say("I am confused by the answers. Let me ask again.")
                state.belief = {n: 1.0 / len(state.order) for n in state.order}

    def _confirmation(self, state: DialogueState, best: str) -> Question | None:
        """After one answer that is not enough, "I will use the banana next to the apple. Is that right?".

        Why a different description: an answer may be wrong because the question was misheard or
        misread; describing the chosen one another way (another landmark, else another relation)
        lets the person catch it. Asked once a round, when one answer made one candidate the lead.
        """
        last = state.last_question
        if state.answers != 1 or last is None or not state.descriptions.get(best):
            return None
        if sum(1 for n in state.order if state.belief[n] >= state.belief[best]) > 1:
            return None  # no single lead to confirm
        descs = [d for d in state.descriptions[best] if d.question_text(state.category) != last.text]
        if not descs:
            return None
        d = min(descs, key=lambda d: (bool(last.landmark) and d.landmark == last.landmark, d.relation == last.relation))
        text = f"I will use the {state.category.replace('_', ' ')} {d.phrase}. Is that right?"
        if text in state.asked:
            return None
        return self.generator.question(d, state.candidates, text=text)

    # -- the candidates as they are now ------------------------------------------------------------

    @staticmethod
    def _identities(candidates: Sequence[SceneObject]) -> dict[object, str]:
        """Candidate identity -> name; the identity is the track's, or the name without one."""
        return {c.name if c.instance_id is None else c.instance_id: c.name for c in candidates}

    def _compare(self, state: DialogueState, now: Sequence[SceneObject]) -> tuple[CandidateChange, list[str]]:
        """How the candidates differ from the round's, and what differs (UNSEEN: some are only missing)."""
        before, after = self._identities(state.candidates), self._identities(now)
        if before == after:
            return CandidateChange.SAME, []
        if all(before.get(k) == v for k, v in after.items()):
            return CandidateChange.UNSEEN, [n for k, n in before.items() if k not in after]
        gone = [n for k, n in before.items() if k not in after]
        new = [n for k, n in after.items() if k not in before]
        renamed = [f"{before[k]} -> {n}" for k, n in after.items() if k in before and before[k] != n]
        return CandidateChange.CHANGED, [*(f"{n} gone" for n in gone), *(f"{n} new" for n in new), *renamed]

    async def _if_changed(self, state: DialogueState, watch: SceneWatch) -> DialogueState | None:
        """A fresh round when the candidates changed for real; None when they are the same or only unseen."""
        candidates, others = watch()
        how, what = self._compare(state, candidates)
        if how is not CandidateChange.CHANGED:
            return None
        return await self._start_again(state, watch, candidates, others, what)

    async def _look_again(self, state: DialogueState, watch: SceneWatch) -> DialogueState | None:
        """None when every candidate is in view as the round knows it (act now); a fresh round when
        they changed, or an unseen one stayed unseen for ``blink_wait_s``."""
        deadline = self.clock.now() + self.blink_wait_s
        waiting = False
        while True:
            candidates, others = watch()
            how, what = self._compare(state, candidates)
            if how is CandidateChange.SAME:
                if waiting:
                    self._note(f"all the {state.category} candidates are seen again")
                return None
            if how is CandidateChange.CHANGED or self.clock.now() >= deadline:
                if how is CandidateChange.UNSEEN:
                    what = [f"{n} not seen for {self.blink_wait_s:.0f} s" for n in what]
                return await self._start_again(state, watch, candidates, others, what)
            if not waiting:
                waiting = True
                self._note(f"{', '.join(what)} not seen right now: waiting before acting")
            await self.clock.sleep(self.watch_poll_s)

    async def _start_again(self, state: DialogueState, watch: SceneWatch, candidates: Sequence[SceneObject],
                           others: Sequence[SceneObject], what: list[str]) -> DialogueState:
        category = state.category
        self._note(f"the {category} candidates changed ({', '.join(what)}): asking again, inferring nothing")
        log.info("candidates for %s changed (%s): asking again", category, ", ".join(what))
        await self._say("Something changed on the table. Let me ask again.")
        if len(candidates) < 2:
            candidates, others = await self._two_in_view(category, watch)
        fresh = self._state_for(category, candidates, others, state.user_position_m)
        fresh.questions = state.questions
        return fresh

    def _state_for(self, category: str, candidates: Sequence[SceneObject], others: Sequence[SceneObject],
                   user_position_m: Sequence[float]) -> DialogueState:
        self._check_candidates(category, candidates)
        try:
            return self._new_state(category, candidates, others, user_position_m)
        except RelationError as exc:  # a bad user position or object position
            raise DisambiguationFailedError(str(exc)) from exc

    async def _two_in_view(self, category: str, watch: SceneWatch) -> tuple[Sequence[SceneObject],
                                                                             Sequence[SceneObject]]:
        """Wait up to ``blink_wait_s`` until at least two candidates are seen (one is no question)."""
        deadline = self.clock.now() + self.blink_wait_s
        while True:
            candidates, others = watch()
            if len(candidates) >= 2:
                return candidates, others
            if self.clock.now() >= deadline:
                raise DisambiguationFailedError(
                    f"only {len(candidates)} {category} in view for {self.blink_wait_s:.0f} s: nothing to ask about")
            await self.clock.sleep(self.watch_poll_s)

    async def _ask_until_clear(self, question: Question, state: DialogueState) -> tuple[Evidence, float]:
        """Ask ``question`` (again after silence, "repeat" or an answer it may not act on) until it is answered."""
        intents: list[str] = []
        for attempt in range(self.max_unclear + 1):
            heard = await self._ask(question)
            understood = understand(heard.text, question)
            evidence = weigh(understood, question, state.candidates, state.user_position_m, live=state.live(),
                             others=state.others)
            intents.append(understood.intent)
            self.records.append(
                QuestionRecord(question.text, question.candidates, heard.text, understood.intent, question.about,
                               self.clock.now(), heard.engine or heard.source)
            )
            self.transcript.add(self.clock.now(), "user", _heard_line(heard))
            log.info("asked %r, heard %r: %s (%s)", question.text, heard.text, understood.intent, evidence.outcome.value)
            if evidence.outcome is Outcome.POSSIBLE:
                return evidence, heard.confidence
            if evidence.outcome is Outcome.ASK_AGAIN:
                self._note(f"not acting on {heard.text!r}: {evidence.reason}")
            if attempt < self.max_unclear:
                await self._say(_RETRY_LINES[evidence.outcome])
        reason = "no answer" if set(intents) == {"none"} else "no clear answer"
        raise DisambiguationFailedError(f"{reason} to {question.text!r} after {self.max_unclear + 1} tries")

    async def _ask(self, question: Question) -> Heard:
        self.transcript.add(self.clock.now(), "robot", question.text)
        # The channel keeps its own listen timeout in clock time. It runs in this task, so its thread
        # work (TTS, STT) freezes simulated time; the outer bound is a wall-clock guard against a hung
        # device or engine (clock.wait_for would let simulated time run on to it during thread work).
        try:
            async with asyncio.timeout(self.listen_timeout_s + self.speak_allowance_s):
                return await self.channel.ask(question, self.listen_timeout_s)
        except TimeoutError:
            return Heard("")
        except ChannelClosedError as exc:
            raise DisambiguationFailedError(f"the person's side closed: {exc}") from exc

    async def _say(self, text: str) -> None:
        self.transcript.add(self.clock.now(), "robot", text)
        try:
            async with asyncio.timeout(self.speak_allowance_s):
                await self.channel.say(text)
        except (TimeoutError, ChannelClosedError) as exc:
            log.warning("could not say %r: %s", text, exc)

    def _note(self, text: str) -> None:
        self.transcript.add(self.clock.now(), "system", text)

    # -- belief ----------------------------------------------------------------------------------

    def _new_state(
        self, category: str, candidates: Sequence[SceneObject], others: Sequence[SceneObject],
        user_position_m: Sequence[float],
    ) -> DialogueState:
        descriptions = self.generator.describe(candidates, others, user_position_m)
        order = order_by_informativeness([c.name for c in candidates], descriptions)
        return DialogueState(
            category=category,
            candidates=tuple(candidates),
            others=tuple(others),
            user_position_m=tuple(float(v) for v in user_position_m),
            descriptions=descriptions,
            order=order,
            belief={n: 1.0 / len(order) for n in order},
            error_rate=self.answer_error_rate,
        )

    def _update(self, state: DialogueState, evidence: Evidence, confidence: float) -> bool:
        """Bayes update from one answer; False when it contradicts every candidate (belief unchanged).

        The answer says the meant one is among ``evidence.possible``; it is trusted with
        probability 1 - error, the error being the assumed answer error rate or, for a recogniser
        unsure of what it heard, more.
        """
        error = min(0.45, max(self.answer_error_rate, 0.5 * (1.0 - float(confidence))))
        belief = {n: b * ((1.0 - error) if n in evidence.possible else error) for n, b in state.belief.items()}
        total = sum(belief.values())
        if total <= 0.0:
            return False
        state.belief = {n: b / total for n, b in belief.items()}
        state.answers += 1
        log.debug("belief: %s", {n: round(b, 4) for n, b in state.belief.items()})
        return True


_RETRY_LINES = {
    Outcome.NONE: "I did not hear an answer.",
    Outcome.REPEAT: "Of course.",
    Outcome.UNSURE: "Sorry, please answer yes or no.",
    Outcome.ASK_AGAIN: "Sorry, I could not tell which one you mean. Please answer yes or no.",
}
