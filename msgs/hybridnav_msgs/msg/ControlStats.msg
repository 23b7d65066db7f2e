# The controller's account of one episode, sent once when the episode ends.
# header.stamp: the stamp of the episode's /navigation/result.
std_msgs/Header header
# Commands sent in the episode.
uint32 steps
# Median wall time from the /scan's arrival to the /cmd_vel [s].
float64 latency_median
# The controller's own compute (last input in -> /cmd_vel out) [s]: sum and median.
float64 compute_total
float64 compute_median
# Commands that were a wait the sub-goal manager asked for (/subgoal `wait`).
uint32 waits
