<?xml version="1.0"?>
<package format="3">
  <name>ssosil_msgs</name>
  <version>0.1.0</version>
  <description>Messages and services of ssosil: actions, privileged simulator state, episode status and info, reset, relabel and policy conditioning.</description>
  <maintainer email="maintainers@ssosil.org">ssosil maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <build_export_depend>roscpp</build_export_depend>
  <build_export_depend>message_runtime</build_export_depend>
  <exec_depend>message_runtime</exec_depend>
</package>
