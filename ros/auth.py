"""Authenticated JSON payloads between the team's nodes: HMAC-SHA256 with one shared key.

Why: the DDS inside the ROS 2 wheels is built without DDS Security, so SROS2 cannot be switched on
and any process on the domain may publish on any topic (docs/ros2.md, "Authentication"). Every
JSON payload one of our nodes sends another therefore travels in an envelope::

    {"sender": "clarify_sim-3f1ff4109a2c", "seq": 17, "sent_s": 1766502000.25,
     "payload": "<the contract's JSON, as text>", "mac": "<64 hex digits>"}

``mac`` is HMAC-SHA256 (stdlib ``hmac``) under the key of every node of one installation, over the
topic, the sender, the sequence number, the send time and the payload, so a message cannot be
forged, changed or moved to another topic without the key. A receiver drops, counts and logs:

* ``oversized`` — over :data:`MAX_MESSAGE_CHARS` (checked first, before any parsing);
* ``unsigned``  — not an envelope (a plain JSON payload, anything else);
* ``forged``    — an envelope whose MAC does not match (a wrong key, a changed byte);
* ``stale``     — sent more than :data:`FRESH_S` away from the receiver's wall clock (a replay
  of an earlier run: the sender id is new to this receiver, so only time tells);
* ``replayed``  — a sequence number not above the last one this receiver took from that sender
  on that topic (a copy of a message, within a run);
* ``malformed`` and ``foreign`` — counted by the receiving module (:meth:`Authenticator.drop`):
  an authentic envelope whose payload breaks the contract, or one from a node it does not
  listen to (a result from another robot than the one the agent connected to).

The sender id is the node's name and 48 random bits chosen at start, so each process numbers its
messages afresh. Verification runs on the ROS thread (:mod:`ros.bridge`), never on the event loop.
The key file: :func:`write_key_file` (``clarify-bt ros keygen -o FILE``), :func:`load_key`.
"""

from __future__ import annotations

import hashlib
import hmac
import itertools
import json
import logging
import math
import os
import secrets
import stat
import threading
import time
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from core.atomic_io import atomic_write_text
from core.errors import BadInputError

log = logging.getLogger(__name__)

#: The key's length: 256 bits, HMAC-SHA256's block-size-independent strength.
KEY_BYTES = 32
#: The environment variable a node reads its key file from when ``--key`` is not given.
KEY_ENV = "CLARIFY_BT_ROS_KEY"
#: The largest envelope accepted (characters): our payloads are well under 4 kB.
MAX_MESSAGE_CHARS = 64 * 1024
#: How far (wall seconds) a message's send time may be from the receiver's clock. Nodes on other
#: machines need clocks synchronised better than this (NTP does it to milliseconds).
FRESH_S = 15.0
#: Why a message was dropped (the counts in the agent's ``--stats``).
DROP_REASONS = ("oversized", "unsigned", "forged", "stale", "replayed", "malformed", "foreign")
#: Drops of one reason logged one by one before the log thins to one line per hundred.
LOGGED_DROPS = 5
_MAX_SENDER_CHARS = 80


class KeyFileError(BadInputError):
    """The key file is missing, unreadable, malformed or readable by others."""


def write_key_file(path: str | os.PathLike[str]) -> None:
    """A fresh random key in ``path`` (hex, one line), mode 0600, written atomically; never replaces one."""
    target = Path(path)
    if target.exists():
        raise KeyFileError(f"{target}: exists; a new key would lock out every node that uses it (remove it first)")
    atomic_write_text(target, secrets.token_hex(KEY_BYTES) + "\n", mode=0o600)


def load_key(path: str | os.PathLike[str] | None) -> bytes:
    """The key in ``path`` (or in ``$CLARIFY_BT_ROS_KEY``); refused unless only its owner may read it."""
    hint = "make one with 'clarify-bt ros keygen -o FILE' and give it to every node (--key FILE or $" + KEY_ENV + ")"
    if path is None:
        path = os.environ.get(KEY_ENV) or None
        if path is None:
            raise KeyFileError(f"no key file: the nodes authenticate every message; {hint}")
    target = Path(path)
    try:
        info = target.stat()
        if not stat.S_ISREG(info.st_mode):
            raise KeyFileError(f"{target}: not a file; {hint}")
        if info.st_mode & 0o077:
            raise KeyFileError(f"{target}: readable by others (mode {stat.S_IMODE(info.st_mode):04o}); "
                               f"run 'chmod 600 {target}'")
        text = target.read_text(encoding="ascii", errors="replace").strip()
    except OSError as exc:
        raise KeyFileError(f"{target}: cannot read the key file ({exc.strerror}); {hint}") from exc
    try:
        key = bytes.fromhex(text)
    except ValueError:
        key = b""
    if len(key) != KEY_BYTES:
        raise KeyFileError(f"{target}: not a key ({2 * KEY_BYTES} hex digits expected); {hint}")
    return key


