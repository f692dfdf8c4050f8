cmake_minimum_required(VERSION 3.16...3.25)

project(autodrive
  VERSION 0.1.0
  DESCRIPTION "Planning, control and simulation of a self-driving, self-parking electric van"
  LANGUAGES CXX)

# ---------------------------------------------------------------------------
# Options (all prefixed AUTODRIVE_)
# catkin_make_isolated and colcon build this repository as the ROS package of
# package.xml (they define CATKIN_DEVEL_PREFIX / CATKIN_INSTALL_INTO_PREFIX_ROOT):
# then the ROS nodes are on and the tests and benchmarks off by default.
if(DEFINED CATKIN_DEVEL_PREFIX OR DEFINED CATKIN_INSTALL_INTO_PREFIX_ROOT)
  set(_autodrive_in_ros_workspace ON)
else()
  set(_autodrive_in_ros_workspace OFF)
endif()
if(_autodrive_in_ros_workspace)
  set(_autodrive_default_tests OFF)
else()
  set(_autodrive_default_tests ON)
endif()
option(AUTODRIVE_BUILD_ROS "Build the ROS 1 nodes (ros/; needs catkin and ROS's message packages)"
  ${_autodrive_in_ros_workspace})
option(AUTODRIVE_BUILD_TESTS "Build the unit and scenario tests" ${_autodrive_default_tests})
option(AUTODRIVE_BUILD_APPS "Build the autodrive command line" ON)
option(AUTODRIVE_BUILD_BENCHMARKS "Build the Google Benchmark targets" ${_autodrive_default_tests})
option(AUTODRIVE_BUILD_SHARED "Build shared libraries" ON)
option(AUTODRIVE_WERROR "Treat compiler warnings as errors" OFF)
option(AUTODRIVE_BUILD_FUZZERS "Build the libFuzzer targets of test/fuzz (clang; see scripts/fuzz.sh)" OFF)
set(AUTODRIVE_SANITIZE "" CACHE STRING
  "Semicolon-separated sanitizers for all targets, e.g. address;undefined")
option(AUTODRIVE_REQUIRE_ALL_TESTS
  "Fail at configure when a test's prerequisite is missing (clang-format, the project's Python), instead of leaving those tests out"
  OFF)

