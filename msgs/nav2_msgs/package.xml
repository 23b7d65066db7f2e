<?xml version="1.0"?>
<package format="3">
  <name>nav2_msgs</name>
  <version>1.3.14</version>
  <description>NavigateToPose and NavigateThroughPoses of Nav2 Jazzy's nav2_msgs (navigation2 1.3.x), vendored because no wheel ships them; only these two actions.</description>
  <maintainer email="dev@hybridnav.invalid">hybridnav developers</maintainer>
  <license>Apache-2.0</license>
  <url type="website">https://github.com/ros-navigation/navigation2/tree/jazzy/nav2_msgs</url>
  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <depend>builtin_interfaces</depend>
  <depend>geometry_msgs</depend>
  <depend>action_msgs</depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>
  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
