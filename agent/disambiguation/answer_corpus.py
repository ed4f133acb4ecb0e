"""The labelled answer corpus and its scoring: how well answers are understood, as the robot acts on them.

Why: an answer understood wrongly is an object picked against the person's word. The corpus
(``data/answers/corpus/author_*.yaml``, one file per writer) holds answers people give, each with
the question it answers and what the person meant. Scoring feeds each answer to
:func:`agent.disambiguation.intents.understand` with its question and turns the result into an
outcome with :func:`agent.disambiguation.evidence.weigh`, the dialogue's own step, on candidates
laid out left to right as the item lists them:

- **right**: the outcome is what was meant (the same candidates, or unsure / repeat / ask_again);
- **wrong**: the outcome leaves a candidate the person ruled out, or acts (leaves candidates) where
  the person was unsure, asked to repeat or contradicted themselves;
- **miss**: anything else, which costs a question but moves nothing.

The file format (shared with the other writers)::

    author: a
    notes: "how it was written"
    items:
      - id: a-001
        category: banana
        candidates: [banana_1, banana_2]   # left to right as the person sees them
        names_said: false                  # the robot said the instance names before
        question: "Is the banana to the left of the bowl?"
        about: [banana_1]                  # the honest answer is yes for these
        answer: "not the left one"
        meant: [banana_2]                  # or unsure | repeat | ask_again

An exclusions file (``exclusions.yaml``: ``{id: reason}``) names items left out of the scoring
because they are malformed or plainly mislabelled; the items' files are never edited.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from agent.disambiguation.channel import Question
from agent.disambiguation.evidence import Outcome, weigh
from agent.disambiguation.intents import understand
from agent.disambiguation.relations import Relation, SceneObject
from core.errors import BadInputError
from core.safe_yaml import load_yaml_file
from core.workspace import DEFAULT_USER_POSITION_M

__all__ = ["CORPUS_DIR", "CorpusError", "CorpusItem", "Score", "load_corpus", "load_exclusions", "outcome_of",
           "score"]

CORPUS_DIR = Path(__file__).resolve().parents[2] / "data" / "answers" / "corpus"
#: What ``meant`` may be instead of a list of candidates.
NOT_A_SET = ("unsure", "repeat", "ask_again")
_KEYS = {"id", "category", "candidates", "names_said", "question", "about", "answer", "meant"}
#: Where the person stands and how far apart the candidates lie for the scoring (metres): a row
#: across the person's view, far enough apart that a side or an ordinal is clear.
_USER_M = DEFAULT_USER_POSITION_M
_SPACING_M = 0.15
_QUESTION_RELATIONS = (
    (r"to the left of the ([a-z]+)", Relation.LEFT_OF), (r"to the right of the ([a-z]+)", Relation.RIGHT_OF),
    (r"in front of the ([a-z]+)", Relation.IN_FRONT_OF), (r"behind the ([a-z]+)", Relation.BEHIND),
    (r"(?:close to|next to|near) the ([a-z]+)", Relation.CLOSE_TO),
)


class CorpusError(BadInputError, ValueError):
    """A corpus file that is not in the format above; the message names the file and the item."""


@dataclass(frozen=True)
class CorpusItem:
    """One labelled answer; ``meant`` is a tuple of candidate names or one of :data:`NOT_A_SET`."""

    id: str
    author: str
    category: str
    candidates: tuple[str, ...]
    names_said: bool
    question: str
    about: tuple[str, ...]
    answer: str
    meant: tuple[str, ...] | str


def _names(value: object, where: str, field: str) -> tuple[str, ...]:
    if not isinstance(value, list) or not all(isinstance(v, str) and v for v in value):
        raise CorpusError(f"{where}: {field}: expected a list of candidate names, got {value!r}")
    return tuple(value)


def _item(raw: object, author: str, where: str) -> CorpusItem:
    if not isinstance(raw, dict):
        raise CorpusError(f"{where}: expected a mapping, got {type(raw).__name__}")
    missing, extra = _KEYS - set(raw), set(raw) - _KEYS
    if missing or extra:
        raise CorpusError(f"{where}: missing {sorted(missing)}, unknown {sorted(extra)}")
    for key in ("id", "category", "question", "answer"):
        if not isinstance(raw[key], str):
            raise CorpusError(f"{where}: {key}: expected text, got {raw[key]!r}")
    if not isinstance(raw["names_said"], bool):
        raise CorpusError(f"{where}: names_said: expected true or false, got {raw['names_said']!r}")
    candidates = _names(raw["candidates"], where, "candidates")
    about = _names(raw["about"], where, "about")
    meant_raw = raw["meant"]
    meant: tuple[str, ...] | str
    if not isinstance(meant_raw, list):
        if meant_raw not in NOT_A_SET:
            raise CorpusError(f"{where}: meant: expected candidates or one of {', '.join(NOT_A_SET)}, got {meant_raw!r}")
        meant = str(meant_raw)
    else:
        meant = _names(meant_raw, where, "meant")
    unknown = [n for n in (*about, *(meant if isinstance(meant, tuple) else ())) if n not in candidates]
    if len(candidates) < 2 or len(set(candidates)) != len(candidates) or unknown:
        raise CorpusError(f"{where}: candidates must be two or more distinct names holding about and meant"
                          + (f" (not among them: {', '.join(unknown)})" if unknown else ""))
    return CorpusItem(raw["id"], author, raw["category"], candidates, raw["names_said"], raw["question"], about,
                      raw["answer"], meant)


def load_corpus(paths: Iterable[Path] | None = None) -> list[CorpusItem]:
    """Every item of the given files (default: every ``author_*.yaml`` in :data:`CORPUS_DIR`)."""
    files = sorted(CORPUS_DIR.glob("author_*.yaml")) if paths is None else list(paths)
    items: list[CorpusItem] = []
    for path in files:
        data = load_yaml_file(path, "answer corpus", CorpusError)
        if not isinstance(data, dict) or not isinstance(data.get("items"), list) or not isinstance(data.get("author"), str):
            raise CorpusError(f"{path}: expected a mapping with 'author' and a list of 'items'")
        items += [_item(raw, data["author"], f"{path.name}: items[{i}]") for i, raw in enumerate(data["items"])]
    ids = [i.id for i in items]
    if len(set(ids)) != len(ids):
        raise CorpusError(f"item ids repeat: {sorted({i for i in ids if ids.count(i) > 1})}")
    return items


def load_exclusions(path: Path | None = None) -> dict[str, str]:
    """Item id -> why it is left out of the scoring (empty when there is no exclusions file)."""
    path = path or CORPUS_DIR / "exclusions.yaml"
    if not path.is_file():
        return {}
    data = load_yaml_file(path, "corpus exclusions", CorpusError)
    if data is None:
        return {}
    if not isinstance(data, dict) or not all(isinstance(k, str) and isinstance(v, str) for k, v in data.items()):
        raise CorpusError(f"{path}: expected a mapping of item id to reason")
    return dict(data)


def _question(item: CorpusItem) -> Question:
    relation, landmark = "", ""
    for pattern, rel in _QUESTION_RELATIONS:
        m = re.search(pattern, item.question.lower())
        if m:
            relation, landmark = rel.value, m.group(1)
            break
    return Question(item.question, item.category, item.about, item.candidates, relation, landmark, item.names_said)


def _scene(item: CorpusItem, question: Question) -> tuple[list[SceneObject], list[SceneObject]]:
    """The candidates in a row across the person's view, left to right as the item lists them, and
    what the question says of the scene: the candidates it asks about nearer or farther when it asks
    by distance, and its landmark where its relation puts it (beside the candidates it is about)."""
    n = len(item.candidates)
    # The person, across the table, looks toward the robot (-x): their right is +y, toward them is +x.
    ys = (np.arange(n) - (n - 1) / 2) * _SPACING_M
    xs = np.full(n, 0.45)
    about = np.array([c in item.about for c in item.candidates])
    text = item.question.lower()
    if re.search(r"\b(closer|closest) to you\b", text):
        xs[about] += _SPACING_M
    elif re.search(r"\b(farther|further|farthest|furthest) from you\b", text):
        xs[about] -= _SPACING_M
    others: list[SceneObject] = []
    lm = _landmark_position(question.relation, about, xs, ys)
    if question.landmark and lm is not None:
        others.append(SceneObject(question.landmark, question.landmark, np.array([*lm, 0.0])))
    cands = [SceneObject(name, item.category, np.array([x, y, 0.0])) for name, x, y in zip(item.candidates, xs, ys)]
    return cands, others


def _landmark_position(relation: str, about: np.ndarray, xs: np.ndarray, ys: np.ndarray) -> tuple[float, float] | None:
    """Where the question's landmark stands for its relation to hold of exactly the ``about`` candidates;
    None when no such place follows from a row (the candidates asked about not at one end of it)."""
    k = int(about.sum())
    half = _SPACING_M / 2
    if relation == Relation.LEFT_OF and about[:k].all():
        return 0.45, float(ys[k - 1] + half)
    if relation == Relation.RIGHT_OF and about[len(about) - k:].all():
        return 0.45, float(ys[len(about) - k] - half)
    if relation in (Relation.IN_FRONT_OF, Relation.BEHIND):
        xs[about] += _SPACING_M if relation == Relation.IN_FRONT_OF else -_SPACING_M
        return 0.45 + (half if relation == Relation.IN_FRONT_OF else -half), 0.0
    if relation == Relation.CLOSE_TO and k == 1:
        i = int(np.flatnonzero(about)[0])
        return 0.45 - 0.06, float(ys[i])
    return None


def outcome_of(item: CorpusItem) -> tuple[str, ...] | str:
    """What the robot does with the item's answer: the candidates left possible, or unsure/repeat/ask_again."""
    question = _question(item)
    candidates, others = _scene(item, question)
    evidence = weigh(understand(item.answer, question), question, candidates, _USER_M, others=others)
    if evidence.outcome is Outcome.POSSIBLE:
        return tuple(n for n in item.candidates if n in evidence.possible)
    if evidence.outcome is Outcome.NONE:
        return "unsure"
    return str(evidence.outcome.value)


