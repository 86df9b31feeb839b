# Every live track at one tracker step; header.frame_id names the tracking frame.
std_msgs/Header header
TrackedHuman[] humans
