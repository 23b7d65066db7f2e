"""World: the `hybridnav-world/1` format, prism geometry, the scene at any sim time, the
seeded scenario of each episode, the occupancy grid, and the TurtleBot3 Burger's constants.

Imports only `records`.
"""
