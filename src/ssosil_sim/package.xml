<?xml version="1.0"?>
<package format="3">
  <name>ssosil_sim</name>
  <version>0.1.0</version>
  <description>The two ssosil benchmark environments (MuJoCo pointmass semantic goal navigation, pinpad sequential navigation) with headless rendering, scripted experts, keyboard teleoperation, and the sim, expert, recorder, collector, teleop and state-markers nodes.</description>
  <maintainer email="maintainers@ssosil.org">ssosil maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>rosbag</depend>
  <depend>rosbag_storage</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>ssosil_msgs</depend>
  <depend>ssosil_demo_bag</depend>
  <depend>cv_bridge</depend>
  <depend>image_transport</depend>
  <depend>visualization_msgs</depend>
  <depend>yaml-cpp</depend>
  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>ssosil_testing</test_depend>
</package>
