# Fault matrix (reliability) and the ROS fault test (ros/test/fault_steering_stuck.test):
# reverse parking into B05 with the van's computer of ../stack.yaml (the MPC),
# and a steering actuator stuck where it stands (steering_rate_limit,
# magnitude 0) from 9 s to 19 s while the van drives (through ROS the space
# is picked up to a few seconds after the start: the window is long enough
# for that). The MPC asks only a step of the steering rate beyond the
# measured angle, within the monitor's 0.15 rad deviation limit; the
# actuator monitor stops the van as it does not follow ("steering actuator:
# not following"), and after the fault the van parks.
name: fault_steering_stuck
description: "B05 reverse-in, the steering actuator stuck from 9 s to 19 s: the actuator monitor stops the van, it parks after the fault"
map: ../../maps/parking_lot.lot.yaml
stack: ../stack.yaml
target: {space: B05, direction: reverse}
duration_s: 60
sim: {plant_dt_s: 0.002, seed: 1, plant: four_wheel}
faults:
  - {type: steering_rate_limit, start_s: 9.0, duration_s: 10.0, magnitude: 0.0}
checks: {collisions: 0, emergency_stops: 1, parked: true}
