cmake_minimum_required(VERSION 3.10)
project(ssosil)

# The workspace's top-level launch/, test/ and bags/ are symlinks to the folders here, so
# `roslaunch ssosil <file>.launch` and `rostest ssosil <file>.test` find them.
find_package(catkin REQUIRED COMPONENTS roscpp rosbag ssosil_msgs)
catkin_package()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch/sim.launch)
  roslaunch_add_file_check(launch/collect.launch out:=/tmp/ssosil_check)

  add_rostest_gtest(${PROJECT_NAME}_test_collect test/collect.test test/test_collect.cpp)
  target_include_directories(${PROJECT_NAME}_test_collect SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(${PROJECT_NAME}_test_collect ${catkin_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_test_collect ${catkin_EXPORTED_TARGETS})
  add_rostest(test/collect_pinpad.test DEPENDENCIES ${PROJECT_NAME}_test_collect)
endif()
