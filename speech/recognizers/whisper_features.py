"""Whisper's input: the 80-band log-mel spectrogram of a 16 kHz window, in numpy.

Why not ``transformers.WhisperFeatureExtractor``: importing it imports torch, 2.2 s before the
first answer can be decoded, in a path that otherwise needs neither. This is the same recipe
(OpenAI's): the audio zero-padded to the window, a centred STFT (400-sample periodic Hann window,
hop 160, reflect padding), power spectrum, Slaney mel filters up to 8 kHz, log10 floored at 1e-10,
clamped to 8 below its maximum, scaled to (x + 4) / 4, and the last frame dropped. A test checks
it against ``WhisperFeatureExtractor`` (tests/speech/test_second_opinion.py).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

SAMPLE_RATE_HZ = 16000
N_FFT = 400
HOP = 160
N_MELS = 80


def _hz_to_mel(hz: np.ndarray) -> np.ndarray:
    """Slaney's mel scale: linear to 1 kHz, logarithmic above."""
    hz = np.asarray(hz, dtype=np.float64)
    mel = hz / (200.0 / 3.0)
    log_step = np.log(6.4) / 27.0
    return np.where(hz >= 1000.0, 15.0 + np.log(np.maximum(hz, 1e-10) / 1000.0) / log_step, mel)


def _mel_to_hz(mel: np.ndarray) -> np.ndarray:
    mel = np.asarray(mel, dtype=np.float64)
    log_step = np.log(6.4) / 27.0
    return np.where(mel >= 15.0, 1000.0 * np.exp(log_step * (mel - 15.0)), mel * (200.0 / 3.0))


@lru_cache(maxsize=1)
def mel_filters() -> np.ndarray:
    """(N_MELS, N_FFT // 2 + 1) triangular filters, Slaney-normalised (equal area)."""
    fft_freqs = np.linspace(0, SAMPLE_RATE_HZ // 2, N_FFT // 2 + 1)
    edges = _mel_to_hz(np.linspace(_hz_to_mel(np.array(0.0)), _hz_to_mel(np.array(8000.0)), N_MELS + 2))
    widths = np.diff(edges)
    slopes = edges[None, :] - fft_freqs[:, None]
    down = -slopes[:, :-2] / widths[:-1]
    up = slopes[:, 2:] / widths[1:]
    filters = np.maximum(0.0, np.minimum(down, up))
    filters *= 2.0 / (edges[2:N_MELS + 2] - edges[:N_MELS])
    return filters.T


@lru_cache(maxsize=1)
def _window() -> np.ndarray:
    return 0.5 - 0.5 * np.cos(2.0 * np.pi * np.arange(N_FFT) / N_FFT)  # periodic Hann


def log_mel(samples: np.ndarray, seconds: int) -> np.ndarray:
    """(1, N_MELS, seconds * 100) float32 features of ``samples`` (float, -1..1) in a window of ``seconds``."""
    length = seconds * SAMPLE_RATE_HZ
    audio = np.zeros(length, dtype=np.float64)
    clip = np.asarray(samples, dtype=np.float64)[:length]
    audio[:len(clip)] = clip
    padded = np.pad(audio, N_FFT // 2, mode="reflect")
    frames = 1 + (len(padded) - N_FFT) // HOP
    index = np.arange(N_FFT)[None, :] + HOP * np.arange(frames)[:, None]
    spectrum = np.abs(np.fft.rfft(padded[index] * _window(), axis=1)) ** 2
    mel = mel_filters() @ spectrum.T
    log_spec = np.log10(np.maximum(mel, 1e-10))[:, :-1]
    log_spec = np.maximum(log_spec, log_spec.max() - 8.0)
    return ((log_spec + 4.0) / 4.0).astype(np.float32)[None, :, :]
