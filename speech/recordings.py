"""What recordings/ is made of: the answer phrases, the synthetic voices and the clips' padding.

Why a module: ``scripts/make_recordings.py`` makes the committed clips from these, and the speech
tests and ``bench/bench_speech.py`` synthesise the same phrases in the same voices afresh (to
measure every voice, not only the committed clips); one list keeps them the same phrases.
"""

from __future__ import annotations

import numpy as np

from speech.wav import SAMPLE_RATE_HZ

#: (text, intent) — the answers a person gives to "Is the banana to the left of the bowl?"
PHRASES: tuple[tuple[str, str], ...] = (
    ("yes", "yes"),
    ("yeah", "yes"),
    ("yes it is", "yes"),
    ("correct", "yes"),
    ("no", "no"),
    ("nope", "no"),
    ("no it isn't", "no"),
    ("no, the other one", "other"),
    ("the other one", "other"),
    ("the left one", "left"),
    ("the one on the left", "left"),
    ("the right one", "right"),
    ("the one on the right", "right"),
    ("I don't know", "unknown"),
    ("I'm not sure", "unknown"),
    ("say that again", "repeat"),
    ("repeat please", "repeat"),
    ("pardon", "repeat"),
)

#: (espeak-ng voice, words per minute); each phrase is spoken by two of them, in rotation.
VOICES: tuple[tuple[str, int], ...] = (
    ("gmw/en-us", 160),
    ("en-gb", 175),
    ("en-gb-x-rp", 140),
    ("en-us+f3", 190),
    ("en-gb-scotland", 150),
    ("en-us+m3", 220),
    ("en-029", 165),
    ("en-us+f5", 130),
)

#: flite voices, one per phrase in rotation (kal is flite's 8 kHz diphone voice, the others
#: clustergen voices of the CMU ARCTIC speakers).
FLITE_VOICES: tuple[str, ...] = ("kal", "slt", "rms", "awb")
#: festival voices held out from all tuning (``speech.corpora``): every phrase in each. Debian
#: packages festvox-kallpc16k, festvox-kdlpc16k and festvox-us-slt-hts.
HELD_OUT_FESTIVAL_VOICES: tuple[str, ...] = ("kal_diphone", "ked_diphone", "cmu_us_slt_arctic_hts")

#: The signal-to-noise ratios of the noisy clips, decibels.
NOISY_SNR_DB = (20.0, 10.0)
#: Seconds of digital silence before and after every clip's speech.
LEAD_S, TAIL_S = 0.3, 0.4


def slug(text: str) -> str:
    """A phrase as a file name's part: "no, the other one" -> "no-the-other-one"."""
    return "".join(c if c.isalnum() else "-" for c in text.lower()).strip("-").replace("--", "-")


def mix_at_snr(speech: np.ndarray, snr_db: float, rng: np.random.Generator) -> np.ndarray:
    """Add white noise so that speech power / noise power = ``snr_db`` (power over voiced samples)."""
    x = speech.astype(np.float64)
    voiced = x[np.abs(x) > 0.02 * np.abs(x).max()]
    p_speech = float(np.mean(voiced**2))
    noise = rng.normal(0.0, np.sqrt(p_speech / 10 ** (snr_db / 10.0)), size=len(x))
    return np.clip(np.round(x + noise), -32768, 32767).astype(np.int16)


def pad(audio: np.ndarray) -> np.ndarray:
    """A clip with its lead-in and trailing digital silence (:data:`LEAD_S`, :data:`TAIL_S`)."""
    return np.concatenate([np.zeros(int(LEAD_S * SAMPLE_RATE_HZ), np.int16), audio,
                           np.zeros(int(TAIL_S * SAMPLE_RATE_HZ), np.int16)])