@dataclass(frozen=True)
class Opened:
    """An authentic payload and who sent it."""

    sender: str
    payload: str


def _mac(key: bytes, topic: str, sender: str, seq: int, sent_s: float, payload: str) -> str:
    message = "\n".join((topic, sender, str(seq), repr(sent_s), payload)).encode("utf-8")
    return hmac.new(key, message, hashlib.sha256).hexdigest()


class Authenticator:
    """Seals what a node sends and opens what it receives (see the module docstring).

    ``wall`` is the wall clock in Unix seconds (injected for tests); ``seal`` is called on the
    event loop's thread, ``open`` on the ROS thread, so the counts are guarded by a lock.
    """

    def __init__(self, key: bytes, node_name: str, wall: Callable[[], float] = time.time) -> None:
        if len(key) != KEY_BYTES:
            raise ValueError(f"a key has {KEY_BYTES} bytes, got {len(key)}")
        self._key = key
        self.sender = f"{node_name[:60]}-{secrets.token_hex(6)}"
        self._wall = wall
        self._seq = itertools.count(1)
        self._last_seq: dict[tuple[str, str], int] = {}
        self._lock = threading.Lock()
        self.drops: Counter[str] = Counter()

    def seal(self, topic: str, payload: str) -> str:
        """``payload`` in a signed envelope for ``topic``."""
        seq, sent_s = next(self._seq), float(round(self._wall(), 6))
        return json.dumps({"sender": self.sender, "seq": seq, "sent_s": sent_s, "payload": payload,
                           "mac": _mac(self._key, topic, self.sender, seq, sent_s, payload)})

    def open(self, topic: str, text: str) -> Opened | None:
        """The authentic payload of ``text``, or None (dropped, counted and logged)."""
        if len(text) > MAX_MESSAGE_CHARS:
            return self._refused("oversized", topic, f"{len(text)} characters (at most {MAX_MESSAGE_CHARS})")
        try:
            data = json.loads(text)
        except (ValueError, RecursionError):
            return self._refused("unsigned", topic, "not JSON")
        if not isinstance(data, dict) or "mac" not in data:
            return self._refused("unsigned", topic, "no signed envelope")
        sender, seq, sent_s, payload, mac = (data.get(k) for k in ("sender", "seq", "sent_s", "payload", "mac"))
        if not (isinstance(sender, str) and 0 < len(sender) <= _MAX_SENDER_CHARS and isinstance(seq, int)
                and not isinstance(seq, bool) and seq > 0 and isinstance(sent_s, float) and math.isfinite(sent_s)
                and isinstance(payload, str) and isinstance(mac, str)):
            return self._refused("unsigned", topic, "an envelope without sender, seq, sent_s, payload and mac")
        if not hmac.compare_digest(mac, _mac(self._key, topic, sender, seq, sent_s, payload)):
            return self._refused("forged", topic, f"the MAC does not match (claimed sender {sender[:40]!r})")
        age_s = self._wall() - sent_s
        if abs(age_s) > FRESH_S:
            return self._refused("stale", topic, f"sent {age_s:+.0f} s from now by {sender} (at most {FRESH_S:.0f} s)")
        with self._lock:
            last = self._last_seq.get((topic, sender), 0)
            if seq <= last:
                return self._refused("replayed", topic, f"seq {seq} from {sender} after {last}", locked=True)
            self._last_seq[(topic, sender)] = seq
        return Opened(sender, payload)

    def _refused(self, reason: str, topic: str, detail: str, *, locked: bool = False) -> Opened | None:
        self.drop(reason, topic, detail, locked=locked)
        return None

    def drop(self, reason: str, topic: str, detail: str, *, locked: bool = False) -> None:
        """Count and log one dropped message (the log thins after :data:`LOGGED_DROPS` of a reason)."""
        if locked:
            self.drops[reason] += 1
            n = self.drops[reason]
        else:
            with self._lock:
                self.drops[reason] += 1
                n = self.drops[reason]
        if n <= LOGGED_DROPS or n % 100 == 0:
            log.warning("dropped a %s message on %s: %s (%d %s so far)", reason, topic, detail[:200], n, reason)

    def drop_counts(self) -> dict[str, int]:
        """Every reason with its count (zeros included), for the closing statistics."""
        with self._lock:
            return {reason: self.drops.get(reason, 0) for reason in DROP_REASONS}
