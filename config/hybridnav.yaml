# hybridnav's parameters: every node's, with the defaults the nodes declare (one file for
# the stack, Nav2's nav2_params.yaml habit). Written by scripts/make_params_file.py from the
# nodes' tables: do not edit this one; copy it, change what you need, and pass the copy with
# `launch.py ... --params-file FILE` or `python nodes/NODE_node.py --ros-args --params-file FILE`.
# `/**/NODE` matches the node under any namespace (launch.py --namespace).

/**/collision_monitor:
  ros__parameters:
    # seconds each twist is rolled out (from 0.1 to 10)
    horizon: 2.5
    # least time to collision [s] with a still point to pass
    min_ttc: 1.0
    # least time to collision [s] with a tracked moving obstacle to pass
    min_ttc_moving: 2.0
    # clearance [m] from the LiDAR to a still point that counts as a collision in the roll-out
    stop_distance: 0.22
    # clearance [m] from the LiDAR that is contact (the collision rule): when no twist keeps the
    # margins, the one that keeps off contact longest is sent (from 0)
    contact_distance: 0.2
    # extra clearance [m] from a moving obstacle
    moving_margin: 0.05
    # growth [m/s] of that margin along the roll-out (the velocity is an estimate)
    moving_margin_rate: 0.05
    # commands in a row stopped or slowed below stuck_speed after which the robot counts as stuck
    stuck_steps: 10
    # [m/s] a changed command this slow counts as a stop
    stuck_speed: 0.05
    # clearance [m] to still points a stuck robot may come within until it moves again
    recovery_distance: 0.205
    # stuck, for this many commands a stop is sent only where no twist that moves the robot keeps
    # the margins (0: never)
    recovery_steps: 10
    # slowest linear speed [m/s] it may send (< 0: reverse)
    min_linear: 0.0
    # > 0: a tracked mover may turn back, and its points moved at minus its velocity must stay
    # clear this long [s] too; 0: off
    turn_back_ttc: 0.0
    # [s] a newest scan or odometry older than this (by this node's clock: sim time under a
    # simulator) stops the robot, as Nav2's collision monitor does (from 0)
    source_timeout: 0.5
    # the simulator steps once per command (launch.py navigate and evaluate): a command is checked
    # against the scan of its own step, held until that scan is in (at most hold_timeout), so that
    # an episode does not depend on which of the controller's command and the simulator's scan
    # reaches this node first
    lockstep: false
    # [s, wall] lockstep: a command held this long without its scan is checked against what there
    # is (from 0)
    hold_timeout: 1.0
    # [s] a scan pairs with the odometry (and sub-goal) nearest its stamp within this, never by
    # equal stamps; at most half a control period (in lockstep a step's scan must not pair with
    # the step before's odometry) (from 0 to 1)
    transform_tolerance: 0.05
    # QoS of the scan subscription: sensor_data (best effort, depth 5, as LiDAR drivers publish
    # and Nav2 subscribes) or reliable (depth 10)
    scan_qos: "sensor_data"
    # the robot's frame (REP 105), which the scan's frame_id hangs on in TF
    robot_base_frame: "base_footprint"
    # velocity commands as geometry_msgs/TwistStamped (Jazzy's diff_drive_controller; Nav2's
    # enable_stamped_cmd_vel) instead of Twist
    enable_stamped_cmd_vel: false
    # [m] a small scan cluster whose points lie this near /map's walls (median) is the map seen
    # again, never a mover (a piece of wall seen between occlusions seems to slide as the robot
    # drives by); 0: movers from the scan alone (from 0 to 1)
    track_map_margin: 0.1
    # true: scan points within track_map_margin of /map's walls are cut out before the scan is
    # split into clusters, so a walker beside a wall or a table is a cluster of its own; false: a
    # cluster is judged whole, by its median
    track_cut_map: true
    # [m/s] once /map is in, the least speed of a moving track (before: 0.15; still shapes seen
    # from a moving robot seem to move, mostly the map's own, which it cuts out) (from 0 to 1)
    track_min_speed_with_map: 0.1
    # [m] once /map is in and its walls are cut out (track_cut_map), the widest scan cluster that
    # may be a mover (without the map: 0.6); 0.9 also follows a cart seen along its side, and two
    # walkers side by side as one (from 0 to 5)
    track_max_extent_with_map: 0.6
    # odometry messages a scan may be older than its stamp says (a driver that stamps on arrival):
    # each scan is placed from the one of these that fits /map's walls best
    # (hybridnav.planning.scan_age; until /map is in, and with 0, from the odometry of its stamp)
    # (from 0 to 10)
    scan_max_lag: 3
    # only a mover moving away from the robot at least this fast [m/s] may turn back (the one it
    # follows); -1: every mover
    turn_back_min_recede: -1.0
    # configure and activate this node as it starts (false: wait for a lifecycle manager, as the
    # launcher is, to drive it through ~/change_state)
    autostart: true

