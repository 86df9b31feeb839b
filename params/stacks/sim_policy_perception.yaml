# Deployment in simulation on perceived humans: as sim_policy.yaml, but the simulator bridge
# publishes synthetic Ouster frames (reflectivity + range images, metadata) instead of
# ground-truth detections, and the detector node (YOLOX + range image) feeds the tracker.
name: sim-policy-perception
use_sim_time: true
nodes:
  sim_bridge:
    module: ratatouille_nodes.sim_bridge
    params: params/sim_bridge.yaml
    use_sim_time: false         # it owns /clock
    ends_stack: true
    set: {wait_for_policy: true, publish_images: true, publish_detections: false}
  detector:
    module: ratatouille_nodes.detector
    params: params/detector.yaml
  fake_jackal:
    module: ratatouille_nodes.fake_jackal
    params: params/fake_jackal.yaml
  override_mux:
    module: ratatouille_nodes.override_mux
    params: params/override_mux.yaml
    set: {autonomous_topic: /ratatouille/policy/cmd_vel, autonomous_stamped: true}
  tracker:
    module: ratatouille_nodes.tracker
    params: params/tracker.yaml
  state:
    module: ratatouille_nodes.state
    params: params/state.yaml
    set: {checkpoint: models/ratatouille_cpu.pt}   # build states to this policy's contract (same file as policy's)
  policy:
    module: ratatouille_nodes.policy
    params: params/policy.yaml
    set: {checkpoint: models/ratatouille_cpu.pt}
