find_package(CLI11 REQUIRED)

add_executable(autodrive_cli autodrive_main.cpp demo.cpp bench_mpc.cpp bench_map_update.cpp tune_pid.cpp
  plan.cpp plan_png.cpp planning_setup.cpp bench_planner.cpp ompl_baseline.cpp run.cpp soak.cpp process.cpp can_vectors.cpp sweep.cpp)
set_target_properties(autodrive_cli PROPERTIES OUTPUT_NAME autodrive)
# The MPC export reads the control module's private problem type.
target_include_directories(autodrive_cli PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(autodrive_cli PRIVATE autodrive::autodrive CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::STB yaml-cpp
  autodrive_ompl $<BUILD_INTERFACE:autodrive_build_flags>)
install(TARGETS autodrive_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
