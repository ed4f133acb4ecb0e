"""The workspace the robot and the person share: the table, where objects may stand, where the person is.

Why in core: the simulator builds the table from these figures, scene files are checked against
them, the dialogue asks about "your left side of the table" relative to its centre, the relation
networks are trained on scenes laid out the same way, and the ROS 2 agent (which has no simulator)
needs them too. Every one of those layers may import core, so each figure is written once, here.

Base frame, metres: x away from the robot (toward the person), y to the robot's left, z up from
the table top.
"""

from __future__ import annotations

import math

#: The table slab's centre: the physical table, and the reference point of the questions about the
#: table's sides and middle ("on your left side of the table").
TABLE_CENTRE_M = (0.30, 0.0)
#: The slab's half extents (x, y, z): a 1.1 x 1.4 m top, 4 cm thick, whose top face is z = 0.
TABLE_HALF_EXTENTS_M = (0.55, 0.70, 0.02)
#: The part of the table objects may stand on (the robot's body is behind x = 0.15; a scene is refused
#: when an object's footprint leaves it).
TABLE_X_RANGE_M = (0.15, 0.80)
TABLE_Y_RANGE_M = (-0.60, 0.60)
#: Where the person stands unless a scene says otherwise: across the table from the robot, facing it.
DEFAULT_USER_POSITION_M = (1.2, 0.0)
#: How far the person stands from the table's centre by default (the relation networks are trained on
#: people standing this far from it, all round the table).
DEFAULT_USER_DISTANCE_M = math.dist(DEFAULT_USER_POSITION_M, TABLE_CENTRE_M)