/**/dwa_controller:
  ros__parameters:
    # td3: the trained policy; dwa: the dynamic window approach (hybridnav.planning.dwa), a
    # classical baseline on the same inputs (nodes/dwa_controller_node.py)
    controller: "dwa"
    # trained policy file (scripts/launch.py train)
    policy: "models/td3_rrt_worlds.pt"
    # act towards /subgoal (false: towards /navigation/goal, TD3 alone)
    use_subgoals: true
    # sim seconds after which a stale scan or sub-goal stops the robot (from 0)
    input_timeout: 0.5
    # also check stale inputs on a 0.1 s sim-time timer (needs /clock)
    watchdog: true
    # [s] a scan pairs with the odometry (and sub-goal) nearest its stamp within this, never by
    # equal stamps; at most half a control period (in lockstep a step's scan must not pair with
    # the step before's odometry) (from 0 to 1)
    transform_tolerance: 0.05
    # QoS of the scan subscription: sensor_data (best effort, depth 5, as LiDAR drivers publish
    # and Nav2 subscribes) or reliable (depth 10)
    scan_qos: "sensor_data"
    # velocity commands as geometry_msgs/TwistStamped (Jazzy's diff_drive_controller; Nav2's
    # enable_stamped_cmd_vel) instead of Twist
    enable_stamped_cmd_vel: false
    # where commands go: /cmd_vel, or /cmd_vel_nav behind the monitor
    cmd_topic: "cmd_vel"
    # on the navigator's goal end publish a zero twist (false in lockstep, where no command means
    # no motion and a late one would step the next episode)
    publish_stop: true
    # [m] the goal checker: a goal this near is reached once the robot is stopped, and within it
    # the command is a zero twist (Nav2's default; the experiments: 0.2) (from 1e-06)
    xy_goal_tolerance: 0.25
    # [m/s] at or below: stopped, for the goal checker (the experiments: 1e9, any speed) (from
    # 1e-09)
    trans_stopped_velocity: 0.25
    # [rad/s] at or below: stopped, for the goal checker (from 1e-09)
    rot_stopped_velocity: 0.25
    # metres from the final goal within which a go-to-goal law replaces the policy
    # (hybridnav.task.goal_approach); 0 turns it off
    goal_approach: 0.5
    # commands in a row slower than 0.05 m/s (waits apart) after which the controller counts as
    # stalled and the goal approach's law drives at the sub-goal for 20 commands
    # (hybridnav.task.stall_recovery); 0 turns it off (from 0 to 1000)
    stall_window: 10
    # configure and activate this node as it starts (false: wait for a lifecycle manager, as the
    # launcher is, to drive it through ~/change_state)
    autostart: true

/**/foxglove_bridge:
  ros__parameters:
    # WebSocket port on 127.0.0.1 (0: any free port, logged)
    port: 8765
    # topics a client may publish (PoseStamped only)
    client_topics: ["goal_pose"]
    # velocity commands as geometry_msgs/TwistStamped (Jazzy's diff_drive_controller; Nav2's
    # enable_stamped_cmd_vel) instead of Twist
    enable_stamped_cmd_vel: false

