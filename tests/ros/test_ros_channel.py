"""The person over ROS 2: any node may answer a question on the answer topic; no answer is silence;
and no question is asked about a scene the camera stopped showing."""

from __future__ import annotations

import asyncio

import pytest

from ros.env import require_rclpy

require_rclpy()

from std_msgs.msg import String  # noqa: E402

from agent.disambiguation.channel import Heard, Question  # noqa: E402
from agent.ros.channel import FreshSceneChannel, RosChannel, StaleSceneError  # noqa: E402
from core.clock import RealtimeClock  # noqa: E402
from ros import contract as c  # noqa: E402
from ros.auth import KEY_BYTES, Authenticator
from ros.bridge import RosBridge  # noqa: E402

QUESTION = Question("Is it the banana more to your left?", "banana", ("banana_1",), ("banana_1", "banana_2"))


#: The key the nodes of these tests share (one process, one installation).
KEY = bytes(range(KEY_BYTES))


@pytest.fixture(autouse=True)
def own_domain(monkeypatch: pytest.MonkeyPatch, ros_domain: int) -> None:
    monkeypatch.setenv("ROS_DOMAIN_ID", str(ros_domain))
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")


def test_a_plain_node_answers_on_the_topic_and_the_channel_hears_it():
    async def main() -> tuple[Heard, list[c.QuestionMessage]]:
        loop = asyncio.get_running_loop()
        person = RosBridge("keyboard_node", loop, Authenticator(KEY, "keyboard_node"))
        agent = RosBridge("agent_under_test", loop, Authenticator(KEY, "agent_under_test"))
        intruder = RosBridge("intruder", loop, Authenticator(bytes(KEY_BYTES), "intruder"))
        try:
            asked: list[c.QuestionMessage] = []
            answers = person.signed_publisher(c.ANSWER, "latched")
            forged, unsigned = intruder.signed_publisher(c.ANSWER, "latched"), intruder.publisher(String, c.ANSWER, "latched")

            async def respond(question: c.QuestionMessage) -> None:
                # The intruder answers first, twice: "no" under a wrong key, then with no signature at all;
                # the person answers once the agent has had (and dropped) both.
                no = c.AnswerMessage(question.question_id, "no", "no", source="intruder").to_json()
                forged.publish(no)
                unsigned.publish(String(data=no))
                for _ in range(500):
                    if agent.auth.drops["forged"] and agent.auth.drops["unsigned"]:
                        break
                    await asyncio.sleep(0.02)
                answers.publish(c.AnswerMessage(question.question_id, "yes, that one", "yes",
                                                source="keyboard_node").to_json())

            def on_question(text: str, sender: str) -> None:
                question = c.QuestionMessage.from_json(text)
                asked.append(question)
                responding.append(loop.create_task(respond(question)))

            responding: list[asyncio.Task[None]] = []
            person.subscribe_signed(c.QUESTION, on_question, "latched")
            channel = RosChannel(agent, RealtimeClock())
            heard = await asyncio.wait_for(channel.ask(QUESTION, listen_timeout_s=20.0), 30.0)
            assert (agent.auth.drops["forged"], agent.auth.drops["unsigned"]) == (1, 1)
            return heard, asked
        finally:
            intruder.close()
            agent.close()
            person.close()

    heard, asked = asyncio.run(main())
    assert heard.text == "yes, that one" and heard.source == "keyboard_node"
    assert [q.text for q in asked] == [QUESTION.text] and asked[0].candidates == ("banana_1", "banana_2")


def test_nobody_answering_is_silence_after_the_listening_timeout():
    async def main() -> Heard:
        bridge = RosBridge("agent_alone", asyncio.get_running_loop(), Authenticator(KEY, "agent_alone"))
        try:
            return await RosChannel(bridge, RealtimeClock()).ask(QUESTION, listen_timeout_s=0.3)
        finally:
            bridge.close()

    assert asyncio.run(main()) == Heard("")


class _Person:
    def __init__(self) -> None:
        self.asked: list[Question] = []

    async def say(self, text: str) -> None: ...

    async def ask(self, question: Question, listen_timeout_s: float) -> Heard:
        self.asked.append(question)
        return Heard("yes")

    async def close(self) -> None: ...


def test_no_question_about_a_scene_the_camera_stopped_showing():
    person, age = _Person(), [0.5]
    channel = FreshSceneChannel(person, lambda: age[0], max_age_s=2.0)
    assert asyncio.run(channel.ask(QUESTION, 5.0)) == Heard("yes")
    age[0] = 2.5
    with pytest.raises(StaleSceneError, match="sent nothing for 2.5 s"):
        asyncio.run(channel.ask(QUESTION, 5.0))
    assert len(person.asked) == 1 and channel.refused == 1


def test_a_late_frame_is_waited_for_before_a_question_is_refused():
    """A frame late because the agent was busy is not a dead camera: the next frame lets the question go."""
    person, age = _Person(), [2.5]

    async def next_frame() -> None:
        await asyncio.sleep(0)
        age[0] = 0.1  # the camera's next frame arrived

    channel = FreshSceneChannel(person, lambda: age[0], max_age_s=2.0, next_frame=next_frame)
    assert asyncio.run(channel.ask(QUESTION, 5.0)) == Heard("yes")
    assert len(person.asked) == 1 and channel.waited == 1 and channel.refused == 0


def test_no_next_frame_after_the_wait_refuses_the_question():
    person, age = _Person(), [2.5]

    async def silent() -> None:
        age[0] = 4.5  # the camera's own wait passed with nothing
        raise TimeoutError("no camera frame for 2.0 s")

    channel = FreshSceneChannel(person, lambda: age[0], max_age_s=2.0, next_frame=silent)
    with pytest.raises(StaleSceneError, match="sent nothing for 4.5 s"):
        asyncio.run(channel.ask(QUESTION, 5.0))
    assert person.asked == [] and channel.refused == 1
