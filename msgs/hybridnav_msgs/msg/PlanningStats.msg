# The re-planning monitor's account of one episode, sent once when the episode ends.
# header.stamp: the stamp of the episode's /navigation/result.
std_msgs/Header header
# /plan_path calls of the episode, and those that found no path.
uint32 calls
uint32 failed
# Calls after the episode's first plan.
uint32 replans
# Wall time of each call as the monitor measured it [s], in call order.
float64[] time_per_call
# Wall time of the calls that found no path [s].
float64 failed_time
# Sim time [s] of each call (the stamp of the /odom it planned from), in call order.
float64[] call_stamps
