cmake_minimum_required(VERSION 3.16)
project(ssosil_learning)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS cv_bridge geometry_msgs image_transport message_filters
             roscpp rosbag_storage roscpp_serialization rostime sensor_msgs std_msgs std_srvs
             ssosil_msgs ssosil_demo_bag)
find_package(Torch REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# The code calls omp.h's functions only (no pragmas): it links libgomp without -fopenmp, whose
# _OPENMP would keep its sources off the precompiled torch header.
find_package(OpenMP REQUIRED)
find_package(faiss REQUIRED)

set(layers util data config model distributed train relabel eval policy pipeline label)
set(layer_libraries ssosil_learning_eval_truth)
foreach(layer ${layers})
  list(APPEND layer_libraries ssosil_learning_${layer})
endforeach()
set(layer_include_dirs)
foreach(layer ${layers})
  list(APPEND layer_include_dirs ${layer}/include)
endforeach()
catkin_package(INCLUDE_DIRS ${layer_include_dirs} LIBRARIES ${layer_libraries}
  CATKIN_DEPENDS cv_bridge geometry_msgs image_transport message_filters roscpp sensor_msgs
                 ssosil_msgs std_msgs std_srvs)
# A precompiled torch header for the sources that include libtorch (ssosil_torch_pch).
include(cmake/torch_pch.cmake)

# The ROS-free core, one library per layer (<layer>/include, <layer>/src), each linking only
# the layers before it, so a header of a later layer does not even resolve in an earlier one:
#   util <- {data, config} <- model <- {train, relabel}; relabel <- eval <- policy;
#   {train, relabel, eval} <- pipeline
#   util <- distributed (c10d worker groups) <- {train, relabel}
#   relabel <- label (the labelling page and which demos to label)
# eval holds what only evaluation may read: the ground truth (the bags' true tasks), the
# retrieval report and the closed-loop result files. train and relabel do not link it, so
# training never reads the true task; its ground-truth readers are also their own library,
# ssosil_learning_eval_truth (data only), for the tools that only read bags.
# (config needs only util; data reads bags with rosbag_storage, needing no ROS master, and
# links neither torch nor FAISS, so the tools that only read bags stay light.)
foreach(layer ${layers})
  file(GLOB sources CONFIGURE_DEPENDS ${layer}/src/*.cpp)
  list(FILTER sources EXCLUDE REGEX "/eval/src/ground_truth\\.cpp$")
  add_library(ssosil_learning_${layer} ${sources})
  target_include_directories(ssosil_learning_${layer} PUBLIC ${layer}/include)
  target_include_directories(ssosil_learning_${layer} SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  add_dependencies(ssosil_learning_${layer} ${catkin_EXPORTED_TARGETS})
endforeach()
target_link_libraries(ssosil_learning_data PUBLIC ssosil_learning_util opencv_core
  PRIVATE ${ssosil_demo_bag_LIBRARIES} ${rosbag_storage_LIBRARIES}
          ${roscpp_serialization_LIBRARIES} ${rostime_LIBRARIES} ${OpenCV_LIBS} yaml-cpp)
target_link_libraries(ssosil_learning_config PUBLIC ssosil_learning_util PRIVATE yaml-cpp)
target_link_libraries(ssosil_learning_model PUBLIC ssosil_learning_data ssosil_learning_config
  PRIVATE ${TORCH_LIBRARIES} ${OpenCV_LIBS} yaml-cpp)
target_link_libraries(ssosil_learning_distributed PUBLIC ssosil_learning_util
  PRIVATE ${TORCH_LIBRARIES})
target_link_libraries(ssosil_learning_train PUBLIC ssosil_learning_model ssosil_learning_distributed
  PRIVATE ${TORCH_LIBRARIES})
target_link_libraries(ssosil_learning_relabel PUBLIC ssosil_learning_model
  ssosil_learning_distributed PRIVATE ${TORCH_LIBRARIES} faiss ${OpenMP_CXX_LIBRARIES} yaml-cpp)
add_library(ssosil_learning_eval_truth eval/src/ground_truth.cpp)
target_include_directories(ssosil_learning_eval_truth PUBLIC eval/include)
target_include_directories(ssosil_learning_eval_truth SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(ssosil_learning_eval_truth PUBLIC ssosil_learning_data)
add_dependencies(ssosil_learning_eval_truth ${catkin_EXPORTED_TARGETS})
target_link_libraries(ssosil_learning_eval PUBLIC ssosil_learning_eval_truth
  ssosil_learning_relabel PRIVATE ${OpenCV_LIBS} nlohmann_json::nlohmann_json yaml-cpp)
target_link_libraries(ssosil_learning_policy PUBLIC ssosil_learning_model ssosil_learning_eval
  PRIVATE ${TORCH_LIBRARIES} ${OpenCV_LIBS})
target_link_libraries(ssosil_learning_pipeline PUBLIC ssosil_learning_train ssosil_learning_relabel
  ssosil_learning_eval PRIVATE yaml-cpp)
target_link_libraries(ssosil_learning_label PUBLIC ssosil_learning_relabel
  PRIVATE ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
# The labelling page's template and script, compiled into the label layer.
set(label_web ${CMAKE_CURRENT_SOURCE_DIR}/label/web)
set(label_web_cpp ${CMAKE_CURRENT_BINARY_DIR}/label_page_assets.cpp)
add_custom_command(OUTPUT ${label_web_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUT=${label_web_cpp} -DNAMES=LABEL_PAGE_HTML,LABEL_PAGE_SCRIPT
          -DFILES=${label_web}/label_demos.html,${label_web}/label_demos.js
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${label_web}/label_demos.html ${label_web}/label_demos.js
          ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding the labelling page" VERBATIM)
target_sources(ssosil_learning_label PRIVATE ${label_web_cpp})
foreach(layer model distributed train relabel eval policy pipeline)
  target_compile_options(ssosil_learning_${layer} PRIVATE ${TORCH_CXX_FLAGS})
endforeach()
foreach(layer ${layers})
  ssosil_torch_pch(ssosil_learning_${layer})
endforeach()
# Every symbol of train and relabel resolves in the layers they link: a call into eval (the
# ground truth) is a link error, not a symbol left for the executable to bring.
set_target_properties(ssosil_learning_train ssosil_learning_relabel PROPERTIES
  LINK_FLAGS -Wl,--no-undefined)
# Data-parallel training uses libtorch's c10d Gloo process group, whose headers need Gloo's
# (Debian's libgloo-dev; libtorch itself carries the Gloo code).
find_path(GLOO_INCLUDE_DIR gloo/config.h)
if(NOT GLOO_INCLUDE_DIR)
  message(FATAL_ERROR "gloo/config.h not found: install libgloo-dev (scripts/install_deps.sh)")
endif()
target_include_directories(ssosil_learning_distributed SYSTEM PRIVATE ${GLOO_INCLUDE_DIR})
target_compile_definitions(ssosil_learning_distributed PRIVATE USE_C10D_GLOO)

# ROS-free command-line tools: tools/<name>.cpp -> <name> (target ssosil_learning_tool_<name>),
# each linking the highest layers it uses.
set(tool_libraries_dataset_summary ssosil_learning_eval_truth)
set(tool_libraries_dump_episode ssosil_learning_data)
set(tool_libraries_make_split ssosil_learning_eval_truth)
set(tool_libraries_train ssosil_learning_train)
set(tool_libraries_relabel ssosil_learning_pipeline)
set(tool_libraries_retrieval_report ssosil_learning_pipeline)
set(tool_libraries_pipeline ssosil_learning_pipeline)
set(tool_libraries_label_demos ssosil_learning_label ssosil_learning_eval_truth yaml-cpp)
set(tools dataset_summary dump_episode make_split train relabel retrieval_report pipeline
    label_demos)
foreach(tool ${tools})
  add_executable(${PROJECT_NAME}_tool_${tool} tools/${tool}.cpp)
  set_target_properties(${PROJECT_NAME}_tool_${tool} PROPERTIES OUTPUT_NAME ${tool})
  target_include_directories(${PROJECT_NAME}_tool_${tool} SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(${PROJECT_NAME}_tool_${tool} ${tool_libraries_${tool}})
  add_dependencies(${PROJECT_NAME}_tool_${tool} ${catkin_EXPORTED_TARGETS})
  install(TARGETS ${PROJECT_NAME}_tool_${tool} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endforeach()

# ROS glue shared by the nodes, and the nodes.
file(GLOB ros_glue_sources CONFIGURE_DEPENDS ros_glue/src/*.cpp)
add_library(ssosil_learning_ros ${ros_glue_sources})
target_include_directories(ssosil_learning_ros PUBLIC ros_glue/include)
# The glue's headers include ROS message headers, and only this package's nodes and tests
# use them (they are not installed); catkin exports no CMake targets, so the fixed path never
# reaches another package.
#catkin_lint: ignore_once external_interface_path
target_include_directories(ssosil_learning_ros SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(ssosil_learning_ros PUBLIC ssosil_learning_policy ssosil_learning_pipeline
                      ${catkin_LIBRARIES})
add_dependencies(ssosil_learning_ros ${catkin_EXPORTED_TARGETS})
file(GLOB node_sources CONFIGURE_DEPENDS nodes/*.cpp)
foreach(src ${node_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${PROJECT_NAME}_${name} ${src})
  set_target_properties(${PROJECT_NAME}_${name} PROPERTIES OUTPUT_NAME ${name})
  target_link_libraries(${PROJECT_NAME}_${name} ssosil_learning_ros)
  install(TARGETS ${PROJECT_NAME}_${name} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endforeach()

install(TARGETS ${layer_libraries} ssosil_learning_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
foreach(layer ${layers})
  install(DIRECTORY ${layer}/include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
endforeach()
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# The trainer and the retrieval report run these for their plots and look for them in
# share/ssosil_learning/scripts of an install space; they are not meant for rosrun.
#catkin_lint: ignore_once wrong_bin_install_destination
catkin_install_python(PROGRAMS scripts/plot_losses.py scripts/plot_tsne.py
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/scripts)

# Benchmarks (bench/<name>.cpp -> <name>, target ssosil_learning_<name>), run by the
# repository's bench/*.sh: built, not installed. Each also times torch and FAISS directly
# beside the core, in the same process. Not installed on purpose: catkin_lint's
# uninstalled_target is silenced from here on, where only these and the tests follow.
set(bench_libraries_bench_dataset_load ssosil_learning_data ${rosbag_storage_LIBRARIES}
    ${roscpp_serialization_LIBRARIES})
set(bench_libraries_bench_ivf ssosil_learning_relabel ${TORCH_LIBRARIES} faiss ${OpenMP_CXX_LIBRARIES})
set(bench_libraries_bench_relabel ssosil_learning_relabel ssosil_learning_train
    ssosil_learning_eval_truth ${TORCH_LIBRARIES}
    faiss ${OpenMP_CXX_LIBRARIES})
set(bench_libraries_bench_train ssosil_learning_train ${TORCH_LIBRARIES})
set(bench_libraries_policy_bench ssosil_learning_policy ssosil_learning_train ${TORCH_LIBRARIES})
#catkin_lint: ignore uninstalled_target
foreach(bench bench_dataset_load bench_ivf bench_relabel bench_train policy_bench)
  add_executable(${PROJECT_NAME}_${bench} bench/${bench}.cpp)
  set_target_properties(${PROJECT_NAME}_${bench} PROPERTIES OUTPUT_NAME ${bench})
  target_include_directories(${PROJECT_NAME}_${bench} PRIVATE tools)  # tool_cli.h
  target_include_directories(${PROJECT_NAME}_${bench} SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(${PROJECT_NAME}_${bench} ${bench_libraries_${bench}})
  add_dependencies(${PROJECT_NAME}_${bench} ${catkin_EXPORTED_TARGETS})
  if(NOT bench STREQUAL bench_dataset_load)
    target_compile_options(${PROJECT_NAME}_${bench} PRIVATE ${TORCH_CXX_FLAGS})
  endif()
  ssosil_torch_pch(${PROJECT_NAME}_${bench})
endforeach()

if(CATKIN_ENABLE_TESTING)
  find_package(ssosil_testing REQUIRED)
  ssosil_test_compile_options()
  file(GLOB unit_tests CONFIGURE_DEPENDS test/unit/test_*.cpp)
  foreach(src ${unit_tests})
    get_filename_component(name ${src} NAME_WE)
    catkin_add_gtest(${PROJECT_NAME}_${name} ${src} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    # These tests define no main(): gtest_main provides it.
    target_link_libraries(${PROJECT_NAME}_${name} GTest::gtest_main ${layer_libraries}
                          ${TORCH_LIBRARIES} ${catkin_LIBRARIES} ${OpenCV_LIBS} yaml-cpp
                          nlohmann_json::nlohmann_json)
    target_include_directories(${PROJECT_NAME}_${name} SYSTEM PRIVATE ${catkin_INCLUDE_DIRS}
                               ${ssosil_testing_INCLUDE_DIRS})
    target_compile_options(${PROJECT_NAME}_${name} PRIVATE ${TORCH_CXX_FLAGS})
  endforeach()

  # Fuzz targets (ssosil_testing's ssosil_fuzz_targets): replayed by test_fuzz_inputs.
  ssosil_fuzz_targets(fuzz_sources TARGETS bag_reader labels_file experiment_config robot_config
                      LIBRARIES ssosil_learning_data ssosil_learning_config)
  target_sources(${PROJECT_NAME}_test_fuzz_inputs PRIVATE ${fuzz_sources})
  target_include_directories(${PROJECT_NAME}_test_fuzz_inputs SYSTEM PRIVATE
                             ${ssosil_testing_INCLUDE_DIRS})
  foreach(src ${unit_tests})
    get_filename_component(name ${src} NAME_WE)
    ssosil_torch_pch(${PROJECT_NAME}_${name})
  endforeach()

  # ROS glue without a master (message types, no node).
  target_link_libraries(${PROJECT_NAME}_test_demo_gatherer ssosil_learning_ros)
  target_link_libraries(${PROJECT_NAME}_test_sim_client ssosil_learning_ros)
  target_link_libraries(${PROJECT_NAME}_test_policy_node_options ssosil_learning_ros)
  # Runs the built tool.
  target_compile_definitions(${PROJECT_NAME}_test_dataset_summary PRIVATE
    DATASET_SUMMARY="$<TARGET_FILE:${PROJECT_NAME}_tool_dataset_summary>")
  add_dependencies(${PROJECT_NAME}_test_dataset_summary ${PROJECT_NAME}_tool_dataset_summary)
  get_filename_component(_scripts "${CMAKE_CURRENT_SOURCE_DIR}/../../scripts" ABSOLUTE)
  target_compile_definitions(${PROJECT_NAME}_test_label_demos PRIVATE
    LABEL_DEMOS="$<TARGET_FILE:${PROJECT_NAME}_tool_label_demos>"
    LABEL_PAGE_BROWSER="${_scripts}/tests/label_page_browser.py")
  add_dependencies(${PROJECT_NAME}_test_label_demos ${PROJECT_NAME}_tool_label_demos)

  # Node tests: each gtest runs under its .test launch file (test main: ros::init, spinner).
  find_package(rostest REQUIRED)
  foreach(t policy_node own_demo robot_policy policy_soak)
    add_rostest_gtest(${PROJECT_NAME}_test_${t} test/rostest/${t}.test
                      test/rostest/test_${t}.cpp)
    target_link_libraries(${PROJECT_NAME}_test_${t} ssosil_learning_ros ${catkin_LIBRARIES}
                          GTest::gtest)
    target_include_directories(${PROJECT_NAME}_test_${t} PRIVATE test/unit test/rostest)
    target_include_directories(${PROJECT_NAME}_test_${t} SYSTEM PRIVATE
                               ${ssosil_testing_INCLUDE_DIRS})
    add_dependencies(${PROJECT_NAME}_test_${t} ${PROJECT_NAME}_policy_node
                     ${PROJECT_NAME}_tool_train ${catkin_EXPORTED_TARGETS})
  endforeach()
endif()
