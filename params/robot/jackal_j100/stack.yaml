# Deployment on a Clearpath Jackal (J100, ROS 2 Jazzy) with an Ouster OS0-128 (docs/robot.md):
# ouster-ros's images -> detector -> tracker -> state -> policy -> override_mux, whose output is the
# highest-priority input of Clearpath's twist_mux (which alone publishes platform/cmd_vel). VT&R3
# gives the localised pose and the taught path (/vtr/odometry, /vtr/loc_path).
#   ratatouille launch params/robot/jackal_j100/stack.yaml          (the project's launcher), or
#   ros2 launch ratatouille_nodes ratatouille.launch.py stack:=params/robot/jackal_j100/stack.yaml
# The namespace is the robot's (its serial, j100_XXXX): relative topics (joy_teleop/joy,
# platform/emergency_stop, platform/cmd_vel) resolve under it; the stack's own and VT&R3's and
# ouster-ros's topics are absolute.
name: jackal-j100-deploy
namespace: j100_0000
use_sim_time: false
nodes:
  detector:
    module: ratatouille_nodes.detector
    params: params/detector.yaml
  tracker:
    module: ratatouille_nodes.tracker
    params: params/robot/jackal_j100/nodes/tracker.yaml
  state:
    module: ratatouille_nodes.state
    params: params/state.yaml
    set: {checkpoint: models/ratatouille_cpu.pt}   # build states to this policy's contract (same file as policy's)
  policy:
    module: ratatouille_nodes.policy
    params: params/policy.yaml
    set: {checkpoint: models/ratatouille_cpu.pt}
  override_mux:
    module: ratatouille_nodes.override_mux
    params: params/robot/jackal_j100/nodes/override_mux.yaml
    set: {autonomous_topic: /ratatouille/policy/cmd_vel, autonomous_stamped: true}
  markers:
    module: ratatouille_nodes.markers
    params: params/markers.yaml
