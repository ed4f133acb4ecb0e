"""pyttsx3's "Audio saved to …" line never reaches our stdout; everything else does, unchanged."""

from __future__ import annotations

import io

import pytest

from speech.tts import _DropSavedNotice


def test_the_saved_notice_is_dropped_with_its_newline_and_the_rest_passes() -> None:
    out = io.StringIO()
    stdout = _DropSavedNotice(out)
    stdout.write("Audio saved to /tmp/x.wav")
    stdout.write("\n")
    stdout.write('{"text": "yes"}\n')
    assert out.getvalue() == '{"text": "yes"}\n'


def test_the_wrapper_answers_for_the_real_stdout_and_a_misspelt_name_fails() -> None:
    out = io.TextIOWrapper(io.BytesIO(), encoding="utf-8")
    stdout = _DropSavedNotice(out)
    assert stdout.encoding == "utf-8" and stdout.buffer is out.buffer and stdout.isatty() is False
    with pytest.raises(AttributeError):
        stdout.encodingg  # noqa: B018 - a typo is an error, not the real stdout's attribute read through