/**/localizer:
  ros__parameters:
    # [x m, y m, yaw rad] map -> odom at the start (the simulator's odom_origin), and again
    # whenever the odometry jumps (a new episode)
    initial_map_to_odom: [0.0, 0.0, 0.0]
    # [s] > 0: map -> odom is also published this far after each odometry's stamp (AMCL's
    # transform_tolerance), for nodes that look it up at 'now'; 0: at the stamp only (a post-dated
    # one would carry an episode's correction into the next's first step) (from 0 to 2)
    post_date: 0.0
    # share of the way map -> odom moves to each scan's fit (from 0 to 1)
    gain: 0.3
    # [m] scan points farther than this from /map's walls (movers, boxes) are left out (from 0.01
    # to 2)
    clip: 0.2
    # the predicted pose's prior, in scan points' worth: it holds the fit where the walls tell
    # nothing (along a corridor) (from 0 to 1000)
    stiffness: 2.0
    # scan points on the walls a fit needs (from 3 to 10000)
    min_inliers: 30
    # [m, rad] a fit that moves the pose farther than this is refused (from 0 to 10)
    max_jump: 0.3
    # [rad/s] no fit while the odometry turns faster (a late scan is then seen turned) (from 0 to
    # 100)
    max_turn_rate: 1.0
    # [m] odometry that jumps farther between two messages is a new start (from 0 to 100)
    max_odom_step: 0.5
    # [s] a scan pairs with the odometry (and sub-goal) nearest its stamp within this, never by
    # equal stamps; at most half a control period (in lockstep a step's scan must not pair with
    # the step before's odometry) (from 0 to 1)
    transform_tolerance: 0.05
    # QoS of the scan subscription: sensor_data (best effort, depth 5, as LiDAR drivers publish
    # and Nav2 subscribes) or reliable (depth 10)
    scan_qos: "sensor_data"
    # the robot's frame (REP 105), which the scan's frame_id hangs on in TF
    robot_base_frame: "base_footprint"
    # configure and activate this node as it starts (false: wait for a lifecycle manager, as the
    # launcher is, to drive it through ~/change_state)
    autostart: true

/**/navigator:
  ros__parameters:
    # [m] a goal nearer than this to an occupied map cell is refused (from 0)
    goal_clearance: 0.2
    # [s] wall time between feedback messages (>= 5 Hz: <= 0.2) (from 0.01 to 10)
    feedback_period: 0.1
    # [m/s] for estimated_time_remaining before the robot has moved (from 0.001)
    nominal_speed: 0.3
    # the frame goals must be given in (an empty frame_id means this one)
    map_frame: "map"
    # [s] a goal stamped with this stack's clock, up to this far ahead of the newest odometry,
    # starts at its stamp (a lockstep client names the episode's first observation); any other
    # stamp (system time, zero) means now
    stamp_tolerance: 1.0
    # [s] wall time a simulator's episode end waits for the controller's goal-checker verdict
    # before it ends the goal without one
    verdict_wait: 1.0
    # configure and activate this node as it starts (false: wait for a lifecycle manager, as the
    # launcher is, to drive it through ~/change_state)
    autostart: true

