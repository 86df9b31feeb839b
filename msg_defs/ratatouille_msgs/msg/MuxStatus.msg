# Published by the override mux with every output command.
std_msgs/Header header
string active_source        # "joystick", "autonomous" or "none"
bool expert_override        # the joystick's deadman is held and it is driving
bool estop                  # the e-stop lock is engaged
string reason               # why this source (or why zero), human readable
geometry_msgs/Twist command # the command published with this status
