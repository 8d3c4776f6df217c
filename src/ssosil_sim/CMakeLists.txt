cmake_minimum_required(VERSION 3.10)
project(ssosil_sim)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS roscpp rosbag rosbag_storage sensor_msgs std_msgs geometry_msgs
             rosgraph_msgs tf2_ros ssosil_msgs ssosil_demo_bag cv_bridge image_transport visualization_msgs)
set(OpenGL_GL_PREFERENCE GLVND)
find_package(mujoco REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL OpenGL)
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
find_package(yaml-cpp REQUIRED)

catkin_package(INCLUDE_DIRS include LIBRARIES ssosil_sim
  CATKIN_DEPENDS geometry_msgs rosgraph_msgs roscpp sensor_msgs ssosil_msgs std_msgs
                 visualization_msgs)

# ROS-free core: environments, renderer, experts.
add_library(ssosil_sim
  src/env_config.cpp
  src/make_env.cpp
  src/point_mass_env.cpp
  src/scene_spec.cpp
  src/scene_env.cpp
  src/detail/camera_renderer.cpp
  src/detail/scene_model.cpp
  src/success_hold.cpp
  src/collection.cpp
  src/sim_session.cpp
  src/dart_noise.cpp
  src/pin_pad_env.cpp
  src/pin_pad_layout.cpp
  src/detail/offscreen_context.cpp
  src/experts/make_expert.cpp
  src/experts/point_mass_expert.cpp
  src/experts/pin_pad_expert.cpp
  src/experts/scene_expert.cpp
  src/experts/demonstrators.cpp
  src/teleop/teleop_keys.cpp
  src/teleop/teleop_mapping.cpp
  src/teleop/teleop_session.cpp)
