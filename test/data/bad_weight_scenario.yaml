# reverse_parking with an MPC config that has a negative weight.
name: bad_weight
map: ../../maps/parking_lot.lot.yaml
vehicle: ../../config/evan.yaml
controller: {type: mpc, config: bad_weight_mpc.yaml}
target: {space: B05, direction: reverse}