/**/planner:
  ros__parameters:
    # rrt | rrtconnect | rrtstar | prm | astar
    algorithm: "rrt"
    # seconds the first query for a goal may take
    planning_timeout: 1.0
    # seconds a re-plan (a query for the same goal as the one before) may take: a re-plan that
    # finds nothing must not hold a lockstep chain for long (the caller keeps its plan). Negative:
    # 0.04 s for rrt, rrtconnect and rrtstar; planning_timeout for prm and astar, whose solvable
    # queries on dynamic_8x8 take 35-80 ms
    replan_timeout: -1.0
    # a complete planner for a query the first gave up on within its timeout, where free cells
    # join the query's ends ('none': no fallback), with planning_timeout
    fallback_algorithm: "astar"
    # inflation applied to /map (a /global_costmap is inflated)
    inflation_radius: 0.35
    # where /map inflated by inflation_radius leaves no way between start and goal, plan on /map
    # inflated by this: a door narrower than twice inflation_radius that the robot fits through
    # (keep it above the robot's collision distance; 0 disables)
    narrow_inflation_radius: 0.25
    # where /global_costmap's inflation leaves no way, first plan on what the scan sees on /map
    # inflated by narrow_inflation_radius (a gap beside a box in a corridor), before planning on
    # /map alone, through it. Off: on the school floor it turns the two 'blocked' timeouts into
    # arrivals but plans beside walkers too (86% -> 76%, collisions 10% -> 20%; NOTES.md,
    # 2026-12-24)
    narrow_seen: false
    # with narrow_seen: only what the scan has seen in place this long [s] (sim time) takes part
    # (a box that stays, not a walker, whose marks move on); the map's own obstacles always do. 0:
    # every mark
    narrow_seen_min_age: 0.0
    # metres between the plan's waypoints
    waypoint_spacing: 0.25
    # OMPL's random numbers are seeded from this and the query's start and goal at each first
    # query for a goal, so an episode plans the same whatever ran before it (negative: never
    # seeded)
    seed: 0
    # rrt: keep and extend the tree between re-plans to the same goal
    reuse_tree: true
    # a start or goal this close [m] to free space, inside the inflation but not in an obstacle,
    # is planned from / to the nearest free cell (0 disables)
    escape_distance: 0.3
    # configure and activate this node as it starts (false: wait for a lifecycle manager, as the
    # launcher is, to drive it through ~/change_state)
    autostart: true

/**/recorder:
  ros__parameters:
    # bag directory to create
    output: "runs/bag"
    # velocity commands as geometry_msgs/TwistStamped (Jazzy's diff_drive_controller; Nav2's
    # enable_stamped_cmd_vel) instead of Twist
    enable_stamped_cmd_vel: false

/**/replanning_monitor:
  ros__parameters:
    # re-plan when the robot is farther than this [m] from the plan
    max_deviation: 0.5
    # costmap inflation [m]; must exceed the 0.2 m collision rule
    inflation_radius: 0.35
    # scan hits closer than this [m] mark obstacles
    mark_max_range: 3.0
    # scan hits this near /map's obstacles [m] are the map seen again and mark nothing (a shelf's
    # face marked a hair outside it blocked plans along the aisle); 0: they mark
    static_margin: 0.1
    # least sim time [s] between two re-plans (a new goal waits not)
    replan_interval: 1.0
    # sim time [s] between /global_costmap updates
    costmap_period: 0.5
    # wall seconds a /plan_path call may take; then it counts as a failed plan and the chain goes
    # on (a hung planner or a lost answer would stop a lockstep chain for good); keep it well
    # above the planner's planning_timeout
    plan_call_timeout: 10.0
    # follow small scan clusters from scan to scan and leave those that move unmarked (off: alone
    # it routes through the cylinders' ring; see NOTES.md)
    track_moving: false
    # [s] a scan pairs with the odometry (and sub-goal) nearest its stamp within this, never by
    # equal stamps; at most half a control period (in lockstep a step's scan must not pair with
    # the step before's odometry) (from 0 to 1)
    transform_tolerance: 0.05
    # QoS of the scan subscription: sensor_data (best effort, depth 5, as LiDAR drivers publish
    # and Nav2 subscribes) or reliable (depth 10)
    scan_qos: "sensor_data"
    # the robot's frame (REP 105), which the scan's frame_id hangs on in TF
    robot_base_frame: "base_footprint"
    # [m] a small scan cluster whose points lie this near /map's walls (median) is the map seen
    # again, never a mover (a piece of wall seen between occlusions seems to slide as the robot
    # drives by); 0: movers from the scan alone (from 0 to 1)
    track_map_margin: 0.1
    # true: scan points within track_map_margin of /map's walls are cut out before the scan is
    # split into clusters, so a walker beside a wall or a table is a cluster of its own; false: a
    # cluster is judged whole, by its median
    track_cut_map: true
    # [m/s] once /map is in, the least speed of a moving track (before: 0.15; still shapes seen
    # from a moving robot seem to move, mostly the map's own, which it cuts out) (from 0 to 1)
    track_min_speed_with_map: 0.1
    # [m] once /map is in and its walls are cut out (track_cut_map), the widest scan cluster that
    # may be a mover (without the map: 0.6); 0.9 also follows a cart seen along its side, and two
    # walkers side by side as one (from 0 to 5)
    track_max_extent_with_map: 0.6
    # odometry messages a scan may be older than its stamp says (a driver that stamps on arrival):
    # each scan is placed from the one of these that fits /map's walls best
    # (hybridnav.planning.scan_age; until /map is in, and with 0, from the odometry of its stamp)
    # (from 0 to 10)
    scan_max_lag: 3
    # configure and activate this node as it starts (false: wait for a lifecycle manager, as the
    # launcher is, to drive it through ~/change_state)
    autostart: true

