cmake_minimum_required(VERSION 3.10)
project(ssosil)

# The workspace's top-level launch/, test/ and bags/ are symlinks to the folders here, so
# `roslaunch ssosil <file>.launch` and `rostest ssosil <file>.test` find them.
find_package(catkin REQUIRED COMPONENTS roscpp rosbag ssosil_msgs)
catkin_package(CATKIN_DEPENDS roscpp ssosil_msgs)

install(DIRECTORY launch bags rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
catkin_install_python(PROGRAMS scripts/robot_standin.py
                      DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(ssosil_testing REQUIRED)
  ssosil_test_compile_options()
  find_package(ssosil_demo_bag REQUIRED)
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch/sim.launch)
  roslaunch_add_file_check(launch/collect.launch out:=/tmp/ssosil_check)
  roslaunch_add_file_check(launch/policy.launch checkpoint:=/tmp/ssosil_check)
  roslaunch_add_file_check(launch/eval.launch dataset:=/tmp/ssosil_check)
  roslaunch_add_file_check(launch/train.launch dataset:=/tmp/ssosil_check)
  roslaunch_add_file_check(launch/teleop.launch)
  roslaunch_add_file_check(launch/robot_standin.launch teleop:=expert)
  roslaunch_add_file_check(launch/policy.launch checkpoint:=/tmp/ssosil_check robot:=robot.yaml)
  roslaunch_add_file_check(launch/teleop.launch record:=true out:=/tmp/ssosil_check rviz:=true)

  # The rviz config parses and shows what the sim publishes (rviz itself is not started).
  find_package(yaml-cpp REQUIRED)
  catkin_add_gtest(${PROJECT_NAME}_test_rviz_config test/test_rviz_config.cpp)
  target_link_libraries(${PROJECT_NAME}_test_rviz_config yaml-cpp)
  target_compile_definitions(${PROJECT_NAME}_test_rviz_config PRIVATE
    SSOSIL_RVIZ_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/rviz/ssosil.rviz")

  add_rostest_gtest(${PROJECT_NAME}_test_collect test/collect.test test/test_collect.cpp)
  target_include_directories(${PROJECT_NAME}_test_collect SYSTEM PRIVATE ${catkin_INCLUDE_DIRS}
                             ${ssosil_testing_INCLUDE_DIRS} ${ssosil_demo_bag_INCLUDE_DIRS})
  target_link_libraries(${PROJECT_NAME}_test_collect ${catkin_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_test_collect ${catkin_EXPORTED_TARGETS})
  add_rostest(test/collect_pinpad.test DEPENDENCIES ${PROJECT_NAME}_test_collect)
  add_rostest(test/collect_reacher.test DEPENDENCIES ${PROJECT_NAME}_test_collect)
  add_rostest(test/collect_dart.test DEPENDENCIES ${PROJECT_NAME}_test_collect)

  # eval.launch end to end: collect, split, train (the ssosil_learning tools) and evaluate.
  add_rostest_gtest(${PROJECT_NAME}_test_eval test/eval.test test/test_eval.cpp)
  target_include_directories(${PROJECT_NAME}_test_eval SYSTEM PRIVATE ${catkin_INCLUDE_DIRS}
                             ${ssosil_testing_INCLUDE_DIRS})
  # Reads the browser check's JSON.
  find_package(nlohmann_json 3 REQUIRED)
  target_link_libraries(${PROJECT_NAME}_test_eval ${catkin_LIBRARIES} nlohmann_json::nlohmann_json)
  add_dependencies(${PROJECT_NAME}_test_eval ${catkin_EXPORTED_TARGETS})

  # train.launch end to end (teacher -> relabel -> student) and the /relabel service.
  add_rostest_gtest(${PROJECT_NAME}_test_learner test/learner.test test/test_learner.cpp)
  add_rostest(test/learner_workers.test DEPENDENCIES ${PROJECT_NAME}_test_learner)
  target_include_directories(${PROJECT_NAME}_test_learner SYSTEM PRIVATE ${catkin_INCLUDE_DIRS}
                             ${ssosil_testing_INCLUDE_DIRS})
  target_link_libraries(${PROJECT_NAME}_test_learner ${catkin_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_test_learner ${catkin_EXPORTED_TARGETS})

  # Several collection workers write the bags of one.
  add_rostest_gtest(${PROJECT_NAME}_test_parallel_collect test/parallel_collect.test
                    test/test_parallel_collect.cpp)
  target_include_directories(${PROJECT_NAME}_test_parallel_collect SYSTEM PRIVATE
                             ${catkin_INCLUDE_DIRS} ${ssosil_testing_INCLUDE_DIRS})
  target_link_libraries(${PROJECT_NAME}_test_parallel_collect ${catkin_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_test_parallel_collect ${catkin_EXPORTED_TARGETS})

  # The robot walk-through with the sim standing in for the robot: stock rosbag record of
  # Twist demos -> a tiny model -> the policy driving the stand-in through Twist.
  add_rostest_gtest(${PROJECT_NAME}_test_robot test/robot.test test/test_robot.cpp)
  target_include_directories(${PROJECT_NAME}_test_robot SYSTEM PRIVATE ${catkin_INCLUDE_DIRS}
                             ${ssosil_testing_INCLUDE_DIRS})
  target_link_libraries(${PROJECT_NAME}_test_robot ${catkin_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_test_robot ${catkin_EXPORTED_TARGETS})

  # Refused launches end by themselves and leave no directory behind.
  add_rostest_gtest(${PROJECT_NAME}_test_bad_args test/bad_args.test test/test_bad_args.cpp)
  target_include_directories(${PROJECT_NAME}_test_bad_args SYSTEM PRIVATE ${catkin_INCLUDE_DIRS}
                             ${ssosil_testing_INCLUDE_DIRS})
  target_link_libraries(${PROJECT_NAME}_test_bad_args ${catkin_LIBRARIES})

  # The experiment runner (scripts/repro): its plan, resume and summary, with a fake command
  # layer in place of ROS and the learning tools. pytest writes the JUnit file that
  # catkin_test_results reads (Debian's python3-pytest; scripts/install_deps.sh installs it).
  get_filename_component(_repro_scripts "${CMAKE_CURRENT_SOURCE_DIR}/../../scripts" ABSOLUTE)
  execute_process(COMMAND ${PYTHON_EXECUTABLE} -c "import pytest"
                  RESULT_VARIABLE _repro_no_pytest OUTPUT_QUIET ERROR_QUIET)
  if(_repro_no_pytest)
    message(WARNING "pytest not found for ${PYTHON_EXECUTABLE}: the runner tests "
                    "(scripts/tests) will fail; install python3-pytest")
  endif()
  set(_repro_results "${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}")
  set(_repro_xml "${_repro_results}/pytest-reproduce.xml")
  set(_repro_pytest "${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider")
  catkin_run_tests_target("pytest" "reproduce" "pytest-reproduce.xml"
    COMMAND "\"${CMAKE_COMMAND}\" -E make_directory ${_repro_results}"
            "${_repro_pytest} ${_repro_scripts}/tests --junitxml=${_repro_xml}"
    WORKING_DIRECTORY "${_repro_scripts}")

  # The launch files' parameters as roslaunch resolves them: the sim's defaults come from
  # sim.yaml alone, arguments given override them.
  set(_launch_xml "${_repro_results}/pytest-launch_params.xml")
  catkin_run_tests_target("pytest" "launch_params" "pytest-launch_params.xml"
    COMMAND "\"${CMAKE_COMMAND}\" -E make_directory ${_repro_results}"
            "${_repro_pytest} ${CMAKE_CURRENT_SOURCE_DIR}/test/launch --junitxml=${_launch_xml}"
    WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/test/launch")

  # Faults during collection: collect.launch with a node killed, or on a full disk (a small
  # tmpfs; skipped without root), then relaunched (test/faults).
  set(_faults_xml "${_repro_results}/pytest-collect_faults.xml")
  catkin_run_tests_target("pytest" "collect_faults" "pytest-collect_faults.xml"
    COMMAND "\"${CMAKE_COMMAND}\" -E make_directory ${_repro_results}"
            "${_repro_pytest} ${CMAKE_CURRENT_SOURCE_DIR}/test/faults --junitxml=${_faults_xml}"
    WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/test/faults")
endif()
