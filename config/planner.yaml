# Parameters of nodes/planner_node.py (every one is declared with this default).
planner:
  ros__parameters:
    algorithm: rrt            # rrt | rrtconnect | rrtstar | prm | astar
    planning_timeout: 1.0     # seconds the first query for a goal may take
    replan_timeout: -1.0      # seconds a re-plan (same goal as the query before) may take;
                              # negative: 0.04 for rrt, rrtconnect, rrtstar, planning_timeout for prm, astar
    inflation_radius: 0.35    # inflation applied to /map (a /global_costmap comes inflated)
    waypoint_spacing: 0.25    # metres between the plan's waypoints
    seed: 0                   # OMPL seeded from this and the query's ends at each new goal (-1: never)
    reuse_tree: true          # rrt: keep and extend the tree between re-plans to the same goal
    escape_distance: 0.3      # plan out of (into) the inflation from a start (to a goal) this close to free space