# The project's Python (plots of runs, report pages, cross-checks): the choice
# of scripts/python.sh (the set-up's virtual environment, never the first
# python3 on PATH), recorded here; the CLI's default, overridden at run time by
# $AUTODRIVE_PYTHON.
if(NOT AUTODRIVE_PYTHON)
  execute_process(COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/python.sh
    OUTPUT_VARIABLE _autodrive_python OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
set(AUTODRIVE_PYTHON "${_autodrive_python}" CACHE FILEPATH
  "The project's Python interpreter (scripts/python.sh chooses it)")
execute_process(COMMAND ${AUTODRIVE_PYTHON} -c "import matplotlib, numpy, yaml, casadi, cantools, can"
  RESULT_VARIABLE _autodrive_python_rc OUTPUT_QUIET ERROR_QUIET)
if(_autodrive_python_rc EQUAL 0 OR NOT AUTODRIVE_BUILD_TESTS)
  set(AUTODRIVE_PYTHON_COMPLETE ON)
else()
  set(AUTODRIVE_PYTHON_COMPLETE OFF)
  set(_msg "${AUTODRIVE_PYTHON} lacks packages of scripts/requirements.txt (run scripts/setup.sh, or pass -DAUTODRIVE_PYTHON=...)")
  if(AUTODRIVE_REQUIRE_ALL_TESTS)
    message(FATAL_ERROR "${_msg}")
  else()
    message(WARNING "${_msg}: the figure tests and the cross-checks are left out")
  endif()
endif()

set(BUILD_SHARED_LIBS ${AUTODRIVE_BUILD_SHARED})
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(AutodriveModule)

# ---------------------------------------------------------------------------
# Dependencies (each belongs to the one module that needs it)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(fcl 0.7 REQUIRED)
find_package(octomap REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(ompl REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# OMPL 1.5's package config gives variables, not a target: wrap them in one
# (exported, so that static builds carry the libraries into consumers).
add_library(autodrive_ompl INTERFACE)
set_target_properties(autodrive_ompl PROPERTIES EXPORT_NAME ompl_dependency)
target_include_directories(autodrive_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
# Only libompl itself: its list also names Boost's development symlinks, which
# libompl.so does not need at link time (it carries its own dependencies).
find_library(AUTODRIVE_OMPL_LIBRARY NAMES ompl PATHS ${OMPL_LIBRARY_DIR} NO_DEFAULT_PATH REQUIRED)
target_link_libraries(autodrive_ompl INTERFACE ${AUTODRIVE_OMPL_LIBRARY})
install(TARGETS autodrive_ompl EXPORT autodriveTargets)
# qpOASES, the MPC's second QP backend, is not in Debian: scripts/setup.sh
# installs PyPI's cmeel-qpoases (headers, libqpOASES.so, qpOASESConfig.cmake
# under cmeel.prefix) into the project's Python environment, where this looks
# first (or -DqpOASES_DIR=...). AUTO builds the backend when found; without
# it the backend says it is absent (mpc.solver.backend: qpoases).
set(AUTODRIVE_WITH_QPOASES AUTO CACHE STRING "The MPC's qpOASES backend: AUTO (when found), ON (required), OFF")
set_property(CACHE AUTODRIVE_WITH_QPOASES PROPERTY STRINGS AUTO ON OFF)
set(AUTODRIVE_HAVE_QPOASES OFF)
if(NOT AUTODRIVE_WITH_QPOASES STREQUAL "OFF")
  set(_autodrive_venv "$ENV{AUTODRIVE_VENV}")
  if(NOT _autodrive_venv)
    set(_autodrive_venv "$ENV{HOME}/.cache/autodrive/venv")
  endif()
  file(GLOB _autodrive_cmeel "${_autodrive_venv}/lib/python3*/site-packages/cmeel.prefix")
  if(AUTODRIVE_WITH_QPOASES STREQUAL "ON")
    find_package(qpOASES 3.2 CONFIG REQUIRED HINTS ${_autodrive_cmeel})
  else()
    find_package(qpOASES 3.2 CONFIG QUIET HINTS ${_autodrive_cmeel})
  endif()
  if(qpOASES_FOUND AND qpOASES_LIBRARY)
    set(AUTODRIVE_HAVE_QPOASES ON)
    # Its package config gives variables: wrapped in a target, as OMPL's.
    add_library(autodrive_qpoases INTERFACE)
    set_target_properties(autodrive_qpoases PROPERTIES EXPORT_NAME qpoases_dependency)
    target_include_directories(autodrive_qpoases SYSTEM INTERFACE ${qpOASES_INCLUDE_DIR})
    # libqpOASES exports its own stand-ins for BLAS and LAPACK routines
    # (dgemm_, dpotrf_, dtrtrs_, dtrcon_); found first, they would serve MUMPS
    # inside Ipopt too, which then crashes in its factorisation. The real
    # libraries are linked ahead of it, so that every library of the process
    # (qpOASES included) binds to them; MpcController checks it at start-up.
    # (--no-as-needed: the linker would drop them, as nothing calls them
    # directly; CMake keeps one copy of each library, the first.)
    find_library(AUTODRIVE_LAPACK_LIBRARY NAMES lapack REQUIRED)
    find_library(AUTODRIVE_BLAS_LIBRARY NAMES blas REQUIRED)
    target_link_libraries(autodrive_qpoases INTERFACE ${AUTODRIVE_LAPACK_LIBRARY} ${AUTODRIVE_BLAS_LIBRARY}
                                                      ${qpOASES_LIBRARY})
    target_link_options(autodrive_qpoases INTERFACE "LINKER:--no-as-needed")
    install(TARGETS autodrive_qpoases EXPORT autodriveTargets)
    message(STATUS "autodrive: the MPC's qpOASES backend with ${qpOASES_LIBRARY} (${qpOASES_VERSION})")
  else()
    message(STATUS "autodrive: no qpOASES found: the MPC's qpOASES backend is absent (scripts/setup.sh installs it)")
  endif()
endif()

# ---------------------------------------------------------------------------
# Modules: dependencies point inward (see README "Layout")
autodrive_add_module(core
  SOURCES src/core/error.cpp src/core/path.cpp
  PUBLIC_DEPS Eigen3::Eigen)

autodrive_add_module(vehicle
  SOURCES
    src/vehicle/params.cpp
    src/vehicle/params_yaml.cpp
    src/vehicle/longitudinal.cpp
    src/vehicle/kinematic_bicycle.cpp
    src/vehicle/dynamic_bicycle.cpp
    src/vehicle/four_wheel.cpp
    src/vehicle/powertrain.cpp
    src/vehicle/plant.cpp
  PUBLIC_DEPS autodrive::core
  PRIVATE_DEPS yaml-cpp)

autodrive_add_module(map
  SOURCES
    src/map/polygon.cpp
    src/map/occupancy_grid.cpp
    src/map/map_io.cpp
    src/map/parking_lot.cpp
    src/map/keep_out.cpp
    src/map/route.cpp
    src/map/tpcap.cpp
    src/map/generators.cpp
  PUBLIC_DEPS autodrive::core
  PRIVATE_DEPS yaml-cpp PkgConfig::STB)
autodrive_add_module(collision
  SOURCES
    src/collision/footprint.cpp
    src/collision/distance_field.cpp
    src/collision/fcl_collision_checker.cpp
    src/collision/obstacle_layer.cpp
  PUBLIC_DEPS autodrive::map
  PRIVATE_DEPS fcl octomap)

autodrive_add_module(control
  SOURCES
    src/control/reference.cpp
    src/control/pid.cpp
    src/control/mpc_qp.cpp
    src/control/mpc.cpp
    src/control/qp_ipopt.cpp
    src/control/qp_qpoases.cpp
    src/control/config_io.cpp
  PUBLIC_DEPS autodrive::vehicle
  PRIVATE_DEPS PkgConfig::IPOPT yaml-cpp)
if(AUTODRIVE_HAVE_QPOASES)
  target_link_libraries(autodrive_control PRIVATE autodrive_qpoases)
  target_compile_definitions(autodrive_control PRIVATE AUTODRIVE_HAVE_QPOASES)
  # Installed, the module finds libqpOASES where the set-up put it.
  set_property(TARGET autodrive_control APPEND PROPERTY INSTALL_RPATH "${qpOASES_LIBRARY_DIR}")
endif()

autodrive_add_module(planning
  SOURCES
    src/planning/reeds_shepp.cpp
    src/planning/heuristics.cpp
    src/planning/hybrid_astar.cpp
    src/planning/config_io.cpp
    src/planning/smoother.cpp
    src/planning/escape.cpp
  PUBLIC_DEPS autodrive::collision
  PRIVATE_DEPS autodrive_ompl yaml-cpp)

autodrive_add_module(hil
  SOURCES
    src/hil/dbc.cpp
    src/hil/protocol.cpp
    src/hil/gate.cpp
    src/hil/candump.cpp
    src/hil/transport.cpp
    src/hil/can_loop.cpp
  PUBLIC_DEPS autodrive::core)

# What runs on the van's computer: localisation, perception, planning,
# control and the supervisor (no simulator in it: the ROS car-side nodes link this).
autodrive_add_module(stack
  SOURCES
    src/stack/config.cpp
    src/stack/config_io.cpp
    src/stack/perception.cpp
    src/stack/planner.cpp
    src/stack/supervisor.cpp
    src/stack/stack.cpp
  PUBLIC_DEPS autodrive::planning autodrive::control autodrive::hil
  PRIVATE_DEPS yaml-cpp)

# What simulates the world: plant, world, sensors, faults, driver model, the runner.
autodrive_add_module(sim
  SOURCES
    src/sim/world.cpp
    src/sim/sensors.cpp
    src/sim/scenario.cpp
    src/sim/simulated_van.cpp
    src/sim/runner.cpp
    src/sim/driver_model.cpp
  PUBLIC_DEPS autodrive::stack
  PRIVATE_DEPS yaml-cpp nlohmann_json::nlohmann_json)

target_include_directories(autodrive_map PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_include_directories(autodrive_vehicle PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_include_directories(autodrive_control PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_include_directories(autodrive_planning PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_include_directories(autodrive_stack PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_include_directories(autodrive_sim PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_include_directories(autodrive_hil PRIVATE ${PROJECT_SOURCE_DIR}/src)

# Umbrella target: links every module.
add_library(autodrive_all INTERFACE)
set_target_properties(autodrive_all PROPERTIES EXPORT_NAME autodrive)
get_property(_autodrive_modules GLOBAL PROPERTY AUTODRIVE_MODULES)
target_link_libraries(autodrive_all INTERFACE ${_autodrive_modules})
add_library(autodrive::autodrive ALIAS autodrive_all)

# ---------------------------------------------------------------------------
if(AUTODRIVE_BUILD_APPS)
  add_subdirectory(apps)
endif()

if(AUTODRIVE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()

if(AUTODRIVE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(AUTODRIVE_BUILD_FUZZERS)
  add_subdirectory(test/fuzz)
endif()

# ---------------------------------------------------------------------------
# ROS 1: one package (package.xml here), whose nodes are thin wrappers of the
# core (ros/). catkin's calls stay in this file, beside package.xml.
if(AUTODRIVE_BUILD_ROS)
  set(_autodrive_ros_deps roscpp std_msgs geometry_msgs nav_msgs sensor_msgs visualization_msgs rosgraph_msgs tf2_ros
    interactive_markers diagnostic_updater dynamic_reconfigure)
  find_package(catkin REQUIRED COMPONENTS ${_autodrive_ros_deps} message_generation)
  add_message_files(DIRECTORY msg FILES DriveCommand.msg DrivePath.msg ParkingSpace.msg ParkingSpaceArray.msg)
  generate_messages(DEPENDENCIES std_msgs geometry_msgs)
  generate_dynamic_reconfigure_options(ros/cfg/MpcWeights.cfg)
  catkin_package(CATKIN_DEPENDS message_runtime ${_autodrive_ros_deps})
  add_subdirectory(ros)
endif()

# ---------------------------------------------------------------------------
# Install and package config: find_package(autodrive) in other projects.
install(DIRECTORY include/autodrive DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS autodrive_all EXPORT autodriveTargets)
install(DIRECTORY config/ DESTINATION ${CMAKE_INSTALL_DATADIR}/autodrive/config)
install(EXPORT autodriveTargets
  NAMESPACE autodrive::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/autodrive)
configure_package_config_file(cmake/autodriveConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/autodriveConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/autodrive)
write_basic_package_version_file(
  ${CMAKE_CURRENT_BINARY_DIR}/autodriveConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/autodriveConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/autodriveConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/autodrive)
