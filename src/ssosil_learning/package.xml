<?xml version="1.0"?>
<package format="3">
  <name>ssosil_learning</name>
  <version>0.1.0</version>
  <description>Semi-supervised one-shot imitation learning: demo datasets from bags, encoders, FiLM policy, imitation and contrastive losses, teacher/student training with kNN relabelling, evaluation, and the learner and policy nodes.</description>
  <maintainer email="maintainers@ssosil.org">ssosil maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>cv_bridge</depend>
  <depend>geometry_msgs</depend>
  <depend>image_transport</depend>
  <depend>message_filters</depend>
  <depend>roscpp</depend>
  <exec_depend>rosbag</exec_depend>
  <depend>rosbag_storage</depend>
  <depend>roscpp_serialization</depend>
  <depend>rostime</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>ssosil_msgs</depend>
  <depend>ssosil_demo_bag</depend>
  <depend>yaml-cpp</depend>
  <test_depend>rostest</test_depend>
  <test_depend>ssosil_sim</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>ssosil_testing</test_depend>
</package>
