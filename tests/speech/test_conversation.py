"""The conversation recording: utterances in order, long gaps shortened, overlaps mixed, written whole."""

from __future__ import annotations

import numpy as np
import pytest

from speech.conversation import ConversationRecording
from speech.errors import AudioFileError
from speech.wav import SAMPLE_RATE_HZ, read_wav


def tone(seconds: float, level: int = 1000) -> np.ndarray:
    return np.full(int(seconds * SAMPLE_RATE_HZ), level, dtype=np.int16)


def test_a_long_pause_between_turns_is_shortened_to_the_maximum_gap() -> None:
    rec = ConversationRecording(max_gap_s=0.5)
    rec.add("robot", 0.0, tone(1.0))
    rec.add("user", 30.0, tone(0.5))  # the robot worked for half a minute in between
    track = rec.mixdown()
    assert len(track) == int(2.0 * SAMPLE_RATE_HZ)
    assert np.all(track[int(1.0 * SAMPLE_RATE_HZ):int(1.5 * SAMPLE_RATE_HZ)] == 0)


def test_a_short_pause_is_kept_as_it_was() -> None:
    rec = ConversationRecording(max_gap_s=1.0)
    rec.add("robot", 0.0, tone(1.0))
    rec.add("user", 1.25, tone(0.5))
    assert len(rec.mixdown()) == int(1.75 * SAMPLE_RATE_HZ)


def test_a_person_talking_over_the_robot_is_mixed_in_where_they_started() -> None:
    rec = ConversationRecording()
    rec.add("robot", 0.0, tone(1.0, 1000))
    rec.add("user", 0.5, tone(1.0, 500))
    track = rec.mixdown()
    assert len(track) == int(1.5 * SAMPLE_RATE_HZ)
    assert track[int(0.75 * SAMPLE_RATE_HZ)] == 1500  # both at once
    assert track[int(1.25 * SAMPLE_RATE_HZ)] == 500


def test_the_saved_file_reads_back_as_the_mixdown(tmp_path) -> None:
    rec = ConversationRecording()
    rec.add("robot", 0.0, tone(0.3))
    rec.add("user", 2.0, tone(0.2, -700))
    path = tmp_path / "conversation.wav"
    assert rec.save(path) == pytest.approx(len(rec.mixdown()) / SAMPLE_RATE_HZ)
    assert np.array_equal(read_wav(path), rec.mixdown())


def test_nothing_said_is_an_error_not_an_empty_file(tmp_path) -> None:
    with pytest.raises(AudioFileError, match="nothing was said"):
        ConversationRecording().save(tmp_path / "empty.wav")
    assert not (tmp_path / "empty.wav").exists()
