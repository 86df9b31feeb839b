# Expert-override data collection in simulation (docs/bags.md): the MPC is the autonomous
# source, the simulator's expert holds the joystick (sim_bridge expert_joystick: Joy through
# the real mux), the tracker and state node run as on the robot, and the recorder writes a bag.
# `ratatouille collect-bags` sets sim_bridge.scenario/seed and recorder.bag per episode.
name: sim-collect
use_sim_time: true
nodes:
  sim_bridge:
    module: ratatouille_nodes.sim_bridge
    params: params/sim_bridge.yaml
    use_sim_time: false
    ends_stack: true
    set: {expert_joystick: true, min_warmup_s: 3.0}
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
  tracker:
    module: ratatouille_nodes.tracker
    params: params/tracker.yaml
  state:
    module: ratatouille_nodes.state
    params: params/state.yaml
  recorder:
    module: ratatouille_nodes.recorder
    params: params/recorder.yaml
