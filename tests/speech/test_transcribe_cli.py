"""``clarify-bt transcribe --json``: the contract keys, and who decided (engine, model, pass, readings)."""

from __future__ import annotations

import json

import pytest

from tests.agent.test_end_to_end import clarify
from tests.conftest import REPO, VOSK_MODEL

CLIPS = [REPO / "recordings" / "clean" / "no__gmw-en-us-160.wav", REPO / "recordings" / "none" / "silence-1s.wav"]


@pytest.mark.parametrize("engine", ["pocketsphinx", pytest.param("vosk", marks=pytest.mark.skipif(
    not VOSK_MODEL.is_dir(), reason=f"vosk model not at {VOSK_MODEL}"))])
def test_json_says_what_was_heard_and_who_decided(engine: str) -> None:
    result = clarify("transcribe", "--engine", engine, "--vosk-model", str(VOSK_MODEL), "--json", *map(str, CLIPS))
    assert result.returncode == 0, result.stderr
    answer, silence = [json.loads(line) for line in result.stdout.splitlines()]
    assert {"file", "text", "intent", "confidence"} <= answer.keys()  # the contract: docs/design.md, 'File formats'
    assert (answer["text"], answer["intent"], answer["engine"]) == ("no", "no", engine)
    assert answer["model"] and answer["decided_by"] == "grammar" and 0 < answer["confidence"] <= 1
    assert any(a["text"] == "no" and a["pass"] == "grammar" for a in answer["alternatives"])
    assert silence["intent"] == "none" and silence["decided_by"] is None
