"""Training the relation networks on generated scenes labelled by the analytic models.

Why generated scenes: the analytic relations are the specification; the networks learn them from
the same box input they would get from a detector, so either can be used (and a network can later
be fine-tuned on human labels). Pairs come from random table scenes seen by a person at a random
side of the table, with object sizes of 4 to 12 cm. The boxes are placed as the runtime places them
(:mod:`core.workspace`): relative to the table's centre, the person as far from it as they stand by
default, so the networks see the input distribution they are asked about.

    agreement = share of unseen pairs where network and analytic labels agree
      presence:         every relation's yes/no (> 0.5) the same
      informativeness:  the same side of 0.5, for relations that hold
"""

from __future__ import annotations

import io
import logging
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from agent.disambiguation.relations import (
    PAIR_RELATIONS,
    SceneObject,
    Viewpoint,
    analytic_informativeness,
    analytic_presence,
    direction_class,
    view_boxes,
)
from core.atomic_io import atomic_write_bytes
from core.workspace import DEFAULT_USER_DISTANCE_M, TABLE_CENTRE_M

log = logging.getLogger(__name__)

#: A loss over the network's output and the target tensors (torch objects, typed loosely: torch loads lazily).
LossFn = Callable[[Any, list[Any]], Any]


@dataclass(frozen=True)
class TrainingOptions:
    presence_pairs: int = 90_000
    informativeness_pairs: int = 30_000  # × 5 rows: one per relation
    epochs: int = 60
    batch: int = 512
    learning_rate: float = 3e-3
    seed: int = 0
    threads: int = 1  # tiny networks: more threads only contend, and slow it several times (docs/measurements.md)


@dataclass(frozen=True)
class Agreement:
    presence: float  # share of pairs with every relation label equal
    informativeness: float  # share of (pair, relation) rows, where the relation holds, on the same side of 0.5
    informativeness_mae: float

    def ok(self, threshold: float = 0.95) -> bool:
        return self.presence >= threshold and self.informativeness >= threshold


def generated_pairs(rng: np.random.Generator, n_pairs: int) -> tuple[np.ndarray, np.ndarray]:
    """Box pairs (n, 4), (n, 4) from random scenes of 3 to 8 objects seen from a random user position."""
    a_rows, b_rows, count = [], [], 0
    while count < n_pairs:
        k = int(rng.integers(3, 9))
        pts = rng.uniform([0.2, -0.45], [0.75, 0.45], (k, 2))
        objs = [SceneObject(f"o{i}", "o", np.array([*p, 0.0]), float(rng.uniform(0.04, 0.12))) for i, p in enumerate(pts)]
        angle = rng.uniform(-np.pi, np.pi) if rng.random() < 0.3 else rng.normal(0.0, 0.4)
        cx, cy = TABLE_CENTRE_M
        user = (cx + DEFAULT_USER_DISTANCE_M * np.cos(angle), cy + DEFAULT_USER_DISTANCE_M * np.sin(angle))
        boxes = view_boxes(objs, Viewpoint.facing(user, TABLE_CENTRE_M), table_centre_m=TABLE_CENTRE_M)
        i, j = np.nonzero(~np.eye(k, dtype=bool))
        a_rows.append(boxes[i])
        b_rows.append(boxes[j])
        count += len(i)
    return np.vstack(a_rows)[:n_pairs], np.vstack(b_rows)[:n_pairs]


def _train(net: Any, inputs: np.ndarray, targets: list[np.ndarray], loss_fn: LossFn, options: TrainingOptions) -> None:
    import torch

    torch.manual_seed(options.seed)
    previous_threads = torch.get_num_threads()
    torch.set_num_threads(options.threads)
    try:
        _epochs(net, inputs, targets, loss_fn, options)
    finally:
        torch.set_num_threads(previous_threads)


