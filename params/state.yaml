# state: tracks + localised pose + taught path + executed commands -> policy state every dt.
/**:
  ros__parameters:
    dt: 0.25                    # state period (s)
    history_steps: 10
    path_nodes_behind: 5
    path_nodes_ahead: 20
    path_spacing: 0.2           # m
    pose_timeout: 0.5           # s: no state when the pose is older
    command_timeout: 0.5        # s: an older executed command counts as zero (the Jackal stops)
    tracks_timeout: 0.5         # s: tracks older than this are stale
    require_tracks: true        # stale tracks -> no state (false: humans absent instead)
    command_stamped: true       # executed commands are TwistStamped (false: Twist)
    frame_id: base_link         # frame of the published state
    world_frame: world          # expected frame of pose, path and tracks
    tracks_topic: /ratatouille/tracks
    odometry_topic: /vtr/odometry
    path_topic: /vtr/loc_path
    command_topic: platform/cmd_vel
    state_topic: /ratatouille/state
