"""The ground every other package stands on: stdlib, numpy, PyYAML and pydantic only; imports nothing of ours.

==================  ==========================================================================
``clock``           the Clock family: real time and simulated (discrete-event) time
``pose``            rigid-body poses and quaternion algebra, metres, ROS order (x, y, z, w)
``atomic_io``       files written whole or not at all
``worker``          one single-thread worker for every blocking engine (PyBullet, vosk, TTS)
``robot``           the Robot protocol the tree acts through, and the skill error tree
``demonstrations``  the paper's demonstration file format (its schema in pydantic)
``inputs``          reading what the user gave: regular files, size caps, output paths checked first
``safe_yaml``       YAML without aliases, duplicate keys or deep nesting
``validation``      shared schema types and one-line schema errors (pydantic: why, see there)
``errors``          the error root, and the one table that maps errors to exit statuses
==================  ==========================================================================
"""
