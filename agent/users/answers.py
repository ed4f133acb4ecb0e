"""The answers file (``--answers FILE``): one answer per line, text or the path of a WAV recording.

Why a reader of its own: the file is read before the run starts, so a missing file, a folder, a
FIFO, a binary file or a WAV line naming something unreadable is one line and exit 2 before the
simulator starts, not a crash or a hang in the middle of a dialogue. Plain code, no schema: every
line is text once the file is decoded, so a schema would check nothing the length check does not.

Rules: a regular UTF-8 text file of at most 1 MiB and :data:`MAX_ANSWERS` lines; blank lines are
silence, ``#`` starts a comment line; an answer is at most :data:`MAX_ANSWER_CHARS` characters; a
line ending in ``.wav`` is a recording (relative to the answers file's folder) of at most
:data:`MAX_ANSWER_S` seconds (from its header, before it is read), and it is decoded now
(:func:`speech.wav.read_wav_info`): an encoding the decoder cannot read or a NaN sample is refused
here, not in the middle of the run.
"""

from __future__ import annotations

import os
from pathlib import Path

from core.errors import BadInputError
from core.inputs import read_input_text

MAX_ANSWERS = 1000
MAX_ANSWER_CHARS = 200
#: The longest spoken answer (seconds): "yes, the one on the left" takes two.
MAX_ANSWER_S = 30.0


class AnswersFileError(BadInputError, ValueError):
    """An answers file that cannot be replayed; the message names the file and the line."""


def is_wav_line(line: str) -> bool:
    return line.lower().endswith(".wav")


def read_answers(path: str | os.PathLike[str]) -> list[str]:
    """The answers of ``path`` in order (comments dropped, WAV paths made absolute and checked)."""
    from speech.errors import AudioFileError
    from speech.wav import read_wav_info

    name = os.fspath(path)
    text = read_input_text(name, "answers", error=AnswersFileError)
    lines = text.splitlines()
    if len(lines) > MAX_ANSWERS:
        raise AnswersFileError(f"{name}: {len(lines)} lines, more than {MAX_ANSWERS} answers")
    base = Path(name).parent
    answers = []
    for number, raw in enumerate(lines, start=1):
        line = raw.strip()
        if len(line) > MAX_ANSWER_CHARS:
            raise AnswersFileError(f"{name}: line {number}: an answer of {len(line)} characters, "
                                   f"expected at most {MAX_ANSWER_CHARS}")
        if line.startswith("#"):
            continue
        if is_wav_line(line):
            wav = Path(line) if Path(line).is_absolute() else base / line
            try:
                read_wav_info(wav, max_duration_s=MAX_ANSWER_S)
            except AudioFileError as exc:
                raise AnswersFileError(f"{name}: line {number}: {exc}") from exc
            line = str(wav)
        answers.append(line)
    return answers
