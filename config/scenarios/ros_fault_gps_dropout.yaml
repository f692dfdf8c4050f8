# The ROS fault test (ros/test/fault_gps_dropout.test) and its CLI twin:
# reverse parking into B05 with the van's computer of ../stack.yaml, and no GPS
# fixes for 4 s while driving: localisation is lost after 1 s, the van stops
# (emergency_stop "localization lost"), and when fixes return it is localised
# again, re-plans from where it stands and parks.
name: ros_fault_gps_dropout
description: "B05 reverse-in, no GPS fixes for 4 s while driving: stop when localisation is lost, resume and park when localised"
map: ../../maps/parking_lot.lot.yaml
stack: ../stack.yaml
target: {space: B05, direction: reverse}
duration_s: 120
sim: {plant_dt_s: 0.002, seed: 1, plant: four_wheel}
faults:
  - {type: gps_dropout, start_s: 8.0, duration_s: 4.0}
checks: {collisions: 0, parked: true, emergency_stops: 1}
