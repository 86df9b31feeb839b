# Replay of a recorded session's mux inputs (docs/bags.md): the bag player owns /clock and plays
# joy, the autonomous source and the e-stop; the override mux and the fake Jackal answer; a
# recorder writes their outputs. `ratatouille replay BAG` sets the bag, the autonomous source,
# the Jackal's initial pose and the recorder's bag, then compares with the recording.
name: replay-mux
use_sim_time: true
nodes:
  bag_player:
    module: ratatouille_nodes.bag_player
    params: params/bag_player.yaml
    use_sim_time: false         # it owns /clock
    ends_stack: true
    set: {wait_for: ["/clock:3", "joy:1", "platform/cmd_vel:2", "/ratatouille/mux/status:1", "platform/odom:1"]}
  override_mux:
    module: ratatouille_nodes.override_mux
    params: params/override_mux.yaml
    set: {autonomous_topic: /vtr/command, autonomous_stamped: false}
  fake_jackal:
    module: ratatouille_nodes.fake_jackal
    params: params/fake_jackal.yaml
  recorder:
    module: ratatouille_nodes.recorder
    params: params/recorder.yaml
    set: {topics: [platform/cmd_vel, /ratatouille/mux/status, platform/odom]}
