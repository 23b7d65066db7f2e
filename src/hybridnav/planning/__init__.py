"""Planning: the costmap, the planner interface with its OMPL and A* plugins, sub-goal
selection and re-plan triggers.

Imports only `records`, `world` and `task`. It sits below `sim` so that an in-process
hybrid chain (the Gymnasium face) can plan.
"""
