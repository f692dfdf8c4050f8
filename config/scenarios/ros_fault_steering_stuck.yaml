# The ROS fault test (ros/test/fault_steering_stuck.test) and its CLI twin:
# reverse parking into B05 with the van's computer of ../stack.yaml, and a
# steering actuator stuck where it stands (steering_rate_limit, magnitude 0)
# from 9 s to 19 s while the van drives (through ROS the space is picked up to
# a few seconds after the start: the window is long enough for that): the
# measured angle leaves the command, and the supervisor's actuator monitor
# stops the van ("steering actuator"). 30 s: the stop and the re-plan after it
# (run longer, the PID's corrections beside the goal end in a collision at 80 s).
name: ros_fault_steering_stuck
description: "B05 reverse-in, the steering actuator stuck from 9 s to 19 s: the actuator monitor stops the van"
map: ../../maps/parking_lot.lot.yaml
stack: ../../test/data/ros_pid_stack.yaml   # the PID: see that file
target: {space: B05, direction: reverse}
duration_s: 30
sim: {plant_dt_s: 0.002, seed: 1, plant: four_wheel}
faults:
  - {type: steering_rate_limit, start_s: 9.0, duration_s: 10.0, magnitude: 0.0}
checks: {collisions: 0, emergency_stops: 1}
