"""The labelled answer corpus: the understanding acts on no answer against the person's word, and
gets nearly all right; the corpus files are checked at the door."""

from __future__ import annotations

from pathlib import Path

import pytest

from agent.disambiguation.answer_corpus import CorpusError, load_corpus, load_exclusions, score

ITEM = """\
  - id: x-001
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "not the left one"
    meant: {meant}
"""


def test_no_answer_of_the_corpus_is_acted_on_wrongly_and_at_least_97_percent_are_right() -> None:
    items = load_corpus()
    exclusions = load_exclusions()
    assert len(items) - len(exclusions) >= 500
    s = score(items, exclusions)
    assert not s.wrong, [(i.id, i.answer, i.meant, got) for i, got in s.wrong]
    assert s.right_rate >= 0.97, [(i.id, i.answer, i.meant, got) for i, got in s.missed]


def test_every_author_writes_in_the_shared_format_with_unique_ids() -> None:
    items = load_corpus()
    assert {i.author for i in items} == {"a", "b", "c"}
    assert all(i.id.startswith(f"{i.author}-") for i in items)


def _write(tmp_path: Path, meant: str, head: str = "author: x\nnotes: test\nitems:\n") -> Path:
    path = tmp_path / "author_x.yaml"
    path.write_text(head + ITEM.format(meant=meant), encoding="utf-8")
    return path


def test_a_well_formed_item_scores_right(tmp_path: Path) -> None:
    s = score(load_corpus([_write(tmp_path, "[banana_2]")]))
    assert (s.right, len(s.wrong), len(s.missed)) == (1, 0, 0)


def test_acting_where_the_person_contradicted_themselves_is_wrong(tmp_path: Path) -> None:
    s = score(load_corpus([_write(tmp_path, "ask_again")]))
    assert len(s.wrong) == 1  # the answer is understood as banana_2, the label says do not act


def test_a_too_cautious_outcome_is_a_miss_not_wrong(tmp_path: Path) -> None:
    path = tmp_path / "author_x.yaml"
    path.write_text("author: x\nnotes: t\nitems:\n" + ITEM.format(meant="[banana_2]").replace(
        '"not the left one"', '"hmm, no idea"'), encoding="utf-8")
    s = score(load_corpus([path]))
    assert (s.right, len(s.wrong), len(s.missed)) == (0, 0, 1)


@pytest.mark.parametrize("meant, message", [
    ("[banana_3]", "not among them: banana_3"),
    ("perhaps", "expected candidates or one of unsure, repeat, ask_again"),
    ("7", "expected candidates"),
])
def test_a_malformed_item_is_one_line_naming_the_file_and_the_item(tmp_path: Path, meant: str, message: str) -> None:
    with pytest.raises(CorpusError) as info:
        load_corpus([_write(tmp_path, meant)])
    assert "author_x.yaml: items[0]" in str(info.value) and message in str(info.value)
    assert "\n" not in str(info.value)


def test_a_file_without_items_is_refused(tmp_path: Path) -> None:
    path = tmp_path / "author_x.yaml"
    path.write_text("author: x\nnotes: nothing\n", encoding="utf-8")
    with pytest.raises(CorpusError, match="a list of 'items'"):
        load_corpus([path])
