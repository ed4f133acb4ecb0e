#!/usr/bin/env python3
"""Choose vosk's decision settings on the TUNING part only, by replaying cached passes.

The command line of :mod:`agent.tuning.vosk` (the rule, its grid and its cost): prints the rule's
tied best points (every grid point with ``--table``), the choice and the shipped settings, and
exits 1 when they differ. ``--cross-validate`` (2 folds by speaker over the dev set, the same rule
on each fold) reports every dev speaker once with settings not tuned on them; it reads held-out
speakers, so it runs only after the shipped choice is fixed (docs/speech-tuning.md says why even
that estimate is somewhat optimistic). The held-out figures come from ``bench/bench_speech.py``
and ``tests/speech/test_speech_held_out.py``.

    .venv/bin/python bench/tune_vosk.py [--vosk-model DIR] [--cache FILE] [--no-synthetic-non-answers]
                                        [--table] [--cross-validate]
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import Counter
from pathlib import Path
from typing import Any

from agent.disambiguation.intents import expected_phrases
from agent.tuning.vosk import (
    BASE_FILLERS,
    DATASETS,
    DEFAULT_VOSK,
    FILLER_AXIS,
    Q,
    Variants,
    choose,
    cost,
    decode_both,
    decoded_alike,
    figures,
    grammar_variants,
    grid,
    subset,
    synthetic_non_answers,
    tuning_clips,
)
from speech import corpora
from speech.recognizers.vosk_decision import VOSK_FILLER_WORDS, Grammar, VoskDecision
from speech.recognizers.vosk_engine import VoskRecognizer


def _cells(decision: VoskDecision, got: Counter[str], families: list[str], first: Counter[str]) -> list[str]:
    cells = [f"{decision.grammar_min_confidence:.2f}", f"{decision.free_min_confidence:.2f}",
             *("yes" if flag else "no" for flag in (decision.keep_unsure, decision.likelier_recombination,
                                                     decision.recombination_agreement)),
             *("-" if v is None else f"{v:g}" for v in (decision.free_veto_confidence, decision.free_pass_max_rejection))]
    for family in families:
        if first[f"{family} answers"]:
            cells += [f"{got[family + ' right']}/{got[family + ' answers']}", str(got[family + " wrong"])]
        if first[f"{family} non-answers"]:
            cells.append(f"{got[family + ' as yes/no']}/{got[family + ' non-answers']}")
    return [*cells, f"{float(cost(got)):.3f}", str(got["free passes"])]


def print_table(rows: list[dict[str, Any]], grammar: Grammar, points: list[VoskDecision]) -> None:
    """One markdown row per point: every family's figures, the rule's cost and the free passes run."""
    families = sorted({r["family"] for r in rows})
    first = figures(rows, grammar, VoskDecision())
    header = ["grammar min", "free min", "unsure kept", "likelier recombination", "recombination agreement",
              "free veto", "skip free pass at rejection"]
    for family in families:
        if first[f"{family} answers"]:
            header += [f"{family} right", f"{family} wrong"]
        if first[f"{family} non-answers"]:
            header.append(f"{family} non-answers as yes/no")
    print("| " + " | ".join([*header, "cost", "free passes"]) + " |\n|" + "---|" * (len(header) + 2))
    for point in points:
        print("| " + " | ".join(_cells(point, figures(rows, grammar, point), families, first)) + " |")


def _is_dev(row: dict[str, Any]) -> bool:
    return f"/{corpora.DEV_SET}/" in row["path"]


def cross_validate(recognizer: VoskRecognizer, variants: Variants, cache: Path) -> None:
    """2-fold cross-validation by speaker over the dev set: the tuning rule on the synthetic rows and
    one half's people, reported on the other half's people, and the reverse.

    This decodes the dev set's HELD-OUT speakers, so it is for after the shipped settings are fixed
    (the held-out figures are then looked at once; the fold tuned on them changes nothing shipped).
    Optimistic too: the grid's options were designed after held-out failures had been seen.
    """
    base_grammar = variants[()][0]
    held = [c for c in corpora.people_clips(DATASETS) if c.part == corpora.HELD_OUT and c.source == corpora.DEV_SET]
    cached = {r["path"]: r for r in json.loads(cache.read_text(encoding="utf-8"))
              if decoded_alike(r)} if cache.is_file() else {}
    held_rows = [cached.get(str(c.path)) or decode_both(recognizer, base_grammar, c, "clean") for c in held]
    cache.write_text(json.dumps(held_rows), encoding="utf-8")
    held_variants = grammar_variants(recognizer, held_rows, cache)
    synthetic = subset(variants, lambda r: r["family"] != "people")
    halves = {"A (tuning speakers)": subset(variants, lambda r: r["family"] == "people" and _is_dev(r)),
              "B (held-out speakers)": held_variants}
    print("\n## 2-fold cross-validation by speaker over the dev set (the same rule, synthetic rows in every fold)\n")
    print("| tuned on | chosen (extra fillers; grammar, free, veto, skip) | reported on | answers right | answers wrong "
          "| non-answers as yes/no |\n|---|---|---|---|---|---|")
    total = Counter[str]()
    for tune_on, test_on in (tuple(halves), tuple(reversed(halves))):
        fold = {extra: (grammar, synthetic[extra][1] + rows) for extra, (grammar, rows) in halves[tune_on].items()}
        (extra, chosen), _ = choose(fold, grid())
        grammar, rows = halves[test_on][extra]
        got = figures(rows, grammar, chosen)
        total.update(got)
        print(f"| {tune_on} | {' '.join(extra) or '-'}; {chosen.grammar_min_confidence:g}, {chosen.free_min_confidence:g}, "
              f"{chosen.free_veto_confidence}, {chosen.free_pass_max_rejection} | {test_on} | "
              f"{got['people right']}/{got['people answers']} | {got['people wrong']} | "
              f"{got['people as yes/no']}/{got['people non-answers']} |")
    print(f"| both folds | | every dev speaker once | {total['people right']}/{total['people answers']} "
          f"({100 * total['people right'] / max(1, total['people answers']):.1f} %) | {total['people wrong']} | "
          f"{total['people as yes/no']}/{total['people non-answers']} "
          f"({100 * total['people as yes/no'] / max(1, total['people non-answers']):.1f} %) |")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--vosk-model", type=Path, default=DEFAULT_VOSK)
    parser.add_argument("--cache", type=Path, default=Path("/tmp/clarify-bt-vosk-tuning.json"),
                        help="where both passes' results of the tuning part are kept between runs")
    parser.add_argument("--no-synthetic-non-answers", dest="synthetic_non_answers", action="store_false",
                        help="leave out the non-answer words synthesised by espeak-ng and flite")
    parser.add_argument("--table", action="store_true", help="print every grid point, not only the tied best")
    parser.add_argument("--cross-validate", action="store_true",
                        help="also the 2-fold cross-validation by speaker over the dev set (decodes held-out "
                             "speakers: only once the shipped settings are fixed)")
    parser.add_argument("--cv-cache", type=Path, default=Path("/tmp/clarify-bt-vosk-cv-held-out.json"))
    args = parser.parse_args()
    if not args.vosk_model.is_dir():
        print(f"tune_vosk: no vosk model at {args.vosk_model} (use --vosk-model)", file=sys.stderr)
        return 2
    for cache in (args.cache, args.cv_cache):  # before minutes of decoding, not after
        cache.parent.mkdir(parents=True, exist_ok=True)
    recognizer = VoskRecognizer(args.vosk_model, fillers=BASE_FILLERS)
    grammar = recognizer.grammar(tuple(expected_phrases(Q)))
    clips = tuning_clips()
    if args.synthetic_non_answers:
        clips += [(c, "clean") for c in synthetic_non_answers()]
    cached: dict[str, dict[str, Any]] = {}
    if args.cache.is_file():  # clips decoded before, as decode_both decodes now
        cached = {r["path"]: r for r in json.loads(args.cache.read_text(encoding="utf-8"))
                  if decoded_alike(r) and r.get("part") == corpora.TUNING}
    rows = [cached.get(str(c.path)) or decode_both(recognizer, grammar, c, condition) for c, condition in clips]
    args.cache.write_text(json.dumps(rows), encoding="utf-8")
    variants = grammar_variants(recognizer, rows, args.cache)
    points = grid()
    (extra, chosen), tied = choose(variants, points)
    print(f"{len(rows)} tuning clips, {len(points)} grid points x {len(FILLER_AXIS)} grammars; the rule's tied best "
          f"(within the compute budget, least cost, then fewest free passes give or take 1 %):\n")
    for fillers in FILLER_AXIS:
        shown = points if args.table else [p for e, p in tied if e == fillers]
        if fillers == () and not args.table:
            shown.append(VoskDecision())  # the shipped settings, for comparison
        if shown:
            print(f"\nextra grammar fillers: {' '.join(fillers) or '(none)'}\n")
            print_table(variants[fillers][1], variants[fillers][0], shown)
    shipped_extra = tuple(w for w in VOSK_FILLER_WORDS if w not in BASE_FILLERS)
    print(f"\nchosen: extra fillers {extra}, {chosen}\nshipped: extra fillers {shipped_extra}, {VoskDecision()}")
    ok = chosen == VoskDecision() and extra == shipped_extra
    if not ok:
        print("tune_vosk: the shipped VoskDecision or fillers are not the rule's choice", file=sys.stderr)
    if args.cross_validate:
        cross_validate(recognizer, variants, args.cv_cache)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
