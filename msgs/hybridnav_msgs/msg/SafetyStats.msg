# The collision monitor's account of one episode, sent once when the episode ends.
# header.stamp: the stamp of the episode's /navigation/result.
std_msgs/Header header
# Commands checked, and how many of them were passed on, slowed, steered, stopped.
uint32 commands
uint32 passed
uint32 slowed
uint32 steered
uint32 stopped
# The monitor's own compute per command [s]: median and largest.
float64 compute_median
float64 compute_max
