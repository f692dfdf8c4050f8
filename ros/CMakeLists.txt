# The ROS 1 nodes: parameters -> the core's validated configs -> core objects;
# messages converted in one place (src/conversions.*). Included from the root
# CMakeLists.txt when AUTODRIVE_BUILD_ROS is on (catkin found there).
#
# Two sides: the car-side nodes (stack, can_bridge, hmi: what would run on the
# van's computer) link autodrive::stack and never the simulator; the sim node
# (the simulated van) is the only one that links autodrive::sim.

set(_autodrive_car_side_nodes stack can_bridge hmi)
set(_autodrive_car_side_sources src/conversions.hpp src/conversions.cpp src/node.hpp src/node_main.cpp)
foreach(node ${_autodrive_car_side_nodes})
  list(APPEND _autodrive_car_side_sources src/${node}_node.cpp)
endforeach()

# The check: a car-side source that includes a simulator header fails the
# configure step (and so the build: the sources are configure dependencies,
# an edit re-runs it). scripts/ros_test.sh also runs it on a bad file.
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/car_side_check.cmake)
set(_car_side_files "")
foreach(f ${_autodrive_car_side_sources})
  list(APPEND _car_side_files ${CMAKE_CURRENT_SOURCE_DIR}/${f})
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_car_side_files})
autodrive_check_car_side(${_car_side_files})

add_library(autodrive_ros_common STATIC src/conversions.cpp src/node_main.cpp)
target_include_directories(autodrive_ros_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(autodrive_ros_common SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(autodrive_ros_common PUBLIC autodrive::stack ${catkin_LIBRARIES})
add_dependencies(autodrive_ros_common ${PROJECT_NAME}_generate_messages_cpp ${PROJECT_NAME}_gencfg)
set_target_properties(autodrive_ros_common PROPERTIES POSITION_INDEPENDENT_CODE ON)

foreach(node sim ${_autodrive_car_side_nodes})
  add_executable(autodrive_${node}_node src/${node}_node.cpp)
  target_link_libraries(autodrive_${node}_node PRIVATE autodrive_ros_common)
  # rosrun autodrive <node>: catkin's package bin folder, and beside it once installed.
  set_target_properties(autodrive_${node}_node PROPERTIES
    OUTPUT_NAME ${node}
    RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION}
    INSTALL_RPATH "$ORIGIN/../../${CMAKE_INSTALL_LIBDIR};$ORIGIN/../../lib")
  install(TARGETS autodrive_${node}_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endforeach()
target_link_libraries(autodrive_sim_node PRIVATE autodrive::sim)

install(DIRECTORY launch rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/ros)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/maps DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# rostest nodes (rostest autodrive <file>.test; scripts/ros_test.sh runs them).
include(AutodriveGTest)
add_executable(autodrive_ros_park_test test/park_test.cpp)
target_link_libraries(autodrive_ros_park_test PRIVATE autodrive_ros_common GTest::gtest)
set_target_properties(autodrive_ros_park_test PROPERTIES
  OUTPUT_NAME park_test
  RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
add_executable(autodrive_ros_conversions_test test/conversions_test.cpp)
target_link_libraries(autodrive_ros_conversions_test PRIVATE autodrive_ros_common GTest::gtest_main)
set_target_properties(autodrive_ros_conversions_test PROPERTIES
  OUTPUT_NAME conversions_test
  RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
