# recorder: the stack's topics into a rosbag2 MCAP bag (ratatouille_nodes/recorder.py, docs/bags.md).
/**:
  ros__parameters:
    bag: ""                     # bag directory, must not exist ("" = runs/bags/rat_YYYYmmdd_HHMMSS)
    topics:                     # the table in ratatouille.bags.topics gives types and QoS
      - /ratatouille/detections
      - /ratatouille/tracks
      - /vtr/odometry
      - /vtr/loc_path
      - joy
      - /vtr/command
      - /ratatouille/policy/cmd_vel
      - /ratatouille/estop
      - platform/cmd_vel
      - /ratatouille/mux/status
      - platform/odom
      - /ratatouille/state
      - /ratatouille/humans_gt
    extra_topics: [""]          # more topics as NAME:pkg/msg/Type
    record_images: false        # also the Ouster images below, decimated
    image_topics: [/ouster/reflec_image, /ouster/range_image]
    image_decimation: 5         # keep one image in 5 (10 Hz -> 2 Hz)
    split_size_mb: 0.0          # new file past this size (0 = never)
    split_duration_s: 0.0       # new file past this span of message time (0 = never)
    flush_period_s: 1.0         # wall seconds between checkpoints: what a SIGKILL can lose
