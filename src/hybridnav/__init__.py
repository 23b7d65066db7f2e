"""hybridnav core: the navigation stack without ROS, one wing per stage.

The wings, lowest first; a module imports only from its own wing and the ones
before it, and never ROS (`tests/unit/test_layering.py` holds the rule):

records     how results are written: atomically, with the commit that made them
world       the world format, geometry, seeded episodes, the robot's constants
task        what the learner sees, gets and does (paper section 3.3)
planning    costmap, the planners behind one call, sub-goals, re-plan triggers
sim         stepping the world: drive, LiDAR, the episode engine, the Gymnasium face
learning    the agents, the training loop, presets, loading a trained policy
evaluation  rates with their intervals, merged summaries (and the failure analysis)

The ROS nodes (`nodes/`) and the rclpy glue (`hybridnav_ros`) sit on top of all of it.
"""
