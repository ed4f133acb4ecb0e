"""How one utterance is decided from vosk's two passes (no model needed: vosk's JSON, as it returns it).

The rule (:func:`speech.recognizers.vosk_decision.decide`): the grammar's answer when it has one and
is sure enough; else an answer the free pass heard, homophones normalised, when its words are sure
enough; else nothing. Readings of one answer spelled with homophones pool their posterior.
"""

from __future__ import annotations

import numpy as np

from speech.recognizers.base import FREE_PASS, GRAMMAR_PASS, answer_in
from speech.recognizers.vosk_decision import (
    UNK,
    Grammar,
    VoskDecision,
    choose_hypothesis,
    decide,
    grammar_is_sure,
    needs_free_pass,
    rejection_posterior,
)

GRAMMAR = Grammar(entries=("yes", "no", "i don't know", "left", "the one on the left", "now", "go", "down", UNK),
                  phrases=frozenset({"yes", "no", "i don't know", "left", "the one on the left"}),
                  fillers=frozenset({"now", "go", "down"}))
SHIPPED = VoskDecision()  # the thresholds chosen on the tuning part
DECISION = VoskDecision(grammar_min_confidence=0.0, free_min_confidence=0.6)


def alternatives(*readings: tuple[str, float]) -> dict:
    """A grammar segment result: n-best readings with vosk's total scores (natural log)."""
    return {"alternatives": [{"text": text, "confidence": score} for text, score in readings]}


def free(*words: tuple[str, float]) -> dict:
    """A free-pass segment result with word posteriors (``SetWords``)."""
    return {"text": " ".join(w for w, _ in words), "result": [{"word": w, "conf": c} for w, c in words]}


def test_a_sure_grammar_answer_is_taken_and_says_so() -> None:
    got = decide([alternatives(("yes", 10.0), ("left", 2.0))], [free(("yes", 0.95))], GRAMMAR, DECISION, "m", 1.0)
    assert (got.text, got.decided_by, got.model) == ("yes", GRAMMAR_PASS, "m")
    assert got.confidence > 0.99
    assert [h.source for h in got.alternatives] == [GRAMMAR_PASS, GRAMMAR_PASS, FREE_PASS]


def test_homophones_pool_their_posterior_against_a_filler() -> None:
    # "now" alone outscores "no" and "know" separately, not together: a real person's "no".
    words, confidence = choose_hypothesis(
        [{"text": "now", "confidence": 0.0}, {"text": "know", "confidence": -0.6}, {"text": "no", "confidence": -0.6}],
        GRAMMAR)
    assert words == ["no"] and 0.5 < confidence < 0.6


def test_when_the_grammar_rejects_a_sure_free_answer_is_taken() -> None:
    # "go" with a rival "no": the grammar is not sure enough of its rejection to skip the free pass.
    got = decide([alternatives(("go", 5.0), ("no", 3.0))], [free(("oh", 0.5), ("know", 0.9))], GRAMMAR, DECISION)
    assert (got.text, got.decided_by) == ("no", FREE_PASS)
    assert got.confidence == 0.9  # the posterior of the answer's own words


def test_an_unsure_free_answer_is_not_taken_over_a_rejection() -> None:
    got = decide([alternatives(("go", 5.0), ("no", 3.0))], [free(("no", 0.4))], GRAMMAR, DECISION)
    assert got.text == "" and got.rejected and got.decided_by == ""
    assert any(h.source == FREE_PASS and h.answer == "no" for h in got.alternatives)  # shown, not taken


def test_free_words_that_only_resemble_an_answer_are_no_answer() -> None:
    got = decide([alternatives((UNK, 5.0))], [free(("go", 0.99))], GRAMMAR, DECISION)
    assert got.text == "" and got.rejected


def test_silence_is_nothing_and_not_a_rejection() -> None:
    got = decide([{"text": ""}], [{"text": ""}], GRAMMAR, DECISION)
    assert got.text == "" and not got.rejected and got.alternatives == ()


def test_answer_in_prefers_the_longest_phrase_and_keeps_i_dont_know() -> None:
    phrases = ["no", "i don't know", "yes", "the left one", "left"]
    assert answer_in("I don't know", phrases) == "i don't know"
    assert answer_in("oh know", phrases) == "no"
    assert answer_in("uh the left one please", phrases) == "the left one"
    assert answer_in("go on", phrases) == ""


def test_an_unsure_grammar_no_is_not_taken_when_the_free_pass_hears_another_word() -> None:
    # A real person's "down" (tuning part): the grammar's "no"/"know" pooled only a quarter of the
    # N-best against "don't"-like rivals; the free pass heard no answer. Nothing is taken.
    grammar = [alternatives(("don't", 0.0), ("know", -1.7), ("no", -1.7), ("down", -2.0))]
    assert not grammar_is_sure(grammar, GRAMMAR, SHIPPED)
    got = decide(grammar, [free(("down", 0.6))], GRAMMAR, SHIPPED)
    assert got.text == "" and got.rejected and got.decided_by == ""
    kept = decide(grammar, [free(("down", 0.6))], GRAMMAR, VoskDecision(0.4, 0.6, keep_unsure=True))
    assert kept.text == "no"  # keeping unsure answers would take it


def test_an_unsure_grammar_answer_defers_to_a_sure_free_answer() -> None:
    grammar = [alternatives(("now", 0.0), ("no", -0.4), ("go", -0.2))]
    got = decide(grammar, [free(("yes", 0.9))], GRAMMAR, SHIPPED)
    assert (got.text, got.decided_by) == ("yes", FREE_PASS)


