"""Safety: the last check between the learned controller and the wheels.

Given what a real robot has (the scan, its odometry, and the moving obstacles tracked from
the scans by `planning.obstacle_tracker`), it keeps a commanded twist from running into
anything within a short horizon.

Imports: `records`, `world`, `task`, `planning`.
"""
