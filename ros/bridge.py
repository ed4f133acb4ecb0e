"""One ROS 2 node beside an asyncio event loop: rclpy spins on its own thread, the loop never blocks.

Why: rclpy has its own executor, and its callbacks run on the thread that spins it. The bridge
spins a private executor (with its own rclpy Context, so several nodes can live in one process,
as tests need) on a daemon thread and hands every message to the loop with
``loop.call_soon_threadsafe``; publishing happens on the loop's thread. Nothing here waits.

Our JSON payloads travel signed (:mod:`ros.auth`): :meth:`RosBridge.signed_publisher` seals what
is published, :meth:`RosBridge.subscribe_signed` opens what arrives on the ROS thread and hands
only authentic payloads to the loop, with their sender. A callback that raises is one log line
and the message is dropped: no message, however made, takes a node down. rclpy's own SIGINT
handler is not installed (it would shut the context under a running node); the CLI handles signals.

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

from ros.auth import Authenticator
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
    """A named rclpy node spun on a thread; subscriptions call back on the asyncio loop.

    ``auth`` signs and checks the JSON payloads of :meth:`signed_publisher` and :meth:`subscribe_signed`.
    """

    def __init__(self, name: str, loop: asyncio.AbstractEventLoop, auth: Authenticator) -> None:
        rclpy = require_rclpy()
        from rclpy.context import Context
        from rclpy.executors import SingleThreadedExecutor
        from rclpy.signals import SignalHandlerOptions

        self.loop = loop
        self.auth = auth
        self._context = Context()
        rclpy.init(context=self._context, signal_handler_options=SignalHandlerOptions.NO)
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
            self._post(topic, callback, msg)

        return self.node.create_subscription(msg_type, topic, on_message, _qos(qos, depth))

    def signed_publisher(self, topic: str, qos: str = "reliable", depth: int = 10) -> SignedPublisher:
        """A publisher of signed JSON payloads (``std_msgs/String``) on ``topic``."""
        from std_msgs.msg import String

        return SignedPublisher(self.publisher(String, topic, qos, depth), topic, self.auth)

    def subscribe_signed(self, topic: str, callback: Callable[[str, str], None], qos: str = "reliable",
                         depth: int = 10) -> Any:
        """Call ``callback(payload, sender)`` on the loop for every authentic message on ``topic``.

        The envelope is checked here, on the ROS thread: a flood of forged or oversized messages
        costs that thread, never the event loop.
        """
        from std_msgs.msg import String

        def on_message(msg: Any) -> None:
            try:
                opened = self.auth.open(topic, msg.data)
            except Exception as exc:  # noqa: BLE001 - the ROS thread must keep spinning, whatever arrives
                log.error("dropped a message on %s: %s: %s", topic, exc.__class__.__name__, str(exc)[:200])
                return
            if opened is not None:
                self._post(topic, callback, opened.payload, opened.sender)

        return self.node.create_subscription(String, topic, on_message, _qos(qos, depth))

    def _post(self, topic: str, callback: Callable[..., None], *args: Any) -> None:
        """Run ``callback(*args)`` on the loop; an exception there is one line, and the message is gone."""

        def guarded() -> None:
            try:
                callback(*args)
            except Exception as exc:  # noqa: BLE001 - a message must never take the node down
                log.error("dropped a message on %s: %s: %s", topic, exc.__class__.__name__, str(exc)[:200])

        if not self._closed:
            try:
                self.loop.call_soon_threadsafe(guarded)
            except RuntimeError:  # the loop closed under us: the node is going away
                pass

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


class SignedPublisher:
    """Publishes JSON payloads sealed by the node's :class:`~ros.auth.Authenticator` (on the loop's thread)."""

    def __init__(self, publisher: Any, topic: str, auth: Authenticator) -> None:
        self._publisher = publisher
        self.topic = topic
        self._auth = auth

    def publish(self, payload: str) -> None:
        from std_msgs.msg import String

        self._publisher.publish(String(data=self._auth.seal(self.topic, payload)))

    def get_subscription_count(self) -> int:
        return int(self._publisher.get_subscription_count())
