include(AutodriveGTest)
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
autodrive_add_test(map keep_out_test)
autodrive_add_test(map tpcap_test)
autodrive_add_test(map shipped_maps_test)
autodrive_add_test(collision footprint_test)
autodrive_add_test(collision distance_field_test)
autodrive_add_test(collision collision_checker_test)
autodrive_add_test(collision obstacle_layer_test)
autodrive_add_test(control reference_test)
autodrive_add_test(control pid_test)
autodrive_add_test(control mpc_test)
autodrive_add_test(control qp_solver_test)
autodrive_add_test(control config_io_test)
autodrive_add_test(planning reeds_shepp_test)
autodrive_add_test(planning hybrid_astar_test)
autodrive_add_test(planning escape_test)
autodrive_add_test(sim world_test)
autodrive_add_test(sim scenario_test)
autodrive_add_test(stack planner_test)
autodrive_add_test(stack keep_out_test)
autodrive_add_test(stack supervisor_test)
autodrive_add_test(stack stack_test)
autodrive_add_test(stack config_io_test)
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
  # Every CLI test runs the command through test/cli/check_cli.py, which asserts
  # its exit code (the README's contract: 0 ok, 1 failed check / no path, 2 bad
  # input, 3 internal error) and its messages, and fails on a sanitizer report.
  set(_cli ${AUTODRIVE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_cli.py)
  set(_cli_exe $<TARGET_FILE:autodrive_cli>)
  set(_cli_sh "\"${AUTODRIVE_PYTHON}\" ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_cli.py")  # in sh -c strings
  # The e-van's vehicle demo (four-wheel plant): full pedal from standstill,
  # then a steady circle at 20 km/h and 0.15 rad, then braking.
  # - 0-50 km/h: at least 3.13 s, the kinetic energy at 50 km/h (1460 kg:
  #   141 kJ) over the 45 kW rated power; at most twice that, 6.26 s (a
  #   powertrain that delivers less than half its rated power is broken);
  # - the circle's radius within 1 % of the kinematic L / tan(delta): at
  #   1.9 m/s^2 the understeer term K * a_y (|K| = 1.2e-5 rad per m/s^2) is
  #   0.02 % of the steering angle, so 1 % is the four-wheel model's own slip
  #   and sampling; a wrong wheelbase or steering sign moves it far more;
  # - braking from 20 km/h recovers energy: at most the 22.5 kJ (6.3 Wh) of
  #   kinetic energy, at least 0.5 Wh (more than the 300 W auxiliaries use
  #   while braking: regeneration off or of the wrong sign gives less).
  add_test(NAME cli.demo COMMAND ${_cli} --exit 0 --expect "wrote .*summary.json"
           --json-range time_0_to_50kph_s=3.13:6.26 --json-range circle_radius_m=16.19:16.52
           --json-range energy_recovered_braking_wh=0.5:6.3 --
           ${_cli_exe} demo --vehicle ${PROJECT_SOURCE_DIR}/config/evan.yaml --out ${PROJECT_BINARY_DIR}/cli_demo_test)
  add_test(NAME cli.bad_vehicle_file COMMAND ${_cli} --exit 2
           --expect "bad_vehicle_unit.yaml: inertia.mass_kg \\(line [0-9]+\\): expected unit 'kg', got 'lb'" --
           ${_cli_exe} check-vehicle ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_vehicle_unit.yaml)
  add_test(NAME cli.check_vehicle COMMAND ${_cli} --exit 0 --expect "min turning radius 3.61 m" --
           ${_cli_exe} check-vehicle ${PROJECT_SOURCE_DIR}/config/evan.yaml)
  add_test(NAME cli.bad_option COMMAND ${_cli} --exit 2 "--expect=argument was not expected: --no-such-flag" --
           ${_cli_exe} plan --no-such-flag)

  # autodrive plan: a reverse park on the lot (with a drawing), a TPCAP case far
  # from the origin (poses in the input's coordinates), and bad input.
  set(_check_plan ${AUTODRIVE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_plan_json.py $<TARGET_FILE:autodrive_cli>)
  set(_plan_png "")
  if(AUTODRIVE_PYTHON_COMPLETE)
    set(_plan_png --png ${PROJECT_BINARY_DIR}/cli_plan_lot.png)
  endif()
  add_test(NAME cli.plan_lot_reverse
    COMMAND ${_check_plan} plan --lot ${PROJECT_SOURCE_DIR}/maps/parking_lot.lot.yaml
            --vehicle ${PROJECT_SOURCE_DIR}/config/evan.yaml --space B02 --direction reverse ${_plan_png})
  add_test(NAME cli.plan_tpcap_far_from_origin
    COMMAND ${_check_plan} plan --tpcap ${PROJECT_SOURCE_DIR}/maps/tpcap/Case14.csv
            --tpcap-goal ${PROJECT_SOURCE_DIR}/maps/tpcap/Case14.csv)
  add_test(NAME cli.plan_unknown_space
    COMMAND ${_cli} --exit 2 --expect "unknown parking space 'Z99'" --
            ${_cli_exe} plan --lot ${PROJECT_SOURCE_DIR}/maps/parking_lot.lot.yaml
            --vehicle ${PROJECT_SOURCE_DIR}/config/evan.yaml --space Z99)
  add_test(NAME cli.plan_corrupt_tpcap
    COMMAND ${_cli} --exit 2 --expect "bad_tpcap.csv: value 5: expected a finite number" --
            ${_cli_exe} plan --tpcap ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_tpcap.csv)
  add_test(NAME cli.plan_goal_in_obstacle
    COMMAND ${_cli} --exit 2 --expect "invalid_goal.*collides" --
            ${_cli_exe} plan --lot ${PROJECT_SOURCE_DIR}/maps/parking_lot.lot.yaml
            --vehicle ${PROJECT_SOURCE_DIR}/config/evan.yaml --goal 15.25 3.25 0)
  # autodrive run, twice per scenario:
  # - cli.run_*: the scenario's own KPI checks (--check: parked within 0.15 m
  #   and 3 deg, no collision, exactly the emergency stops and re-plans it
  #   expects), with the MPC's cap out of play (--mpc-time-cap 2) so that the
  #   run is the same on any machine;
  # - realtime.run_*: as users run it, the shipped cap (35 ms per solve, the
  #   real-time configuration) and the plots drawn, asserting what must hold
  #   on a loaded machine (test/cli/check_run.py): parked, no collision, no
  #   control step over the stack's 100 ms period (a van's computer has the
  #   period, not more; in the sanitizer build our code runs 2-5x slower, so
  #   there the period is not asserted, see below), and map.png and signals.png drawn.
  #   A solve cut short by the cap costs re-plans and time, never safety.
  set(_check_run "\"${AUTODRIVE_PYTHON}\" ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_run.py")
  # The figures need the project's Python with its packages (the top level
  # says so at configure when they are missing, and fails there in CI).
  if(AUTODRIVE_PYTHON_COMPLETE)
    set(_figures "--figures")
    set(_plots "--expect 'plots: ' --reject 'plots not made'")
  else()
    set(_figures "")
    set(_plots "")
  endif()
  # Under the sanitizers Ipopt's solves take 35-45 ms, at the 40 ms step
  # deadline, and on a slow machine the van crawls on fallbacks past the
  # scenario's time: there the real-time runs use qpOASES (a few ms a solve),
  # so that the deadline's path (the solve on its own thread, late solves
  # adopted) still runs under ASan; Ipopt's real-time runs are the release build's.
  set(_rt_backend "")
  if(AUTODRIVE_SANITIZE)
    set(_period "")
    if(AUTODRIVE_HAVE_QPOASES)
      set(_rt_backend "--mpc-backend qpoases")
    endif()
  else()
    set(_period "--max-step-ms 100")
  endif()
  foreach(_scenario aisle_obstacle reverse_parking forward_parking integral_manual_park)
    add_test(NAME cli.run_${_scenario}
      COMMAND ${_cli} --exit 0 --expect "all checks passed" --
              ${_cli_exe} run ${PROJECT_SOURCE_DIR}/config/scenarios/${_scenario}.yaml
              --out ${PROJECT_BINARY_DIR}/cli_run_${_scenario} --check --no-plots --mpc-time-cap 2)
    set(_o ${PROJECT_BINARY_DIR}/realtime_run_${_scenario})
    add_test(NAME realtime.run_${_scenario}
      COMMAND sh -c "rm -rf ${_o} && ${_cli_sh} --exit 0 ${_plots} -- ${_cli_exe} run ${PROJECT_SOURCE_DIR}/config/scenarios/${_scenario}.yaml --out ${_o} ${_rt_backend} && ${_check_run} ${_o} --parked ${_period} ${_figures}")
    set_tests_properties(cli.run_${_scenario} realtime.run_${_scenario} PROPERTIES LABELS "scenario" TIMEOUT 900)
  endforeach()
  # The HiL variant through the CAN loop keeps the cap out of play: what it
  # compares is the bus, not the solver's timing.
  add_test(NAME cli.run_reverse_parking_can
    COMMAND ${_cli} --exit 0 --expect "all checks passed" --
            ${_cli_exe} run ${PROJECT_SOURCE_DIR}/config/scenarios/reverse_parking_can.yaml
            --out ${PROJECT_BINARY_DIR}/cli_run_reverse_parking_can --check --no-plots --mpc-time-cap 2)
  set_tests_properties(cli.run_reverse_parking_can PROPERTIES LABELS "scenario" TIMEOUT 900)
  # A box in front of the target's mouth: the van waits, gives up after
  # supervisor.blocked_give_up_s, the operator picks another space, it parks there.
  add_test(NAME cli.run_blocked_space
    COMMAND ${_cli} --exit 0 --expect "all checks passed" --
            ${_cli_exe} run ${PROJECT_SOURCE_DIR}/config/scenarios/blocked_space.yaml
            --out ${PROJECT_BINARY_DIR}/cli_run_blocked_space --check --no-plots --mpc-time-cap 2)
  set_tests_properties(cli.run_blocked_space PROPERTIES LABELS "scenario" TIMEOUT 900)
  # The integral test with each plan taken 0.5 s after it was asked for (as
  # on a car computer whose search takes that long): its checks still hold.
  add_test(NAME cli.run_integral_plan_latency
    COMMAND ${_cli} --exit 0 --expect "all checks passed" --
            ${_cli_exe} run ${PROJECT_SOURCE_DIR}/config/scenarios/integral.yaml
            --out ${PROJECT_BINARY_DIR}/cli_run_integral_plan_latency --check --no-plots --mpc-time-cap 2
            --plan-latency 0.5)
  set_tests_properties(cli.run_integral_plan_latency PROPERTIES LABELS "scenario" TIMEOUT 900)
  # A plot that cannot be made is one clear message, and the run still succeeds.
  add_test(NAME cli.run_without_matplotlib
    COMMAND ${CMAKE_COMMAND} -E env AUTODRIVE_PYTHON=/nonexistent/python3
            ${_cli} --exit 0 --expect "plots not made: /nonexistent/python3 \\(from .AUTODRIVE_PYTHON\\) cannot be started; run scripts/setup.sh"
            --reject "Traceback" --
            ${_cli_exe} run ${PROJECT_SOURCE_DIR}/config/scenarios/dlc_pid_80.yaml --out ${PROJECT_BINARY_DIR}/cli_run_no_python)
  # autodrive plan: no path within the budget is exit 1, with the reason.
  add_test(NAME cli.plan_no_path_in_budget
    COMMAND ${_cli} --exit 1 --expect "no path within the time budget of 1 ms" --
            ${_cli_exe} plan --tpcap ${PROJECT_SOURCE_DIR}/maps/tpcap/Case19.csv --time-limit-ms 1)
  # autodrive sweep: two seeds in parallel processes; shards into one folder
  # merged into the table of the whole sweep; a stopped sweep resumed (each
  # run done once); a folder's other sweep and a folder without one refused.
  add_test(NAME cli.sweep_seeds_and_shards
    COMMAND ${AUTODRIVE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_sweep_resume.py $<TARGET_FILE:autodrive_cli>
            ${CMAKE_CURRENT_SOURCE_DIR}/data/sweep_aisle.yaml ${PROJECT_BINARY_DIR}/cli_sweep --mpc-time-cap 2)
  set_tests_properties(cli.sweep_seeds_and_shards PROPERTIES LABELS "scenario" TIMEOUT 900)
  # Progress: on a terminal (script(1) gives the sweep one) a live line with
  # done / total, failures, elapsed and ETA, the runs' own output in their logs;
  # not on a terminal, one line per run.
  add_test(NAME cli.sweep_progress
    COMMAND sh -c "${_cli_sh} --exit 0 --expect 'sweep: 1/2 done, 0 failed, 1 running, elapsed 0m[0-9]+s, ETA 0m[0-9]+s' --reject 's simulated' -- script -qec 'rm -rf ${PROJECT_BINARY_DIR}/cli_sweep_tty ${PROJECT_BINARY_DIR}/cli_sweep_plain && ${_cli_exe} sweep ${CMAKE_CURRENT_SOURCE_DIR}/data/sweep_aisle.yaml --out ${PROJECT_BINARY_DIR}/cli_sweep_tty --jobs 2 --mpc-time-cap 2' /dev/null && ${_cli_sh} --exit 0 --expect '\\[2/2\\] aisle_obstacle_seed[12] +done' --reject 'ETA' -- ${_cli_exe} sweep ${CMAKE_CURRENT_SOURCE_DIR}/data/sweep_aisle.yaml --out ${PROJECT_BINARY_DIR}/cli_sweep_plain --jobs 2 --mpc-time-cap 2")
  set_tests_properties(cli.sweep_progress PROPERTIES LABELS "scenario" TIMEOUT 900)
  # Targets: every listed space and direction is a run, named after both.
  add_test(NAME cli.sweep_targets
    COMMAND sh -c "rm -rf ${PROJECT_BINARY_DIR}/cli_sweep_targets && \"$<TARGET_FILE:autodrive_cli>\" sweep ${CMAKE_CURRENT_SOURCE_DIR}/data/sweep_targets.yaml --out ${PROJECT_BINARY_DIR}/cli_sweep_targets --jobs 2 --mpc-time-cap 2 && test $(wc -l < ${PROJECT_BINARY_DIR}/cli_sweep_targets/sweep.csv) -eq 3 && grep -q '^reverse_parking_A06_reverse,[^,]*,-1,A06,reverse,.*,parked,' ${PROJECT_BINARY_DIR}/cli_sweep_targets/sweep.csv && grep -q '^reverse_parking_B05_reverse,[^,]*,-1,B05,reverse,.*,parked,' ${PROJECT_BINARY_DIR}/cli_sweep_targets/sweep.csv")
  set_tests_properties(cli.sweep_targets PROPERTIES LABELS "scenario" TIMEOUT 900)
  # The sweeps run two runs at a time (--jobs 2): ctest is told, so that it does
  # not put more processes than cores on the machine.
  set_tests_properties(cli.sweep_seeds_and_shards cli.sweep_progress cli.sweep_targets PROPERTIES PROCESSORS 2)
  add_test(NAME cli.sweep_occupied_target
    COMMAND ${_cli} --exit 2 --expect "targets.spaces\\[1\\]: parking space 'A01': is occupied" --
            ${_cli_exe} sweep ${CMAKE_CURRENT_SOURCE_DIR}/data/sweep_bad_target.yaml --out ${PROJECT_BINARY_DIR}/cli_sweep_bad)
  # SIGINT during a run: exit code 130, every step so far in run.csv, the reason in summary.json.
  set(_int ${PROJECT_BINARY_DIR}/cli_run_interrupted)
  add_test(NAME cli.run_interrupted_by_sigint
    COMMAND sh -c "rm -rf ${_int}; \"$<TARGET_FILE:autodrive_cli>\" run ${PROJECT_SOURCE_DIR}/config/scenarios/integral.yaml --out ${_int} --no-plots --mpc-time-cap 2 > /dev/null & p=$!; n=0; while [ $(cat ${_int}/run.csv 2>/dev/null | wc -l) -lt 30 ] && [ $n -lt 1200 ]; do sleep 0.1; n=$((n+1)); done; kill -INT $p; wait $p; rc=$?; echo exit $rc; grep -q '\"end_reason\": \"interrupted\"' ${_int}/summary.json && test $rc -eq 130 && test $(wc -l < ${_int}/run.csv) -ge 30")
  set_tests_properties(cli.run_interrupted_by_sigint PROPERTIES LABELS "scenario" TIMEOUT 300)
  add_test(NAME cli.run_unknown_space
    COMMAND ${_cli} --exit 2 --expect "unknown parking space 'Z99'" --
            ${_cli_exe} run ${PROJECT_SOURCE_DIR}/config/scenarios/reverse_parking.yaml --space Z99
            --out ${PROJECT_BINARY_DIR}/cli_run_unknown_space --no-plots)
  # The paper's experiments and the reliability runs, once with each of the
  # MPC's QP solvers: Ipopt (the scenarios' own) and qpOASES (--mpc-backend),
  # whose claims must hold alike; the qpOASES ones are named *.qpoases and
  # write to experiments_qpoases/.
  foreach(_backend ipopt qpoases)
    if(_backend STREQUAL "qpoases" AND NOT AUTODRIVE_HAVE_QPOASES)
      continue()
    endif()
    if(_backend STREQUAL "ipopt")
      set(_sfx "")
      set(_mpc "")
      set(_exp ${PROJECT_BINARY_DIR}/experiments)
    else()
      set(_sfx ".qpoases")
      set(_mpc "--mpc-backend qpoases")
      set(_exp ${PROJECT_BINARY_DIR}/experiments_qpoases)
    endif()
    # The paper's experiments (sec. 5): the runs, then the report script checks
    # the claims on them (thresholds argued in scripts/report_experiments.py).
    set(_run "\"$<TARGET_FILE:autodrive_cli>\" run ${_mpc}")
    set(_report "\"${AUTODRIVE_PYTHON}\" ${PROJECT_SOURCE_DIR}/scripts/report_experiments.py")
    set(_check_figures "\"${AUTODRIVE_PYTHON}\" ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_figures.py")
    set(_sc ${PROJECT_SOURCE_DIR}/config/scenarios)
    add_test(NAME experiment.route_setting1_vs_setting2${_sfx}
      COMMAND sh -c "${_run} ${_sc}/route_setting1.yaml --out ${_exp}/route_setting1 --check --no-plots --mpc-time-cap 2 && ${_run} ${_sc}/route_setting2.yaml --out ${_exp}/route_setting2 --check --no-plots --mpc-time-cap 2 && ${_report} route ${_exp}/route_setting1 ${_exp}/route_setting2 --out ${_exp}/report --check")
    # The report page as scripts/experiments.sh makes it, with its figure: three
    # panels of 990x792 pixels, the MPC in matplotlib's first colour, the PID in
    # its second, pure pursuit in its third.
    if(AUTODRIVE_PYTHON_COMPLETE)
      set(_dlc40_figure "--require-figures && grep -q '^!\\[.*\\](dlc_40_histories.png)' ${_exp}/report/dlc_40.md && ${_check_figures} ${_exp}/report/dlc_40_histories.png --size 990x792 --colour MPC=#1f77b4:800 --colour PID=#ff7f0e:800 --colour 'pure pursuit=#2ca02c:800'")
    else()
      set(_dlc40_figure "")
    endif()
    add_test(NAME experiment.dlc_mpc_vs_pid_40${_sfx}
      COMMAND sh -c "rm -f ${_exp}/report/dlc_40_histories.png && ${_run} ${_sc}/dlc_mpc_40.yaml --out ${_exp}/dlc_mpc_40 --no-plots --mpc-time-cap 2 && ${_run} ${_sc}/dlc_pid_40.yaml --out ${_exp}/dlc_pid_40 --no-plots && ${_run} ${_sc}/dlc_pure_pursuit_40.yaml --out ${_exp}/dlc_pure_pursuit_40 --no-plots && ${_report} dlc ${_exp}/dlc_mpc_40 ${_exp}/dlc_pid_40 --extra 'pure pursuit=${_exp}/dlc_pure_pursuit_40' --name dlc_40 --out ${_exp}/report --check ${_dlc40_figure}")
    # The issue's speed: at 60 km/h the van is near its tyres' limit (the line needs
    # 8.3 m/s^2); measured: the MPC passes on 20 of 20 seeds (README).
    add_test(NAME experiment.dlc_mpc_vs_pid_60${_sfx}
      COMMAND sh -c "${_run} ${_sc}/dlc_mpc_60.yaml --out ${_exp}/dlc_mpc_60 --no-plots --mpc-time-cap 2 && ${_run} ${_sc}/dlc_pid_60.yaml --out ${_exp}/dlc_pid_60 --no-plots && ${_report} dlc ${_exp}/dlc_mpc_60 ${_exp}/dlc_pid_60 --name dlc_60 --out ${_exp}/report --check")
    # At 80 km/h the course needs about 15 m/s^2 of lateral acceleration, beyond
    # what the e-van's tyres give (friction coefficient 1.0 of config/evan.yaml:
    # at most 9.81 m/s^2), so every controller must leave its lane and touch a
    # cone: a run that passes would mean the plant's tyres do not saturate.
    # Pure pursuit on the route meets its scenario's own checks.
    set(_dlc80 "")
    foreach(_c mpc pid pure_pursuit)
      list(APPEND _dlc80 "${_cli_sh} --exit 0 --expect '^dlc_${_c}_80: collision' -- ${_run} ${_sc}/dlc_${_c}_80.yaml --out ${_exp}/dlc_${_c}_80 --no-plots --mpc-time-cap 2")
    endforeach()
    list(JOIN _dlc80 " && " _dlc80)
    add_test(NAME experiment.dlc_80_and_pure_pursuit${_sfx}
      COMMAND sh -c "${_dlc80} && ${_report} dlc ${_exp}/dlc_mpc_80 ${_exp}/dlc_pid_80 --extra 'pure pursuit=${_exp}/dlc_pure_pursuit_80' --name dlc_80 --out ${_exp}/report --beyond-grip --check --require-figures && ${_cli_sh} --exit 0 --expect 'all checks passed' -- ${_run} ${_sc}/route_pure_pursuit.yaml --out ${_exp}/route_pure_pursuit --check --no-plots")
    set_tests_properties(experiment.route_setting1_vs_setting2${_sfx} experiment.dlc_mpc_vs_pid_40${_sfx} experiment.dlc_mpc_vs_pid_60${_sfx}
      experiment.dlc_80_and_pure_pursuit${_sfx} PROPERTIES LABELS "scenario;experiment" TIMEOUT 1200)
    # Eleven route laps: in the release build only (scripts/test.sh skips the
    # label "long" under the sanitizers; the same code runs in the route test).
    add_test(NAME experiment.energy_sweep${_sfx}
      COMMAND sh -c "rm -rf ${_exp}/energy && \"$<TARGET_FILE:autodrive_cli>\" sweep ${PROJECT_SOURCE_DIR}/config/sweeps/energy.yaml --out ${_exp}/energy --jobs 2 --mpc-time-cap 2 ${_mpc} && ${_report} energy ${_exp}/energy --out ${_exp}/report --check")
    set_tests_properties(experiment.energy_sweep${_sfx} PROPERTIES LABELS "scenario;experiment;long" TIMEOUT 1800)
    # The fault matrix (reliability): one injected fault per run; all must end
    # without a collision and, after the fault, parked.
    add_test(NAME experiment.fault_matrix${_sfx}
      COMMAND sh -c "rm -rf ${_exp}/fault_matrix && \"$<TARGET_FILE:autodrive_cli>\" sweep ${PROJECT_SOURCE_DIR}/config/sweeps/fault_matrix.yaml --out ${_exp}/fault_matrix --jobs 2 --mpc-time-cap 2 ${_mpc} && ${_report} sweep ${_exp}/fault_matrix --name fault_matrix --min-success 1.0 --out ${_exp}/report --check")
    set_tests_properties(experiment.fault_matrix${_sfx} PROPERTIES LABELS "scenario;experiment;long" TIMEOUT 1200)
    # The sweeps keep the MPC's cap out of play (--mpc-time-cap 2): with it the
    # runs are deterministic (the planner's budgets are expansion counts, the
    # seeds fixed), so each run's outcome is the same on any machine and every
    # run must park: a user parks in any free space both ways, and the integral
    # test must hold on every one of its 50 draws (sensor noise, start pose, the
    # box's position and trigger). One failing run is a regression to look at,
    # not noise. Release build only (label long).
    add_test(NAME experiment.integral_monte_carlo${_sfx}
      COMMAND sh -c "rm -rf ${_exp}/integral_monte_carlo && \"$<TARGET_FILE:autodrive_cli>\" sweep ${PROJECT_SOURCE_DIR}/config/sweeps/integral_monte_carlo.yaml --out ${_exp}/integral_monte_carlo --jobs 2 --mpc-time-cap 2 ${_mpc} && ${_report} sweep ${_exp}/integral_monte_carlo --name integral_monte_carlo --min-success 1.0 --out ${_exp}/report --check")
    add_test(NAME experiment.parking_all_spaces${_sfx}
      COMMAND sh -c "rm -rf ${_exp}/parking_all_spaces && \"$<TARGET_FILE:autodrive_cli>\" sweep ${PROJECT_SOURCE_DIR}/config/sweeps/parking_all_spaces.yaml --out ${_exp}/parking_all_spaces --jobs 2 --mpc-time-cap 2 ${_mpc} && ${_report} sweep ${_exp}/parking_all_spaces --name parking_all_spaces --min-success 1.0 --out ${_exp}/report --check")
    # The soak, nine simulated minutes of it (the hour is `autodrive soak`):
    # every leg parks, none collides, and malloc's blocks in use after the
    # warm-up legs grow by less than 0.06 MB. The bound: a leg plans at least
    # one path of 30-60 m (0.1 m samples, 32-byte poses: 10-20 kB), so keeping
    # one path per leg over the run's 7 legs after the warm-up (11 legs in
    # 0.15 h, the baseline after the 4th) would grow the heap by 0.07 MB or
    # more (measured: 0.01 MB); resident memory is printed, not bounded (it
    # moves by whole pages with glibc's arenas).
    add_test(NAME reliability.soak_short${_sfx}
      COMMAND sh -c "\"$<TARGET_FILE:autodrive_cli>\" soak ${PROJECT_SOURCE_DIR}/config/scenarios/soak.yaml --out ${_exp}/soak --hours 0.15 --mpc-time-cap 2 ${_mpc} && \"${AUTODRIVE_PYTHON}\" -c \"import json, sys; j = json.load(open('${_exp}/soak/soak.json')); print(j); sys.exit(0 if j['collisions'] == 0 and j['parked'] == j['legs'] and j['legs'] >= 10 and j['heap_in_use_mb']['growth_after_warmup'] < 0.06 else 1)\"")
    set_tests_properties(experiment.integral_monte_carlo${_sfx} experiment.parking_all_spaces${_sfx} reliability.soak_short${_sfx}
      PROPERTIES LABELS "scenario;experiment;long" TIMEOUT 2400)
    set_tests_properties(experiment.energy_sweep${_sfx} experiment.fault_matrix${_sfx} experiment.integral_monte_carlo${_sfx}
      experiment.parking_all_spaces${_sfx} PROPERTIES PROCESSORS 2)
  endforeach()
  add_test(NAME cli.sweep_bad_file
    COMMAND ${_cli} --exit 2 --expect "bad_sweep.yaml: seed \\(line 2\\): unknown field" --
            ${_cli_exe} sweep ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_sweep.yaml --out ${PROJECT_BINARY_DIR}/cli_sweep_bad)
endif()

# The code is formatted (.clang-format): fails on any file clang-format would change.
find_program(CLANG_FORMAT clang-format)
if(NOT CLANG_FORMAT AND AUTODRIVE_REQUIRE_ALL_TESTS)
  message(FATAL_ERROR "clang-format not found: the style test needs it (scripts/setup.sh installs it)")
elseif(NOT CLANG_FORMAT)
  message(WARNING "clang-format not found: the style test is left out")
endif()
if(CLANG_FORMAT)
  file(GLOB_RECURSE _autodrive_sources CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/include/*.hpp ${PROJECT_SOURCE_DIR}/src/*.cpp ${PROJECT_SOURCE_DIR}/src/*.hpp
    ${PROJECT_SOURCE_DIR}/apps/*.cpp ${PROJECT_SOURCE_DIR}/apps/*.hpp
    ${PROJECT_SOURCE_DIR}/test/*.cpp ${PROJECT_SOURCE_DIR}/test/*.hpp
    ${PROJECT_SOURCE_DIR}/bench/*.cpp
    ${PROJECT_SOURCE_DIR}/ros/*.cpp ${PROJECT_SOURCE_DIR}/ros/*.hpp)
  add_test(NAME style.clang_format COMMAND ${CLANG_FORMAT} --dry-run --Werror ${_autodrive_sources})
  set_tests_properties(style.clang_format PROPERTIES LABELS "style")
endif()

if(AUTODRIVE_BUILD_APPS)
  # bench mpc: every closed loop of the table finishes with every solve solved
  # (exit 1 otherwise: a figure of failing solves is no figure), with qpOASES
  # beside Ipopt on the same problems. A 2 s cap: this checks the loops, not
  # the machine's speed (under the sanitizers parking at N = 40 takes about
  # 38 ms a solve, near the config's 50 ms, and a loaded machine tips it into
  # timeouts and an unfinished loop).
  set(_bench_compare "")
  if(AUTODRIVE_HAVE_QPOASES)
    set(_bench_compare --compare-backend qpoases)
  endif()
  add_test(NAME cli.bench_mpc_json
    COMMAND ${_cli} --exit 0 --json-key failures=0 --json-key unfinished=0 --json-key runs=6 --
            ${_cli_exe} bench mpc --json --source ${PROJECT_SOURCE_DIR} --mpc-time-cap 2 ${_bench_compare})
  # The planner benchmark runs end to end (one TPCAP case, a short RRT* budget).
  add_test(NAME cli.bench_planner_json
    COMMAND ${_cli} --exit 0 --json-key summary.tpcap_solved=1 --
            ${_cli_exe} bench planner --json --source ${PROJECT_SOURCE_DIR} --only Case4 --repeat 1 --ompl-times 0.2)
  # Side by side with FCL's exact check: the same path on a lot query.
  add_test(NAME cli.bench_planner_compare_fcl
    COMMAND ${_cli} --exit 0 --json-key summary.fcl_same_paths=1 --
            ${_cli_exe} bench planner --json --source ${PROJECT_SOURCE_DIR} --only B02 --repeat 1 --ompl-times 0 --compare-fcl)
  # Benchmarks time themselves: each runs alone.
  set_tests_properties(cli.bench_mpc_json cli.bench_planner_json cli.bench_planner_compare_fcl
    PROPERTIES LABELS "bench" TIMEOUT 300 RUN_SERIAL ON)
endif()

# The MPC against an independent CasADi formulation (scripts/casadi_crosscheck.py):
# the optimal costs must agree within 1e-6 relative. Needs the project's Python
# with its packages (scripts/setup.sh; the top level checks it).
set(AUTODRIVE_CROSSCHECK_PYTHON ${AUTODRIVE_PYTHON})
if(AUTODRIVE_BUILD_APPS AND AUTODRIVE_PYTHON_COMPLETE)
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
