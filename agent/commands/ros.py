"""``clarify-bt ros sim|agent|voice``: the simulated YuMi, the agent and the voice as ROS 2 nodes.

The interface between them is docs/ros2.md. The ROS 2 wheels are an optional extra
(``pip install 'clarify-bt[ros]'``); without them this command says so in one line (exit 2).
Nodes find each other through ``ROS_DOMAIN_ID`` and ``ROS_AUTOMATIC_DISCOVERY_RANGE`` as usual,
and obey only messages signed with the installation's key: ``clarify-bt ros keygen -o FILE``
makes one; every node reads it from ``--key FILE`` or ``$CLARIFY_BT_ROS_KEY`` and refuses to start
without it (exit 2).
"""

from __future__ import annotations

import argparse
import asyncio
import json
import signal
import sys
from typing import Any

from agent.commands import options
from agent.detection import DETECTOR_KINDS
from agent.disambiguation.policies import POLICIES
from core.conversation import LISTEN_TIMEOUT_S
from core.errors import BadInputError, TaskFailedError
from core.inputs import check_output_file
from sim.robot_model import ROBOT_MODELS
from speech.recognizers.factory import ENGINES

ROLES = ("sim", "agent", "voice", "keygen")
#: The most camera frames ``ros sim --camera-frames`` may allow before the camera stops.
MAX_CAMERA_FRAMES = 1_000_000
AGENT_USERS = ("sim", "text", "ros")


def _stop_on_signals(stop: asyncio.Event) -> None:
    loop = asyncio.get_running_loop()
    for sig in (signal.SIGINT, signal.SIGTERM):
        loop.add_signal_handler(sig, stop.set)


def _key(args: argparse.Namespace) -> bytes:
    """The installation's key (``--key`` or ``$CLARIFY_BT_ROS_KEY``), checked before any work."""
    from ros.auth import load_key

    return load_key(args.key)


def _load_scene(path: str, view: Any = None) -> Any:
    """The scene, checked as ``view`` (the sim node's robot model and camera) sees it; YuMi's by default."""
    from sim.scene import load_scene

    return load_scene(path, view=view)


# -- sim ------------------------------------------------------------------------------------------


def handle_sim(args: argparse.Namespace) -> int:
    from ros.env import require_rclpy

    require_rclpy()
    from agent.report import objects_report
    from sim.sim_node import SimNode, SimNodeSettings

    if args.report is not None:
        check_output_file(args.report, "report")
    key = _key(args)

    settings = SimNodeSettings(realtime=args.realtime, robot_model=args.robot_model, seed=args.seed,
                               slip_probability=args.slip_probability, camera_frames=args.camera_frames,
                               camera_hz=args.camera_hz)
    from sim.visibility import ViewSettings

    scene = _load_scene(args.scene, ViewSettings(robot_model=settings.robot_model, camera_size=settings.camera_size))

    async def serve() -> Any:
        import time

        stop = asyncio.Event()
        _stop_on_signals(stop)
        node = SimNode(scene, settings, key)
        started = time.perf_counter()
        waiter = asyncio.get_running_loop().create_task(node.run(stop))
        ready = asyncio.get_running_loop().create_task(node.ready.wait())
        await asyncio.wait({waiter, ready}, return_when=asyncio.FIRST_COMPLETED)
        ready.cancel()
        if not waiter.done():
            print(f"sim node up: {len(scene.objects)} objects, {'wall' if args.realtime else 'simulated'} time "
                  "(Ctrl-C ends it and writes the report)", flush=True)
        if args.duration is not None:
            asyncio.get_running_loop().call_later(args.duration, stop.set)
        return await waiter, time.perf_counter() - started

    result, wall_s = asyncio.run(serve())
    print(f"sim node done: {result.goals} skill goal(s), {result.sim_time_s:.1f} s simulated, {wall_s:.1f} s wall",
          flush=True)
    if args.report:
        objects_report(scene, result.start, result.end, result.sim_time_s, wall_s).save(args.report)
    return 0


# -- agent ----------------------------------------------------------------------------------------


