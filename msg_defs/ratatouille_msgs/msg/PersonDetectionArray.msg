# Person detections of one LiDAR frame; header.frame_id is the sensor frame
# (os_sensor on the real robot), header.stamp the frame's stamp.
std_msgs/Header header
PersonDetection[] detections
