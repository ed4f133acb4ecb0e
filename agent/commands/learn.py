"""``clarify-bt learn DEMOS_DIR [-o tree.yaml] [--no-disambiguation] [--render tree.svg]``.

Learns the tree, prints it (ASCII) with the inferred frames and targets, and saves it atomically.
"""

from __future__ import annotations

import argparse

from agent.commands import options
from core.errors import BadInputError
from core.inputs import check_output_file, check_outputs_apart
from core.demonstrations import load_demonstrations
from bt.learning import FrameOptions, LearningOptions, PlanningError, learn_tree
from bt.tree_spec import ascii_tree, save_tree


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "learn",
        help="learn a Behavior Tree from demonstrations",
        description="Learn a pick-and-place Behavior Tree from demonstrations in the paper's format.",
    )
    parser.add_argument("demos_dir", metavar="DEMOS_DIR", help="folder with info.yaml and demoN/data_K.yaml")
    parser.add_argument("-o", "--output", default="tree.yaml", help="where to save the tree (default: tree.yaml)")
    parser.add_argument("--no-disambiguation", action="store_true",
                        help="leave out the Scene Clear? / Disambiguate subtree")
    parser.add_argument("--render", metavar="FILE", help="also draw the tree (.svg, .png, .pdf or .dot)")
    parser.add_argument("--eps", type=options.eps_m, default=FrameOptions.eps_m,
                        help="DBSCAN eps in metres (default: %(default)s, the paper's)")
    parser.add_argument("--tolerance", choices=("paper", "spread"), default="paper",
                        help="paper: place 3 cm sphere, drop 10 cm cylinder; spread: the targets' max "
                             "distance to their mean (as the paper's code writes it)")
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    check_output_file(args.output, "tree")
    if args.render is not None:
        from bt.render import check_render_path

        check_output_file(args.render, "rendering")
        check_render_path(args.render)
    check_outputs_apart([("-o", args.output), ("--render", args.render)],
                        input_folders=[("DEMOS_DIR", args.demos_dir)])
    try:
        demo_set = load_demonstrations(args.demos_dir)
        options = LearningOptions(frames=FrameOptions(eps_m=args.eps, tolerance=args.tolerance))
        task = learn_tree(demo_set, disambiguation=not args.no_disambiguation, options=options)
    except PlanningError as exc:  # the demonstrations do not reach their own goal: bad input too
        raise BadInputError(f"cannot build a tree from {args.demos_dir}: {exc}") from exc
    save_tree(task.tree, args.output)  # checked against the tree schema first; the earlier file kept on failure
    print(ascii_tree(task.tree))
    print()
    print(task.describe())
    print(f"saved {args.output}")
    if args.render:
        from bt.render import render

        render(task.tree, None, args.render)
        print(f"rendered {args.render}")
    return 0