def handle_agent(args: argparse.Namespace) -> int:
    from ros.env import require_rclpy

    require_rclpy()

    for path, what in ((args.report, "report"), (args.stats, "link statistics")):
        if path is not None:
            check_output_file(path, what)
    key = _key(args)

    from agent.commands.run import (
        check_intended_marks,
        check_tree_fits_scene,
        print_dialogue,
        print_outcome,
    )
    from agent.ros.agent_node import AgentNodeSettings, person_channel_maker, run_agent
    from agent.runtime import RuntimeSettings
    from agent.users import UserSettings
    from bt.tree_spec import load_tree
    from core.workspace import DEFAULT_USER_POSITION_M

    tree = load_tree(args.tree)
    scene = _load_scene(args.scene) if args.scene else None
    if args.user == "sim" and scene is None:
        raise BadInputError("--user sim needs --scene FILE: the simulated person reads the meant objects from it")
    if scene is not None:
        check_tree_fits_scene(tree, scene)
        if args.user == "sim":
            check_intended_marks(scene)
    user_position = scene.user_position_m if scene is not None else DEFAULT_USER_POSITION_M
    settings = AgentNodeSettings(
        runtime=RuntimeSettings(tick_hz=args.tick_hz, policy=args.policy, listen_timeout_s=args.listen_timeout,
                                **options.dialogue_settings(args, channel=args.user)),
        user_position_m=(float(user_position[0]), float(user_position[1])),
        connect_timeout_s=args.connect_timeout, link_timeout_s=args.link_timeout, skill_timeout_s=args.skill_timeout,
        expect_segmentation=args.detector == "sim")
    from agent.detection import DetectorChoice

    detector = DetectorChoice(args.detector, args.detector_checkpoint, seed=args.seed).make()

    people = UserSettings(kind=args.user, seed=args.seed, listen_timeout_s=args.listen_timeout,
                          noise_p=args.user_noise or 0.0)
    make_channel = person_channel_maker(args.user, people, scene)

    async def agent() -> Any:
        interrupt = asyncio.Event()
        _stop_on_signals(interrupt)
        return await run_agent(tree, settings, make_channel, key, detector, interrupt)

    run = asyncio.run(agent())
    if run.interrupted:
        raise KeyboardInterrupt  # the CLI's one line and exit 130; the skill under way was cancelled
    report = run.report(scene)
    print_dialogue(report)
    print_outcome(report)
    if args.report:
        report.save(args.report)
    if args.stats:
        from core.atomic_io import atomic_write_text

        atomic_write_text(args.stats, json.dumps(run.stats(), indent=2) + "\n")
    if not report.success:
        raise TaskFailedError(report.error or "the task failed")
    return 0


# -- voice ----------------------------------------------------------------------------------------


def handle_voice(args: argparse.Namespace) -> int:
    from ros.env import require_rclpy

    require_rclpy()
    from agent.ros.voice_node import VoiceNodeSettings, serve_voice

    key = _key(args)

    if args.answers is not None:
        from agent.users.answers import read_answers

        read_answers(args.answers)
    from agent.users.errors import ChannelSetupError
    from agent.users.voice import SpeechSettings
    from speech.errors import SpeechError

    speech = SpeechSettings(engine=args.engine, vosk_model=args.vosk_model, listen_timeout_s=args.listen_timeout,
                            answers_file=args.answers)
    settings = VoiceNodeSettings(key=key, kind="answers" if args.answers else args.input, speech=speech)

    async def serve() -> int:
        stop = asyncio.Event()
        _stop_on_signals(stop)
        return await serve_voice(settings, stop, ready=lambda: print("voice node up", flush=True))

    try:
        answered = asyncio.run(serve())
    except (SpeechError, ChannelSetupError) as exc:
        # The audio layer's hint names run's options; the voice node's keyboard is --input text.
        raise BadInputError(str(exc).replace("--user text", "--input text")) from exc
    print(f"voice node done: {answered} answer(s) published", flush=True)
    return 0


# -- keygen ---------------------------------------------------------------------------------------


def handle_keygen(args: argparse.Namespace) -> int:
    from ros.auth import write_key_file

    write_key_file(args.output)
    print(f"wrote a new key to {args.output} (mode 0600): give it to every node with --key {args.output}", flush=True)
    return 0


def handle(args: argparse.Namespace) -> int:
    handler = {"sim": handle_sim, "agent": handle_agent, "voice": handle_voice,
               "keygen": handle_keygen}.get(args.role or "")
    if handler is None:
        from ros.env import require_rclpy

        require_rclpy()  # without the wheels, the install hint is the most useful answer
        print(f"usage: clarify-bt ros {{{','.join(ROLES)}}} ... (clarify-bt ros ROLE --help)", file=sys.stderr)
        return 2
    return handler(args)


