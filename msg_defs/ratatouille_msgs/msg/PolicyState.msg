# The assembled policy state (ratatouille.state.PolicyState), flattened row-major.
# All positions are in the robot's frame at header.stamp; header.frame_id names it.
std_msgs/Header header
uint32 history_steps        # T
uint32 path_nodes           # P
float32[] path              # P x 4: x, y, cos dtheta, sin dtheta
float32[] robot_history     # T x 2, oldest first, left aligned
uint32 robot_len
float32[] command_history   # T x 2 executed (v, omega), oldest first
uint32 command_len
float32[] humans            # N x T x 2, oldest first per human
uint32[] human_len          # N valid lengths