@dataclass(frozen=True)
class Score:
    """Right, wrong and missed items of one part of the corpus, with the wrong and missed ones."""

    right: int
    wrong: tuple[tuple[CorpusItem, tuple[str, ...] | str], ...]
    missed: tuple[tuple[CorpusItem, tuple[str, ...] | str], ...]

    @property
    def total(self) -> int:
        return self.right + len(self.wrong) + len(self.missed)

    @property
    def right_rate(self) -> float:
        return self.right / self.total if self.total else 0.0


def score(items: Sequence[CorpusItem], exclusions: dict[str, str] | None = None) -> Score:
    """Score every item not excluded (see the module docstring for right, wrong and miss)."""
    right = 0
    wrong: list[tuple[CorpusItem, tuple[str, ...] | str]] = []
    missed: list[tuple[CorpusItem, tuple[str, ...] | str]] = []
    for item in items:
        if exclusions and item.id in exclusions:
            continue
        got = outcome_of(item)
        if isinstance(item.meant, tuple):
            if isinstance(got, tuple) and set(got) == set(item.meant):
                right += 1
            elif isinstance(got, tuple) and not set(got) <= set(item.meant):
                wrong.append((item, got))
            else:
                missed.append((item, got))
        elif got == item.meant:
            right += 1
        elif isinstance(got, tuple):
            wrong.append((item, got))
        else:
            missed.append((item, got))
    return Score(right, tuple(wrong), tuple(missed))
