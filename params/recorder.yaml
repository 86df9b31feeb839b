# recorder: the stack's topics into a rosbag2 MCAP bag (ratatouille_nodes/recorder.py, docs/bags.md).
# Only what differs from the defaults goes here; defaults: RecorderParams in ratatouille_nodes/recorder.py
# (topics: every topic of the table in ratatouille.core.topics, which gives types and QoS).
/**:
  ros__parameters: {}
