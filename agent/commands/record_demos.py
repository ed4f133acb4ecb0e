"""``clarify-bt record-demos --scene S -n 3 -o DIR [--seed N] [--gui]``: teach by demonstration.

A scripted demonstrator (sim/demonstrator.py) moves the simulated YuMi's gripper as a person would
in lead-through mode and records the end effector in every candidate frame, in the paper's format.
"""

from __future__ import annotations

import argparse
import os

from agent.errors import BadInputError, TaskFailedError
from bt.robot import SkillError


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "record-demos",
        help="record demonstrations in the simulator",
        description="Record pick-and-drop demonstrations of the simulated YuMi in the paper's format.",
    )
    parser.add_argument("--scene", help="scene YAML (default: a built-in banana, bowl and apple)")
    parser.add_argument("-n", type=int, default=3, help="number of demonstrations (default: 3)")
    parser.add_argument("-o", "--output", required=True, metavar="DEMOS_DIR", help="folder to write")
    parser.add_argument("--seed", type=int, default=0, help="random seed of the placements (default: 0)")
    parser.add_argument("--object", default="banana", help="category to pick (default: banana)")
    parser.add_argument("--target", default="bowl", help="category to drop it in (default: bowl)")
    parser.add_argument("--action", choices=("drop", "place"), default="drop")
    parser.add_argument("--robot-model", choices=("yumi", "primitive"), default="primitive",
                        help="robot collision model (same kinematics; default: primitive, fast)")
    parser.add_argument("--gui", action="store_true", help="lead-through in PyBullet's GUI window")
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from sim.demonstrator import DemonstrationTask, record_demonstrations
    from sim.scene import SceneError, demonstration_scene, load_scene

    if args.n < 1:
        raise BadInputError(f"-n must be at least 1, got {args.n}")
    if args.gui:
        if not os.environ.get("DISPLAY") and not os.environ.get("WAYLAND_DISPLAY"):
            raise BadInputError("--gui needs a display (DISPLAY is not set); record without --gui")
        raise BadInputError("--gui lead-through is not available in this version; record without --gui")
    try:
        scene = load_scene(args.scene) if args.scene else demonstration_scene()
        task = DemonstrationTask(object_category=args.object.replace("_", " "),
                                 target_category=args.target.replace("_", " "), action=args.action)
        demo_set = record_demonstrations(scene, args.n, args.output, seed=args.seed,
                                         robot_model=args.robot_model, task=task)
    except SceneError as exc:
        raise BadInputError(str(exc)) from exc
    except SkillError as exc:
        raise TaskFailedError(f"the demonstrator failed: {exc}") from exc
    except OSError as exc:
        raise BadInputError(f"cannot write {args.output}: {exc.strerror or exc}") from exc
    print(f"recorded {len(demo_set.demonstrations)} demonstrations in {args.output} "
          f"(frames: {', '.join(demo_set.frames)})")
    return 0
