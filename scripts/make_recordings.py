#!/usr/bin/env python3
"""Generate recordings/: the spoken answers the tests replay, with recordings/manifest.csv.

Why generated: the clips must be reproducible (same espeak-ng, same seed → same files) and small.
Every answer intent is spoken in several phrasings, by several espeak-ng voices and speeds
(through pyttsx3, the synthesiser the product uses); some are mixed with white noise at 20 and
10 dB SNR; and there are clips of silence and of noise alone, which must be heard as nothing. Then every
phrase once more from the other offline synthesisers Debian ships, whose voices are built from
recorded human speech and so sound unlike espeak-ng's formant synthesis: flite 2.2 (voices kal,
slt, rms, awb in rotation; a few of them with noise too) and festival 2.5 (``text2wave``), every
phrase in each of three voices (kal_diphone, ked_diphone, cmu_us_slt_arctic_hts): the synthetic
family no setting is tuned on (``speech.corpora``; ``--festival-only`` remakes just those). Both
only make the clips (``apt-get install flite festival festvox-kdlpc16k festvox-us-slt-hts``); the tests replay the committed WAVs. All clips are 16 kHz mono 16-bit (flite's 8 kHz
kal resampled) with 0.3 s of lead-in and 0.4 s of trailing digital silence.

    .venv/bin/python scripts/make_recordings.py [--out recordings] [--seed 7] [--festival-only]
"""

from __future__ import annotations

import argparse
import asyncio
import csv
import io
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Callable

import numpy as np


from core.atomic_io import atomic_write_text
from speech.tts import Pyttsx3Speaker
from speech.recordings import (
    FLITE_VOICES,
    HELD_OUT_FESTIVAL_VOICES,
    NOISY_SNR_DB,
    PHRASES,
    VOICES,
    mix_at_snr,
    pad,
    slug,
)
from speech.wav import SAMPLE_RATE_HZ, read_wav_info, to_mono16k, write_wav

async def make(out: Path, seed: int) -> list[dict[str, str]]:
    rng = np.random.default_rng(seed)
    rows: list[dict[str, str]] = []
    speakers: dict[tuple[str, int], Pyttsx3Speaker] = {}

    async def speak(text: str, voice: str, rate: int) -> np.ndarray:
        key = (voice, rate)
        if key not in speakers:
            speakers[key] = Pyttsx3Speaker(voice, rate)
        return pad((await speakers[key].synthesize(text)).audio)

    def keep(name: str, audio: np.ndarray, text: str, intent: str, voice: str, rate: str, condition: str,
             snr: str, how: str) -> None:
        write_wav(out / name, audio)
        rows.append({"file": name, "text": text, "intent": intent, "voice": voice, "rate_wpm": rate,
                     "condition": condition, "snr_db": snr, "made_by": how})

    for i, (text, intent) in enumerate(PHRASES):
        for k in range(2):
            voice, rate = VOICES[(2 * i + k) % len(VOICES)]
            audio = await speak(text, voice, rate)
            name = f"clean/{slug(text)}__{slug(voice)}-{rate}.wav"
            keep(name, audio, text, intent, voice, str(rate), "clean", "",
                 f"pyttsx3 {voice} {rate} wpm")
            if k == 0 and i % 2 == 0:  # every other phrase, first voice: noisy copies
                for snr in NOISY_SNR_DB:
                    noisy = mix_at_snr(audio, snr, rng)
                    keep(f"noisy/{slug(text)}__{slug(voice)}-{rate}__snr{int(snr)}.wav", noisy, text, intent,
                         voice, str(rate), "noisy", f"{snr:g}", f"pyttsx3 {voice} {rate} wpm + white noise seed {seed}")
    for seconds in (1.0, 2.5):
        keep(f"none/silence-{seconds:g}s.wav", np.zeros(int(seconds * SAMPLE_RATE_HZ), np.int16), "", "none",
             "", "", "silence", "", "digital silence")
    for level_dbfs in (-50.0, -35.0, -25.0):
        amp = 32768.0 * 10 ** (level_dbfs / 20.0)
        noise = np.clip(np.round(rng.normal(0.0, amp, size=2 * SAMPLE_RATE_HZ)), -32768, 32767).astype(np.int16)
        keep(f"none/white-noise-{int(-level_dbfs)}dbfs.wav", noise, "", "none", "", "", "noise", "",
             f"white noise {level_dbfs:g} dBFS seed {seed}")
    for speaker in speakers.values():
        await speaker.close()
    other_synthesisers(keep, seed + 1)
    return rows


