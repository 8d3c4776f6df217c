cmake_minimum_required(VERSION 3.10)
project(ssosil_learning)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS cv_bridge roscpp rosbag_storage sensor_msgs std_msgs
             std_srvs ssosil_msgs)
find_package(Torch REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(yaml-cpp REQUIRED)
find_package(OpenMP REQUIRED)
find_package(faiss REQUIRED)

catkin_package(INCLUDE_DIRS include LIBRARIES ssosil_learning
  CATKIN_DEPENDS cv_bridge roscpp sensor_msgs ssosil_msgs std_msgs std_srvs)

# ROS-free core (rosbag_storage reads bags; it needs no ROS master).
file(GLOB core_sources CONFIGURE_DEPENDS
  src/data/*.cpp src/nn/*.cpp src/losses/*.cpp src/train/*.cpp src/knn/*.cpp src/*.cpp)
add_library(ssosil_learning ${core_sources})
target_include_directories(ssosil_learning PUBLIC include PRIVATE src)
target_include_directories(ssosil_learning SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(ssosil_learning PRIVATE ${TORCH_LIBRARIES} ${OpenCV_LIBS} yaml-cpp
                      faiss OpenMP::OpenMP_CXX ${catkin_LIBRARIES})
target_compile_options(ssosil_learning PRIVATE ${TORCH_CXX_FLAGS})
add_dependencies(ssosil_learning ${catkin_EXPORTED_TARGETS})

# ROS-free command-line tools: src/tools/<name>.cpp -> <name>.
file(GLOB tool_sources CONFIGURE_DEPENDS src/tools/*.cpp)
foreach(src ${tool_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${PROJECT_NAME}_${name} ${src})
  set_target_properties(${PROJECT_NAME}_${name} PROPERTIES OUTPUT_NAME ${name})
  # rosbag_storage (no ROS master) for the tools that read bags directly.
  target_include_directories(${PROJECT_NAME}_${name} SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(${PROJECT_NAME}_${name} ssosil_learning ${catkin_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_${name} ${catkin_EXPORTED_TARGETS})
  if(name MATCHES "^bench_")
    # Benchmarks time FAISS and torch directly beside the core, in the same process.
    target_link_libraries(${PROJECT_NAME}_${name} ${TORCH_LIBRARIES} faiss OpenMP::OpenMP_CXX)
    target_compile_options(${PROJECT_NAME}_${name} PRIVATE ${TORCH_CXX_FLAGS})
  endif()
  install(TARGETS ${PROJECT_NAME}_${name} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endforeach()

# ROS glue shared by the nodes, and the nodes.
file(GLOB ros_glue_sources CONFIGURE_DEPENDS src/ros_glue/*.cpp)
add_library(ssosil_learning_ros ${ros_glue_sources})
target_include_directories(ssosil_learning_ros PUBLIC src)
# The glue's headers include ROS message headers, and only this package's nodes and tests
# use them (they are not installed); catkin exports no CMake targets, so the fixed path never
# reaches another package.
#catkin_lint: ignore_once external_interface_path
target_include_directories(ssosil_learning_ros SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(ssosil_learning_ros PUBLIC ssosil_learning ${catkin_LIBRARIES})
add_dependencies(ssosil_learning_ros ${catkin_EXPORTED_TARGETS})
file(GLOB node_sources CONFIGURE_DEPENDS src/nodes/*.cpp)
foreach(src ${node_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${PROJECT_NAME}_${name} ${src})
  set_target_properties(${PROJECT_NAME}_${name} PROPERTIES OUTPUT_NAME ${name})
  target_link_libraries(${PROJECT_NAME}_${name} ssosil_learning_ros)
  install(TARGETS ${PROJECT_NAME}_${name} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endforeach()

install(TARGETS ssosil_learning ssosil_learning_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# The trainer and the retrieval report run these for their plots and look for them in
# share/ssosil_learning/scripts of an install space; they are not meant for rosrun.
#catkin_lint: ignore_once wrong_bin_install_destination
catkin_install_python(PROGRAMS scripts/plot_losses.py scripts/plot_tsne.py
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/scripts)

if(CATKIN_ENABLE_TESTING)
  file(GLOB unit_tests CONFIGURE_DEPENDS test/unit/test_*.cpp)
  foreach(src ${unit_tests})
    get_filename_component(name ${src} NAME_WE)
    catkin_add_gtest(${PROJECT_NAME}_${name} ${src} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    # These tests define no main(): gtest_main provides it.
    target_link_libraries(${PROJECT_NAME}_${name} GTest::gtest_main ssosil_learning ${TORCH_LIBRARIES}
                          ${catkin_LIBRARIES} ${OpenCV_LIBS} yaml-cpp)
    target_include_directories(${PROJECT_NAME}_${name} PRIVATE src)
    target_include_directories(${PROJECT_NAME}_${name} SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
    target_compile_options(${PROJECT_NAME}_${name} PRIVATE ${TORCH_CXX_FLAGS})
  endforeach()
  # ROS glue without a master (message types, no node).
  target_link_libraries(${PROJECT_NAME}_test_demo_gatherer ssosil_learning_ros)
  # Runs the built tool.
  target_compile_definitions(${PROJECT_NAME}_test_dataset_summary PRIVATE
    DATASET_SUMMARY="$<TARGET_FILE:${PROJECT_NAME}_dataset_summary>")
  add_dependencies(${PROJECT_NAME}_test_dataset_summary ${PROJECT_NAME}_dataset_summary)

  # Node tests: each gtest runs under its .test launch file (test main: ros::init, spinner).
  find_package(rostest REQUIRED)
  foreach(t policy_node own_demo)
    add_rostest_gtest(${PROJECT_NAME}_test_${t} test/rostest/${t}.test
                      test/rostest/test_${t}.cpp)
    target_link_libraries(${PROJECT_NAME}_test_${t} ssosil_learning_ros ${catkin_LIBRARIES}
                          GTest::gtest)
    target_include_directories(${PROJECT_NAME}_test_${t} PRIVATE test/unit test/rostest)
    add_dependencies(${PROJECT_NAME}_test_${t} ${PROJECT_NAME}_policy_node
                     ${PROJECT_NAME}_train ${catkin_EXPORTED_TARGETS})
  endforeach()
endif()
