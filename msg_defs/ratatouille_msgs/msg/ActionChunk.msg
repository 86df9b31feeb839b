# The policy's predicted action chunk at header.stamp: H steps of (v, omega), dt apart.
std_msgs/Header header
float32 dt
float32[] v                 # H
float32[] omega             # H
# Probability of each candidate (hybrid: one per omega-bin sequence; discrete: per bin;
# continuous: [1.0]); `selected` is the index of the executed candidate.
float32[] probabilities
uint32 selected
