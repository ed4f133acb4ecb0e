"""The agent's side of ROS 2: the runtime's world made of topics (docs/ros2.md).

The three nodes are named for what they are: ``agent/ros/agent_node.py`` and
``agent/ros/voice_node.py`` here, and ``sim/sim_node.py`` (the simulated robot, which may not
import ``agent``).

* :mod:`agent.ros.robot`   :class:`RosRobot` — a :class:`core.robot.Robot` whose skills are goals
  to a robot node, with a wall-clock watchdog on that node's heartbeat;
* :mod:`agent.ros.camera`  :class:`RosCamera` — a :class:`vision.camera.Camera` assembled from the
  image, camera info, pose and segmentation topics; :class:`RosPerception` over it;
* :mod:`agent.ros.channel` :class:`RosChannel` — questions and answers on topics (``--user ros``),
  and :class:`FreshSceneChannel`, which asks nothing about a scene the camera no longer shows;
* :mod:`agent.ros.agent_node` the agent node: connects, picks its Clock (the robot's signed clock or the wall),
  and calls :func:`agent.runtime.run_tree` — the same runtime the simulator's run uses;
* :mod:`agent.ros.voice_node` the voice node: speaks each question, publishes the answer.

rclpy is imported only inside these modules' functions (through :mod:`ros.bridge`).
"""
