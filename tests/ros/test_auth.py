"""ros.auth: only what the installation's key signed, once, fresh and small, is opened; the key file
is the owner's alone. (No ROS needed: the envelope is plain JSON.)"""

from __future__ import annotations

import json
import os
import stat

import pytest

from ros import auth
from ros.auth import Authenticator, KeyFileError, load_key, write_key_file

KEY = bytes(range(auth.KEY_BYTES))


class _Wall:
    def __init__(self) -> None:
        self.now = 1_766_500_000.0

    def __call__(self) -> float:
        return self.now


def _pair() -> tuple[Authenticator, Authenticator, _Wall]:
    wall = _Wall()
    return Authenticator(KEY, "sim", wall), Authenticator(KEY, "agent", wall), wall


def test_keygen_writes_a_key_only_its_owner_may_read_and_never_replaces_one(tmp_path):
    path = tmp_path / "ros.key"
    write_key_file(path)
    assert stat.S_IMODE(path.stat().st_mode) == 0o600
    assert len(load_key(path)) == auth.KEY_BYTES
    with pytest.raises(KeyFileError, match="exists"):
        write_key_file(path)


def test_a_key_file_readable_by_others_or_malformed_or_missing_is_refused(tmp_path, monkeypatch):
    path = tmp_path / "ros.key"
    write_key_file(path)
    os.chmod(path, 0o640)
    with pytest.raises(KeyFileError, match="readable by others .mode 0640.; run 'chmod 600"):
        load_key(path)
    bad = tmp_path / "bad.key"
    bad.write_text("not hex\n")
    os.chmod(bad, 0o600)
    with pytest.raises(KeyFileError, match="64 hex digits expected"):
        load_key(bad)
    with pytest.raises(KeyFileError, match="cannot read"):
        load_key(tmp_path / "none.key")
    monkeypatch.delenv(auth.KEY_ENV, raising=False)
    with pytest.raises(KeyFileError, match="no key file.*clarify-bt ros keygen -o FILE"):
        load_key(None)
    monkeypatch.setenv(auth.KEY_ENV, str(path))
    os.chmod(path, 0o600)
    assert load_key(None) == load_key(path)


def test_a_sealed_payload_opens_once_with_its_sender():
    sim, agent, _ = _pair()
    sealed = sim.seal("/clarify/robot/state", '{"stamp_s": 1.0}')
    opened = agent.open("/clarify/robot/state", sealed)
    assert opened is not None and opened.payload == '{"stamp_s": 1.0}' and opened.sender == sim.sender
    assert agent.open("/clarify/robot/state", sealed) is None  # the same message again
    assert agent.drops == {"replayed": 1}


def test_forged_unsigned_moved_stale_and_oversized_messages_are_dropped_by_reason():
    sim, agent, wall = _pair()
    intruder = Authenticator(bytes(auth.KEY_BYTES), "sim", wall)
    topic = "/clarify/skill/result"
    changed = json.loads(sim.seal(topic, '{"status": "aborted"}'))
    changed["payload"] = '{"status": "succeeded"}'
    cases = {
        "forged": [intruder.seal(topic, "{}"), json.dumps(changed), sim.seal("/clarify/skill/cancel", "{}")],
        "unsigned": ['{"goal_id": "g", "status": "succeeded"}', "not json", "[]", "[" * 20_000,
                     json.dumps({"mac": "00", "seq": True})],
        "oversized": ["x" * (auth.MAX_MESSAGE_CHARS + 1)],
    }
    for texts in cases.values():
        for text in texts:
            assert agent.open(topic, text) is None
    old = sim.seal(topic, "{}")
    wall.now += auth.FRESH_S + 1
    assert agent.open(topic, old) is None
    assert agent.drop_counts() == {"oversized": 1, "unsigned": 5, "forged": 3, "stale": 1, "replayed": 0,
                                   "malformed": 0, "foreign": 0}
    assert agent.open(topic, sim.seal(topic, "{}")) is not None  # the real sender still gets through