/**/simulator:
  ros__parameters:
    # world file (hybridnav-world/1)
    world: "worlds/static_4x4.yaml"
    # a map_server map (YAML + PGM/PNG) instead of `world`: its occupied cells become walls and it
    # is published on /map as map_server publishes it
    map: ""
    # TurtleBot3s in the world; more than 1: each under its own namespace (robot_prefix + 1, + 2,
    # ...), one /clock and one sim/reset for all (from 1 to 2)
    robots: 1
    # robots > 1: robot i's namespace is this followed by i (robot1)
    robot_prefix: "robot"
    # robots 2: where robot 2 goes (hybridnav.sim.multi_robot.pair_scenario): crossing (across
    # robot 1's route), head_on (robot 1's route reversed) or independent
    pair_mode: "crossing"
    # lockstep: one control period per /cmd_vel; realtime: timer-driven
    mode: "lockstep"
    # realtime mode: sim seconds per wall second (from 0.01 to 1000)
    real_time_factor: 1.0
    # scenario seed of the first episode (episode 0 of this seed)
    seed: 0
    # seconds of sim time per step (10 Hz) (from 0.001 to 1)
    control_period: 0.1
    # steps before an episode times out; 0: the world's max_episode_time (60 s unless the world
    # file says otherwise) over control_period (from 0)
    max_episode_steps: 0
    # Gaussian range noise sigma [m] (LDS-01: 0.01) (from 0 to 1)
    lidar_noise_std: 0.0
    # share of beams that return nothing (NaN), drawn per scan (from 0 to 1)
    lidar_dropout: 0.0
    # each /scan holds what the LiDAR measured this many control periods before (stamped when it
    # is published, as a driver that stamps on arrival) (from 0 to 50)
    scan_latency_periods: 0
    # [rad/m] std of the odometry's heading bias, drawn per episode: /odom and /tf drift from the
    # truth as the robot drives (from 0 to 1)
    odom_drift: 0.0
    # each step the wheels slip by U(0, this) of the command, which the odometry does not see
    # (from 0 to 0.9)
    wheel_slip: 0.0
    # LiDAR samples over 360 deg (from 1 to 100000)
    lidar_beams: 360
    # analytic (numpy, default) or pybullet (rayTestBatch)
    lidar_backend: "analytic"
    # kinematic (exact arcs) or bullet (PyBullet wheels, validation)
    drive: "kinematic"
    # slowest linear speed [m/s] of /cmd_vel: 0 is the design's v >= 0; -0.1 a slow reverse
    min_linear: 0.0
    # wheel-rim acceleration limit [m/s^2]; 0 disables it
    wheel_accel_limit: 0.0
    # /map cell size [m] (from 0.001 to 10)
    map_resolution: 0.05
    # realtime mode: a command older than this [s] becomes zero (from 0)
    cmd_timeout: 0.5
    # the planner's inflation [m], for the failure analysis of each failed episode
    analysis_inflation: 0.35
    # episodes of the scenario seed drawn at load time: a world whose obstacles cannot be placed
    # fails before the first episode, naming the episode and the reason (0: off)
    check_episodes: 20
    # end an episode on success, collision or timeout (false: free-running, as `launch.py bringup`
    # runs it: nothing ends, a step into an obstacle is not taken)
    end_episodes: true
    # publish each episode's goal on /navigation/goal (latched) for the planner chain
    publish_goal: true
    # publish moving obstacles and appeared boxes on /sim/obstacles (ground truth)
    publish_obstacles: true
    # publish an identity map -> odom on /tf_static (the simulator's odometry is exact); false
    # when a localiser (AMCL, slam_toolbox) owns that transform
    publish_map_to_odom: true
    # [m] where the odom frame lies in the map (a robot's odometry starts where it was switched
    # on): /odom and /tf give the pose from there, map -> odom says where it is
    odom_origin_x: 0.0
    # [m] see odom_origin_x
    odom_origin_y: 0.0
    # [rad] see odom_origin_x
    odom_origin_yaw: 0.0
    # velocity commands as geometry_msgs/TwistStamped (Jazzy's diff_drive_controller; Nav2's
    # enable_stamped_cmd_vel) instead of Twist
    enable_stamped_cmd_vel: false
    # frame of /map and of the episodes' goals (REP 105)
    map_frame: "map"
    # frame of /odom and the parent of the robot on /tf
    odom_frame: "odom"
    # the robot's frame: /odom's child_frame_id
    robot_base_frame: "base_footprint"
    # the LiDAR's frame: /scan's frame_id
    scan_frame: "base_scan"

