# The sub-goal the local controller should drive to next.
# header.stamp: sim time of the odometry it was computed from; header.frame_id: frame of `target` (map).
std_msgs/Header header
geometry_msgs/Point target
# Euclidean distance from the robot (base_footprint) to the target [m].
float64 distance
# Bearing of the target in the robot frame, counter-clockwise from the robot's heading [rad], in [-pi, pi].
float64 angle
# Index of this sub-goal among the plan's waypoints and the number of waypoints.
uint32 index
uint32 count
# True when the target is the final navigation goal.
bool is_final
# True when the robot should wait where it is: a tracked mover is about to cross the way
# ahead and waiting here is clear of it (hybridnav.planning.yielding); the controller stops.
bool wait
