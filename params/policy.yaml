# policy: policy state -> model -> command + action chunk.
/**:
  ros__parameters:
    checkpoint: models/ratatouille_cpu.pt  # policy file (relative to the working directory)
    execution_mode: receding    # receding (first action, re-plan each step) or ensemble
    ensemble_m: 0.1             # temporal ensembling: weight exp(-m * i), i = 0 the oldest plan
    state_timeout: 0.5          # s: zero command when the latest state is older (header stamp)
    watchdog_rate_hz: 20.0
    frame_id: base_link
    torch_threads: 1
    state_topic: /ratatouille/state
    cmd_topic: /ratatouille/policy/cmd_vel
    chunk_topic: /ratatouille/policy/action_chunk
