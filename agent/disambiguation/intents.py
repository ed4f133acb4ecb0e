"""Answer understanding: the ONE place that maps what was heard to what the person meant.

Why one place: the dialogue manager, ``clarify-bt transcribe --json`` and the recordings manifest
must agree on what "yeah", "know" (a recogniser's "no") or "the left one" mean. Rules, not a
model: the vocabulary of a yes/no dialogue is small, the rules are readable and testable, and they
run in microseconds inside the event loop (``bench/bench_answers.py`` prints the time per answer).

Intents (contract, as ``transcribe --json`` prints them)::

    yes, no        an answer to the yes/no question
    other          "no, the other one": not the one asked about
    left, right    a direct pick by side ("the left one")
    pick           any other direct pick: by exclusion ("not the left one", "anything but the
                   left one"), ordinal ("the middle one", "the second from the left"), by name
                   ("banana two", once the robot has said the names) or by landmark
    unknown        "I don't know", gibberish, or contradicting itself
    repeat         "can you repeat", "say that again", "pardon"
    none           silence: nothing was heard

The intent is a summary; what the dialogue acts on is the whole :class:`Understanding`: its
``polarity`` (the yes or no, if said) and its ``picks`` (each a :class:`Choice`, perhaps negated).
:mod:`agent.disambiguation.evidence` turns them into the candidates the answer leaves possible,
and an answer whose parts exclude each other ("yes, the right one" about the left one) leaves none:
the robot asks again instead of acting.

How an answer is read, and why:

1. **Self-corrections**: "the left one, no wait, the right one": what follows the last correction
   marker ("wait", "I mean", "actually", "sorry") stands, when something was answered before it.
2. **Clauses** (split at punctuation) are read one by one and combined; a bare "no" right after a
   pick negates the pick, as people echo the question ("left? no").
3. **Negation scope**: a negator ("not", "isn't", "anything but", "except", "neither", "nor")
   applies to the pick that follows it ("the one that is not on the left" excludes the left one)
   and is then used up; the words left over decide yes or no, where a negator turns agreement into
   no ("absolutely not", "I don't think so", "that's not right").
4. **"right"** is a side after "the", "on", "to", "far", "my" or before "one", "side" or the
   category, and agreement otherwise ("right", "that's right"); "that's the right one" may be
   either, so both readings must agree for the robot to act.
5. **Hedges count**: "I think so" is a yes, "probably not" a no; "maybe" alone is not an answer.
6. **Words the rules do not read** (:attr:`Understanding.unread`) make the dialogue ask again: an
   unread word may change what the rest means ("no, the one just beside the lamp").
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from agent.disambiguation.channel import Question
from agent.disambiguation.relations import Relation

INTENTS: tuple[str, ...] = ("yes", "no", "other", "left", "right", "pick", "unknown", "repeat", "none")


@dataclass(frozen=True)
class Choice:
    """One direct pick: by ``side`` ("left"/"right"), counted ``rank`` from that side, the
    ``middle`` one, ``distance`` to the person ("near"/"far"), a ``landmark`` category, or a
    candidate's ``name``; ``negated`` when the person excludes it ("not the left one").

    ``vague`` marks a pick that was said but names no one candidate here ("the second one" with no
    side, "banana two" before the robot said any names, "on your left" said to the robot): the
    dialogue must not act on it.
    """

    side: str | None = None
    distance: str | None = None
    landmark: str | None = None  # a category named as a landmark, e.g. "cup"
    rank: int = 1  # 1: the one at ``side``; 2: the second from it
    middle: bool = False
    name: str | None = None  # a candidate's registry name ("banana_2"), when the robot said the names
    negated: bool = False
    vague: bool = False
    echo: bool = False  # repeats the question's own landmark relation ("the one near the cup" to "close to the cup?")
    neighbour: bool = False  # "the one next to it": beside the one the question was about (on ``side``, if said)
    group: bool = False  # "the two on the right" (``rank`` of them), "the right ones" (rank 0: the side's group)
    #: With ``landmark``, a pair relation ("left_of": "the one to the left of the bowl"), which may
    #: hold for several candidates; empty for "near the bowl", the one nearest it.
    relation: str = ""

    def __bool__(self) -> bool:
        return bool(self.side or self.distance or self.landmark or self.middle or self.name or self.vague
                    or self.neighbour or self.group)


@dataclass(frozen=True)
class Understanding:
    """What an answer meant: one of :data:`INTENTS`, its yes/no, its picks and the normalised text.

    ``polarity``: True for yes, False for no, None when neither was said. ``conflict``: yes and no
    in one breath ("yes no"); ``unsure``: the person says they do not know.
    """

    intent: str
    choice: Choice = Choice()  # the first pick, if any (the others are in ``picks``)
    text: str = ""
    polarity: bool | None = None
    picks: tuple[Choice, ...] = field(default=())
    conflict: bool = False
    unsure: bool = False
    #: Words the rules did not read: they may change what the rest means, so the dialogue asks again.
    unread: tuple[str, ...] = ()

    @property
    def is_answer(self) -> bool:
        """True when the answer carries evidence about the question (a yes/no or a pick)."""
        return not self.conflict and (self.polarity is not None or bool(self.picks))


# -- vocabulary ------------------------------------------------------------------------------------

#: Agreement, hedged or not. "right" is agreement only where it is not a side (see _side_words).
_YES_PHRASES = (
    "yes", "yeah", "yep", "yup", "yea", "ya", "yah", "yeh", "yess", "yesss", "sure", "correct", "exactly",
    "affirmative", "indeed", "yse", "yas", "ye", "yeap", "yesh", "yeas", "ys", "yep yep", "of course", "absolutely", "definitely", "certainly", "precisely", "true",
    "uh huh", "mhm", "mm hmm", "mmhmm", "you got it", "got it", "you bet", "bingo", "spot on", "that one",
    "this one", "that is the one", "thats the one", "thats it", "that is it", "ok", "okay", "alright",
    "all right", "i think so", "i believe so", "i guess so", "i suppose so", "think so", "believe so",
    "probably", "pretty sure", "go ahead", "go for it", "do it", "please do", "perfect", "good", "great",
    "agreed", "totally", "for sure", "you are right", "youre right", "aye", "no doubt", "no doubt about it", "without a doubt",
    "no question about it", "one of those", "one of them", "one of these",
    "those", "these", "those two", "these two", "afraid so", "i reckon so", "reckon so",
    "i would think so", "i would say so", "id say so", "seems so", "looks like it", "look like it", "looks that way", "seems like it", "likely", "most likely",
    "think it is", "believe it is", "that would be it", "thats the one i mean", "the one you said",
    "the one you mentioned", "what you said", "the one you described",
)
#: Refusal words; a negator ("not", "isn't", "don't") turns agreement into refusal too.
_NO_PHRASES = (
    "no", "nope", "nah", "nay", "know", "wrong", "incorrect", "negative", "false", "no way", "nuh uh", "not at all",
    "afraid not", "not quite", "not exactly", "not that one", "not this one", "not that", "not it", "not even close",
    "that one is wrong", "that is wrong", "thats wrong", "is wrong", "thats the wrong one", "neither of those", "neither of them",
    "uh uh", "nop", "noo", "nooo", "stop", "i doubt it", "doubt it", "hardly", "unlikely", "nowhere near",
)
_NEGATORS = ("not", "isnt", "dont", "doesnt", "aint", "wasnt", "never", "nor", "neither")
#: "It is." agrees only when it is all the clause says ("it is the other one" does not); not a
#: bare "that's" or "is it", which a recogniser may have cut from "that's not it".
_WEAK_YES = ("it is", "it sure is", "sure is", "i guess", "i suppose", "i guess so", "i suppose so")
_UNKNOWN_PHRASES = (
    "i dont know", "dont know", "i do not know", "do not know", "not sure", "im not sure", "unsure",
    "i am not sure", "no idea", "i have no idea", "no clue", "cant tell", "i cant tell", "i cannot tell",
    "cannot tell", "maybe", "perhaps", "who knows", "dunno", "i dunno", "hard to say", "i dont remember",
    "not certain", "beats me", "cant say", "i cant say", "either", "either one", "whichever", "maybe not",
    "perhaps not", "maybe yes", "maybe no", "good question", "no comment", "not a clue", "i forget", "idk",
    "hard to tell", "cant really tell", "really cant tell", "cant really say", "let me think", "cant remember", "i cant remember", "i forgot", "cannot remember", "dont remember",
)
_REPEAT_PHRASES = (
    "repeat", "can you repeat", "could you repeat", "please repeat", "repeat that", "repeat the question",
    "say that again", "say again", "say it again", "pardon", "pardon me", "come again",
    "what did you say", "what was it", "what did you ask", "what do you mean", "sorry", "excuse me", "i didnt hear", "i did not hear", "didnt catch",
    "did not catch", "i didnt catch that", "one more time", "what was that", "what was the question",
)  # not "huh" inside a clause: "uh huh" agrees
_FILLERS = frozenset((
    "um", "uh", "uhm", "hmm", "hm", "er", "erm", "well", "oh", "ah", "so", "like", "please", "sir", "maam",
    "just", "i", "think", "guess", "believe", "mean", "want", "take", "pick", "grab", "use", "the", "a", "one",
    "ones", "it", "its", "is", "thats", "that", "this", "im", "am", "id", "say", "would", "be", "then", "and",
    "okay", "ok", "hey", "robot", "side", "of", "on", "at", "to", "in", "meant", "actually", "wait", "honestly",
    "really", "quite", "very", "pretty", "for", "me", "my", "you", "your", "there", "here", "now",
    "thanks", "thank", "cheers", "mate", "buddy", "dude", "man", "an", "said", "told", "already", "was", "are",
    "we", "us", "can", "could", "should", "go", "with", "sorry", "hmmm", "mmm", "lol", "haha", "bot",
    "again", "yet", "too", "also", "still", "definitely", "choose", "need", "do", "get", "move", "but",
    "much", "if", "kind", "lot", "appreciated", "which", "wanted", "afraid", "two", "three", "four", "five", "any", "them", "away", "even",
))
_OTHER_WORDS = ("other", "another", "different")
#: "That one" points without saying where: alone it agrees, beside a pick it only points (how vosk's
#: bigram often recombines "the one on the left": "that one on the left").
_POINTING_PHRASES = ("that one", "this one", "thats the one", "that is the one", "its the one", "it is the one")
#: Alone they agree; beside a pick they only say how sure ("definitely the right one" is a pick).
_INTENSIFIERS = ("most likely", "absolutely", "definitely", "certainly", "probably", "likely", "surely", "for sure",
                 "totally", "exactly")
#: How recognisers recombine "the other one" from grammar words ("the not that one"): other.
_OTHER_PHRASES = ("the not that one", "the not the one")
#: Self-correction markers: what follows the last one stands.
_CORRECTIONS = ("no wait", "wait no", "wait", "i mean", "i meant", "actually", "no sorry", "sorry", "scratch that",
                "or rather", "rather", "oops", "my bad", "correction", "hang on", "hold on")
_ORDINAL_WORDS = {"first": 1, "1st": 1, "second": 2, "2nd": 2, "third": 3, "3rd": 3, "fourth": 4, "4th": 4,
                  "fifth": 5, "5th": 5, "sixth": 6, "6th": 6, "last": 1}
_NUMBER_WORDS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8,
                 "nine": 9, "ten": 10}
_NEAR_WORDS = ("closer", "closest", "nearer", "nearest", "near", "front")
_FAR_WORDS = ("farther", "further", "farthest", "furthest", "behind", "back", "far")
_LANDMARK_LEAD = ("near", "next to", "close to", "by", "beside", "besides", "with")
_NOT_LANDMARKS = frozenset(("me", "you", "it", "one", "left", "right", "other", "them", "way", "side", "table",
                            "edge", "end", "middle", "center", "centre", "far", "front", "back"))
_AFTER_RIGHT_SIDE = frozenset(("one", "ones", "side", "hand", "handside", "end", "most", "corner", "edge"))
_BEFORE_RIGHT_SIDE = frozenset(("the", "far", "my", "your", "on", "to", "at", "from", "furthest", "farthest",
                                "most", "left", "leftmost"))
_RELATION_ECHO = {"left of": Relation.LEFT_OF, "right of": Relation.RIGHT_OF, "in front of": Relation.IN_FRONT_OF,
                  "behind": Relation.BEHIND, "close to": Relation.CLOSE_TO, "next to": Relation.CLOSE_TO,
                  "near": Relation.CLOSE_TO, "by": Relation.CLOSE_TO, "beside": Relation.CLOSE_TO}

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
#: Where one clause ends and the next begins ("left? no", "no, the right one").
_CLAUSE_RE = re.compile(r"[,.;:!?]+|\s[-–—]+\s|[–—]|\.\.\.")


def normalise(text: str) -> str:
    """Lower case, no punctuation, apostrophes dropped ("that's" → "thats"), single spaces."""
    text = _APOSTROPHE_RE.sub("", text.lower())
    text = _NON_WORD_RE.sub(" ", text)
    return _SPACE_RE.sub(" ", text).strip()


#: Drawn-out and one-letter answers, typed or transcribed ("noooo", "yesss", "y").
_STRETCHED = ((re.compile(r"(?<![^ ])no+(?![^ ])"), "no"), (re.compile(r"(?<![^ ])ye+s+(?![^ ])"), "yes"),
              (re.compile(r"(?<![^ ])yea+h+(?![^ ])"), "yeah"), (re.compile(r"(?<![^ ])nope+(?![^ ])"), "nope"),
              (re.compile(r"^y$"), "yes"), (re.compile(r"^n$"), "no"), (re.compile(r"(?<![^ ])u+h+(?![^ ])"), "uh"),
              (re.compile(r"(?<![^ ])h+m+(?![^ ])"), "hmm"), (re.compile(r"(?<![^ ])u+m+(?![^ ])"), "um"))
#: Slips of the keyboard common enough to read as meant.
_TYPOS = {"write": "right", "nto": "not", "thta": "that", "taht": "that", "teh": "the", "exaclty": "exactly", "exacty": "exactly",
          "corect": "correct", "correcct": "correct", "rigth": "right", "rihgt": "right", "lfet": "left",
          "letf": "left", "wrnog": "wrong"}


#: "left no right", "the middle one no the left one": a no between two picks takes back the first.
_RETRACTION_RE = re.compile(r"\b(left|right|middle|one|first|second|third|fourth|last|closer|farther|further|nearer)"
                            r" no (?=the\b|left\b|right\b|middle\b|first\b|second\b|third\b|last\b|closer\b|farther\b)",
                            re.IGNORECASE)


def _clauses(text: str) -> list[str]:
    """The answer cut into normalised clauses, without empty ones."""
    parts = []
    text = _RETRACTION_RE.sub(r"\1, wait, ", text)
    for p in _CLAUSE_RE.split(_APOSTROPHE_RE.sub("", text)):
        p = " ".join(_TYPOS.get(w, w) for w in normalise(p).split())
        for pattern, word in _STRETCHED:
            p = pattern.sub(word, p)
        if p:
            parts.append(p)
    return parts


def _after_last_correction(clauses: list[str]) -> list[str]:
    """What follows the last self-correction marker, when something follows it (see :func:`understand`)."""
    best: tuple[int, int] | None = None  # (clause index, word index just after the marker)
    for ci, clause in enumerate(clauses):
        words = clause.split()
        for wi in range(len(words)):
            for marker in _CORRECTIONS:
                m = marker.split()
                if words[wi:wi + len(m)] == m:
                    end = (ci, wi + len(m))
                    if best is None or end > best:
                        best = end
    if best is None:
        return clauses
    ci, wi = best
    rest = [" ".join(clauses[ci].split()[wi:])] + clauses[ci + 1:]
    rest = [r for r in rest if r]
    content = [w for r in rest for w in r.split() if w not in _FILLERS]
    if len(rest) > 1 and rest[0] in ("no", "nope", "sorry", "no sorry"):
        rest = rest[1:]  # "…, wait, no, the left one": that no takes back the words before, not the question
    return rest if content else clauses


@dataclass
class _Clause:
    """One clause being read: its words, which of them the rules used, and what they said."""

    words: list[str]
    used: list[bool]
    picks: list[Choice] = field(default_factory=list)
    yes: bool = False
    no: bool = False
    negator: bool = False
    other: bool = False
    unsure: bool = False
    repeat: bool = False
    picks_end: int = 0  # the word after the last pick
    retracted: bool = False  # a no after the picks took them back

    @property
    def polarity(self) -> bool | None:
        if self.conflict:
            return None
        if self.negator or self.no or self.other:
            return False
        return True if self.yes else None

    @property
    def conflict(self) -> bool:
        """Yes and no at once ("yes no", "yes, the other one"; "not the other one" is no plain no either)."""
        return (self.yes and not self.negator and (self.no or self.other)) or (self.other and self.negator)

    @property
    def bare_no(self) -> bool:
        return self.no and not (self.yes or self.negator or self.other or self.picks)


_NEGATION_BEFORE = (("anything", "but"), ("everything", "but"), ("all", "but"), ("any", "but"), ("except", "for"),
                    ("other", "than"), ("instead", "of"), ("rather", "than"), ("apart", "from"), ("not",), ("isnt",),
                    ("aint",), ("except",), ("neither",), ("nor",), ("but",), ("never",), ("wasnt",), ("dont",))
#: Words that may stand between a negator and the pick it negates ("not ON THE left").
_NEGATION_GAP = frozenset(("the", "a", "one", "on", "at", "to", "in", "from", "my", "of", "side", "hand", "is", "that",
                           "which", "thats", "its", "it", "want", "take", "pick", "mean", "need", "grab", "choose",
                           "use", "like", "do"))


def _negate_before(clause: _Clause, start: int) -> bool:
    """Whether a negator governs the pick starting at word ``start``; uses the negator up if so."""
    i = start
    gap = 0
    while i > 0 and gap <= 5:
        for phrase in _NEGATION_BEFORE:
            k = len(phrase)
            if i - k >= 0 and tuple(clause.words[i - k:i]) == phrase and not any(clause.used[i - k:i]):
                if phrase == ("but",) and not (i - 2 >= 0 and clause.words[i - 2] in ("anything", "everything", "all")):
                    continue
                for j in range(i - k, i):
                    clause.used[j] = True
                return True
        if clause.words[i - 1] not in _NEGATION_GAP or clause.used[i - 1]:
            return False
        i -= 1
        gap += 1
    return False


def _mark(clause: _Clause, start: int, end: int) -> None:
    for j in range(start, end):
        clause.used[j] = True


def _find(clause: _Clause, pattern: str | re.Pattern[str]) -> list[tuple[re.Match[str], int, int]]:
    """Matches of ``pattern`` over the clause's unused words (a used word breaks a match), each with
    the word span it covers."""
    text = " ".join(w if not u else "\x00" for w, u in zip(clause.words, clause.used))
    if isinstance(pattern, str):
        pattern = re.compile(rf"(?<![^ ]){pattern}(?![^ ])")
    out = []
    for m in pattern.finditer(text):
        start = text[:m.start()].count(" ")
        out.append((m, start, start + len(m.group(0).split())))
    return out


def _alternation(phrases: tuple[str, ...]) -> re.Pattern[str]:
    """One pattern for whole-word phrases, the longest first (so "uh huh" is not read as "huh")."""
    body = "|".join(re.escape(p) for p in sorted(phrases, key=len, reverse=True))
    return re.compile(rf"(?<![^ ])(?:{body})(?![^ ])")


def _mark_phrases(clause: _Clause, pattern: re.Pattern[str]) -> bool:
    """Use up every phrase of ``pattern`` in the clause; whether there was one."""
    matches = _find(clause, pattern)
    for _, start, end in matches:
        _mark(clause, start, end)
    return bool(matches)


def _add_pick(clause: _Clause, found: tuple[re.Match[str], int, int], choice: Choice) -> None:
    _, start, end = found
    _mark(clause, start, end)
    clause.picks_end = max(clause.picks_end, end)
    negated = _negate_before(clause, start)
    clause.picks.append(Choice(**{**choice.__dict__, "negated": negated}))
_UNKNOWN_RE = _alternation(_UNKNOWN_PHRASES)
_REPEAT_RE = _alternation(_REPEAT_PHRASES)
_POINTING_RE = _alternation((*_POINTING_PHRASES, *_INTENSIFIERS))
_OTHER_RE = _alternation(_OTHER_PHRASES)
#: Yes and no phrases in one pattern, the longest first: "not that one" is a no although it holds
#: the yes "that one", "no doubt about it" a yes although it starts with "no".
_POLAR_RE = _alternation((*_YES_PHRASES, *_NO_PHRASES))
_NO_SET = frozenset(_NO_PHRASES)
_SIDE_MODIFIER = r"(?:far|furthest|farthest|most|all the way|very)(?: to| on| over on)?(?: the| your| my)?"


def _read_clause(text: str, question: Question | None, *, more_sides: bool) -> _Clause:
    """Picks (with their negation), then yes/no from the words no pick used.

    ``more_sides``: another clause of the answer names a side, so a bare "right" here is one too.
    """
    words = text.split()
    clause = _Clause(words, [False] * len(words))
    category = question.category.replace("_", " ") if question is not None else ""
    cat = re.escape(category) if category else "(?!x)x"
    q_text = normalise(question.text) if question is not None else ""
    # 1. not answers: "I don't know" holds "know", a recogniser's "no"
    clause.unsure = _mark_phrases(clause, _UNKNOWN_RE)
    clause.repeat = _mark_phrases(clause, _REPEAT_RE)
    # 2. picks, most specific first
    for found in _find(clause, r"(?:close|closer|closest|near|nearer|nearest|next) to (?:me|you)|near (?:me|you)"):
        m = found[0]
        _add_pick(clause, found, Choice(distance="near"))
    for found in _find(clause, r"far(?:ther|thest)? (?:away )?from (?:me|you)"):
        m = found[0]
        _add_pick(clause, found, Choice(distance="far"))
    for found in _find(clause, r"(?:just |right )?(?:next to|beside|by) (?:it|that one|that|this one)"):
        _add_pick(clause, found, Choice(neighbour=True))
    for found in _find(clause, r"(?:just )?(?:to the |on the )?(left|right) of (?:it|that one|that|this one)"):
        _add_pick(clause, found, Choice(neighbour=True, side=found[0].group(1)))
    for found in _find(clause, r"(?:far|farther|further|farthest|furthest) (?:away )?from (?:the |a )?[a-z]+"):
        m = found[0]
        _add_pick(clause, found, Choice(vague=True))  # away from a landmark: not a pick the robot resolves
    for found in _find(clause, r"(?:to the |on the )?(left of|right of|in front of|behind|close to|closer to|closest to|"
                           r"nearer to|nearest to|nearest|closest|next to|near|by|beside|besides|with)"
                           r" (?:the |a |that |this )?([a-z]+)"):
        m = found[0]
        landmark = m.group(2)
        if landmark in _NOT_LANDMARKS or landmark == category or (category and landmark == category.split()[-1]):
            continue
        relation = _RELATION_ECHO.get(m.group(1), Relation.CLOSE_TO)
        echo = question is not None and landmark == question.landmark and relation == question.relation
        _add_pick(clause, found, Choice(landmark=landmark, echo=echo,
                                        relation="" if relation == Relation.CLOSE_TO else relation.value))
    ordinal = "|".join(_ORDINAL_WORDS)
    number = "|".join((*_NUMBER_WORDS, r"\d{1,2}"))
    # "the second from the left", "the first one on the right", "number two from the left" (a
    # number counts only with "from": "the two on the right" are two candidates, not the second)
    for found in _find(clause, rf"(?:the )?({ordinal})(?: one| {cat})?(?: from| on| at| to)(?: the| (your)| my)? (left|right)"
                               rf"|(?:the )?(?:number )?({number})(?: {cat})? from(?: the| (your)| my)? (left|right)"):
        m = found[0]
        word, yours, side = (m.group(1), m.group(2), m.group(3)) if m.group(1) else (m.group(4), m.group(5), m.group(6))
        rank = _ORDINAL_WORDS.get(word) or _NUMBER_WORDS.get(word) or int(word)
        _add_pick(clause, found, Choice(side=side, rank=rank, vague=bool(yours)))
    for found in _find(clause, rf"(?:{cat}|number) ({number})"):
        m = found[0]
        n = _NUMBER_WORDS.get(m.group(1)) or int(m.group(1))
        named = question is not None and question.names_said
        _add_pick(clause, found, Choice(name=f"{question.category}_{n}" if named and question else None, vague=not named))
    for found in _find(clause, r"(?:the )?(?:middle|center|centre|central)(?: one)?|in between"):
        m = found[0]
        _add_pick(clause, found, Choice(middle=True))
    # "second? no, first": an ordinal alone is a clause of its own
    # "second? no, first": an ordinal alone counts too, from the side the question counted from;
    # with no side said it names no one ("the second one": from which end?)
    for found in _find(clause, rf"(?:the )?({ordinal})(?: one| {cat})?"):
        m, start, _ = found
        if start > 0 and words[start - 1] in ("a", "one"):
            continue  # "wait a second"
        word = m.group(1)
        side = "left" if "from your left" in q_text else "right" if "from your right" in q_text else None
        if word == "last" and side is not None:  # the last one counted from the left is the rightmost
            side = "right" if side == "left" else "left"
        _add_pick(clause, found, Choice(side=side, rank=_ORDINAL_WORDS[word], vague=side is None))
    count = "|".join(("two", "three", "four", "2", "3", "4"))
    for found in _find(clause, rf"(?:the )?({count}) (?:{cat}s? |{cat}es )?(?:on|to|at) (?:the |my )?(left|right)"
                               rf"|(?:the )?(left|right) ({count})"):
        m = found[0]
        k, side = (m.group(1), m.group(2)) if m.group(1) else (m.group(4), m.group(3))
        _add_pick(clause, found, Choice(side=side, rank=_NUMBER_WORDS.get(k) or int(k), group=True))
    for found in _find(clause, r"(?:the )?(left|right) ones|(?:the )?ones (?:on|to|at) (?:the |my )?(left|right)"):
        m = found[0]
        _add_pick(clause, found, Choice(side=m.group(1) or m.group(2), rank=0, group=True))
    ambiguous_right = bool(_find(clause, rf"(?:thats|that is|its|it is|this is) the right(?: one| {cat})"))
    for found in _find(clause, rf"(?:{_SIDE_MODIFIER} )?(left|right|leftmost|rightmost)(?: most)?(?: hand)?(?: side| end)?"):
        m = found[0]
        side = m.group(1).removesuffix("most")
        _, start, end = found
        if side == "right" and m.group(0) == "right" and not more_sides:
            before = words[start - 1] if start > 0 else ""
            after = words[end] if end < len(words) else ""
            names_category = bool(category) and " ".join(words[end:end + len(category.split())]) == category
            if before not in _BEFORE_RIGHT_SIDE and after not in _AFTER_RIGHT_SIDE and not names_category:
                continue  # agreement: "that's right", "right"
        said_to_robot = "your" in words[max(0, start - 2):start]  # the robot's left, or the person's?
        _add_pick(clause, found, Choice(side=side, vague=said_to_robot))
        if side == "right" and ambiguous_right:
            clause.yes = True  # "that's the right one": the correct one, or the one on the right
    for found in _find(clause, r"(?:in )?(?:the )?(" + "|".join(_NEAR_WORDS + _FAR_WORDS) + ")(?: one)?"):
        m = found[0]
        _add_pick(clause, found, Choice(distance="near" if m.group(1) in _NEAR_WORDS else "far"))
    # "right no": a no after the picks, with nothing else after them, takes them back ("left? no")
    trailing = [i for i in range(clause.picks_end, len(words)) if not clause.used[i] and words[i] not in _FILLERS]
    if clause.picks and len(trailing) == 1 and words[trailing[0]] in ("no", "nope", "nah") \
            and not any(p.negated for p in clause.picks) and "no" not in words[:clause.picks_end]:
        clause.picks = [Choice(**{**p.__dict__, "negated": True}) for p in clause.picks]
        clause.used[trailing[0]] = True
        clause.retracted = True
    # 3. yes and no in what is left; "that one" beside a pick only points ("that one on the left")
    if clause.picks:
        _mark_phrases(clause, _POINTING_RE)
    clause.other = _mark_phrases(clause, _OTHER_RE)
    for m, start, end in _find(clause, _POLAR_RE):
        _mark(clause, start, end)
        if m.group(0) in _NO_SET:
            clause.no = True
        else:
            clause.yes = True
    for i, w in enumerate(words):
        if clause.used[i]:
            continue
        if w in _OTHER_WORDS:
            clause.other = True
        elif w == "right":
            clause.yes = True
        elif w in _NEGATORS:
            clause.negator = True
        else:
            continue
        clause.used[i] = True
    if not (clause.yes or clause.no or clause.negator or clause.other or clause.picks):
        whole = " ".join(words)
        if whole in _WEAK_YES:
            clause.yes = True
        elif whole in ("huh", "eh", "what", "again", "what what", "hm what", "huh what"):
            clause.repeat = True
        if clause.yes or clause.repeat:
            clause.used = [True] * len(words)
    return clause


def understand(text: str, question: Question | None = None) -> Understanding:
    """Map a recognised answer to an :class:`Understanding`; ``question`` is what was asked, if any.

    See the module docstring for the rules. A bare "right" is agreement after a question and a side
    without one.
    """
    norm = normalise(text)
    if not norm:
        return Understanding("none", text=norm)
    if norm == "right" and question is None:
        return Understanding("right", choice=Choice(side="right"), text=norm, picks=(Choice(side="right"),))
    said = _clauses(text)
    clauses_text = _after_last_correction(said)
    side_re = r"\b(left|leftmost|rightmost)\b|\b(the|on|far|my) right\b|\bright (one|side)\b"
    sides = [bool(re.search(side_re, c)) for c in clauses_text]
    taken_back_side = clauses_text != said and any(re.search(side_re, c) for c in said if c not in clauses_text)
    clauses: list[_Clause] = []
    for i, c in enumerate(clauses_text):
        more_sides = taken_back_side or any(sides[:i] + sides[i + 1:]) or (
            c == "right" and i + 1 < len(clauses_text) and clauses_text[i + 1] in ("no", "nope", "nah"))
        clauses.append(_read_clause(c, question, more_sides=more_sides))
    # "left? no": a bare no right after a bare pick negates the pick
    for prev, cur in zip(clauses, clauses[1:]):
        if cur.bare_no and prev.picks and prev.polarity is None and not prev.conflict \
                and not any(p.negated for p in prev.picks):
            prev.picks = [Choice(**{**p.__dict__, "negated": not p.negated}) for p in prev.picks]
            cur.no = False
            prev.retracted = True
    polarities = {c.polarity for c in clauses if c.polarity is not None}
    # "left, I mean right... no": taking back the correction too leaves nothing that stands
    corrected_twice = clauses_text != said and any(c.retracted for c in clauses)
    conflict = any(c.conflict for c in clauses) or len(polarities) > 1 or corrected_twice
    picks = tuple(p for c in clauses for p in c.picks)
    polarity = None if conflict or not polarities else polarities.pop()
    other = any(c.other for c in clauses)
    unsure = any(c.unsure for c in clauses)
    choice = picks[0] if picks else Choice()
    known = _FILLERS | _category_words(question)
    unread = tuple(w for c in clauses for w, used in zip(c.words, c.used) if not used and w not in known)
    if conflict:
        return Understanding("unknown", choice=choice, text=norm, picks=picks, conflict=True, unread=unread)
    if polarity is None and not picks:
        if unsure:
            return Understanding("unknown", text=norm, unsure=True)
        if any(c.repeat for c in clauses):
            return Understanding("repeat", text=norm)
        return Understanding("unknown", text=norm, unread=unread)
    intent = _intent(polarity, other, picks)
    return Understanding(intent, choice=choice, text=norm, polarity=polarity, picks=picks, unread=unread)


def _category_words(question: Question | None) -> frozenset[str]:
    """The asked category's words, singular and plural ("banana", "bananas")."""
    if question is None:
        return frozenset()
    words = question.category.replace("_", " ").split()
    return frozenset((*words, *(w + "s" for w in words), *(w + "es" for w in words)))


def _intent(polarity: bool | None, other: bool, picks: tuple[Choice, ...]) -> str:
    """The contract's one-word summary of an answer (the dialogue acts on the whole Understanding)."""
    if polarity is True:
        return "yes"
    plain_side = [p for p in picks if p.side and p.rank == 1 and not (p.negated or p.vague or p.middle or p.name)]
    if picks and all(p.echo for p in picks) and polarity is None:
        return "yes"
    if other or (polarity is False and picks and all(p.landmark for p in picks)):
        return "other"
    if len(picks) == 1 and plain_side and not picks[0].distance and not picks[0].landmark:
        return str(plain_side[0].side)
    if picks:
        return "pick"
    return "no"
