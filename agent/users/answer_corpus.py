"""People's answers, as a labelled corpus gives them: how the simulated person words what it means.

Why: a simulated person who answers in the robot's own words ("yes", "no") can never say what the
robot fails to understand. The corpus (``data/answers/corpus/*.yaml``) holds answers people wrote
to yes/no questions, each labelled with what it leaves possible::

    - candidates: [banana_1, banana_2]   # left to right as the person sees them
      about: [banana_1]                  # the candidates the question described
      answer: "not the left one"
      meant: [banana_2]                  # or unsure | repeat | ask_again

The person picks, for what it wants to say, an answer whose **meaning shape** matches: which
positions (left to right) the question was about and which the answer leaves possible. An answer
that names a side or a rank ("the left one", "the second") is used only where the shape matches
exactly (same number of candidates, same positions), so its words are true of this table too; a
plain one ("nope", "yes it is") wherever its yes or no matches. Answers that point at other objects
or at depth ("the one near the cup", "the closer one") and answers that say the robot's names are
left out: the corpus does not say where those things were. Only ``answer``, ``meant``, ``about``
and ``candidates`` are read; the robot's parser is never asked.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from core.errors import BadInputError

#: Where the corpus lives in the repository.
DEFAULT_CORPUS_DIR = Path(__file__).resolve().parents[2] / "data" / "answers" / "corpus"

#: Words that tie an answer to where the candidates are, left to right.
_POSITIONAL = re.compile(r"\b(left|right|middle|centre|center|first|second|third|fourth|last|other|"
                         r"leftmost|rightmost|two|three|four|both|neither|either)\b")
#: Words that tie an answer to things the corpus does not place (other objects, depth) or to names.
_UNPLACED = re.compile(r"\b(near|nearer|nearest|next|beside|by|close|closer|closest|far|farther|farthest|"
                       r"further|furthest|front|behind|back|bowl|cup|plate|box|table|_\d)\b|\bof the\b|\d")


class CorpusError(BadInputError, ValueError):
    """An answer corpus that cannot be read (no files, not YAML, items without their fields)."""


@dataclass(frozen=True)
class CorpusAnswer:
    """One usable answer: its words, the category they speak of, and its meaning shape."""

    text: str
    category: str  # the category word the answer may use ("banana"), from its candidates' names
    count: int  # how many candidates the question had
    about: frozenset[int]  # positions (0: leftmost) the question described
    meant: frozenset[int] | None  # positions the answer leaves possible; None: "I'm not sure"
    positional: bool  # names a side or a rank: usable only where the positions match


def _category(name: str) -> str:
    return name.rsplit("_", 1)[0] if name.rsplit("_", 1)[-1].isdigit() else name


def _item(raw: object, source: str) -> CorpusAnswer | None:
    if not isinstance(raw, dict) or not all(k in raw for k in ("answer", "meant", "about", "candidates")):
        raise CorpusError(f"{source}: an item needs answer, meant, about and candidates")
    text, meant, about, candidates = raw["answer"], raw["meant"], raw["about"], raw["candidates"]
    if not isinstance(text, str) or not isinstance(candidates, list) or not isinstance(about, list) or not candidates:
        raise CorpusError(f"{source}: item {raw.get('id', '?')}: answer must be text, about and candidates lists")
    index = {str(name): i for i, name in enumerate(candidates)}
    if any(str(a) not in index for a in about):
        raise CorpusError(f"{source}: item {raw.get('id', '?')}: about names a candidate it does not list")
    words = text.lower()
    if raw.get("names_said") or _UNPLACED.search(words.replace(_category(str(candidates[0])), "")):
        return None
    if meant == "unsure":
        shape = None
    elif isinstance(meant, list) and meant and all(str(m) in index for m in meant):
        shape = frozenset(index[str(m)] for m in meant)
    else:
        return None  # repeat, ask_again: the simulated person always answers
    return CorpusAnswer(text.strip(), _category(str(candidates[0])), len(candidates),
                        frozenset(index[str(a)] for a in about), shape, bool(_POSITIONAL.search(words)))


def load_corpus(folder: str | Path = DEFAULT_CORPUS_DIR) -> list[CorpusAnswer]:
    """The usable answers of every ``*.yaml`` in ``folder`` that holds an ``items`` list; :class:`CorpusError`
    when there are none."""
    files = sorted(Path(folder).glob("*.yaml"))
    if not files:
        raise CorpusError(f"no answer corpus in {folder} (*.yaml files of people's answers)")
    out: list[CorpusAnswer] = []
    for path in files:
        try:
            doc = yaml.safe_load(path.read_text(encoding="utf-8"))
        except (OSError, UnicodeDecodeError, yaml.YAMLError) as exc:
            raise CorpusError(f"{path}: cannot read the answer corpus: {exc}") from exc
        items = doc.get("items") if isinstance(doc, dict) else None
        if not isinstance(items, list):
            continue  # not a file of answers (the corpus's notes on items left out of scoring)
        out += [a for a in (_item(raw, str(path)) for raw in items) if a is not None]
    if not out:
        raise CorpusError(f"no usable answers in the corpus files of {folder} (mappings with an items list)")
    return out


def _plural(noun: str) -> str:
    return noun + ("es" if noun.endswith(("s", "x", "ch", "sh")) else "s")


class AnswerPhrasing:
    """Chooses a person's words from the corpus for what they mean to say."""

    def __init__(self, answers: Sequence[CorpusAnswer], rng: np.random.Generator) -> None:
        self.answers = list(answers)
        self.rng = rng
        if not any(a.meant is None for a in self.answers):
            raise CorpusError("the answer corpus has no 'unsure' answer")

    def phrase(self, count: int, about: frozenset[int], meant: frozenset[int] | None, category: str) -> str:
        """Words that say ``meant`` (positions left possible, None: not sure) to a question about ``about``."""
        fits = [a for a in self.answers if self._fits(a, count, about, meant)]
        if not fits:
            raise CorpusError(f"no answer in the corpus means {sorted(meant) if meant is not None else 'unsure'} "
                              f"of {count} candidates to a question about {sorted(about)}")
        chosen = fits[int(self.rng.integers(len(fits)))]
        return self._in_words_of(chosen, category)

    @staticmethod
    def _fits(a: CorpusAnswer, count: int, about: frozenset[int], meant: frozenset[int] | None) -> bool:
        if meant is None or a.meant is None:
            return meant is None and a.meant is None and not a.positional
        if a.positional:
            return a.count == count and a.about == about and a.meant == meant
        everyone = frozenset(range(count))
        if meant == about:  # a plain yes
            return a.meant == a.about
        if meant == everyone - about:  # a plain no
            return a.meant == frozenset(range(a.count)) - a.about
        return False

    @staticmethod
    def _in_words_of(a: CorpusAnswer, category: str) -> str:
        spoken = category.replace("_", " ")
        text = re.sub(rf"\b{re.escape(_plural(a.category))}\b", _plural(spoken), a.text, flags=re.IGNORECASE)
        return re.sub(rf"\b{re.escape(a.category)}\b", spoken, text, flags=re.IGNORECASE)
