# Deployment in simulation: the policy drives through the override mux; the fake Jackal moves;
# the simulator bridge publishes pose, path and ground-truth detections. One episode per run.
name: sim-policy
use_sim_time: true
nodes:
  sim_bridge:
    module: ratatouille_nodes.sim_bridge
    params: params/sim_bridge.yaml
    use_sim_time: false         # it owns /clock
    ends_stack: true
    set: {wait_for_policy: true}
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
