rosbag2_bagfile_information:
  version: 9
  storage_identifier: mcap
  duration: &id002
    nanoseconds: 14500000000
  starting_time: &id001
    nanoseconds_since_epoch: 0
  message_count: 1230
  topics_with_message_count:
  - message_count: 145
    topic_metadata:
      name: /scan
      type: sensor_msgs/msg/LaserScan
      serialization_format: cdr
      offered_qos_profiles: []
      type_description_hash: RIHS01_64c191398013af96509d518dac71d5164f9382553fce5c1f8cca5be7924bd828
  - message_count: 145
    topic_metadata:
      name: /odom
      type: nav_msgs/msg/Odometry
      serialization_format: cdr
      offered_qos_profiles: []
      type_description_hash: RIHS01_3cc97dc7fb7502f8714462c526d369e35b603cfc34d946e3f2eda2766dfec6e0
  - message_count: 145
    topic_metadata:
      name: /tf
      type: tf2_msgs/msg/TFMessage
      serialization_format: cdr
      offered_qos_profiles: []
      type_description_hash: RIHS01_e369d0f05a23ae52508854b66f6aa0437f3449d652e8cbf22d5abe85d020f087
  - message_count: 1
    topic_metadata:
      name: /tf_static
      type: tf2_msgs/msg/TFMessage
      serialization_format: cdr
      offered_qos_profiles: []
      type_description_hash: RIHS01_e369d0f05a23ae52508854b66f6aa0437f3449d652e8cbf22d5abe85d020f087
  - message_count: 145
    topic_metadata:
      name: /clock
      type: rosgraph_msgs/msg/Clock
      serialization_format: cdr
      offered_qos_profiles: []
      type_description_hash: RIHS01_692f7a66e93a3c83e71765d033b60349ba68023a8c689a79e48078bcb5c58564
  - message_count: 1
    topic_metadata:
      name: /map
      type: nav_msgs/msg/OccupancyGrid
      serialization_format: cdr
      offered_qos_profiles: []
      type_description_hash: RIHS01_8d348150c12913a31ee0ec170fbf25089e4745d17035792a1ba94d6f0bc0cfc7
  - message_count: 143
    topic_metadata:
      name: /cmd_vel
      type: geometry_msgs/msg/Twist
      serialization_format: cdr
      offered_qos_profiles: []
      type_description_hash: RIHS01_9c45bf16fe0983d80e3cfe750d6835843d265a9a6c46bd2e609fcddde6fb8d2a
  - message_count: 0
    topic_metadata:
      name: /cmd_vel_nav
      type: geometry_msgs/msg/Twist
      serialization_format: cdr
      offered_qos_profiles: []
      type_description_hash: RIHS01_9c45bf16fe0983d80e3cfe750d6835843d265a9a6c46bd2e609fcddde6fb8d2a
  - message_count: 0
    topic_metadata:
      name: /safety/state
      type: hybridnav_msgs/msg/SafetyState
      serialization_format: cdr
      offered_qos_profiles: []
      type_description_hash: RIHS01_941ddd81a84bcce4870420be0f7096c9c408e1f93d4f28f0cf5d0e9020ce4bf2
  - message_count: 0
    topic_metadata:
      name: /safety/stats
      type: hybridnav_msgs/msg/SafetyStats
      serialization_format: cdr
      offered_qos_profiles: []
      type_description_hash: RIHS01_ef3416d8e50267c97ea20ab29070769c85e5adcf4ca49be940c1056213b7ad6b
  - message_count: 145
    topic_metadata:
      name: /sim/obstacles
      type: visualization_msgs/msg/MarkerArray
      serialization_format: cdr
      offered_qos_profiles: []
      type_description_hash: RIHS01_86cb8800b6fb05b5eff1abd7a56f62a5641d3ae9a1c29e78e67e704f1d067dcf
  - message_count: 3
    topic_metadata:
      name: /goal_pose
      type: geometry_msgs/msg/PoseStamped
      serialization_format: cdr
      offered_qos_profiles: []
      type_description_hash: RIHS01_10f3786d7d40fd2b54367835614bff85d4ad3b5dab62bf8bca0cc232d73b4cd8
  - message_count: 40
    topic_metadata:
      name: /global_costmap
      type: nav_msgs/msg/OccupancyGrid
      serialization_format: cdr
      offered_qos_profiles: []
      type_description_hash: RIHS01_8d348150c12913a31ee0ec170fbf25089e4745d17035792a1ba94d6f0bc0cfc7
  - message_count: 7
    topic_metadata:
      name: /global_plan
      type: nav_msgs/msg/Path
      serialization_format: cdr
      offered_qos_profiles: []
      type_description_hash: RIHS01_1957a5bb3cee5da65c4e52e52b65a93df227efce4c20f8458b36e73066ca334b
  - message_count: 144
    topic_metadata:
      name: /subgoal
      type: hybridnav_msgs/msg/SubGoal
      serialization_format: cdr
      offered_qos_profiles: []
      type_description_hash: RIHS01_b02dbb5771713e2a5424698370e770150ef2829f316980cb073b8334ea3daaec
  - message_count: 1
    topic_metadata:
      name: /navigation/result
      type: hybridnav_msgs/msg/EpisodeResult
      serialization_format: cdr
      offered_qos_profiles: []
      type_description_hash: RIHS01_a431abd62d173719b1d898d3f449cd9db330c17d6a78fec839ce9bde19fe72ef
  - message_count: 8
    topic_metadata:
      name: /navigation/replans
      type: std_msgs/msg/UInt32
      serialization_format: cdr
      offered_qos_profiles: []
      type_description_hash: RIHS01_a5c874829b752bc5fa190024b0ad76f578cc278271e855c7d02a818b3516fb4a
  - message_count: 10
    topic_metadata:
      name: /navigation/planning_time
      type: std_msgs/msg/Float64
      serialization_format: cdr
      offered_qos_profiles: []
      type_description_hash: RIHS01_705ba9c3d1a09df43737eb67095534de36fd426c0587779bda2bc51fe790182a
  - message_count: 1
    topic_metadata:
      name: /navigation/planning_stats
      type: hybridnav_msgs/msg/PlanningStats
      serialization_format: cdr
      offered_qos_profiles: []
      type_description_hash: RIHS01_816961306bd36ef3670e99e26b7d97bff58e2540f44d2ad0195ceb3fc272899b
  - message_count: 1
    topic_metadata:
      name: /navigation/control_stats
      type: hybridnav_msgs/msg/ControlStats
      serialization_format: cdr
      offered_qos_profiles: []
      type_description_hash: RIHS01_b0d442c0e3f2177b56369d13b4f2573cfc74540d5b9536d9a9944c7dad98c17e
  - message_count: 145
    topic_metadata:
      name: /navigation/monitor_tick
      type: std_msgs/msg/Header
      serialization_format: cdr
      offered_qos_profiles: []
      type_description_hash: RIHS01_f49fb3ae2cf070f793645ff749683ac6b06203e41c891e17701b1cb597ce6a01
  compression_format: ''
  compression_mode: ''
  relative_file_paths:
  - td3_rrt_bag_0.mcap
  files:
  - path: td3_rrt_bag_0.mcap
    starting_time: *id001
    duration: *id002
    message_count: 1230
  custom_data: null
  ros_distro: jazzy
