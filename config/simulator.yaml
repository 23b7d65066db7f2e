# Parameters of nodes/simulator_node.py (every one is declared with this default).
simulator:
  ros__parameters:
    world: worlds/dynamic_8x8.yaml   # world file (hybridnav-world/1)
    mode: lockstep                   # lockstep: one control period per /cmd_vel; realtime: timer
    real_time_factor: 1.0            # realtime mode: sim seconds per wall second
    seed: 0                          # scenario seed of the first episode
    control_period: 0.1              # sim seconds per step (10 Hz)
    max_episode_steps: 600           # steps before an episode times out (60 s)
    lidar_noise_std: 0.0             # Gaussian range noise sigma [m]; LDS-01 is about 0.01
    lidar_beams: 360                 # samples over 360 deg
    lidar_backend: analytic          # analytic (numpy) or pybullet (rayTestBatch)
    min_linear: 0.0                  # slowest /cmd_vel linear speed [m/s]: 0 is the design's
                                     # v >= 0; launch.py --reverse V sets -V (a slow reverse)
    drive: kinematic                 # kinematic (exact arcs) or bullet (PyBullet wheels)
    wheel_accel_limit: 0.0           # wheel-rim acceleration limit [m/s^2]; 0 disables it
    map_resolution: 0.05             # /map cell size [m]
    cmd_timeout: 0.5                 # realtime: a command older than this [s] becomes zero
    check_episodes: 20               # episodes of the seed drawn at load time: an unplaceable world fails at once
    publish_goal: true               # each episode's goal on /goal_pose (latched), for the planner chain
    publish_map_to_odom: true        # identity map -> odom on /tf_static; false when a localiser owns it
    odom_origin_x: 0.0               # where the odom frame lies in the map [m] (odometry starts there)
    odom_origin_y: 0.0
    odom_origin_yaw: 0.0             # [rad]
    map_frame: map                   # frame ids (REP 105)
    odom_frame: odom
    robot_base_frame: base_footprint # /odom's child_frame_id; a "robot1/" prefix carries to base_link
    scan_frame: base_scan
