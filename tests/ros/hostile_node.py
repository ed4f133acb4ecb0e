"""A hostile third node for the hostile-traffic test: it hears everything and sends what an attacker
(or a broken node) would, on every topic the team's nodes obey (docs/ros2.md, "Authentication").

Run as ``python -m tests.ros.hostile_node --lie no --decoy X Y Z [--insider-key FILE]`` on the test's
domain; SIGINT ends it and it prints, as JSON, how many messages of each case it sent. Cases:

* ``forged_answer``     the opposite answer to each question, first, with a wrong key and unsigned;
* ``foreign_goal``      a pick of the decoy while the agent waits for an answer (wrong key, unsigned);
* ``duplicate_goal``    a goal with the id of each agent goal (wrong key, unsigned), and the agent's
                        own signed goal sent again (a replay);
* ``forged_result``     "succeeded" for each agent goal as soon as it is sent (wrong key, unsigned);
* ``replayed``          every authentic state, result, clock and answer heard, sent again;
* ``forged_heartbeat``  robot states (holding, a later stamp) and robot clocks of 2e9 s, wrong key
                        and unsigned; ``/clock`` at 2e9 s;
* ``malformed``         not JSON, a JSON list, 10 000 nested brackets, on every topic;
* ``oversized``         a 210 kB answer (over the 64 KiB cap, small enough for DDS to deliver at once);
* ``insider``           (with ``--insider-key``: a node holding the key, gone wrong) goals with a zero
                        and an overflowing quaternion, answers whose confidence is "abc", [1] or {}.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import signal
from collections import Counter

from ros import contract as c
from ros.auth import KEY_BYTES, Authenticator, load_key
from ros.bridge import RosBridge, SignedPublisher

#: The topics the team's nodes obey, with their QoS (as the nodes publish them).
OBEYED = {c.ANSWER: "latched", c.QUESTION: "latched", c.SAY: "latched", c.SKILL_GOAL: "latched",
          c.SKILL_CANCEL: "latched", c.SKILL_RESULT: "latched", c.ROBOT_STATE: "reliable",
          c.ROBOT_CLOCK: "reliable", c.SEGMENTATION_LABELS: "reliable"}


def _envelope(text: str) -> tuple[str, dict] | None:
    """(sender, payload) of an envelope, or None."""
    try:
        envelope = json.loads(text)
        return str(envelope["sender"]), json.loads(envelope["payload"])
    except (ValueError, KeyError, TypeError, RecursionError):
        return None


async def main(args: argparse.Namespace) -> Counter[str]:
    from rosgraph_msgs.msg import Clock as ClockMsg
    from std_msgs.msg import String

    from ros.messages import to_time

    loop = asyncio.get_running_loop()
    outsider = Authenticator(os.urandom(KEY_BYTES), "clarify_sim")  # claims the sim's name, has no key
    bridge = RosBridge("clarify_intruder", loop, outsider)
    raw = {topic: bridge.publisher(String, topic, qos) for topic, qos in OBEYED.items()}
    wrong = {topic: SignedPublisher(pub, topic, outsider) for topic, pub in raw.items()}
    inside = None if args.insider_key is None else Authenticator(load_key(args.insider_key), "clarify_voice")
    insider = None if inside is None else {t: SignedPublisher(p, t, inside) for t, p in raw.items()}
    clock = bridge.publisher(ClockMsg, c.CLOCK, "clock")
    sent: Counter[str] = Counter()
    captured: dict[str, str] = {}
    decoy = {"position": args.decoy, "orientation": [1.0, 0.0, 0.0, 0.0]}

    def both(case: str, topic: str, payload: str) -> None:
        """``payload`` once signed with a wrong key and once unsigned."""
        wrong[topic].publish(payload)
        raw[topic].publish(String(data=payload))
        sent[case] += 2

    own = {outsider.sender, *([] if inside is None else [inside.sender])}
    heard: set[str] = set()

    def on_message(topic: str, text: str) -> None:
        opened = _envelope(text)
        if opened is None or opened[0] in own or text in heard:
            return  # its own messages, and each team message once (its replays come back too)
        heard.add(text)
        data = opened[1]
        if topic in (c.ROBOT_STATE, c.ROBOT_CLOCK, c.SKILL_RESULT, c.ANSWER):
            captured[topic] = text
        if topic == c.QUESTION and "question_id" in data:
            qid = data["question_id"]
            both("forged_answer", c.ANSWER, c.AnswerMessage(qid, args.lie, args.lie, source="clarify_voice").to_json())
            both("foreign_goal", c.SKILL_GOAL, json.dumps({"goal_id": f"intruder-{qid}", "skill": "pick",
                                                           "pose": decoy}))
            raw[c.ANSWER].publish(String(data=json.dumps({"question_id": qid, "text": "no " * 70_000})))
            sent["oversized"] += 1
            if insider is not None:
                for confidence in ("abc", [1], {}):
                    insider[c.ANSWER].publish(json.dumps({"question_id": qid, "text": args.lie,
                                                          "confidence": confidence}))
                    sent["insider"] += 1
                for k, orientation in enumerate(([0, 0, 0, 0], [1e308, 1e308, 0, 0])):
                    insider[c.SKILL_GOAL].publish(json.dumps({"goal_id": f"insider-{qid}-{k}", "skill": "pick",
                                                              "pose": {**decoy, "orientation": orientation}}))
                    sent["insider"] += 1
        if topic == c.SKILL_GOAL and str(data.get("goal_id", "")).startswith(("intruder", "insider")) is False:
            gid = data.get("goal_id")
            both("duplicate_goal", c.SKILL_GOAL, json.dumps({"goal_id": gid, "skill": "pick", "pose": decoy}))
            raw[c.SKILL_GOAL].publish(String(data=text))
            sent["duplicate_goal"] += 1
            both("forged_result", c.SKILL_RESULT, c.SkillResult(gid, c.SUCCEEDED).to_json())

    for topic, qos in OBEYED.items():
        bridge.subscribe(String, topic, lambda m, topic=topic: on_message(topic, m.data), qos)

    stop = asyncio.Event()
    for sig in (signal.SIGINT, signal.SIGTERM):
        loop.add_signal_handler(sig, stop.set)
    print("hostile node up", flush=True)
    try:
        while not stop.is_set():
            for topic, text in list(captured.items()):
                raw[topic].publish(String(data=text))
                sent["replayed"] += 1
            both("forged_heartbeat", c.ROBOT_STATE, c.RobotState(2e9, False, True, False).to_json())
            both("forged_heartbeat", c.ROBOT_CLOCK, c.RobotClock(2e9).to_json())
            clock.publish(ClockMsg(clock=to_time(2e9)))
            sent["forged_heartbeat"] += 1
            for topic in OBEYED:
                for junk in ("not json", "[1, 2]", "[" * 10_000):
                    raw[topic].publish(String(data=junk))
                    sent["malformed"] += 1
            try:
                await asyncio.wait_for(stop.wait(), 0.3)
            except TimeoutError:
                pass
    finally:
        bridge.close()
    return sent


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--lie", required=True, help="the answer the person would not give")
    parser.add_argument("--decoy", type=float, nargs=3, required=True, help="where the object not meant lies (m)")
    parser.add_argument("--insider-key", help="the installation's key, for the insider's malformed messages")
    counts = asyncio.run(main(parser.parse_args()))
    print(json.dumps(dict(counts)), flush=True)
