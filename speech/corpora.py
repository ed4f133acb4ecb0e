"""The voices speech is tuned and measured on, and which part of them is for tuning.

Why one place: a threshold, a grammar or a word list chosen on the clips it is then measured on
says nothing about the next person. The benchmark, the tests and anyone who tunes read the parts
from here, so they cannot drift apart. The rules:

* **Real people** (the Speech Commands clips in ``../shared/datasets``) are split *by speaker*,
  never by clip: a speaker's part is the parity of the SHA-256 of their id, so the split is stable,
  needs no list, and puts 34 of the dev set's 62 people (106 answers, 121 non-answers) in the
  tuning part. Every clip of a tuning speaker is tuning material, in whichever data set it lies
  (five people of ``speech-commands-sample`` also speak in the dev set; four of them, 15 clips,
  are tuning speakers). The rest of ``speech-commands-sample`` (other people) is held out.
  Background-noise clips have no speaker; they are split by the hash of their file name (9 of
  the dev set's 20 are tuning). In all: tuning 111 answers and 140 non-answers, held out 138
  answers and 216 non-answers.
* **Synthetic voices** are split by *family*: espeak-ng (the product's own voice) and flite are
  for tuning, festival is held out whole (its diphone and HTS voices are built from recorded
  people, unlike espeak-ng's formant synthesis). The committed festival clips in ``recordings/``
  are those held-out voices.

A clip's ``expected`` intents are the answers that count as right: a bare "right" to "Is the
banana to the left of the bowl?" may be the side or an agreement, so both count. A clip with no
expected intent is a *non-answer* ("go", "on", other words, noise): it must not come out as yes or
no.
"""

from __future__ import annotations

import csv
import hashlib
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

TUNING = "tuning"
HELD_OUT = "held-out"
PARTS = (TUNING, HELD_OUT)

#: Synthesiser families: tuned on, and held out whole.
TUNING_FAMILIES = ("espeak-ng", "flite")
HELD_OUT_FAMILIES = ("festival",)

#: Speech Commands words that answer "Is the banana to the left of the bowl?", and how.
ANSWER_WORDS: dict[str, tuple[str, ...]] = {
    "yes": ("yes",), "no": ("no",), "left": ("left",), "right": ("right", "yes"),
}

#: The data set folders beside the checkout (``../shared/datasets``).
DEV_SET = "speech-commands-dev"
SAMPLE_SET = "speech-commands-sample"


@dataclass(frozen=True)
class Clip:
    """One recording with what it should be understood as."""

    path: Path
    family: str  #: "people", or the synthesiser: "espeak-ng", "flite", "festival"
    voice: str  #: the speaker's id (people) or the synthesiser's voice
    text: str  #: what was said ("" for noise)
    expected: tuple[str, ...]  #: intents that count as right; empty for a non-answer
    part: str  #: TUNING or HELD_OUT
    source: str = ""  #: data set or "recordings"

    @property
    def is_answer(self) -> bool:
        return bool(self.expected)


def speaker_part(speaker: str) -> str:
    """The part a real person belongs to (stable: the parity of the SHA-256 of their id)."""
    return TUNING if int(hashlib.sha256(speaker.encode()).hexdigest(), 16) % 2 == 0 else HELD_OUT


def family_part(family: str) -> str:
    """The part a synthesiser family belongs to (festival is held out whole)."""
    return HELD_OUT if family in HELD_OUT_FAMILIES else TUNING


def _word_clip(path: Path, word: str, speaker: str, source: str, part: str) -> Clip:
    return Clip(path=path, family="people", voice=speaker, text=word if word != "silence" else "",
                expected=ANSWER_WORDS.get(word, ()), part=part, source=source)


def people_clips(datasets_dir: Path) -> list[Clip]:
    """Every real person's clip of the two Speech Commands sets under ``datasets_dir`` (absent: none)."""
    clips: list[Clip] = []
    tuning_speakers: set[str] = set()
    dev = datasets_dir / DEV_SET
    if (dev / "manifest.csv").is_file():
        with open(dev / "manifest.csv", encoding="utf-8") as handle:
            for row in csv.DictReader(handle):
                word, speaker = row["word"] or "silence", row["speaker"]
                part = speaker_part(speaker or row["file"])
                if speaker and part == TUNING:
                    tuning_speakers.add(speaker)
                clips.append(_word_clip(dev / row["file"], word, speaker, DEV_SET, part))
    sample = datasets_dir / SAMPLE_SET
    if sample.is_dir():  # other people: held out, but for the few who are tuning speakers of the dev set
        for path in sorted(sample.glob("*/*.wav")):
            speaker = path.name.split("_")[0]
            part = TUNING if speaker in tuning_speakers else HELD_OUT
            clips.append(_word_clip(path, path.parent.name, speaker, SAMPLE_SET, part))
    return clips


def synthesiser_family(voice: str) -> str:
    """The family of a recordings manifest ``voice`` ("flite/kal" → flite, "en-gb" → espeak-ng)."""
    head = voice.split("/")[0]
    return head if head in ("flite", "festival") else "espeak-ng"


def recorded_clips(recordings_dir: Path, conditions: Iterable[str] = ("clean",)) -> list[Clip]:
    """The committed synthetic clips of ``conditions``, each in its family's part."""
    wanted = set(conditions)
    clips = []
    with open(recordings_dir / "manifest.csv", encoding="utf-8") as handle:
        for row in csv.DictReader(handle):
            if row["condition"] not in wanted:
                continue
            family = synthesiser_family(row["voice"]) if row["voice"] else "noise"
            expected = (row["intent"],) if row["intent"] != "none" else ()
            clips.append(Clip(path=recordings_dir / row["file"], family=family, voice=row["voice"],
                              text=row["text"], expected=expected,
                              part=family_part(family), source="recordings"))
    return clips
