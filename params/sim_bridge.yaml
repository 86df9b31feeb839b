# sim_bridge: one simulator episode for the ROS stack (see ratatouille_nodes/sim_bridge.py).
/**:
  ros__parameters:
    scenarios: suite27          # scenario file or shipped suite name
    scenario: ""                # scenario name in that file ("" = the first)
    seed: -1                    # episode seed (-1 = the scenario's first listed seed)
    real_time_factor: 1.0       # sim seconds per wall second
    clock_period: 0.01          # sim seconds per /clock tick
    pose_rate_hz: 20.0          # /vtr/odometry rate (sim time)
    detection_rate_hz: 10.0     # ground-truth detections, as the Ouster's 10 Hz
    ready_timeout: 60.0         # wall seconds to wait for the stack to drive
    result_file: ""             # where to write the episode result as JSON ("" = none)
    world_frame: world
    robot_frame: base_link
    sensor_frame: os_sensor
    sensor_offset: [0.0, 0.0, 0.0]   # os_sensor in base_link: x, y, yaw
    detection_range: 30.0
    publish_detections: true
    publish_images: false       # perception mode: synthetic Ouster images + metadata for the detector node
    image_width: 1024           # simulated OS0-128 columns (lidar_mode WIDTHx10)
    sensor_height: 0.55         # m, the LiDAR above the ground (rendering)
    env_seed: -1                # room / clutter / looks / noise seed (-1 = the episode seed)
    wait_for_policy: false      # also wait for the policy's first action chunk (policy stacks)
    # Data collection (docs/bags.md): the simulator's expert (the mix driver's takeover rule)
    # holds the joystick, publishing sensor_msgs/Joy on joy_topic; the mapping must be the mux's.
    expert_joystick: false
    min_warmup_s: 0.0           # sim seconds the world waits at its start at least (every recorder subscription matched)
    joy_rate_hz: 20.0           # Joy messages per sim second, as a joy driver
    joy_topic: joy
    enable_button: 4
    enable_turbo_button: 5
    axis_linear: 1
    axis_angular: 0
    scale_linear: 0.5
    scale_linear_turbo: 1.0
    scale_angular: 1.0
    scale_angular_turbo: 1.0
