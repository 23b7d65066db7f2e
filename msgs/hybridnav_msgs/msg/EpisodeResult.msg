# Published by the simulator when an episode ends.
uint8 SUCCESS=0
uint8 COLLISION=1
uint8 TIMEOUT=2
uint8 ABORTED=3

std_msgs/Header header
uint64 episode_id
uint64 seed
# One of the constants above.
uint8 outcome
uint32 steps
# Sim time the episode lasted [s].
float64 sim_time
# Sum of odometry displacement [m].
float64 path_length
float64 cumulative_reward
# Mean |w_t - w_(t-1)| of the commands that stepped the episode [rad/s]; NaN with fewer than two.
float64 smoothness
# Smallest LiDAR range of any observation of the episode [m].
float64 min_clearance
# Why it failed (empty for a success).
FailureAnalysis failure