target_include_directories(ssosil_sim PUBLIC include PRIVATE src)
# libEGL and libOSMesa are dlopen()ed at run time: MuJoCo binds its GL entry points once per
# process and prefers eglGetProcAddress when libEGL is linked, which breaks OSMesa.
target_link_libraries(ssosil_sim PRIVATE mujoco::mujoco yaml-cpp ${CMAKE_DL_LIBS})
target_compile_definitions(ssosil_sim PRIVATE
  SSOSIL_SIM_MODEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models")

# ROS glue shared by the nodes.
add_library(ssosil_sim_ros
  src/ros_glue/params.cpp
  src/ros_glue/conversions.cpp
  src/ros_glue/dataset_dir.cpp
  src/ros_glue/episode_recorder.cpp
  src/ros_glue/expert_responder.cpp
  src/ros_glue/state_markers.cpp
  src/ros_glue/worker_barrier.cpp
  src/ros_glue/sim_ros_port.cpp
  src/ros_glue/recorder_ready.cpp)
target_include_directories(ssosil_sim_ros PUBLIC src)
# The glue's headers include ROS message headers, and only this package's nodes and tests
# use them (they are not installed); catkin exports no CMake targets, so the fixed path never
# reaches another package.
#catkin_lint: ignore_once external_interface_path
target_include_directories(ssosil_sim_ros SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(ssosil_sim_ros PUBLIC ssosil_sim ${catkin_LIBRARIES})
add_dependencies(ssosil_sim_ros ${catkin_EXPORTED_TARGETS})

foreach(node sim_node expert_node recorder_node collector_node teleop_node state_markers_node)
  add_executable(${PROJECT_NAME}_${node} src/nodes/${node}.cpp)
  set_target_properties(${PROJECT_NAME}_${node} PROPERTIES OUTPUT_NAME ${node})
  target_link_libraries(${PROJECT_NAME}_${node} ssosil_sim_ros)
  install(TARGETS ${PROJECT_NAME}_${node} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endforeach()
# The teleop node's own glue: keys from a terminal or a topic, the sim as it drives it.
target_sources(${PROJECT_NAME}_teleop_node PRIVATE src/teleop/terminal_input.cpp
               src/ros_glue/key_source.cpp src/ros_glue/teleop_sim.cpp)

# ROS-free description of an env (its tasks, action, image), for scripts.
add_executable(${PROJECT_NAME}_env_info src/tools/env_info.cpp)
set_target_properties(${PROJECT_NAME}_env_info PROPERTIES OUTPUT_NAME env_info)
target_link_libraries(${PROJECT_NAME}_env_info ssosil_sim yaml-cpp)
install(TARGETS ${PROJECT_NAME}_env_info RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# ROS-free benchmark of the raw core loop (bench/sim_bench.sh runs it beside the node).
add_executable(${PROJECT_NAME}_raw_loop_bench src/tools/raw_loop_bench.cpp)
set_target_properties(${PROJECT_NAME}_raw_loop_bench PROPERTIES OUTPUT_NAME raw_loop_bench)
target_link_libraries(${PROJECT_NAME}_raw_loop_bench ssosil_sim)
install(TARGETS ${PROJECT_NAME}_raw_loop_bench RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

install(TARGETS ssosil_sim ssosil_sim_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config models scenes DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(ssosil_testing REQUIRED)
  ssosil_test_compile_options()
  # Fuzz targets (ssosil_testing's ssosil_fuzz_targets): replayed by test_fuzz_inputs.
  ssosil_fuzz_targets(fuzz_sources TARGETS action_message LIBRARIES ssosil_sim_ros)
  catkin_add_gtest(${PROJECT_NAME}_test_fuzz_inputs test/unit/test_fuzz_inputs.cpp ${fuzz_sources}
                   WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${PROJECT_NAME}_test_fuzz_inputs ssosil_sim_ros)
  target_include_directories(${PROJECT_NAME}_test_fuzz_inputs SYSTEM PRIVATE
                             ${ssosil_testing_INCLUDE_DIRS})

  foreach(t point_mass_env pin_pad_env scene_spec scene_env experts demonstrators success_hold
          collection sim_session teleop_keys teleop_mapping teleop_session)
    catkin_add_gtest(${PROJECT_NAME}_test_${t} test/unit/test_${t}.cpp)
    target_link_libraries(${PROJECT_NAME}_test_${t} ssosil_sim)
    target_include_directories(${PROJECT_NAME}_test_${t} PRIVATE src)
    target_compile_definitions(${PROJECT_NAME}_test_${t} PRIVATE
      SSOSIL_SIM_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  endforeach()

  # ROS glue without a master: EpisodeRecorder, ExpertResponder.
  catkin_add_gtest(${PROJECT_NAME}_test_episode_recorder test/unit/test_episode_recorder.cpp)
  target_link_libraries(${PROJECT_NAME}_test_episode_recorder ssosil_sim_ros)
  target_include_directories(${PROJECT_NAME}_test_episode_recorder SYSTEM PRIVATE
                             ${ssosil_testing_INCLUDE_DIRS})
  catkin_add_gtest(${PROJECT_NAME}_test_expert_responder test/unit/test_expert_responder.cpp)
  target_link_libraries(${PROJECT_NAME}_test_expert_responder ssosil_sim_ros)
  catkin_add_gtest(${PROJECT_NAME}_test_state_markers test/unit/test_state_markers.cpp)
  target_link_libraries(${PROJECT_NAME}_test_state_markers ssosil_sim_ros)
  catkin_add_gtest(${PROJECT_NAME}_test_sim_yaml test/unit/test_sim_yaml.cpp)
  target_link_libraries(${PROJECT_NAME}_test_sim_yaml ssosil_sim_ros yaml-cpp)
  target_compile_definitions(${PROJECT_NAME}_test_sim_yaml PRIVATE
    SSOSIL_SIM_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

  # Node tests: each gtest runs under its .test launch file and needs the node binaries.
  foreach(t sim_node bad_params recorder_sigint collector_retry)
    add_rostest_gtest(${PROJECT_NAME}_test_${t} test/rostest/${t}.test test/rostest/test_${t}.cpp)
    target_link_libraries(${PROJECT_NAME}_test_${t} ssosil_sim_ros)
    target_compile_definitions(${PROJECT_NAME}_test_${t} PRIVATE
      SSOSIL_SIM_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
    target_include_directories(${PROJECT_NAME}_test_${t} SYSTEM PRIVATE ${ssosil_testing_INCLUDE_DIRS})
    add_dependencies(${PROJECT_NAME}_test_${t} ${PROJECT_NAME}_sim_node ${PROJECT_NAME}_recorder_node
                     ${PROJECT_NAME}_collector_node ${PROJECT_NAME}_expert_node
                     ${PROJECT_NAME}_teleop_node ${PROJECT_NAME}_state_markers_node)
  endforeach()
  add_rostest(test/rostest/collector_late_links.test DEPENDENCIES ${PROJECT_NAME}_test_collector_retry)

  # teleop_node drives the sim from scripted keys while the recorder records (both envs).
  add_rostest_gtest(${PROJECT_NAME}_test_teleop test/rostest/teleop_pointmass.test
                    test/rostest/test_teleop.cpp)
  target_link_libraries(${PROJECT_NAME}_test_teleop ssosil_sim_ros)
  target_include_directories(${PROJECT_NAME}_test_teleop SYSTEM PRIVATE ${ssosil_testing_INCLUDE_DIRS})
  add_dependencies(${PROJECT_NAME}_test_teleop ${PROJECT_NAME}_sim_node ${PROJECT_NAME}_recorder_node
                   ${PROJECT_NAME}_teleop_node)
  add_rostest(test/rostest/teleop_pinpad.test DEPENDENCIES ${PROJECT_NAME}_test_teleop)
  add_rostest(test/rostest/teleop_reacher.test DEPENDENCIES ${PROJECT_NAME}_test_teleop)
endif()
