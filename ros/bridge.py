"""One ROS 2 node beside an asyncio event loop: rclpy spins on its own thread, the loop never blocks.

Why: rclpy has its own executor, and its callbacks run on the thread that spins it. The bridge
spins a private executor (with its own rclpy Context, so several nodes can live in one process,
as tests need) on a daemon thread and hands every message to the loop with
``loop.call_soon_threadsafe``; publishing happens on the loop's thread. Nothing here waits.

QoS (docs/ros2.md): ``reliable`` keep-last for state and sensors; ``latched`` (reliable,
transient local) for goals, results, cancels and the dialogue, so a message sent before the
other side matched is still delivered; ``clock`` (best effort, depth 1) as ROS's own /clock.
"""

from __future__ import annotations

import asyncio
import logging
import threading
from collections.abc import Callable
from typing import Any

from ros.env import require_rclpy

log = logging.getLogger(__name__)

#: QoS profile names a topic may use (see the module docstring).
QOS_KINDS = ("reliable", "latched", "clock")


def _qos(kind: str, depth: int) -> Any:
    from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

    if kind == "clock":
        return QoSProfile(depth=1, history=HistoryPolicy.KEEP_LAST, reliability=ReliabilityPolicy.BEST_EFFORT)
    durability = DurabilityPolicy.TRANSIENT_LOCAL if kind == "latched" else DurabilityPolicy.VOLATILE
    return QoSProfile(depth=depth, history=HistoryPolicy.KEEP_LAST, reliability=ReliabilityPolicy.RELIABLE,
                      durability=durability)


class RosBridge:
    """A named rclpy node spun on a thread; subscriptions call back on the asyncio loop."""

    def __init__(self, name: str, loop: asyncio.AbstractEventLoop) -> None:
        rclpy = require_rclpy()
        from rclpy.context import Context
        from rclpy.executors import SingleThreadedExecutor

        self.loop = loop
        self._context = Context()
        rclpy.init(context=self._context)
        self.node = rclpy.create_node(name, context=self._context)
        self._executor = SingleThreadedExecutor(context=self._context)
        self._executor.add_node(self.node)
        self._closed = False
        self._thread = threading.Thread(target=self._spin, name=f"ros-{name}", daemon=True)
        self._thread.start()

    def _spin(self) -> None:
        try:
            while self._context.ok() and not self._closed:
                self._executor.spin_once(timeout_sec=0.05)
        except Exception:
            if not self._closed:
                log.exception("the ROS executor stopped")

    def publisher(self, msg_type: Any, topic: str, qos: str = "reliable", depth: int = 10) -> Any:
        return self.node.create_publisher(msg_type, topic, _qos(qos, depth))

    def subscribe(self, msg_type: Any, topic: str, callback: Callable[[Any], None], qos: str = "reliable",
                  depth: int = 10) -> Any:
        """Call ``callback(msg)`` on the event loop for every message on ``topic``."""

        def on_message(msg: Any) -> None:
            if not self._closed:
                try:
                    self.loop.call_soon_threadsafe(callback, msg)
                except RuntimeError:  # the loop closed under us: the node is going away
                    pass

        return self.node.create_subscription(msg_type, topic, on_message, _qos(qos, depth))

    def close(self) -> None:
        """Stop spinning and release the node (idempotent)."""
        if self._closed:
            return
        self._closed = True
        self._thread.join(timeout=2.0)
        try:
            self._executor.shutdown(timeout_sec=1.0)
            self.node.destroy_node()
            self._context.try_shutdown()
        except Exception:
            log.debug("ROS shutdown", exc_info=True)