def test_a_reading_no_phrase_allows_is_kept_with_its_posterior_for_understanding() -> None:
    grammar = [alternatives(("yes it in", 0.0), ("yes it then", -1.0))]  # a recombination of "yes it is"
    words, confidence = choose_hypothesis(grammar[0]["alternatives"], GRAMMAR)
    assert words == ["yes", "it", "in"] and 0.7 < confidence < 0.75
    by_posterior = VoskDecision(recombination_agreement=False)
    assert grammar_is_sure(grammar, GRAMMAR, by_posterior)
    unsure = [alternatives(("that", 0.0), ("yes it then", -0.01), ("what", -0.02))]
    assert not grammar_is_sure(unsure, GRAMMAR, by_posterior)


def test_a_recombination_is_taken_only_when_the_free_pass_heard_one_of_its_words() -> None:
    # "sure" out of "i'm not sure" for a real person's "sheila": the free pass heard "sheila".
    grammar = [alternatives(("i don't", 0.0))]  # a recombination: no phrase, sure by its posterior
    assert not grammar_is_sure(grammar, GRAMMAR, SHIPPED)  # so the free pass runs
    got = decide(grammar, [free(("sheila", 1.0))], GRAMMAR, SHIPPED)
    assert got.text == "" and got.rejected
    borne_out = decide(grammar, [free(("i", 0.7), ("don't", 0.9))], GRAMMAR, SHIPPED)
    assert (borne_out.text, borne_out.decided_by) == ("i don't", GRAMMAR_PASS)
    assert decide(grammar, [], GRAMMAR, SHIPPED).text == "i don't"  # no free pass (grammar alone): as before
    phrase = [alternatives(("yes", 0.0))]  # a phrase needs no agreement
    assert grammar_is_sure(phrase, GRAMMAR, SHIPPED)


def test_a_likelier_recombination_can_be_taken_over_an_unsure_phrase() -> None:
    readings = [{"text": "the left", "confidence": 0.0}, {"text": "left", "confidence": -1.6}]
    assert choose_hypothesis(readings, GRAMMAR)[0] == ["left"]  # shipped: the phrase, unsure (0.17)
    words, confidence = choose_hypothesis(readings, GRAMMAR, likelier_recombination=True)
    assert words == ["the", "left"] and 0.8 < confidence < 0.85


def test_the_free_veto_rejects_a_sure_answer_the_free_pass_heard_plainly_as_another_word() -> None:
    veto = VoskDecision(free_veto_confidence=0.95)
    nope = [alternatives(("no", 0.0))]
    assert not grammar_is_sure(nope, GRAMMAR, veto)  # every answer waits for the free pass
    assert decide(nope, [free(("follow", 1.0))], GRAMMAR, veto).text == ""
    assert decide(nope, [free(("follow", 0.9))], GRAMMAR, veto).text == "no"  # not plain enough
    assert decide(nope, [free(("know", 1.0))], GRAMMAR, veto).text == "no"  # the answer, spelled otherwise
    long = [alternatives(("the one on the left", 0.0))]
    assert decide(long, [free(("lieutenant", 1.0))], GRAMMAR, veto).text == "the one on the left"  # fewer words
    assert decide(nope, [free(("follow", 1.0))], GRAMMAR, SHIPPED).text == "no"  # shipped: no veto


def test_a_long_phrase_is_judged_per_word_so_its_many_rivals_do_not_make_it_unsure() -> None:
    # 0.3 for five words is about 0.79 a word; 0.3 for one word is unsure.
    rivals = [("the one on the left", 0.0), *((f"the one on the left {w}", np.log(0.7 / 0.3 / 6)) for w in "abcdef")]
    assert grammar_is_sure([alternatives(*rivals)], GRAMMAR, SHIPPED)
    assert not grammar_is_sure([alternatives(("yes", 0.0), ("no", -0.01), ("left", -0.02))], GRAMMAR, SHIPPED)


def test_a_sure_rejection_skips_the_free_pass_and_ignores_what_it_would_hear() -> None:
    # The free pass costs several times the grammar pass; a "go" the grammar's whole N-best reads as
    # fillers or [unk] does not get it, and a free-pass "no" (a real "learn" at 0.52) cannot win.
    sure_go = [alternatives(("go", 0.0), ("[unk]", -1.0), ("down go", -2.0))]
    assert rejection_posterior(sure_go, GRAMMAR) > 0.9999
    assert not needs_free_pass(sure_go, GRAMMAR, SHIPPED)
    assert decide(sure_go, [free(("no", 0.9))], GRAMMAR, SHIPPED).text == ""  # the in-step pass's, ignored
    always = VoskDecision(free_pass_max_rejection=None)
    assert needs_free_pass(sure_go, GRAMMAR, always)
    assert decide(sure_go, [free(("no", 0.9))], GRAMMAR, always).text == "no"
    # A rival answer in the N-best (here 12 %) keeps the free pass: the grammar is not that sure.
    unsure_go = [alternatives(("go", 2.0), ("no", 0.0))]
    assert 0.87 < rejection_posterior(unsure_go, GRAMMAR) < 0.89
    assert needs_free_pass(unsure_go, GRAMMAR, SHIPPED)
    assert decide(unsure_go, [free(("no", 0.9))], GRAMMAR, SHIPPED).text == "no"
    # Silence (no segment heard anything) counts as a sure rejection; a sure answer needs no free pass.
    assert rejection_posterior([{"alternatives": [{"text": "", "confidence": 0.0}]}], GRAMMAR) == 1.0
    assert not needs_free_pass([alternatives(("yes", 0.0))], GRAMMAR, SHIPPED)
