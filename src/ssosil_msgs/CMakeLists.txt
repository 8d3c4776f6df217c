cmake_minimum_required(VERSION 3.10)
project(ssosil_msgs)
find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs)
add_message_files(FILES Action.msg SimState.msg EpisodeStatus.msg EpisodeInfo.msg EpisodeInfoV1.msg EpisodeInfoV2.msg TrainingProgress.msg
  PolicyStatus.msg CollectionSummary.msg RecorderReady.msg)
add_service_files(FILES Reset.srv Relabel.srv SetDemo.srv LoadCheckpoint.srv)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)
# include/ (header only): the reset service's client, shared by the nodes that start episodes.
catkin_package(INCLUDE_DIRS include CATKIN_DEPENDS message_runtime std_msgs geometry_msgs roscpp)

install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
