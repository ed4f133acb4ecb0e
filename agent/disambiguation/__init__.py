"""The paper's disambiguation framework, free of robot, vision, speech and simulator.

==================  ==========================================================================
``relations``       spatial relations from the person's viewpoint (left of, behind, close to, …)
``questions``       the question generator: a candidate by its most informative relation
``policies``        which candidate (or group) to ask about next, and when the belief suffices
``intents``         answer understanding: text → yes / no / left / right / repeat / other
``dialogue``        one disambiguation: ask, listen with a timeout, understand, resolve
``channel``         the answer-channel protocol every kind of person implements
``models``          the relation networks (the paper's RPN and RIN), in numpy at run time
==================  ==========================================================================

It imports only :mod:`core` (an import contract in pyproject.toml keeps it so), so the same
framework serves the simulator, a real robot and a ROS 2 system.
"""
