# Expert-override data collection on the Jackal (docs/robot.md): VT&R3 repeats the taught path
# (its unstamped /vtr/command is the mux's autonomous source), the expert overrides with
# Clearpath's joystick (deadman held), and `ros2 bag record` records the session (docs/robot.md
# lists the topics). The state node runs without a checkpoint (params/state.yaml's shape), as in
# the simulated collection (params/stacks/sim_collect.yaml); no policy runs.
#   ratatouille launch params/robot/jackal_j100/stack_collect.yaml
name: jackal-j100-collect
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
  override_mux:
    module: ratatouille_nodes.override_mux
    params: params/robot/jackal_j100/nodes/override_mux.yaml
    set: {autonomous_topic: /vtr/command, autonomous_stamped: false}
  markers:
    module: ratatouille_nodes.markers
    params: params/markers.yaml
