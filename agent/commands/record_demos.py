"""``clarify-bt record-demos --scene S -n 3 -o DIR [--seed N] [--gui]``: teach by demonstration.

A scripted demonstrator (sim/demonstrator.py) moves the simulated YuMi's gripper as a person would
in lead-through mode and records the end effector in every candidate frame, in the paper's format.
With ``--gui`` the person does it in PyBullet's window (sim/leadthrough.py): drag the magenta
handle, keys p/d/l record pick/drop/place, n starts the next demonstration, q finishes.
"""

from __future__ import annotations

import argparse
import asyncio
import contextlib
import os
import shutil
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import TYPE_CHECKING

from agent.commands import options
from core.demonstrations import DemonstrationSet
from core.errors import BadInputError, TaskFailedError
from core.inputs import check_output_dir, check_outputs_apart
from core.robot import SkillError
from sim.robot_model import ROBOT_MODELS

if TYPE_CHECKING:  # the simulator pulls in PyBullet; load it only when recording starts
    from sim.demonstrator import DemonstrationTask
    from sim.scene import Scene


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "record-demos",
        help="record demonstrations in the simulator",
        description="Record pick-and-drop demonstrations of the simulated YuMi in the paper's format.",
    )
    parser.add_argument("--scene", help="scene YAML with one --object and one --target (default: a built-in scene of "
                        "the two and one object more; for the banana and the bowl, an apple)")
    parser.add_argument("-n", type=options.count(100), default=3, help="number of demonstrations (1..100, default: 3)")
    parser.add_argument("-o", "--output", required=True, metavar="DEMOS_DIR",
                        help="folder to write: a new or empty one (written whole at the end, or not at all)")
    parser.add_argument("--force", action="store_true", help="replace a DEMOS_DIR that holds something, whole")
    parser.add_argument("--seed", type=options.seed, default=0, help="random seed of the placements (default: 0)")
    parser.add_argument("--object", help="category to pick (default: banana)")
    parser.add_argument("--target", help="category to drop it in (default: bowl)")
    parser.add_argument("--action", choices=("drop", "place"),
                        help="what the scripted demonstrator does over the target, drop (default) or place "
                             "(with --gui: your keys d and l)")
    parser.add_argument("--step", action="append", metavar="OBJECT:TARGET[:drop|place]",
                        help="one step of a task of several, done in this order in every demonstration (repeat it: "
                             "--step banana:bowl --step apple:cup); instead of --object, --target and --action")
    parser.add_argument("--robot-model", choices=ROBOT_MODELS,
                        help="robot model (same kinematics; default: primitive, fast; yumi with --gui)")
    parser.add_argument("--gui", action="store_true",
                        help="teach it yourself in PyBullet's window: drag the magenta handle, up/down arrows for "
                        "height; keys p pick, d drop, l place, n next demonstration, q quit (needs a display)")
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from sim.demonstrator import record_demonstrations
    from sim.scene import demonstration_scene, load_scene

    check_output_dir(args.output, "demonstrations", force=args.force)
    check_outputs_apart([], inputs=[("--scene", args.scene)], output_folders=[("-o", args.output)])
    args.robot_model = args.robot_model or ("yumi" if args.gui else "primitive")
    try:
        steps = task_steps(args)
        first = steps[0]
        if args.scene:
            scene = load_scene(args.scene)
        elif len(steps) > 2:
            raise BadInputError(f"{len(steps)} steps: the built-in scene holds two at most; give a --scene")
        else:
            second = (steps[1].object_category, steps[1].target_category) if len(steps) == 2 else None
            scene = demonstration_scene(first.object_category, first.target_category, second)
        with staged_folder(args.output) as staging:
            if args.gui:
                demo_set = _lead_through(scene, steps, args, staging)
            else:
                demo_set = record_demonstrations(scene, args.n, staging, seed=args.seed,
                                                 robot_model=args.robot_model, task=steps)
            if not demo_set.demonstrations:
                raise TaskFailedError(f"no demonstration was recorded; nothing written to {args.output}")
    except SkillError as exc:
        raise TaskFailedError(f"the demonstrator failed: {exc}") from exc
    except OSError as exc:
        raise BadInputError(f"cannot write {args.output}: {exc.strerror or exc}") from exc
    recorded = len(demo_set.demonstrations)
    count = f"{recorded} of the {args.n} demonstrations asked for" if recorded < args.n else f"{recorded} demonstrations"
    print(f"recorded {count} in {args.output} (frames: {', '.join(demo_set.frames)})")
    return 0


