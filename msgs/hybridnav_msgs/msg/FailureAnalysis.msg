# Why an episode failed, from the scene the simulator rebuilds at the time of the failure.
# Empty strings and NaN where it does not apply (a success; a timeout has no hit).
# What was hit: arena wall, interior wall, static obstacle, moving obstacle, appeared box.
string hit_kind
string hit_id
# Bearing of the hit, counter-clockwise from the robot's heading [deg], and its sector:
# front (|bearing| <= 45), side, rear (|bearing| >= 135).
float64 bearing_deg
string sector
# How long the hit obstacle had been in the scan, unbroken, up to the impact [s].
float64 visible_s
# Speeds at the impact [m/s]: the robot's and the obstacle's, and each one's speed towards
# the other along the line between them.
float64 robot_speed
float64 obstacle_speed
float64 robot_closing_speed
float64 obstacle_closing_speed
# Whether the segment robot -> sub-goal passed within the planner's inflation of the hit
# obstacle: 1 yes, 0 no, -1 unknown (no sub-goal).
int8 subgoal_through_inflation
# A timeout's class: stuck, oscillating, blocked (by an appeared box) or wandering.
string timeout_class
