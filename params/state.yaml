# state: tracks + localised pose + taught path + executed commands -> the policy state every state.dt.
# Defaults: StateNodeParams (ratatouille_nodes/state.py) and AssemblerConfig / StateConfig
# (ratatouille.core.state_assembly, ratatouille.core.state). With `checkpoint` set the state's
# shape and period (state.dt, state.history_steps, state.path_nodes_behind, state.path_nodes_ahead,
# state.path_spacing) come from the checkpoint's contract; set one here only to repeat it
# (a different value makes the node refuse to start). Only what differs from the defaults below.
/**:
  ros__parameters: {}