def register(sub: argparse._SubParsersAction) -> None:
    parser = sub.add_parser("ros", help="run the simulated YuMi, the agent or the voice as ROS 2 nodes",
                            description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.set_defaults(handler=handle, role=None)
    roles = parser.add_subparsers(dest="role", metavar="ROLE")

    sim = roles.add_parser("sim", help="the PyBullet YuMi: camera, joints, /clock and skills over ROS 2")
    sim.add_argument("--scene", required=True, help="scene YAML (objects, user position)")
    sim.add_argument("--realtime", action="store_true", help="pace to the wall clock (no /clock is published)")
    sim.add_argument("--report", metavar="FILE", help="on exit, write every object's start and end (JSON)")
    sim.add_argument("--robot-model", choices=ROBOT_MODELS, default="yumi")
    sim.add_argument("--seed", type=options.seed, default=0)
    sim.add_argument("--slip-probability", type=options.probability_below(1.0), default=0.0, metavar="P")
    sim.add_argument("--camera-hz", type=options.rate_hz, default=2.0, help="camera frames per second of the node's clock")
    sim.add_argument("--camera-frames", type=options.count(MAX_CAMERA_FRAMES, minimum=0), metavar="N",
                     help="fault injection: the camera stops after N frames to a subscriber")
    sim.add_argument("--duration", type=options.duration_s, metavar="S", help="end after S wall seconds (default: on a signal)")
    _add_key_option(sim)
    sim.set_defaults(handler=handle)

    agent = roles.add_parser("agent", help="the learned tree, acting and asking over ROS 2")
    agent.add_argument("--tree", required=True, help="tree file written by 'clarify-bt learn'")
    agent.add_argument("--user", choices=AGENT_USERS, default="ros",
                       help="sim: a simulated person (needs --scene); text: the keyboard; ros: the dialogue topics")
    agent.add_argument("--scene", help="the scene file the simulated person reads the meant objects from")
    agent.add_argument("--policy", choices=tuple(POLICIES), default="paper")
    agent.add_argument("--seed", type=options.seed, default=0)
    agent.add_argument("--tick-hz", type=options.tick_hz, default=0.4)
    agent.add_argument("--listen-timeout", type=options.seconds, default=LISTEN_TIMEOUT_S, metavar="S")
    options.add_dialogue_options(agent)
    agent.add_argument("--connect-timeout", type=options.seconds, default=60.0, metavar="S",
                       help="wall seconds to wait for the robot node")
    agent.add_argument("--link-timeout", type=options.seconds, default=5.0, metavar="S",
                       help="wall seconds of silence after which the robot node is taken for gone")
    agent.add_argument("--detector", choices=DETECTOR_KINDS, default="sim",
                       help="sim: the segmentation topic (a simulator's); detr: a DETR checkpoint on the colour image")
    agent.add_argument("--detector-checkpoint", metavar="DIR", help="local transformers checkpoint for --detector detr")
    agent.add_argument("--report", metavar="FILE", help="write the run report (JSON)")
    agent.add_argument("--skill-timeout", type=options.seconds, default=120.0, metavar="S",
                       help="wall seconds a skill may take before it is cancelled and the run ends (default 120)")
    agent.add_argument("--stats", metavar="FILE",
                       help="write link measurements (camera rate and size, skill round trips, dropped messages)")
    _add_key_option(agent)
    agent.set_defaults(handler=handle)

    voice = roles.add_parser("voice", help="speak each question, publish the understood answer")
    voice.add_argument("--input", choices=("voice", "text"), default="voice",
                       help="voice: microphone and speaker; text: the keyboard")
    voice.add_argument("--answers", metavar="FILE", help="replay answers (one per line, text or WAV paths)")
    voice.add_argument("--engine", choices=ENGINES, default="auto")
    voice.add_argument("--vosk-model", metavar="DIR")
    voice.add_argument("--listen-timeout", type=options.seconds, default=LISTEN_TIMEOUT_S, metavar="S")
    _add_key_option(voice)
    voice.set_defaults(handler=handle)

    keygen = roles.add_parser("keygen", help="make the key every node signs and checks its messages with")
    keygen.add_argument("-o", "--output", required=True, metavar="FILE",
                        help="the key file to write (mode 0600; an existing file is never replaced)")
    keygen.set_defaults(handler=handle)


def _add_key_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--key", metavar="FILE",
                        help="the installation's key ('clarify-bt ros keygen -o FILE'; default $CLARIFY_BT_ROS_KEY); "
                             "messages not signed with it are dropped")
