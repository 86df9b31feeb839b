# What the policy node's safety shield did with the chunk predicted at header.stamp
# (ratatouille.core.shield): the executed mode, its rank by probability, its predicted clearance.
std_msgs/Header header
bool enabled
bool intervened             # the executed chunk differs from the most probable mode's
string action               # kept | switched | scaled | stopped
int32 mode                  # executed candidate (-1: a stop)
int32 rank                  # its rank by probability (0 = most probable; -1: a stop)
float32 probability
float32 clearance           # predicted smallest surface clearance over the chunk (m; inf: nobody)
float32 scale               # speed factor applied to the mode (1: none, 0: stopped)
string reason
