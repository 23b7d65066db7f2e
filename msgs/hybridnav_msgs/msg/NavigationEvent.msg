# What a node of the chain tells the navigator about the running goal, once per event
# (not per control step): the controller's goal checker, and the recoveries that
# feedback's number_of_recoveries counts.
# header.stamp: the odometry (REACHED, NOT_REACHED) or scan (STOP, REVERSE, YIELD) it is
# about; header.frame_id: the frame of `position`.
std_msgs/Header header
# The controller's goal checker: the goal at `position` is reached (within
# xy_goal_tolerance, robot stopped) at this odometry.
uint8 REACHED=0
# The controller's goal checker, when a simulator ended the episode: the goal at `position`
# was not reached by the episode's last odometry.
uint8 NOT_REACHED=1
# The collision monitor began to stop the robot (a stop after commands that passed).
uint8 STOP=2
# The collision monitor began to back the robot up.
uint8 REVERSE=3
# The sub-goal manager began to wait for a mover (yielding).
uint8 YIELD=4
uint8 event
# REACHED, NOT_REACHED: the goal; STOP, REVERSE, YIELD: the robot's position.
geometry_msgs/Point position
