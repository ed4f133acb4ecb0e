"""ROS 2 plumbing shared by the sim, agent and voice nodes: the interface contract and one bridge.

Why a package of its own: the simulator's node (:mod:`sim.sim_node`) and the agent's nodes
(:mod:`agent.ros`) speak the same topics, and ``sim`` may not import ``agent``. This package holds
what both need — topic names, frame ids and the JSON payloads (:mod:`ros.contract`), the signed
envelope they travel in (:mod:`ros.auth`), message conversions (:mod:`ros.messages`), the
rclpy-to-asyncio bridge (:mod:`ros.bridge`) and the Clock that follows the robot's
(:mod:`ros.clock`) — and imports only ``core`` and ``vision``.

rclpy is an optional extra (``pip install 'clarify-bt[ros]'``): only :func:`ros.env.require_rclpy`
and the modules it guards import it, so every other command works without it. docs/ros2.md is
the contract a real robot driver, camera or speech stack implements to take a node's place.
"""
