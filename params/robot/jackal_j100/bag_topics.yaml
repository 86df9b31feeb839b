# Where a Jackal (J100) session bag recorded with `ros2 bag record` keeps each role's topic
# (docs/robot.md): `ratatouille extract BAG --topics params/robot/jackal_j100/bag_topics.yaml`,
# the same for `ratatouille replay`. Roles not named here keep the topic-table names
# (ratatouille.core.topics.BAG_ROLES), resolved in the namespace. Set the namespace to your
# robot's (its serial: j100_XXXX), or leave it out to have it found from the bag.
namespace: j100_0000
topics:
  joy: joy_teleop/joy                 # Clearpath's joystick
  estop: platform/emergency_stop      # Clearpath's e-stop lock
