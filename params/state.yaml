# state: tracks + localised pose + taught path + executed commands -> the policy state every state.dt.
# Defaults: StateNodeParams (ratatouille_nodes/state.py) and AssemblerConfig / StateConfig
# (ratatouille.core.state_assembly, ratatouille.core.state). With `checkpoint` set the state's
# shape and period (state.dt, state.history_steps, state.path_nodes_behind, state.path_nodes_ahead,
# state.path_spacing) come from the checkpoint's contract; set one here only to repeat it
# (a different value makes the node refuse to start). predict_tracks_to_tick (true) moves each track
# from its estimate's stamp to the tick with its velocity, by at most max_prediction_s (0.5 s);
# bag extraction applies the same rule (`ratatouille extract --no-predict-tracks` for bags of a node run
# without it; docs/ros.md, "Latency"). Only what differs from the defaults below.
/**:
  ros__parameters: {}