def _category(text: str) -> str:
    return text.replace("_", " ").strip().lower()


def task_steps(args: argparse.Namespace) -> tuple[DemonstrationTask, ...]:
    """The steps to demonstrate: each ``--step OBJECT:TARGET[:ACTION]``, or the one of --object/--target/--action."""
    from sim.demonstrator import DemonstrationTask

    if not args.step:
        obj, target = _category(args.object or "banana"), _category(args.target or "bowl")
        if obj == target:
            raise BadInputError(f"--object and --target are both {obj!r}; the object goes into something else")
        pairs = [(obj, target, args.action or "drop")]
    else:
        if args.object is not None or args.target is not None or args.action is not None:
            raise BadInputError("--step replaces --object, --target and --action: give one or the other")
        pairs = []
        for text in args.step:
            parts = text.split(":")
            if len(parts) not in (2, 3) or not all(p.strip() for p in parts):
                raise BadInputError(f"--step {text!r}: expected OBJECT:TARGET or OBJECT:TARGET:drop|place")
            action = parts[2].strip() if len(parts) == 3 else "drop"
            if action not in ("drop", "place"):
                raise BadInputError(f"--step {text!r}: the action is drop or place, not {action!r}")
            pairs.append((_category(parts[0]), _category(parts[1]), action))
    for (obj, target, _), text in zip(pairs, args.step or [], strict=False):
        if obj == target:
            raise BadInputError(f"--step {text!r}: {obj!r} would go into itself; the object goes into something else")
    return tuple(DemonstrationTask(object_category=o, target_category=t, action=a) for o, t, a in pairs)


@contextlib.contextmanager
def staged_folder(final: str | os.PathLike[str]) -> Iterator[Path]:
    """A fresh hidden folder beside ``final``, renamed into its place when the block ends normally.

    Why: a demonstration set is one unit. Recording into ``final`` itself mixed a new set with an
    old one (``-n 5`` then ``-n 3`` left five), and a crash left half of one. The block's folder
    replaces ``final`` whole (the old one is moved aside first, then deleted); on an error it is
    deleted and ``final`` is left as it was. Staging folders left by a killed run are hidden
    (``.NAME.*.part``), ignored by ``learn``, and removed by the next recording.
    """
    target = Path(final)
    parent = target.parent if str(target.parent) else Path(".")
    parent.mkdir(parents=True, exist_ok=True)
    for stale in parent.glob(f".{target.name}.*.part"):
        shutil.rmtree(stale, ignore_errors=True)
    staging = Path(tempfile.mkdtemp(prefix=f".{target.name}.", suffix=".part", dir=parent))
    try:
        yield staging
        old = None
        if target.exists():
            old = Path(tempfile.mkdtemp(prefix=f".{target.name}.", suffix=".part", dir=parent))
            os.replace(target, old / "old")
        os.replace(staging, target)
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)
    finally:
        shutil.rmtree(staging, ignore_errors=True)


def _lead_through(scene: Scene, task: tuple[DemonstrationTask, ...], args: argparse.Namespace,
                  out_dir: Path) -> DemonstrationSet:
    """The person teaches in PyBullet's window, paced by the wall clock."""
    from core.clock import RealtimeClock
    from sim.gui import require_display
    from sim.leadthrough import KEYS, lead_through_async

    require_display()
    keys = ", ".join(f"{k} {v}" for k, v in KEYS.items())
    print(f"lead-through: drag the magenta handle with the mouse (the gripper follows), up/down "
          f"arrows for height, the slider for yaw; keys: {keys}. The demonstrations are written to {args.output} when you finish.", flush=True)
    return asyncio.run(lead_through_async(scene, args.n, out_dir, RealtimeClock(), task=task, seed=args.seed,
                                          robot_model=args.robot_model, gui=True, robot_visual="full"))
