<?xml version="1.0"?>
<package format="3">
  <name>ssosil</name>
  <version>0.1.0</version>
  <description>Bringup package of ssosil: holds the launch files, the rviz config, system rostests and sample bags (the workspace's top-level launch/, test/ and bags/ are symlinks to them), so `roslaunch ssosil X.launch` and `rostest ssosil X.test` work.</description>
  <maintainer email="maintainers@ssosil.org">ssosil maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>ssosil_sim</exec_depend>
  <exec_depend>ssosil_learning</exec_depend>
  <exec_depend>rviz</exec_depend>
  <depend>roscpp</depend>
  <depend>rosbag</depend>
  <depend>ssosil_msgs</depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <test_depend>geometry_msgs</test_depend>
  <test_depend>std_srvs</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>ssosil_testing</test_depend>
  <test_depend>ssosil_demo_bag</test_depend>
  <test_depend>yaml-cpp</test_depend>
  <test_depend>python3-pytest</test_depend>
</package>
