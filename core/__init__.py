"""The ground every other package stands on: stdlib, numpy and PyYAML only; imports nothing of ours.

Enforced twice: an import-linter contract in pyproject.toml, and tests/core/test_core_imports.py,
which allows only a whitelist (a new dependency fails there first).

==================  ==========================================================================
``clock``           the Clock family: real time and simulated (discrete-event) time
``pose``            rigid-body poses and quaternion algebra, metres, ROS order (x, y, z, w)
``atomic_io``       files written whole or not at all
``worker``          one single-thread worker for every blocking engine (PyBullet, vosk, TTS)
``robot``           the Robot protocol the tree acts through, and the skill error tree
``demonstrations``  the paper's demonstration file format, checked by plain code
``inputs``          reading what the user gave: regular files, size caps, output paths checked first
``safe_yaml``       YAML without aliases, duplicate keys or deep nesting
``validation``      value checks, one-line schema errors, JSON Schema tidy-up (stdlib only)
``errors``          the error root, and the one table that maps errors to exit statuses
``workspace``       the table, where objects may stand and where the person stands (metres)
``conversation``    how long the person is given to start an answer
==================  ==========================================================================
"""