def _synthesised(command: list[str], text: str | None = None) -> np.ndarray:
    """Run a synthesiser that writes a WAV file (its path replaces ``{out}``), as 16 kHz int16."""
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "say.wav"
        args = [str(path) if a == "{out}" else a for a in command]
        subprocess.run(args, input=text.encode() if text is not None else None, check=True,
                       capture_output=True, timeout=60)
        samples, rate, _ = read_wav_info(path)
        return pad(to_mono16k(samples, rate))


def other_synthesisers(keep: Callable[..., None], seed: int) -> None:
    """flite and festival clips, handed to ``keep`` (after the espeak-ng ones, with their own noise
    generator, so that the espeak-ng files stay byte for byte what they were)."""
    missing = [tool for tool in ("flite", "text2wave") if shutil.which(tool) is None]
    if missing:
        raise SystemExit(f"make_recordings: {', '.join(missing)} not found; apt-get install -y flite festival")
    rng = np.random.default_rng(seed)
    for i, (text, intent) in enumerate(PHRASES):
        voice = FLITE_VOICES[i % len(FLITE_VOICES)]
        audio = _synthesised(["flite", "-voice", voice, "-t", text, "-o", "{out}"])
        how = f"flite 2.2 -voice {voice}, resampled to 16 kHz"
        name = f"clean/{slug(text)}__flite-{voice}.wav"
        keep(name, audio, text, intent, f"flite/{voice}", "", "clean", "", how)
        if i % 3 == 0:
            for snr in NOISY_SNR_DB:
                keep(f"noisy/{slug(text)}__flite-{voice}__snr{int(snr)}.wav", mix_at_snr(audio, snr, rng), text,
                     intent, f"flite/{voice}", "", "noisy", f"{snr:g}", f"{how} + white noise seed {seed}")
    festival_clips(keep)


def festival_clips(keep: Callable[..., None]) -> None:
    """Every phrase in every held-out festival voice (deterministic: the same files every run)."""
    if shutil.which("text2wave") is None:
        raise SystemExit("make_recordings: text2wave not found; apt-get install -y festival festvox-kallpc16k "
                         "festvox-kdlpc16k festvox-us-slt-hts")
    for voice in HELD_OUT_FESTIVAL_VOICES:
        for text, intent in PHRASES:
            audio = _synthesised(["text2wave", "-eval", f"(voice_{voice})", "-o", "{out}"], text)
            keep(f"clean/{slug(text)}__festival-{slug(voice)}.wav", audio, text, intent,
                 f"festival/{voice}", "", "clean", "", f"festival 2.5 text2wave voice {voice}")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path(__file__).resolve().parents[1] / "recordings")
    parser.add_argument("--seed", type=int, default=7)
    parser.add_argument("--festival-only", action="store_true",
                        help="(re)make only the held-out festival clips, keeping every other row of the manifest")
    args = parser.parse_args()
    if args.festival_only:
        with open(args.out / "manifest.csv", encoding="utf-8") as handle:
            rows = [r for r in csv.DictReader(handle) if not r["voice"].startswith("festival/")]
        new: list[dict[str, str]] = []

        def keep(name: str, audio: np.ndarray, text: str, intent: str, voice: str, rate: str, condition: str,
                 snr: str, how: str) -> None:
            write_wav(args.out / name, audio)
            new.append({"file": name, "text": text, "intent": intent, "voice": voice, "rate_wpm": rate,
                        "condition": condition, "snr_db": snr, "made_by": how})

        festival_clips(keep)
        rows += new
    else:
        rows = asyncio.run(make(args.out, args.seed))
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=list(rows[0]), lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    atomic_write_text(args.out / "manifest.csv", buf.getvalue())
    print(f"wrote {len(rows)} clips and {args.out / 'manifest.csv'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
