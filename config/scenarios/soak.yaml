# Soak (the reliability issue): `autodrive soak config/scenarios/soak.yaml --out
# runs/soak [--hours 1]` drives leg after leg in one process: each leg leaves
# the space the van stands in (the first starts at the entrance) and parks in
# the next free space (a stride through the lot's free spaces, reverse-in and
# forward-in in turn), with a new seed each leg (sensor noise, the boxes'
# positions and triggers). Three boxes appear when the van comes near them: in
# the west and east connectors and on aisle 2; each leg starts with an empty
# lot again. A leg that does not park is counted, and the next starts from
# the entrance. Per leg and overall: parked, emergency stops, re-plans, the
# control steps' compute and the process's resident memory.
name: soak
description: "leave a space, drive, park in the next; boxes appear in the connectors and aisle 2"
map: ../../maps/parking_lot.lot.yaml
stack: ../stack.yaml   # the van's computer: vehicle, planner, controller, speed, safety
target: {space: A05, direction: reverse}  # each leg replaces it
duration_s: 180
sim: {seed: 100}
obstacles:
  - {id: box_west, pose: {x: 10.0, y: 18.5, yaw: 0.0}, length_m: 1.0, width_m: 1.5, trigger: {x: 10.0, y: 18.5, radius_m: 8.0}}
  - {id: box_east, pose: {x: 61.0, y: 18.5, yaw: 0.0}, length_m: 1.0, width_m: 1.5, trigger: {x: 61.0, y: 18.5, radius_m: 8.0}}
  - {id: box_aisle2, pose: {x: 35.0, y: 27.3, yaw: 0.0}, length_m: 1.0, width_m: 1.5, trigger: {x: 35.0, y: 27.5, radius_m: 7.5}}
randomize: {obstacle_xy_m: 0.5, obstacle_trigger_m: 1.0}
