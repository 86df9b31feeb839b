# A tracked human in the frame of the enclosing array's header (the T&R map frame).
uint32 id
geometry_msgs/Point position
# m/s, in the same frame
geometry_msgs/Vector3 velocity
# seconds since the track was first confirmed
float32 age
