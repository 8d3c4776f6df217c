cmake_minimum_required(VERSION 3.10)
project(ssosil_testing)

find_package(catkin REQUIRED COMPONENTS roscpp)
catkin_package(INCLUDE_DIRS include CATKIN_DEPENDS roscpp CFG_EXTRAS ssosil_testing-extras.cmake)

install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
