"""The ground every other package stands on: stdlib, numpy and PyYAML only; imports nothing of ours.

==================  ==========================================================================
``clock``           the Clock family: real time and simulated (discrete-event) time
``pose``            rigid-body poses and quaternion algebra, metres, ROS order (x, y, z, w)
``atomic_io``       files written whole or not at all
``worker``          one single-thread worker for every blocking engine (PyBullet, vosk, TTS)
``robot``           the Robot protocol the tree acts through, and the skill error tree
``demonstrations``  the paper's demonstration file format
``errors``          the error root, and the one table that maps errors to exit statuses
==================  ==========================================================================
"""
