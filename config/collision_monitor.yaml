# Parameters of nodes/collision_monitor_node.py (every one is declared with this default).
collision_monitor:
  ros__parameters:
    horizon: 2.5          # seconds each twist (v, w) is rolled out as an arc
    min_ttc: 1.0          # a command passes when no still point comes within stop_distance for this long [s]
    min_ttc_moving: 2.0   # ... and no tracked moving obstacle for this long [s]
    stop_distance: 0.22   # clearance [m] from the LiDAR to a still point that the roll-out treats
                          # as a collision (the simulator's collision rule is 0.2 m)
    moving_margin: 0.05   # [m] more for a tracked moving obstacle ...
    moving_margin_rate: 0.05  # [m/s] ... growing along the roll-out
    stuck_steps: 10       # stops in a row after which the robot counts as stuck ...
    recovery_distance: 0.205  # ... and may come this close [m] to still points until it moves
    min_linear: 0.0       # slowest linear speed it may send [m/s]; below 0 it may back up
                          # (launch.py --reverse V sets -V here and in the simulator)
    turn_back_ttc: 0.0    # > 0: a mover may also turn back (carts at an aisle's end); its
                          # reversed prediction must stay clear this long [s]; 0: off
    turn_back_min_recede: -1.0  # ... only a mover moving away from the robot this fast [m/s]
                          # (the one it follows); -1: every mover