/**/subgoal_manager:
  ros__parameters:
    # farthest distance [m] of a sub-goal along the plan
    lookahead: 1.5
    # a waypoint this close [m] counts as passed
    reached_distance: 0.3
    # a plan ending this close [m] to the goal is a plan for it
    goal_tolerance: 0.05
    # inflation [m] of /map for line of sight (until /global_costmap)
    inflation_radius: 0.35
    # [s] keep the robot -> sub-goal segment off movers' paths this far ahead (0: off)
    mover_horizon: 0.0
    # [m] the least distance from a mover's edge along its path
    mover_clearance: 0.3
    # [s] wait while going on along the plan would meet a mover this soon (0: never wait)
    yield_horizon: 0.0
    # [m/s] the robot's assumed progress along the plan
    yield_speed: 0.4
    # [m] from a mover's edge along the way ahead
    yield_clearance: 0.3
    # [m] from a mover's edge to where the robot may wait
    yield_wait_clearance: 0.25
    # [s] the longest wait, then as long without one
    yield_max_wait: 10.0
    # [m] wait only for a meeting this near a wall of /map, a passage too narrow to share (0:
    # anywhere)
    yield_room: 0.0
    # [m] where the robot's own spot is in the mover's path, step aside first to a safe spot at
    # most this far along the way there (0: never)
    yield_refuge: 0.0
    # answer an /odom only after the re-planning monitor's tick for it (and the plan it made)
    wait_for_monitor: false
    # [s] a scan pairs with the odometry (and sub-goal) nearest its stamp within this, never by
    # equal stamps; at most half a control period (in lockstep a step's scan must not pair with
    # the step before's odometry) (from 0 to 1)
    transform_tolerance: 0.05
    # QoS of the scan subscription: sensor_data (best effort, depth 5, as LiDAR drivers publish
    # and Nav2 subscribes) or reliable (depth 10)
    scan_qos: "sensor_data"
    # the robot's frame (REP 105), which the scan's frame_id hangs on in TF
    robot_base_frame: "base_footprint"
    # [m] a small scan cluster whose points lie this near /map's walls (median) is the map seen
    # again, never a mover (a piece of wall seen between occlusions seems to slide as the robot
    # drives by); 0: movers from the scan alone (from 0 to 1)
    track_map_margin: 0.1
    # true: scan points within track_map_margin of /map's walls are cut out before the scan is
    # split into clusters, so a walker beside a wall or a table is a cluster of its own; false: a
    # cluster is judged whole, by its median
    track_cut_map: true
    # [m/s] once /map is in, the least speed of a moving track (before: 0.15; still shapes seen
    # from a moving robot seem to move, mostly the map's own, which it cuts out) (from 0 to 1)
    track_min_speed_with_map: 0.1
    # [m] once /map is in and its walls are cut out (track_cut_map), the widest scan cluster that
    # may be a mover (without the map: 0.6); 0.9 also follows a cart seen along its side, and two
    # walkers side by side as one (from 0 to 5)
    track_max_extent_with_map: 0.6
    # odometry messages a scan may be older than its stamp says (a driver that stamps on arrival):
    # each scan is placed from the one of these that fits /map's walls best
    # (hybridnav.planning.scan_age; until /map is in, and with 0, from the odometry of its stamp)
    # (from 0 to 10)
    scan_max_lag: 3
    # configure and activate this node as it starts (false: wait for a lifecycle manager, as the
    # launcher is, to drive it through ~/change_state)
    autostart: true

