# What the collision monitor did with one command (one per /cmd_vel_nav).
# header.stamp: the stamp of the scan the command was checked against.
std_msgs/Header header
uint8 PASS=0
uint8 SLOWED=1
uint8 STEERED=2
uint8 STOPPED=3
uint8 decision
# The command as it came (/cmd_vel_nav) and as it was sent (/cmd_vel) [m/s, rad/s].
float64 v_in
float64 w_in
float64 v_out
float64 w_out
# Time to collision over the horizon of the command and of what was sent [s]; inf: clear.
float64 ttc_in
float64 ttc_out
# From the LiDAR to the nearest scan point now [m].
float64 clearance
# Moving obstacles tracked in the scan.
uint32 tracks
# Why the command was stopped whatever it was: "" normally; else the source that cannot be
# trusted (no scan or odometry yet, or the newest older than source_timeout).
string reason
