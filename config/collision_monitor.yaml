# Parameters of nodes/collision_monitor_node.py (every one is declared with this default).
collision_monitor:
  ros__parameters:
    horizon: 2.0          # seconds each twist (v, w) is rolled out as an arc
    min_ttc: 1.0          # a command passes when nothing comes within stop_distance for this long [s]
    stop_distance: 0.25   # clearance [m] from the LiDAR that the roll-out treats as a collision
                          # (the simulator's collision rule is 0.2 m)
    min_linear: 0.0       # slowest linear speed it may send [m/s]; the simulator clamps v >= 0
