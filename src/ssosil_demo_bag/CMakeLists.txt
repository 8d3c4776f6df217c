cmake_minimum_required(VERSION 3.10)
project(ssosil_demo_bag)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS rosbag_storage roscpp_serialization rostime sensor_msgs
             ssosil_msgs)
# The bag layout check unpacks chunks itself (lz4 frames, bz2).
find_package(BZip2 REQUIRED)
find_library(LZ4_LIBRARY lz4)
find_path(LZ4_INCLUDE_DIR lz4frame.h)
find_path(XXHASH_INCLUDE_DIR xxhash.h)
if(NOT LZ4_LIBRARY OR NOT LZ4_INCLUDE_DIR OR NOT XXHASH_INCLUDE_DIR)
  message(FATAL_ERROR "liblz4 or xxhash not found: install liblz4-dev libxxhash-dev "
                      "(scripts/install_deps.sh)")
endif()

catkin_package(INCLUDE_DIRS include LIBRARIES ssosil_demo_bag
  CATKIN_DEPENDS rosbag_storage roscpp_serialization rostime sensor_msgs ssosil_msgs)

# The demo-bag format in one library: its topics, the episode info's schemas, the content
# digest, the writer the recorder and the test fixtures use, and the checks every reader runs
# before rosbag parses a file.
add_library(ssosil_demo_bag
  src/bag_records.cpp
  src/bag_writer.cpp
  src/episode_digest.cpp
  src/episode_info.cpp)
target_include_directories(ssosil_demo_bag PUBLIC include)
target_include_directories(ssosil_demo_bag SYSTEM PRIVATE ${catkin_INCLUDE_DIRS} ${LZ4_INCLUDE_DIR}
                           ${XXHASH_INCLUDE_DIR})
target_link_libraries(ssosil_demo_bag PUBLIC ${catkin_LIBRARIES} PRIVATE ${LZ4_LIBRARY} BZip2::BZip2)
add_dependencies(ssosil_demo_bag ${catkin_EXPORTED_TARGETS})

install(TARGETS ssosil_demo_bag
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(${PROJECT_NAME}_test_bag_writer test/test_bag_writer.cpp)
  target_link_libraries(${PROJECT_NAME}_test_bag_writer ssosil_demo_bag)
  target_include_directories(${PROJECT_NAME}_test_bag_writer SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
endif()
