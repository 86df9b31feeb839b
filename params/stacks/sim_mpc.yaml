# Data-collection set-up in simulation: the path-tracking MPC is the autonomous source
# (a joystick on `joy` overrides it through the mux). One episode per run.
name: sim-mpc
use_sim_time: true
nodes:
  sim_bridge:
    module: ratatouille_nodes.sim_bridge
    params: params/sim_bridge.yaml
    use_sim_time: false
    ends_stack: true
  fake_jackal:
    module: ratatouille_nodes.fake_jackal
    params: params/fake_jackal.yaml
  override_mux:
    module: ratatouille_nodes.override_mux
    params: params/override_mux.yaml
    set: {autonomous_topic: /vtr/command, autonomous_stamped: false}
  mpc:
    module: ratatouille_nodes.mpc
    params: params/mpc.yaml
