"""A synthetic noise floor mixed into audio before PocketSphinx decodes it.

Why: synthesised speech (espeak-ng, flite) and zero-padded clips contain stretches of *digital
silence*, exact zeros that no microphone produces. PocketSphinx's front end takes the logarithm of
each filter-bank energy, so zeros give extreme cepstra that drag its running cepstral mean and its
silence and noise models far from anything in training; the first words after such a stretch are
then misheard or lost ("no" heard as the filler "oh"). A faint white noise at about -60 dBFS, the
room tone of a quiet room through a microphone, removes that without masking speech: pocketsphinx
heard more of both the espeak-ng recordings and the human Speech Commands answers, with no more
non-answers heard as yes/no (docs/speech-tuning.md; ``bench/bench_speech.py`` measures it). On
real microphone audio, whose own floor is louder, it changes little.

The noise is pseudo-random from a fixed seed per utterance, so a clip decodes the same way however
it is cut into chunks and however often it is decoded.
"""

from __future__ import annotations

import numpy as np

#: Level of the added noise floor, in dB relative to a full-scale 16-bit sample (RMS).
DEFAULT_NOISE_FLOOR_DBFS = -60.0


class NoiseFloor:
    """Adds white noise at ``level_dbfs`` to successive chunks of one utterance (``int16`` in, out)."""

    def __init__(self, level_dbfs: float = DEFAULT_NOISE_FLOOR_DBFS, seed: int = 0) -> None:
        if not -120.0 <= level_dbfs <= -20.0:
            raise ValueError(f"noise floor {level_dbfs} dBFS is outside -120..-20 dBFS")
        self._sigma = 32768.0 * 10.0 ** (level_dbfs / 20.0)
        self._rng = np.random.default_rng(seed)

    def __call__(self, chunk: np.ndarray) -> np.ndarray:
        noise = self._rng.normal(0.0, self._sigma, size=len(chunk))
        return np.clip(np.round(chunk.astype(np.float64) + noise), -32768, 32767).astype(np.int16)