/**/td3_controller:
  ros__parameters:
    # td3: the trained policy; dwa: the dynamic window approach (hybridnav.planning.dwa), a
    # classical baseline on the same inputs (nodes/dwa_controller_node.py)
    controller: "td3"
    # trained policy file (scripts/launch.py train)
    policy: "models/td3_rrt_worlds.pt"
    # act towards /subgoal (false: towards /navigation/goal, TD3 alone)
    use_subgoals: true
    # sim seconds after which a stale scan or sub-goal stops the robot (from 0)
    input_timeout: 0.5
    # also check stale inputs on a 0.1 s sim-time timer (needs /clock)
    watchdog: true
    # [s] a scan pairs with the odometry (and sub-goal) nearest its stamp within this, never by
    # equal stamps; at most half a control period (in lockstep a step's scan must not pair with
    # the step before's odometry) (from 0 to 1)
    transform_tolerance: 0.05
    # QoS of the scan subscription: sensor_data (best effort, depth 5, as LiDAR drivers publish
    # and Nav2 subscribes) or reliable (depth 10)
    scan_qos: "sensor_data"
    # velocity commands as geometry_msgs/TwistStamped (Jazzy's diff_drive_controller; Nav2's
    # enable_stamped_cmd_vel) instead of Twist
    enable_stamped_cmd_vel: false
    # where commands go: /cmd_vel, or /cmd_vel_nav behind the monitor
    cmd_topic: "cmd_vel"
    # on the navigator's goal end publish a zero twist (false in lockstep, where no command means
    # no motion and a late one would step the next episode)
    publish_stop: true
    # [m] the goal checker: a goal this near is reached once the robot is stopped, and within it
    # the command is a zero twist (Nav2's default; the experiments: 0.2) (from 1e-06)
    xy_goal_tolerance: 0.25
    # [m/s] at or below: stopped, for the goal checker (the experiments: 1e9, any speed) (from
    # 1e-09)
    trans_stopped_velocity: 0.25
    # [rad/s] at or below: stopped, for the goal checker (from 1e-09)
    rot_stopped_velocity: 0.25
    # metres from the final goal within which a go-to-goal law replaces the policy
    # (hybridnav.task.goal_approach); 0 turns it off
    goal_approach: 0.5
    # commands in a row slower than 0.05 m/s (waits apart) after which the controller counts as
    # stalled and the goal approach's law drives at the sub-goal for 20 commands
    # (hybridnav.task.stall_recovery); 0 turns it off (from 0 to 1000)
    stall_window: 10
    # configure and activate this node as it starts (false: wait for a lifecycle manager, as the
    # launcher is, to drive it through ~/change_state)
    autostart: true

/**/trainer:
  ros__parameters:
    # td3 | ddpg | sac
    algorithm: "td3"
    # paper | default | quick, or a path to a preset YAML
    preset: "default"
    # hybrid: act towards /subgoal (false: TD3 alone, the final goal)
    use_subgoals: true
    # total environment steps to reach (resumes below it)
    steps: 300000
    # training seed: agent initialisation, noise, and the episode scenarios
    seed: 0
    # output directory (resumed when it holds a checkpoint)
    out: "runs/train"
    # transfer: initialise networks and targets from this checkpoint
    init_from: ""
    # the simulator's world file, recorded in the run's metadata
    world: ""
    # show a progress bar
    progress: true
    # the collision monitor is in the loop: commands go out on /cmd_vel_nav, and /safety/state
    # prices each change it makes (reward.intervention_penalty)
    safety: false
    # episodes of the final evaluation in this process (-1: the preset's; the launcher passes 0
    # and evaluates over parallel chains itself)
    final_eval: -1
