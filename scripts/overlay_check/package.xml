<?xml version="1.0"?>
<package format="3">
  <name>ssosil_overlay_check</name>
  <version>0.1.0</version>
  <description>A package of another workspace that builds against installed ssosil packages (scripts/check_install.sh).</description>
  <maintainer email="maintainers@ssosil.org">ssosil maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>ssosil_learning</depend>
  <depend>ssosil_sim</depend>
</package>
