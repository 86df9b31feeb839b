# mpc: human-blind path-tracking MPC (stand-in for VT&R3's /vtr/command).
/**:
  ros__parameters:
    rate_hz: 10.0               # VT&R3's control period is 100 ms
    pose_timeout: 0.5           # stop when the localised pose is older than this (s)
    horizon: 16                 # planned steps of 0.25 s
    v_ref: 1.0                  # cruise speed (m/s)
    v_max: 1.0
    omega_max: 1.0
    pose_topic: /vtr/odometry
    path_topic: /vtr/loc_path
    command_topic: /vtr/command
