"""rclpy and process glue shared by the node shells, the launcher and the integration tests:
message conversions, the lockstep client, the process group that starts nodes on a private
domain and ends them by PID.

The core (`hybridnav`) never imports rclpy; everything that does lives here or in `nodes/`.
"""
