"""rosbag2 (MCAP) bags of the stack: recording, bag -> dataset extraction, replay.

ROS-free (rosbags only): the ``recorder`` and ``bag_player`` nodes wrap these modules.
See ``docs/bags.md``.
"""
