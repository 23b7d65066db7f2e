"""rclpy glue shared by the node shells, the launcher and the integration tests.

The core (`hybridnav`) never imports rclpy; everything that does lives here or in `nodes/`.
"""
