<?xml version="1.0"?>
<package format="3">
  <name>ssosil_demo_bag</name>
  <version>0.1.0</version>
  <description>The demo-bag format of ssosil in one library: the topics of an episode bag, the episode info's schema versions, the content digest, the writer the recorder uses, and the checks a reader runs before rosbag parses a file. No ROS master needed.</description>
  <maintainer email="maintainers@ssosil.org">ssosil maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>rosbag_storage</depend>
  <depend>roscpp_serialization</depend>
  <depend>rostime</depend>
  <depend>sensor_msgs</depend>
  <depend>ssosil_msgs</depend>
  <build_depend>libxxhash-dev</build_depend>
  <depend>bzip2</depend>
  <depend>liblz4-dev</depend>
  <test_depend>gtest</test_depend>
  <test_depend>std_msgs</test_depend>
</package>
