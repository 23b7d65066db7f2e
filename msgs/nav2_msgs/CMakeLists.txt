cmake_minimum_required(VERSION 3.16)
project(nav2_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(geometry_msgs REQUIRED)

# Only the two navigator actions of Nav2 Jazzy (navigation2 1.3.x, Apache-2.0), field for field:
# a client written for Nav2 gets the same type hashes here.
rosidl_generate_interfaces(${PROJECT_NAME}
  "action/NavigateToPose.action"
  "action/NavigateThroughPoses.action"
  DEPENDENCIES builtin_interfaces geometry_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
