<?xml version="1.0"?>
<package format="3">
  <name>ssosil_testing</name>
  <version>0.1.0</version>
  <description>
    Test support shared by the ssosil packages' node tests (rostest): bounded waits, a log of
    every message of a topic, a command runner and the node-test main(). Header-only.
  </description>
  <maintainer email="maintainers@ssosil.org">ssosil maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>gtest</depend>
</package>
