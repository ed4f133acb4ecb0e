"""Trained relation networks shipped with the package, and how to load them.

Why: the paper scores relations with two small networks (presence, informativeness). The analytic
models in :mod:`agent.disambiguation.relations` are the default; these networks are a drop-in replacement
(``QuestionGenerator(load_presence(), load_informativeness())``) trained on analytically labelled
generated scenes (:mod:`agent.disambiguation.models.training`, ``clarify-bt train-relations``). Weights are local
``.pt`` files next to this module (a few KB); nothing is downloaded.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from agent.disambiguation.models.networks import NumpyInformativeness, NumpyPresence
from agent.disambiguation.relations import RelationError
from core.errors import missing_dependency

#: The relation models a question generator may use (``--relations``): the analytic ones
#: (:mod:`agent.disambiguation.relations`), or these networks.
RELATION_KINDS = ("analytic", "learned")

WEIGHTS_DIR = Path(__file__).resolve().parent
PRESENCE_WEIGHTS = WEIGHTS_DIR / "presence.pt"
INFORMATIVENESS_WEIGHTS = WEIGHTS_DIR / "informativeness.pt"


def load_state(path: str | Path) -> dict[str, np.ndarray]:
    """A state dict (.pt) as numpy arrays; :class:`RelationError` with the reason when unusable."""
    try:
        import torch
    except ImportError as exc:
        raise missing_dependency("torch", "reading the learned relation networks' weights") from exc

    p = Path(path)
    if not p.is_file():
        raise RelationError(f"no relation weights at {p} (train them with `clarify-bt train-relations`)")
    try:
        state = torch.load(p, map_location="cpu", weights_only=True)
    except Exception as exc:  # torch raises many types for a corrupt file
        raise RelationError(f"cannot read relation weights {p}: {exc}".splitlines()[0]) from exc
    if not isinstance(state, dict):
        raise RelationError(f"{p} does not hold a state dict")
    return {k: v.detach().cpu().numpy() for k, v in state.items()}


def load_presence(path: str | Path = PRESENCE_WEIGHTS) -> NumpyPresence:
    """The presence network (numpy inference) from ``path``, by default the shipped weights."""
    return NumpyPresence(load_state(path))


def load_informativeness(path: str | Path = INFORMATIVENESS_WEIGHTS) -> NumpyInformativeness:
    """The informativeness network (numpy inference) from ``path``, by default the shipped weights."""
    return NumpyInformativeness(load_state(path))
