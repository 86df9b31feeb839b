# tracker: person detections (sensor frame) + localised pose -> Norfair tracks in the T&R frame.
/**:
  ros__parameters:
    rate_hz: 10.0               # fixed tracker rate; norfair's Kalman step is 1 / rate_hz
    distance_threshold: 1.0     # m: largest detection-to-track distance that matches
    hit_counter_max: 10         # steps a confirmed track coasts without detections (~1 s)
    initialization_delay: 2     # a track is confirmed after initialization_delay + 1 matches
    measurement_std: 0.1        # m, detection position noise per axis
    accel_std: 1.0              # m/s^2, constant-velocity process noise per axis
    initial_speed_std: 1.0      # m/s, prior on a new track's speed
    max_gap_s: 1.0              # a longer gap (or time going backwards) resets the tracker
    max_range: 50.0             # m, farther detections are dropped
    sensor_xyz: [0.0, 0.0, 0.0] # sensor mount in base_link (m); default identity
    sensor_rpy: [0.0, 0.0, 0.0] # sensor mount roll, pitch, yaw (rad)
    pose_timeout: 0.5           # s: detections need a pose this close to their stamp
    update_on_detections: true  # step on each detection frame (the sensor rate must equal rate_hz); the timer coasts
    frame_id: world             # tracking frame (VT&R3's map frame)
    detections_topic: /ratatouille/detections
    odometry_topic: /vtr/odometry
    tracks_topic: /ratatouille/tracks
