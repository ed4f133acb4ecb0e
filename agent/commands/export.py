"""``clarify-bt export tree.yaml --format yaml|paper|btcpp [-o FILE]``: print or save a converted tree."""

from __future__ import annotations

import argparse
import sys

from core.atomic_io import atomic_write_text
from core.inputs import check_output_file, check_outputs_apart
from bt.export import EXPORT_FORMATS, export_tree
from bt.tree_spec import load_tree


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "export",
        help="convert a learned tree to the paper's string list or BehaviorTree.CPP v4 XML",
        description="Convert a learned tree: yaml (our format), paper (the paper's node string list), "
        "btcpp (BehaviorTree.CPP v4 XML that Groot2 opens).",
    )
    parser.add_argument("tree", metavar="TREE", help="a tree saved by `clarify-bt learn`")
    parser.add_argument("--format", choices=EXPORT_FORMATS, required=True, help="output format")
    parser.add_argument("-o", "--output", metavar="FILE", help="write here (atomically) instead of stdout")
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    if args.output is not None:
        check_output_file(args.output, "exported tree")
        check_outputs_apart([("-o", args.output)], inputs=[("TREE", args.tree)])
    tree = load_tree(args.tree)
    text = export_tree(tree, args.format)
    if args.output:
        atomic_write_text(args.output, text)
    else:
        sys.stdout.write(text)
    return 0
