cmake_minimum_required(VERSION 3.16)
project(hybridnav_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(std_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/SubGoal.msg"
  "msg/EpisodeResult.msg"
  "msg/FailureAnalysis.msg"
  "msg/PlanningStats.msg"
  "msg/ControlStats.msg"
  "msg/SafetyState.msg"
  "msg/SafetyStats.msg"
  "msg/NavigationEvent.msg"
  "srv/ResetEpisode.srv"
  DEPENDENCIES builtin_interfaces std_msgs geometry_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
