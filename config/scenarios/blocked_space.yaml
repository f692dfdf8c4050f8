# A space the van cannot reach along the aisles: a box stands in aisle 2
# right in front of C09's mouth, so every way in crosses C08. The lot keeps
# the van out of other spaces (space_crossing: forbid), so the stack stops
# ("no way along the aisles: waiting for it to clear"), tries again every
# supervisor.blocked_wait_s (5 s) and after blocked_give_up_s (30 s) gives up
# and tells the operator ("blocked ... pick another space"); the operator
# picks C11 (target.alternatives) and the van parks there.
name: blocked_space
description: "a box in front of C09's mouth: wait, give up, the operator picks C11, park there"
map: ../../maps/parking_lot.lot.yaml
stack: ../stack.yaml   # the van's computer: vehicle, planner, controller, speed, safety
target: {space: C09, direction: reverse, alternatives: [C11]}
duration_s: 180
sim: {seed: 7}
obstacles:
  - {id: box, pose: {x: 35.0, y: 27.3, yaw: 0.0}, length_m: 1.0, width_m: 1.5, trigger: {x: 35.0, y: 27.5, radius_m: 7.5}}
checks: {parked: true, collisions: 0, emergency_stops: 1, space: C11}
