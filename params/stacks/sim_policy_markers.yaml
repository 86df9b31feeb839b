# sim_policy.yaml plus the markers node (tracks, local path, executed and candidate chunks as
# MarkerArray topics; params/foxglove_layout.json shows them). A separate stack so that the
# default simulated stacks do not pay for an extra process on a small machine.
name: sim-policy-markers
extends: params/stacks/sim_policy.yaml
nodes:
  markers:
    module: ratatouille_nodes.markers
    params: params/markers.yaml
