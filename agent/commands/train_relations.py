"""``clarify-bt train-relations [-o DIR] [--presence-pairs N] [--informativeness-pairs N] [--epochs N] [--seed N]``.

Trains the presence and informativeness networks on generated scenes labelled analytically,
prints how often they agree with the analytic labels on unseen scenes, and saves
``presence.pt`` and ``informativeness.pt`` atomically (default: the package's shipped weights).
Exit 1 when the agreement is below 95% (the weights are then not written).
"""

from __future__ import annotations

import argparse
import importlib.util
import time
from pathlib import Path

from agent.commands import options

from core.errors import BadInputError, TaskFailedError, missing_dependency


def register(subparsers: argparse._SubParsersAction) -> None:
    from agent.disambiguation.models import WEIGHTS_DIR
    from agent.disambiguation.models.training import TrainingOptions

    d = TrainingOptions()
    parser = subparsers.add_parser(
        "train-relations",
        help="train the relation presence and informativeness networks",
        description="Train the relation networks on analytically labelled generated scenes.",
    )
    parser.add_argument("-o", "--output-dir", default=str(WEIGHTS_DIR), help="where to write the .pt files "
                        "(default: the shipped weights, %(default)s)")
    parser.add_argument("--presence-pairs", type=options.count(1_000_000), default=d.presence_pairs)
    parser.add_argument("--informativeness-pairs", type=options.count(1_000_000), default=d.informativeness_pairs)
    parser.add_argument("--epochs", type=options.count(10_000), default=d.epochs)
    parser.add_argument("--seed", type=options.seed, default=d.seed)
    parser.add_argument("--min-agreement", type=options.fraction, default=0.95, help="refuse to save below this (0..1)")
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from agent.disambiguation.models.networks import NumpyInformativeness, NumpyPresence
    from agent.disambiguation.models.training import TrainingOptions, agreement, numpy_state, save_state, train_informativeness, train_presence

    if min(args.presence_pairs, args.informativeness_pairs, args.epochs) < 1:
        raise BadInputError("--presence-pairs, --informativeness-pairs and --epochs must be at least 1")
    out = Path(args.output_dir)
    if out.exists() and not out.is_dir():
        raise BadInputError(f"--output-dir {out} is not a folder")
    if importlib.util.find_spec("torch") is None:
        raise missing_dependency("torch", "train-relations")
    options = TrainingOptions(presence_pairs=args.presence_pairs, informativeness_pairs=args.informativeness_pairs,
                              epochs=args.epochs, seed=args.seed)
    t0 = time.perf_counter()
    presence = numpy_state(train_presence(options))
    informativeness = numpy_state(train_informativeness(options))
    agree = agreement(NumpyPresence(presence), NumpyInformativeness(informativeness))
    print(f"trained in {time.perf_counter() - t0:.1f} s")
    print(f"presence agreement         {agree.presence:.2%}")
    print(f"informativeness agreement  {agree.informativeness:.2%}  (mean abs error {agree.informativeness_mae:.4f})")
    if not agree.ok(args.min_agreement):
        raise TaskFailedError(f"agreement below {args.min_agreement:.0%}: weights not saved (train longer)")
    try:
        save_state(presence, out / "presence.pt")
        save_state(informativeness, out / "informativeness.pt")
    except OSError as exc:
        raise BadInputError(f"cannot write weights to {out}: {exc.strerror or exc}") from exc
    print(f"saved {out / 'presence.pt'} and {out / 'informativeness.pt'}")
    return 0
