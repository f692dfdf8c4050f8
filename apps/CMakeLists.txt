find_package(CLI11 REQUIRED)

add_executable(autodrive_cli autodrive_main.cpp demo.cpp bench_mpc.cpp bench_map_update.cpp tune_pid.cpp
  plan.cpp plan_png.cpp planning_setup.cpp bench_planner.cpp ompl_baseline.cpp run.cpp soak.cpp process.cpp python.cpp can_vectors.cpp sweep.cpp sweep_slurm.cpp)
set_target_properties(autodrive_cli PROPERTIES OUTPUT_NAME autodrive)
# The MPC export reads the control module's private problem type.
target_include_directories(autodrive_cli PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(autodrive_cli PRIVATE autodrive::autodrive CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::STB yaml-cpp
  autodrive_ompl $<BUILD_INTERFACE:autodrive_build_flags>)
# The plots of `autodrive run`: the project's Python (AUTODRIVE_PYTHON, top
# level) and its scripts, from the source tree or, installed, share/autodrive.
target_compile_definitions(autodrive_cli PRIVATE
  AUTODRIVE_DEFAULT_PYTHON="${AUTODRIVE_PYTHON}"
  AUTODRIVE_SOURCE_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts"
  AUTODRIVE_INSTALLED_SCRIPTS_DIR="${CMAKE_INSTALL_FULL_DATADIR}/autodrive/scripts")
install(TARGETS autodrive_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/plot_run.py ${PROJECT_SOURCE_DIR}/scripts/report_experiments.py
  DESTINATION ${CMAKE_INSTALL_DATADIR}/autodrive/scripts)
