find_package(GTest REQUIRED)
include(GoogleTest)

# autodrive_add_test(<module> <name>): test/<module>/<name>.cpp -> one gtest
# executable, each TEST registered with ctest under "<module>.".
function(autodrive_add_test module name)
  set(target test_${module}_${name})
  add_executable(${target} ${module}/${name}.cpp)
  target_link_libraries(${target} PRIVATE autodrive::autodrive GTest::gtest GTest::gtest_main
                        $<BUILD_INTERFACE:autodrive_build_flags>)
  target_compile_definitions(${target} PRIVATE AUTODRIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # Tests may include private headers of the modules they test (src/<module>/...).
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  gtest_discover_tests(${target} TEST_PREFIX "${module}." DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS "unit;${module}")
endfunction()

autodrive_add_test(core angles_test)
autodrive_add_test(core stats_test)
autodrive_add_test(core pose_test)
autodrive_add_test(core path_test)
autodrive_add_test(core error_test)
autodrive_add_test(vehicle params_test)
autodrive_add_test(vehicle kinematic_bicycle_test)
autodrive_add_test(vehicle longitudinal_test)
autodrive_add_test(vehicle dynamic_bicycle_test)
autodrive_add_test(vehicle four_wheel_test)
autodrive_add_test(vehicle powertrain_test)
autodrive_add_test(vehicle plant_test)
autodrive_add_test(map polygon_test)
autodrive_add_test(map map_io_test)
autodrive_add_test(map parking_lot_test)
autodrive_add_test(map tpcap_test)
autodrive_add_test(map shipped_maps_test)
autodrive_add_test(collision footprint_test)
autodrive_add_test(collision distance_field_test)
autodrive_add_test(collision collision_checker_test)
autodrive_add_test(collision obstacle_layer_test)
autodrive_add_test(control reference_test)
autodrive_add_test(control pid_test)
autodrive_add_test(control mpc_test)
autodrive_add_test(control config_io_test)
autodrive_add_test(planning reeds_shepp_test)
autodrive_add_test(planning hybrid_astar_test)
autodrive_add_test(planning escape_test)
autodrive_add_test(sim world_test)
autodrive_add_test(sim scenario_test)
autodrive_add_test(sim stack_test)
autodrive_add_test(reliability bad_input_test)
autodrive_add_test(sim runner_test)
autodrive_add_test(hil dbc_test)
autodrive_add_test(hil can_loop_test)
autodrive_add_test(hil gate_test)
autodrive_add_test(hil transport_test)

# The consumer project: installs this build into a scratch prefix and builds
# test/consumer against it with find_package(autodrive), then runs it.
add_test(NAME consumer.find_package
  COMMAND ${CMAKE_COMMAND}
    -DAUTODRIVE_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${PROJECT_BINARY_DIR}/consumer_test
    -DEVAN_YAML=${PROJECT_SOURCE_DIR}/config/evan.yaml
    -DCMAKE_GENERATOR=${CMAKE_GENERATOR}
    "-DSANITIZE=${AUTODRIVE_SANITIZE}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(consumer.find_package PROPERTIES LABELS "consumer" TIMEOUT 600)

if(AUTODRIVE_BUILD_APPS)
  add_test(NAME cli.demo COMMAND autodrive_cli demo --vehicle ${PROJECT_SOURCE_DIR}/config/evan.yaml
           --out ${PROJECT_BINARY_DIR}/cli_demo_test)
  add_test(NAME cli.bad_vehicle_file COMMAND autodrive_cli check-vehicle ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_vehicle_unit.yaml)
  set_tests_properties(cli.bad_vehicle_file PROPERTIES
    PASS_REGULAR_EXPRESSION "bad_vehicle_unit.yaml: inertia.mass_kg \\(line [0-9]+\\): expected unit 'kg', got 'lb'")
  add_test(NAME cli.check_vehicle COMMAND autodrive_cli check-vehicle ${PROJECT_SOURCE_DIR}/config/evan.yaml)
  set_tests_properties(cli.check_vehicle PROPERTIES PASS_REGULAR_EXPRESSION "min turning radius 3.61 m")

  # autodrive plan: a reverse park on the lot (with a drawing), a TPCAP case far
  # from the origin (poses in the input's coordinates), and bad input.
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  set(_check_plan ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_plan_json.py $<TARGET_FILE:autodrive_cli>)
  add_test(NAME cli.plan_lot_reverse
    COMMAND ${_check_plan} plan --lot ${PROJECT_SOURCE_DIR}/maps/parking_lot.lot.yaml
            --vehicle ${PROJECT_SOURCE_DIR}/config/evan.yaml --space B02 --direction reverse
            --png ${PROJECT_BINARY_DIR}/cli_plan_lot.png)
  add_test(NAME cli.plan_tpcap_far_from_origin
    COMMAND ${_check_plan} plan --tpcap ${PROJECT_SOURCE_DIR}/maps/tpcap/Case14.csv
            --tpcap-goal ${PROJECT_SOURCE_DIR}/maps/tpcap/Case14.csv)
  add_test(NAME cli.plan_unknown_space
    COMMAND autodrive_cli plan --lot ${PROJECT_SOURCE_DIR}/maps/parking_lot.lot.yaml
            --vehicle ${PROJECT_SOURCE_DIR}/config/evan.yaml --space Z99)
  set_tests_properties(cli.plan_unknown_space PROPERTIES PASS_REGULAR_EXPRESSION "unknown parking space 'Z99'")
  add_test(NAME cli.plan_corrupt_tpcap
    COMMAND autodrive_cli plan --tpcap ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_tpcap.csv)
  set_tests_properties(cli.plan_corrupt_tpcap PROPERTIES PASS_REGULAR_EXPRESSION "bad_tpcap.csv: value 5: expected a finite number")
  add_test(NAME cli.plan_goal_in_obstacle
    COMMAND autodrive_cli plan --lot ${PROJECT_SOURCE_DIR}/maps/parking_lot.lot.yaml
            --vehicle ${PROJECT_SOURCE_DIR}/config/evan.yaml --goal 15.25 3.25 0)
  set_tests_properties(cli.plan_goal_in_obstacle PROPERTIES PASS_REGULAR_EXPRESSION "invalid_goal.*collides")
  # autodrive run: the scenario's own KPI checks decide the exit code.
  add_test(NAME cli.run_aisle_obstacle
    COMMAND autodrive_cli run ${PROJECT_SOURCE_DIR}/config/scenarios/aisle_obstacle.yaml
            --out ${PROJECT_BINARY_DIR}/cli_run_aisle_obstacle --check --mpc-time-cap 2)
  set_tests_properties(cli.run_aisle_obstacle PROPERTIES LABELS "scenario" TIMEOUT 600)
  # Reverse parking with the MPC: parked within 0.15 m and 3 deg, no collision.
  add_test(NAME cli.run_reverse_parking
    COMMAND autodrive_cli run ${PROJECT_SOURCE_DIR}/config/scenarios/reverse_parking.yaml
            --out ${PROJECT_BINARY_DIR}/cli_run_reverse_parking --check --no-plots --mpc-time-cap 2)
  set_tests_properties(cli.run_reverse_parking PROPERTIES LABELS "scenario" TIMEOUT 900)
  add_test(NAME cli.run_reverse_parking_can
    COMMAND autodrive_cli run ${PROJECT_SOURCE_DIR}/config/scenarios/reverse_parking_can.yaml
            --out ${PROJECT_BINARY_DIR}/cli_run_reverse_parking_can --check --no-plots --mpc-time-cap 2)
  set_tests_properties(cli.run_reverse_parking_can PROPERTIES LABELS "scenario" TIMEOUT 900)
  # The integral test without its obstacle: MANUAL to the entrance, AUTO, park.
  add_test(NAME cli.run_integral_manual_park
    COMMAND autodrive_cli run ${PROJECT_SOURCE_DIR}/config/scenarios/integral_manual_park.yaml
            --out ${PROJECT_BINARY_DIR}/cli_run_integral_manual_park --check --no-plots --mpc-time-cap 2)
  set_tests_properties(cli.run_integral_manual_park PROPERTIES LABELS "scenario" TIMEOUT 900)
  # autodrive sweep: two seeds in parallel processes, shards, the merged table.
  add_test(NAME cli.sweep_seeds_and_shards
    COMMAND sh -c "\"$<TARGET_FILE:autodrive_cli>\" sweep ${CMAKE_CURRENT_SOURCE_DIR}/data/sweep_aisle.yaml --out ${PROJECT_BINARY_DIR}/cli_sweep --jobs 2 --mpc-time-cap 2 && \"$<TARGET_FILE:autodrive_cli>\" sweep ${CMAKE_CURRENT_SOURCE_DIR}/data/sweep_aisle.yaml --out ${PROJECT_BINARY_DIR}/cli_sweep_shard --shard 2/2 --mpc-time-cap 2 && test $(wc -l < ${PROJECT_BINARY_DIR}/cli_sweep/sweep.csv) -eq 3 && test $(wc -l < ${PROJECT_BINARY_DIR}/cli_sweep_shard/sweep.csv) -eq 2 && grep -q '^aisle_obstacle_seed2,[^,]*,2,,,,,,,,,,,,0,' ${PROJECT_BINARY_DIR}/cli_sweep/sweep.csv")
  set_tests_properties(cli.sweep_seeds_and_shards PROPERTIES LABELS "scenario" TIMEOUT 900)
  # Targets: every listed space and direction is a run, named after both.
  add_test(NAME cli.sweep_targets
    COMMAND sh -c "\"$<TARGET_FILE:autodrive_cli>\" sweep ${CMAKE_CURRENT_SOURCE_DIR}/data/sweep_targets.yaml --out ${PROJECT_BINARY_DIR}/cli_sweep_targets --jobs 2 --mpc-time-cap 2 && test $(wc -l < ${PROJECT_BINARY_DIR}/cli_sweep_targets/sweep.csv) -eq 3 && grep -q '^reverse_parking_A06_reverse,[^,]*,-1,A06,reverse,.*,parked,' ${PROJECT_BINARY_DIR}/cli_sweep_targets/sweep.csv && grep -q '^reverse_parking_B05_reverse,[^,]*,-1,B05,reverse,.*,parked,' ${PROJECT_BINARY_DIR}/cli_sweep_targets/sweep.csv")
  set_tests_properties(cli.sweep_targets PROPERTIES LABELS "scenario" TIMEOUT 900)
  add_test(NAME cli.sweep_occupied_target
    COMMAND autodrive_cli sweep ${CMAKE_CURRENT_SOURCE_DIR}/data/sweep_bad_target.yaml --out ${PROJECT_BINARY_DIR}/cli_sweep_bad)
  set_tests_properties(cli.sweep_occupied_target PROPERTIES PASS_REGULAR_EXPRESSION "targets.spaces\\[1\\]: parking space 'A01': is occupied")
  # SIGINT during a run: exit code 130, every step so far in run.csv, the reason in summary.json.
  set(_int ${PROJECT_BINARY_DIR}/cli_run_interrupted)
  add_test(NAME cli.run_interrupted_by_sigint
    COMMAND sh -c "rm -rf ${_int}; \"$<TARGET_FILE:autodrive_cli>\" run ${PROJECT_SOURCE_DIR}/config/scenarios/integral.yaml --out ${_int} --no-plots --mpc-time-cap 2 > /dev/null & p=$!; n=0; while [ $(cat ${_int}/run.csv 2>/dev/null | wc -l) -lt 30 ] && [ $n -lt 1200 ]; do sleep 0.1; n=$((n+1)); done; kill -INT $p; wait $p; rc=$?; echo exit $rc; grep -q '\"end_reason\": \"interrupted\"' ${_int}/summary.json && test $rc -eq 130 && test $(wc -l < ${_int}/run.csv) -ge 30")
  set_tests_properties(cli.run_interrupted_by_sigint PROPERTIES LABELS "scenario" TIMEOUT 300)
  add_test(NAME cli.run_unknown_space
    COMMAND autodrive_cli run ${PROJECT_SOURCE_DIR}/config/scenarios/reverse_parking.yaml --space Z99
            --out ${PROJECT_BINARY_DIR}/cli_run_unknown_space --no-plots)
  set_tests_properties(cli.run_unknown_space PROPERTIES PASS_REGULAR_EXPRESSION "unknown parking space 'Z99'")
  # The paper's experiments (sec. 5): the runs, then the report script checks
  # the claims on them (thresholds argued in scripts/report_experiments.py).
  set(_exp ${PROJECT_BINARY_DIR}/experiments)
  set(_run "\"$<TARGET_FILE:autodrive_cli>\" run")
  set(_report "\"${Python3_EXECUTABLE}\" ${PROJECT_SOURCE_DIR}/scripts/report_experiments.py")
  set(_sc ${PROJECT_SOURCE_DIR}/config/scenarios)
  add_test(NAME experiment.route_setting1_vs_setting2
    COMMAND sh -c "${_run} ${_sc}/route_setting1.yaml --out ${_exp}/route_setting1 --check --no-plots --mpc-time-cap 2 && ${_run} ${_sc}/route_setting2.yaml --out ${_exp}/route_setting2 --check --no-plots --mpc-time-cap 2 && ${_report} route ${_exp}/route_setting1 ${_exp}/route_setting2 --out ${_exp}/report --check")
  add_test(NAME experiment.dlc_mpc_vs_pid_40
    COMMAND sh -c "${_run} ${_sc}/dlc_mpc_40.yaml --out ${_exp}/dlc_mpc_40 --no-plots --mpc-time-cap 2 && ${_run} ${_sc}/dlc_pid_40.yaml --out ${_exp}/dlc_pid_40 --no-plots && ${_report} dlc ${_exp}/dlc_mpc_40 ${_exp}/dlc_pid_40 --name dlc_40 --out ${_exp}/report --check")
  # The issue's speed: at 60 km/h the van is near its tyres' limit (the line needs
  # 8.3 m/s^2); measured: the MPC passes on 20 of 20 seeds (README).
  add_test(NAME experiment.dlc_mpc_vs_pid_60
    COMMAND sh -c "${_run} ${_sc}/dlc_mpc_60.yaml --out ${_exp}/dlc_mpc_60 --no-plots --mpc-time-cap 2 && ${_run} ${_sc}/dlc_pid_60.yaml --out ${_exp}/dlc_pid_60 --no-plots && ${_report} dlc ${_exp}/dlc_mpc_60 ${_exp}/dlc_pid_60 --name dlc_60 --out ${_exp}/report --check")
  set_tests_properties(experiment.route_setting1_vs_setting2 experiment.dlc_mpc_vs_pid_40 experiment.dlc_mpc_vs_pid_60
    PROPERTIES LABELS "scenario;experiment" TIMEOUT 1200)
  # Eleven route laps: in the release build only (scripts/test.sh skips the
  # label "long" under the sanitizers; the same code runs in the route test).
  add_test(NAME experiment.energy_sweep
    COMMAND sh -c "\"$<TARGET_FILE:autodrive_cli>\" sweep ${PROJECT_SOURCE_DIR}/config/sweeps/energy.yaml --out ${_exp}/energy --jobs 2 --mpc-time-cap 2 && ${_report} energy ${_exp}/energy --out ${_exp}/report --check")
  set_tests_properties(experiment.energy_sweep PROPERTIES LABELS "scenario;experiment;long" TIMEOUT 1800)
  # Experiment 1, forward-in (reverse-in is cli.run_reverse_parking above).
  add_test(NAME experiment.forward_parking
    COMMAND autodrive_cli run ${_sc}/forward_parking.yaml --out ${_exp}/forward_parking --check --no-plots --mpc-time-cap 2)
  set_tests_properties(experiment.forward_parking PROPERTIES LABELS "scenario;experiment" TIMEOUT 900)
  # Experiment 5 over 50 seeds (sensor noise, start pose, the box's position and
  # trigger): at least 90 % park without a collision -- the paper shows one run;
  # a user of the integral test needs it to work on (nearly) every draw.
  # Measured: 50 of 50. Release build only (label long).
  # The fault matrix (reliability): one injected fault per run; all must end
  # without a collision and, after the fault, parked.
  add_test(NAME experiment.fault_matrix
    COMMAND sh -c "\"$<TARGET_FILE:autodrive_cli>\" sweep ${PROJECT_SOURCE_DIR}/config/sweeps/fault_matrix.yaml --out ${_exp}/fault_matrix --jobs 2 --mpc-time-cap 2 && ${_report} sweep ${_exp}/fault_matrix --name fault_matrix --min-success 1.0 --out ${_exp}/report --check")
  set_tests_properties(experiment.fault_matrix PROPERTIES LABELS "scenario;experiment" TIMEOUT 1200)
  add_test(NAME experiment.integral_monte_carlo
    COMMAND sh -c "\"$<TARGET_FILE:autodrive_cli>\" sweep ${PROJECT_SOURCE_DIR}/config/sweeps/integral_monte_carlo.yaml --out ${_exp}/integral_monte_carlo --jobs 2 --mpc-time-cap 2 && ${_report} sweep ${_exp}/integral_monte_carlo --name integral_monte_carlo --min-success 0.9 --out ${_exp}/report --check")
  # Every free space, forward-in and reverse-in: at least 95 % park. The
  # bound is the state measured (88 of 88 since session 9; 87 before, B07
  # reverse-in held on the brake) less four runs of slack for the machine; a
  # regression guard, not a target (that is 100 %).
  add_test(NAME experiment.parking_all_spaces
    COMMAND sh -c "\"$<TARGET_FILE:autodrive_cli>\" sweep ${PROJECT_SOURCE_DIR}/config/sweeps/parking_all_spaces.yaml --out ${_exp}/parking_all_spaces --jobs 2 --mpc-time-cap 2 && ${_report} sweep ${_exp}/parking_all_spaces --name parking_all_spaces --min-success 0.95 --out ${_exp}/report --check")
  # The soak, six simulated minutes of it (the hour is `autodrive soak`, README):
  # every leg parks, none collides, and the resident memory after the warm-up
  # legs grows by less than 4 MB (after malloc_trim; measured: 0.2 MB here, 1.1 MB over the hour, README).
  add_test(NAME reliability.soak_short
    COMMAND sh -c "\"$<TARGET_FILE:autodrive_cli>\" soak ${PROJECT_SOURCE_DIR}/config/scenarios/soak.yaml --out ${_exp}/soak --hours 0.1 --mpc-time-cap 2 && \"${Python3_EXECUTABLE}\" -c \"import json, sys; j = json.load(open('${_exp}/soak/soak.json')); print(j); sys.exit(0 if j['collisions'] == 0 and j['parked'] == j['legs'] and j['rss_mb']['growth_after_warmup'] < 4 else 1)\"")
  set_tests_properties(experiment.integral_monte_carlo experiment.parking_all_spaces reliability.soak_short
    PROPERTIES LABELS "scenario;experiment;long" TIMEOUT 2400)
  add_test(NAME cli.sweep_bad_file COMMAND autodrive_cli sweep ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_sweep.yaml --out ${PROJECT_BINARY_DIR}/cli_sweep_bad)
  set_tests_properties(cli.sweep_bad_file PROPERTIES PASS_REGULAR_EXPRESSION "bad_sweep.yaml: seed \\(line 2\\): unknown field")
endif()

# The code is formatted (.clang-format): fails on any file clang-format would change.
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  file(GLOB_RECURSE _autodrive_sources CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/include/*.hpp ${PROJECT_SOURCE_DIR}/src/*.cpp ${PROJECT_SOURCE_DIR}/src/*.hpp
    ${PROJECT_SOURCE_DIR}/apps/*.cpp ${PROJECT_SOURCE_DIR}/apps/*.hpp
    ${PROJECT_SOURCE_DIR}/test/*.cpp ${PROJECT_SOURCE_DIR}/test/*.hpp
    ${PROJECT_SOURCE_DIR}/bench/*.cpp)
  add_test(NAME style.clang_format COMMAND ${CLANG_FORMAT} --dry-run --Werror ${_autodrive_sources})
  set_tests_properties(style.clang_format PROPERTIES LABELS "style")
endif()

if(AUTODRIVE_BUILD_APPS)
  add_test(NAME cli.bench_mpc_json COMMAND autodrive_cli bench mpc --json --source ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.bench_mpc_json PROPERTIES LABELS "bench" TIMEOUT 300
    PASS_REGULAR_EXPRESSION "\"median_iterations\"")
  # The planner benchmark runs end to end (one TPCAP case, a short RRT* budget).
  add_test(NAME cli.bench_planner_json
    COMMAND autodrive_cli bench planner --json --source ${PROJECT_SOURCE_DIR} --only Case4 --repeat 1 --ompl-times 0.2)
  set_tests_properties(cli.bench_planner_json PROPERTIES LABELS "bench" TIMEOUT 300
    PASS_REGULAR_EXPRESSION "\"tpcap_solved\": 1")
  # Side by side with FCL's exact check: the same path on a lot query.
  add_test(NAME cli.bench_planner_compare_fcl
    COMMAND autodrive_cli bench planner --json --source ${PROJECT_SOURCE_DIR} --only B02 --repeat 1 --ompl-times 0 --compare-fcl)
  set_tests_properties(cli.bench_planner_compare_fcl PROPERTIES LABELS "bench" TIMEOUT 300
    PASS_REGULAR_EXPRESSION "\"fcl_same_paths\": 1,")
endif()

# The MPC against an independent CasADi formulation (scripts/casadi_crosscheck.py):
# the optimal costs must agree within 1e-6 relative. Needs a Python with casadi
# (scripts/setup.sh makes one; scripts/build.sh passes it here).
set(AUTODRIVE_CROSSCHECK_PYTHON "" CACHE FILEPATH "Python interpreter with casadi for the MPC cross-check")
if(AUTODRIVE_BUILD_APPS AND AUTODRIVE_CROSSCHECK_PYTHON)
  add_test(NAME control.casadi_crosscheck
    COMMAND ${CMAKE_COMMAND} -E env
      sh -c "\"$<TARGET_FILE:autodrive_cli>\" bench mpc --source \"${PROJECT_SOURCE_DIR}\" --export-problems \"${PROJECT_BINARY_DIR}/mpc_problems\" && \"${AUTODRIVE_CROSSCHECK_PYTHON}\" \"${PROJECT_SOURCE_DIR}/scripts/casadi_crosscheck.py\" \"${PROJECT_BINARY_DIR}/mpc_problems\" --repeats 1")
  set_tests_properties(control.casadi_crosscheck PROPERTIES LABELS "crosscheck" TIMEOUT 600)
  # The CAN codec against cantools, both ways, and the candump log.
  add_test(NAME hil.cantools_crosscheck
    COMMAND ${CMAKE_COMMAND} -E env
      sh -c "\"$<TARGET_FILE:autodrive_cli>\" can vectors --dbc \"${PROJECT_SOURCE_DIR}/config/evan.dbc\" --out \"${PROJECT_BINARY_DIR}/can_vectors\" --count 200 && \"${AUTODRIVE_CROSSCHECK_PYTHON}\" \"${PROJECT_SOURCE_DIR}/scripts/cantools_crosscheck.py\" \"${PROJECT_SOURCE_DIR}/config/evan.dbc\" \"${PROJECT_BINARY_DIR}/can_vectors\"")
  set_tests_properties(hil.cantools_crosscheck PROPERTIES LABELS "crosscheck" TIMEOUT 300)
  # python-can's socketcand client joins `autodrive canhub` and talks to the rig's side.
  add_test(NAME hil.python_can_joins_canhub
    COMMAND ${AUTODRIVE_CROSSCHECK_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/python_can_check.py
            $<TARGET_FILE:autodrive_cli> ${PROJECT_SOURCE_DIR}/config/evan.dbc)
  set_tests_properties(hil.python_can_joins_canhub PROPERTIES LABELS "crosscheck" TIMEOUT 120)
endif()
