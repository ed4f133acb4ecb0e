"""Answer understanding: the ONE place that maps what was heard to what the person meant.

Why one place: the dialogue manager, ``clarify-bt transcribe --json`` and the recordings manifest
must agree on what "yeah", "know" (a recogniser's "no") or "the left one" mean. Rules, not a
model: the vocabulary of a yes/no dialogue is small, the rules are readable and testable, and they
run in microseconds inside the event loop.

Intents (contract, as ``transcribe --json`` prints them)::

    yes, no        an answer to the yes/no question
    other          "no, the other one": not the one asked about
    left, right    a direct pick by side ("the left one")
    unknown        "I don't know", gibberish, or contradicting itself
    repeat         "can you repeat", "say that again", "pardon"
    none           silence: nothing was heard

A direct pick by landmark ("the one near the cup") has no intent of its own in that vocabulary:
its :attr:`Understanding.choice` carries the landmark (and a side or distance, when said), and the
dialogue acts on the choice. Its intent is ``other`` when it also negates ("no, the one near the
cup"), ``yes`` when it repeats a "close to the cup" question, else ``unknown``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from agent.disambiguation.channel import Question
from agent.disambiguation.relations import Relation

INTENTS: tuple[str, ...] = ("yes", "no", "other", "left", "right", "unknown", "repeat", "none")


@dataclass(frozen=True)
class Choice:
    """Hints of a direct pick: ``side`` is "left"/"right", ``distance`` "near"/"far" (to the person)."""

    side: str | None = None
    distance: str | None = None
    landmark: str | None = None  # a category named as a landmark, e.g. "cup"

    def __bool__(self) -> bool:
        return bool(self.side or self.distance or self.landmark)


@dataclass(frozen=True)
class Understanding:
    """What an answer meant: one of :data:`INTENTS`, plus pick hints and the normalised text."""

    intent: str
    choice: Choice = Choice()
    text: str = ""

    @property
    def is_answer(self) -> bool:
        """True when the answer carries evidence about the question (yes/no/other or a pick)."""
        return self.intent in ("yes", "no", "other", "left", "right") or bool(self.choice)


# -- vocabulary ------------------------------------------------------------------------------------

_YES_PHRASES = (
    "yes", "yeah", "yep", "yup", "yea", "ya", "yah", "yes please", "sure", "correct", "thats right",
    "that is right", "thats correct", "that is correct", "exactly", "affirmative", "indeed",
    "of course", "absolutely", "definitely", "right", "it is", "true", "uh huh", "mhm", "thats it",
    "that is it", "that one", "this one", "ok", "okay", "i think so", "yes it is", "correct yes",
)
_NO_PHRASES = (
    "no", "nope", "nah", "know", "wrong", "incorrect", "negative", "not that one", "it isnt",
    "it is not", "not really", "no way", "thats wrong", "that is wrong", "not", "false", "nay",
    "no it isnt", "no it is not", "no no", "not correct", "not right", "thats not right",
    "that is not right", "thats not it", "that is not it", "not it", "not that", "not this one",
    "thats not the one", "not the one",
)
_UNKNOWN_PHRASES = (
    "i dont know", "dont know", "i do not know", "do not know", "not sure", "im not sure",
    "i am not sure", "no idea", "i have no idea", "cant tell", "i cant tell", "i cannot tell",
    "maybe", "who knows", "dunno", "i dunno", "hard to say", "i dont remember",
)
_REPEAT_PHRASES = (
    "repeat", "can you repeat", "could you repeat", "please repeat", "repeat that",
    "repeat the question", "say that again", "say again", "say it again", "again", "pardon",
    "pardon me", "come again", "what", "what did you say", "sorry", "excuse me", "huh",
    "i didnt hear", "i did not hear", "i didnt catch that", "one more time",
)
_OTHER_WORDS = ("other", "another", "different")
#: "That one" points without saying where: as an answer it agrees, but a side named with it
#: ("that one on the left", how vosk's bigram often recombines "the one on the left") is the pick.
_POINTING_PHRASES = ("that one", "this one")
#: How recognisers recombine "the other one" from grammar words ("the not that one"): other.
_OTHER_PHRASES = ("the not that one", "the not the one")
_LEFT_WORDS = ("left", "leftmost")
_RIGHT_WORDS = ("right", "rightmost")
_NEAR_WORDS = ("closer", "closest", "nearer", "nearest", "front")
_FAR_WORDS = ("farther", "further", "farthest", "furthest", "behind", "back")
_LANDMARK_LEAD = ("near", "next to", "close to", "by", "beside", "besides", "at", "with")

#: What people answer to a yes/no question, in a few forms per intent: the *grammar* a recogniser
#: decodes one turn against (:func:`expected_phrases`). Small on purpose: every extra phrase is a
#: way to mishear (vosk compiles the list into a word bigram, so words of different phrases
#: recombine), so this holds the common forms, not every form :func:`understand` accepts.
_GRAMMAR_YES = ("yes", "yeah", "yep", "yes it is", "yes please", "correct", "that's right", "right")
_GRAMMAR_NO = ("no", "nope", "no it isn't", "no it's not")  # not "wrong": heard for "on", "off", "up"
_GRAMMAR_OTHER = ("the other one", "no the other one")
_GRAMMAR_SIDES = ("left", "the left one", "the one on the left", "the right one", "the one on the right")
_GRAMMAR_UNKNOWN = ("i don't know", "i'm not sure")
_GRAMMAR_REPEAT = ("say that again", "repeat", "repeat please", "repeat the question", "pardon")


def expected_phrases(question: Question | None = None) -> list[str]:
    """The phrases that answer ``question``: the recogniser's grammar for this turn.

    yes/no forms, the other one, the sides, don't know and repeat requests; for a question with a
    landmark also "the one near the <landmark>" (a direct pick). Lower case, spelled with
    apostrophes as the recognisers' vocabularies are; every phrase is understood as its intent.
    """
    phrases = [*_GRAMMAR_YES, *_GRAMMAR_NO, *_GRAMMAR_OTHER, *_GRAMMAR_SIDES, *_GRAMMAR_UNKNOWN,
               *_GRAMMAR_REPEAT]
    if question is not None and question.landmark and question.landmark.isalpha():
        landmark = question.landmark.lower()
        phrases += [f"the one near the {landmark}", f"the one next to the {landmark}"]
    return phrases


_APOSTROPHE_RE = re.compile(r"[’'`]")
_NON_WORD_RE = re.compile(r"[^a-z0-9 ]+")
_SPACE_RE = re.compile(r"\s+")


def normalise(text: str) -> str:
    """Lower case, no punctuation, apostrophes dropped ("that's" → "thats"), single spaces."""
    text = _APOSTROPHE_RE.sub("", text.lower())
    text = _NON_WORD_RE.sub(" ", text)
    return _SPACE_RE.sub(" ", text).strip()


def _has_phrase(text: str, phrases: tuple[str, ...]) -> bool:
    padded = f" {text} "
    return any(f" {p} " in padded for p in phrases)


def _strip_phrases(text: str, phrases: tuple[str, ...]) -> str:
    padded = f" {text} "
    for p in sorted(phrases, key=len, reverse=True):
        padded = padded.replace(f" {p} ", " ")
    return _SPACE_RE.sub(" ", padded).strip()


def _words(text: str) -> list[str]:
    return text.split() if text else []


def _landmark(text: str) -> str | None:
    """The noun after "near/next to/close to … the", e.g. "cup" in "the one near the cup"."""
    for lead in sorted(_LANDMARK_LEAD, key=len, reverse=True):
        m = re.search(rf"(?:^| ){lead} (?:the |a |that |this )?([a-z]+)", text)
        if m and m.group(1) not in ("me", "you", "it", "one", "left", "right", "other", "them"):
            return m.group(1)
    return None


_AGREEING_RIGHT = {
    "right", "thats right", "that is right", "yes right", "right yes", "yeah right", "right right",
    "its right", "quite right", "all right", "alright", "yes thats right", "yeah thats right",
}


def _choice(text: str, question: Question | None) -> Choice:
    words = set(_words(text))
    side = None
    if words & set(_LEFT_WORDS):
        side = "left"
    if words & set(_RIGHT_WORDS) and text not in _AGREEING_RIGHT:
        side = "right" if side is None else None  # "left … right" names no single side
    distance = None
    if words & set(_NEAR_WORDS) or re.search(r"(close|near|next) to (me|you)\b", text):
        distance = "near"
    if words & set(_FAR_WORDS) or re.search(r"far from (me|you)\b", text):
        distance = "far" if distance is None else None
    landmark = _landmark(text)
    if question is not None and landmark == question.category:
        landmark = None  # "the banana near …" names the target, not a landmark
    return Choice(side=side, distance=distance, landmark=landmark)


def understand(text: str, question: Question | None = None) -> Understanding:
    """Map a recognised answer to an :class:`Understanding`; ``question`` is what was asked, if any.

    Order matters: silence, then "I don't know" (it contains "know", a recogniser's "no"), then
    repeat requests, "the other one", direct picks, and finally yes/no words. A bare "right" is
    an agreement after a question and a side without one.
    """
    norm = normalise(text)
    if not norm:
        return Understanding("none", text=norm)
    if _has_phrase(norm, _UNKNOWN_PHRASES):
        return Understanding("unknown", text=norm)
    words = _words(norm)
    if _has_phrase(norm, _OTHER_PHRASES):
        return Understanding("other", choice=_choice(norm, question), text=norm)
    yes_phrases = tuple(p for p in _YES_PHRASES if p != "right")
    # "not that one", "that's not right": a yes phrase inside a negation is a no
    unnegated = _strip_phrases(norm, tuple(p for p in _NO_PHRASES if " " in p))
    says_yes = _has_phrase(unnegated, yes_phrases) or (norm in _AGREEING_RIGHT and (norm != "right" or question is not None))
    says_no = _has_phrase(norm, _NO_PHRASES)
    if _has_phrase(norm, _REPEAT_PHRASES) and not (says_yes or says_no):
        return Understanding("repeat", text=norm)
    if norm == "right" and question is None:
        return Understanding("right", choice=Choice(side="right"), text=norm)
    choice = _choice(unnegated, question)
    if says_yes and choice.side and not _has_phrase(_strip_phrases(unnegated, _POINTING_PHRASES), yes_phrases):
        says_yes = False  # "that one on the left": the side is the answer, "that one" only points
    if any(w in _OTHER_WORDS for w in words):
        return Understanding("other", choice=choice, text=norm)
    if says_yes and says_no:
        return Understanding("unknown", text=norm)  # "yes no": contradicts itself
    if says_yes:
        return Understanding("yes", choice=choice, text=norm)
    if choice.side:
        return Understanding(choice.side, choice=choice, text=norm)
    if choice:
        if says_no:
            return Understanding("other", choice=choice, text=norm)
        if (
            question is not None
            and question.relation == Relation.CLOSE_TO
            and choice.landmark is not None
            and choice.landmark == question.landmark
        ):
            return Understanding("yes", choice=choice, text=norm)
        return Understanding("unknown", choice=choice, text=norm)
    if says_no:
        return Understanding("no", text=norm)
    return Understanding("unknown", text=norm)
