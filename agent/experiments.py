"""The built-in scenes of ``clarify-bt demo``, after the paper's experiments.

a          one banana, one bowl: nothing to ask
b          two bananas; the person means the one on their left
c          two bananas and an apple; the person means the one on their right
d          two bowls; the person means the far one
e          two bananas and two bowls: the bowl is asked about first, then the banana
e-remove   as e, but the person takes a banana away while the robot asks about bananas

The scripted demonstrator teaches in sim.scene.demonstration_scene() (one banana, one bowl).
"""

from __future__ import annotations

from typing import Any

USER = {"position": [1.2, 0.0]}

EXPERIMENTS: dict[str, dict[str, Any]] = {
    "a": {
        "objects": [
            {"category": "banana", "position": [0.42, -0.12], "yaw": 30},
            {"category": "bowl", "position": [0.50, 0.20]},
        ],
        "user": USER,
    },
    "b": {
        "objects": [
            {"category": "banana", "position": [0.40, -0.18], "yaw": 30, "intended": True},
            {"category": "banana", "position": [0.45, 0.05], "yaw": -20},
            {"category": "bowl", "position": [0.52, 0.25]},
        ],
        "user": USER,
    },
    "c": {
        "objects": [
            {"category": "banana", "position": [0.38, -0.16], "yaw": 10},
            {"category": "banana", "position": [0.44, 0.10], "yaw": -30, "intended": True},
            {"category": "bowl", "position": [0.58, -0.05]},
            {"category": "apple", "position": [0.34, 0.24]},
        ],
        "user": USER,
    },
    "d": {
        "objects": [
            {"category": "banana", "position": [0.42, 0.00], "yaw": 90},
            {"category": "bowl", "position": [0.38, 0.22]},
            {"category": "bowl", "position": [0.55, -0.20], "intended": True},
        ],
        "user": USER,
    },
    "e": {
        "objects": [
            {"category": "banana", "position": [0.40, -0.05], "yaw": 0, "intended": True},
            {"category": "banana", "position": [0.50, 0.08], "yaw": 45},
            {"category": "bowl", "position": [0.38, 0.24], "intended": True},
            {"category": "bowl", "position": [0.56, -0.22]},
        ],
        "user": USER,
    },
}
EXPERIMENTS["e-remove"] = {**EXPERIMENTS["e"], "events": [{"at_question": 2, "remove": 1}]}
EXPERIMENT_NAMES = ("a", "b", "c", "d", "e", "e-remove")
