"""The two relation networks, with the paper's shapes, and their numpy inference.

Why numpy inference: the networks are tiny (a few hundred weights); a forward pass in numpy takes
microseconds, so the question generator can call it inside the event loop without a worker
thread, and ``torch`` is needed only to train and to read the shipped ``.pt`` files.

* :class:`PresenceNet` — input the normalised box pair (8 numbers), hidden 32-16 (ReLU), a
  softmax over :data:`agent.disambiguation.relations.DIRECTION_CLASSES` (the four exclusive directions or none)
  and a sigmoid for ``close_to``, which can hold together with a direction.
* :class:`InformativenessNet` — input the box pair plus a one-hot relation (13 numbers), hidden
  64-16-8 (ReLU), one sigmoid output.
"""

from __future__ import annotations

from collections.abc import Mapping

from typing import Any

import numpy as np

from agent.disambiguation.relations import DIRECTION_CLASSES, PAIR_RELATIONS, RelationError

PRESENCE_HIDDEN = (32, 16)
INFORMATIVENESS_HIDDEN = (64, 16, 8)
PAIR_INPUTS = 8
INFO_INPUTS = PAIR_INPUTS + len(PAIR_RELATIONS)


def _torch_modules() -> tuple[type[Any], type[Any]]:  # torch is imported only to build or train the networks
    import torch
    from torch import nn

    class PresenceNet(nn.Module):  # type: ignore[misc]  # nn.Module is Any: mypy skips torch (pyproject)
        """Box pair → (direction logits over DIRECTION_CLASSES, close_to logit)."""

        def __init__(self) -> None:
            super().__init__()
            h1, h2 = PRESENCE_HIDDEN
            self.body = nn.Sequential(nn.Linear(PAIR_INPUTS, h1), nn.ReLU(), nn.Linear(h1, h2), nn.ReLU())
            self.direction = nn.Linear(h2, len(DIRECTION_CLASSES))
            self.close = nn.Linear(h2, 1)

        def forward(self, x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
            h = self.body(x)
            return self.direction(h), self.close(h).squeeze(-1)

    class InformativenessNet(nn.Module):  # type: ignore[misc]
        """Box pair + one-hot relation → informativeness logit."""

        def __init__(self) -> None:
            super().__init__()
            h1, h2, h3 = INFORMATIVENESS_HIDDEN
            self.body = nn.Sequential(
                nn.Linear(INFO_INPUTS, h1), nn.ReLU(), nn.Linear(h1, h2), nn.ReLU(),
                nn.Linear(h2, h3), nn.ReLU(), nn.Linear(h3, 1),
            )

        def forward(self, x: torch.Tensor) -> torch.Tensor:
            logits: torch.Tensor = self.body(x).squeeze(-1)
            return logits

    return PresenceNet, InformativenessNet


def build_presence_net() -> Any:
    return _torch_modules()[0]()


def build_informativeness_net() -> Any:
    return _torch_modules()[1]()


def pair_input(boxes_a: np.ndarray, boxes_b: np.ndarray) -> np.ndarray:
    """The networks' input (n, 8): both boxes, centred on the table centre (0.5)."""
    a = np.asarray(boxes_a, dtype=np.float32).reshape(-1, 4)
    b = np.asarray(boxes_b, dtype=np.float32).reshape(-1, 4)
    if a.shape != b.shape:
        raise RelationError(f"box pairs differ in number: {a.shape[0]} and {b.shape[0]}")
    return np.hstack([a, b]) - 0.5


def info_input(boxes_a: np.ndarray, boxes_b: np.ndarray, relation_idx: np.ndarray) -> np.ndarray:
    """Input (n, 13): the box pair and a one-hot of the relation."""
    x = pair_input(boxes_a, boxes_b)
    r = np.asarray(relation_idx, dtype=int).reshape(-1)
    if r.shape[0] != x.shape[0] or np.any((r < 0) | (r >= len(PAIR_RELATIONS))):
        raise RelationError(f"relation indices must be 0..{len(PAIR_RELATIONS) - 1}, one per pair")
    return np.hstack([x, np.eye(len(PAIR_RELATIONS), dtype=np.float32)[r]])


def _mlp(x: np.ndarray, layers: list[tuple[np.ndarray, np.ndarray]]) -> np.ndarray:
    for i, (w, b) in enumerate(layers):
        x = x @ w.T + b
        if i < len(layers) - 1:
            x = np.maximum(x, 0.0)
    return x


def _sigmoid(x: np.ndarray) -> np.ndarray:
    result: np.ndarray = 0.5 * (1.0 + np.tanh(0.5 * x))
    return result


class NumpyPresence:
    """:class:`agent.disambiguation.relations.PresenceModel` from a trained PresenceNet's weights."""

    def __init__(self, state: Mapping[str, np.ndarray]) -> None:
        try:
            self.body = [(state["body.0.weight"], state["body.0.bias"]), (state["body.2.weight"], state["body.2.bias"])]
            self.direction = (state["direction.weight"], state["direction.bias"])
            self.close = (state["close.weight"], state["close.bias"])
        except KeyError as exc:
            raise RelationError(f"presence weights lack {exc.args[0]!r}: not a PresenceNet state") from exc
        if self.body[0][0].shape != (PRESENCE_HIDDEN[0], PAIR_INPUTS):
            raise RelationError(f"presence weights have shape {self.body[0][0].shape}, expected (32, 8)")

    def presence(self, boxes_a: np.ndarray, boxes_b: np.ndarray) -> np.ndarray:
        h = np.maximum(_mlp(pair_input(boxes_a, boxes_b), self.body), 0.0)
        logits = h @ self.direction[0].T + self.direction[1]
        logits -= logits.max(axis=1, keepdims=True)
        soft = np.exp(logits)
        soft /= soft.sum(axis=1, keepdims=True)
        close = _sigmoid(h @ self.close[0].T + self.close[1])
        return np.hstack([soft[:, :4], close]).astype(float)


class NumpyInformativeness:
    """:class:`agent.disambiguation.relations.InformativenessModel` from a trained InformativenessNet's weights."""

    def __init__(self, state: Mapping[str, np.ndarray]) -> None:
        try:
            self.layers = [(state[f"body.{i}.weight"], state[f"body.{i}.bias"]) for i in (0, 2, 4, 6)]
        except KeyError as exc:
            raise RelationError(f"informativeness weights lack {exc.args[0]!r}: not an InformativenessNet state") from exc
        if self.layers[0][0].shape != (INFORMATIVENESS_HIDDEN[0], INFO_INPUTS):
            raise RelationError(f"informativeness weights have shape {self.layers[0][0].shape}, expected (64, 13)")

    def informativeness(self, boxes_a: np.ndarray, boxes_b: np.ndarray, relation_idx: np.ndarray) -> np.ndarray:
        return _sigmoid(_mlp(info_input(boxes_a, boxes_b, relation_idx), self.layers)[:, 0]).astype(float)
