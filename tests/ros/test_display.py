"""What the agent node shows: the frames' names are latched and sent when the naming changes, so a
display whose discovery was slow (seconds, on a loaded machine) still learns the namings it missed."""

from __future__ import annotations

import asyncio
import json
from types import SimpleNamespace

import pytest

from ros.env import require_rclpy

require_rclpy()

from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy  # noqa: E402
from std_msgs.msg import String  # noqa: E402

from agent.ros.agent_node import NAMINGS_KEPT, _Display  # noqa: E402
from core.clock import SimClock  # noqa: E402
from ros import contract as c  # noqa: E402
from ros.auth import KEY_BYTES, Authenticator  # noqa: E402
from ros.bridge import RosBridge  # noqa: E402
from tests.fakes import see, sighting  # noqa: E402
from vision.registry import FrameRegistry  # noqa: E402

ROOT = {"0": SimpleNamespace(name="root", status=SimpleNamespace(name="RUNNING"))}


@pytest.fixture(autouse=True)
def own_domain(monkeypatch: pytest.MonkeyPatch, ros_domain: int) -> None:
    monkeypatch.setenv("ROS_DOMAIN_ID", str(ros_domain))
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")


def test_a_display_that_joins_late_gets_every_naming_once() -> None:
    registry = FrameRegistry()
    left, right = sighting("banana", 0.40, -0.20), sighting("banana", 0.45, 0.10)
    see(registry, [left, right, sighting("bowl", 0.55, 0.25)])

    async def main() -> list[list[str]]:
        loop = asyncio.get_running_loop()
        auth = Authenticator(bytes(KEY_BYTES), "display")  # the displays are not signed: any key will do
        agent, late = RosBridge("agent_display", loop, auth), RosBridge("late_display", loop, auth)
        try:
            display = _Display(agent, registry, SimClock())
            display(1, ROOT)
            display(2, ROOT)  # the same naming: not sent again
            registry.resolve("banana", registry.lookup("banana_2").instance_id)
            display(3, ROOT)
            heard: list[list[str]] = []
            latched = QoSProfile(depth=NAMINGS_KEPT, reliability=ReliabilityPolicy.RELIABLE,
                                 durability=DurabilityPolicy.TRANSIENT_LOCAL)
            late.node.create_subscription(String, c.FRAME_NAMES, lambda m: heard.append(json.loads(m.data)), latched)
            for _ in range(200):  # discovery, then the history
                if len(heard) >= 2:
                    break
                await asyncio.sleep(0.05)
            await asyncio.sleep(0.3)  # nothing more arrives
            return heard
        finally:
            late.close()
            agent.close()

    heard = asyncio.run(main())
    assert heard == [["banana_1", "banana_2", "bowl"], ["banana_1", "banana", "bowl"]], heard
