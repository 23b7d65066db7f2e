# Parameters of nodes/planner_node.py (every one is declared with this default).
planner:
  ros__parameters:
    algorithm: rrt            # rrt | rrtconnect | rrtstar | prm | astar
    planning_timeout: 1.0     # seconds a query may take
    inflation_radius: 0.35    # inflation applied to /map (a /global_costmap comes inflated)
    waypoint_spacing: 0.25    # metres between the plan's waypoints
    reuse_tree: true          # rrt: keep and extend the tree between re-plans to the same goal
    escape_distance: 0.3      # plan out of (into) the inflation from a start (to a goal) this close to free space
