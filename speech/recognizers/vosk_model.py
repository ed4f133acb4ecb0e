"""Loading a vosk model so that its decoding repeats: Kaldi's dither, drawn from a seed per utterance.

Why: before computing its features Kaldi adds Gaussian noise to every sample (``--dither``, 1.0 by
default, in 16-bit sample units), so that digital silence still has a finite log energy. vosk draws
that noise from one generator per process, so the same clip decoded twice is heard differently:
a real person's "no" got a word posterior of 0.69 and then 0.59 in one process, enough to cross a
threshold. Whether a replayed WAV answer is taken then depended on what was decoded before it,
and a test or a tuning run could not be repeated.

So the model is loaded with its dither off (a temporary overlay of the model folder whose feature
config gets ``--dither=0``; vosk reads every file while it loads and keeps none open) and
:class:`SeededDither` adds the same amount of noise itself, from :data:`DITHER_SEED`, afresh for
each utterance: the same audio always decodes alike, and the features see the noise the model was
trained with.
"""

from __future__ import annotations

import logging
import re
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from speech.errors import RecognizerError
from speech.recognizers.base import as_pcm16

log = logging.getLogger(__name__)

#: Kaldi's own default (``FrameExtractionOptions::dither``), used when the model's config sets none.
KALDI_DEFAULT_DITHER = 1.0
#: Every utterance's noise starts from this seed, so an utterance never depends on the ones before it.
DITHER_SEED = 0
#: The feature configs vosk reads (MFCC for most models, filterbanks for some); each gets the dither off.
FEATURE_CONFIGS = ("mfcc.conf", "fbank.conf")

_DITHER_RE = re.compile(r"^--dither=(\S*)$")


@dataclass(frozen=True)
class LoadedVoskModel:
    """A vosk model loaded without Kaldi's dither, and the dither :class:`SeededDither` must add."""

    model: Any  #: ``vosk.Model`` (untyped)
    dither: float  #: noise scale in 16-bit sample units; 0.0 when the model's config turned it off


class SeededDither:
    """Kaldi's dither for one utterance: Gaussian noise of ``scale`` from a fixed seed.

    Fed chunk by chunk, it adds the same noise as to the whole recording at once, so a microphone's
    chunks and a file decode alike.
    """

    def __init__(self, scale: float, seed: int = DITHER_SEED) -> None:
        self.scale = float(scale)
        self._rng = np.random.default_rng(seed)

    def __call__(self, chunk: np.ndarray) -> bytes:
        """``chunk`` (mono int16) with this utterance's next samples of noise, as the PCM bytes vosk takes."""
        pcm = as_pcm16(chunk)  # validates it, and is the answer when there is no noise to add
        if not self.scale or not len(chunk):
            return pcm
        noisy = np.asarray(chunk, dtype=np.float64) + self._rng.standard_normal(len(chunk)) * self.scale
        return np.clip(np.rint(noisy), -32768, 32767).astype("<i2").tobytes()


def dither_of(config_text: str) -> float:
    """The ``--dither`` a Kaldi feature config sets (its last one wins, as in Kaldi), or Kaldi's default."""
    value = KALDI_DEFAULT_DITHER
    for line in config_text.splitlines():
        match = _DITHER_RE.match(line.split("#", 1)[0].strip())
        if match:
            try:
                value = float(match.group(1))
            except ValueError:
                raise RecognizerError(f"the model's feature config sets --dither={match.group(1)!r}, not a number") \
                    from None
    if not np.isfinite(value) or value < 0:
        raise RecognizerError(f"the model's feature config sets --dither={value}, not a non-negative number")
    return value


def load_without_dither(model_path: Path) -> LoadedVoskModel:
    """Load the vosk model at ``model_path`` with Kaldi's dither off; the folder itself is not touched."""
    import vosk

    if not model_path.is_dir():
        raise RecognizerError(f"vosk could not load the model at {model_path}: no such folder")
    conf = model_path / "conf"
    configs = [conf / name for name in FEATURE_CONFIGS if (conf / name).is_file()]
    if not configs:  # no config to set the dither in: vosk's own (unrepeatable) dither stays
        log.warning("vosk model at %s has no %s: its decoding will not repeat exactly", model_path,
                    " or ".join(FEATURE_CONFIGS))
        return LoadedVoskModel(vosk.Model(str(model_path)), 0.0)
    try:
        dither = dither_of(configs[0].read_text(encoding="utf-8"))
    except RecognizerError as exc:
        raise RecognizerError(f"vosk could not load the model at {model_path}: {exc}") from None
    with tempfile.TemporaryDirectory(prefix="clarify-bt-vosk-") as tmp:
        overlay = Path(tmp)
        for entry in model_path.iterdir():
            if entry.name != "conf":
                (overlay / entry.name).symlink_to(entry.resolve())
        (overlay / "conf").mkdir()
        for entry in conf.iterdir():
            if entry.name in FEATURE_CONFIGS:
                text = entry.read_text(encoding="utf-8")
                (overlay / "conf" / entry.name).write_text(f"{text.rstrip()}\n--dither=0\n", encoding="utf-8")
            else:
                (overlay / "conf" / entry.name).symlink_to(entry.resolve())
        model = vosk.Model(str(overlay))
    return LoadedVoskModel(model, dither)


__all__ = ["DITHER_SEED", "KALDI_DEFAULT_DITHER", "LoadedVoskModel", "SeededDither", "dither_of",
           "load_without_dither"]
