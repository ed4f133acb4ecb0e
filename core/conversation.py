"""How long the person is given to start an answer: one figure for every layer that waits for them.

Why in core: the dialogue (agent), the microphone's listener (speech), the ROS 2 question message
(ros) and the command line's ``--listen-timeout`` all wait for the same person, and each of those
layers may import core only in common.
"""

from __future__ import annotations

#: Seconds from the end of a question to the start of an answer before the turn counts as silence.
LISTEN_TIMEOUT_S = 8.0
