# `ratatouille replay` of a Jackal session bag (docs/robot.md): params/stacks/replay_mux.yaml with
# the robot's mux settings (Clearpath's joystick scales) on the replay stack's own topic names
# (the bag player plays the robot's /j100_XXXX/joy_teleop/joy as joy, the fake Jackal listens on
# platform/cmd_vel):
#   ratatouille replay BAG --stack params/robot/jackal_j100/replay.yaml --topics params/robot/jackal_j100/bag_topics.yaml
name: jackal-j100-replay
extends: params/stacks/replay_mux.yaml
nodes:
  override_mux:
    module: ratatouille_nodes.override_mux
    params: params/robot/jackal_j100/nodes/override_mux.yaml
    set: {autonomous_topic: /vtr/command, autonomous_stamped: false, output_topic: platform/cmd_vel, joy_topic: joy,
          estop_topic: /ratatouille/estop}
