"""The bodies the robot must keep apart, as discs (DR-MPC's simulator; docs/background.md, section 3).

One owner for each size: the simulator (``SimConfig``), the reward (``RewardConfig``) and the
safety shield (``ShieldConfig``) take their defaults from here.
"""

#: The Jackal's footprint as a disc (m).
ROBOT_RADIUS = 0.3
#: A person as a disc (m).
HUMAN_RADIUS = 0.3
#: Surface-to-surface clearance below which the reward calls the robot too close (m).
TOO_CLOSE_CLEARANCE = 0.22