def _epochs(net: Any, inputs: np.ndarray, targets: list[np.ndarray], loss_fn: LossFn, options: TrainingOptions) -> None:
    import torch

    opt = torch.optim.Adam(net.parameters(), lr=options.learning_rate)
    sched = torch.optim.lr_scheduler.CosineAnnealingLR(opt, options.epochs)
    x = torch.as_tensor(inputs)
    ys = [torch.as_tensor(t) for t in targets]
    n = x.shape[0]
    for epoch in range(options.epochs):
        perm = torch.randperm(n)
        total = 0.0
        for start in range(0, n, options.batch):
            idx = perm[start : start + options.batch]
            opt.zero_grad()
            loss = loss_fn(net(x[idx]), [y[idx] for y in ys])
            loss.backward()
            opt.step()
            total += float(loss.detach()) * len(idx)
        sched.step()
        if epoch % 10 == 0 or epoch == options.epochs - 1:
            log.info("epoch %d loss %.4f", epoch, total / n)


def train_presence(options: TrainingOptions = TrainingOptions()) -> Any:
    """A PresenceNet trained on analytic labels (direction class, close_to)."""
    import torch
    from torch.nn import functional as F

    from agent.disambiguation.models.networks import build_presence_net, pair_input

    rng = np.random.default_rng(options.seed)
    a, b = generated_pairs(rng, options.presence_pairs)
    p = analytic_presence(a, b)
    targets: list[np.ndarray] = [direction_class(p).astype(np.int64), (p[:, 4] > 0.5).astype(np.float32)]
    net = build_presence_net()

    def loss(out: Any, ys: list[Any]) -> Any:
        direction, close = out
        return F.cross_entropy(direction, ys[0]) + F.binary_cross_entropy_with_logits(close, ys[1])

    _train(net, pair_input(a, b), targets, loss, options)
    return net.eval().requires_grad_(False) if isinstance(net, torch.nn.Module) else net


def train_informativeness(options: TrainingOptions = TrainingOptions()) -> Any:
    """An InformativenessNet trained on analytic informativeness (soft targets), all relations."""
    from torch.nn import functional as F

    from agent.disambiguation.models.networks import build_informativeness_net, info_input

    rng = np.random.default_rng(options.seed + 1)
    a, b = generated_pairs(rng, options.informativeness_pairs)
    r = np.tile(np.arange(len(PAIR_RELATIONS)), len(a))
    a, b = np.repeat(a, len(PAIR_RELATIONS), axis=0), np.repeat(b, len(PAIR_RELATIONS), axis=0)
    y = analytic_informativeness(a, b, r).astype(np.float32)
    net = build_informativeness_net()

    def loss(out: Any, ys: list[Any]) -> Any:
        return F.binary_cross_entropy_with_logits(out, ys[0])

    _train(net, info_input(a, b, r), [y], loss, options)
    return net.eval().requires_grad_(False)


def numpy_state(net: Any) -> dict[str, np.ndarray]:
    return {k: v.detach().cpu().numpy().astype(np.float32) for k, v in net.state_dict().items()}


def save_state(state: dict[str, np.ndarray], path: str | Path) -> None:
    """Save weights as a torch state dict (.pt), atomically."""
    import torch

    buf = io.BytesIO()
    torch.save({k: torch.from_numpy(v) for k, v in state.items()}, buf)
    atomic_write_bytes(path, buf.getvalue())


def agreement(presence: Any, informativeness: Any, *, pairs: int = 20_000, seed: int = 12345) -> Agreement:
    """How often the given models agree with the analytic labels on unseen generated pairs."""
    rng = np.random.default_rng(seed)
    a, b = generated_pairs(rng, pairs)
    truth = analytic_presence(a, b) > 0.5
    got = np.asarray(presence.presence(a, b)) > 0.5
    presence_ok = float(np.mean(np.all(truth == got, axis=1)))
    r = np.tile(np.arange(len(PAIR_RELATIONS)), len(a))
    ra, rb = np.repeat(a, len(PAIR_RELATIONS), axis=0), np.repeat(b, len(PAIR_RELATIONS), axis=0)
    y = analytic_informativeness(ra, rb, r)
    pred = np.asarray(informativeness.informativeness(ra, rb, r))
    holds = truth.reshape(-1)
    info_ok = float(np.mean((y[holds] > 0.5) == (pred[holds] > 0.5)))
    return Agreement(presence_ok, info_ok, float(np.mean(np.abs(y - pred))))
