# A stack file whose MPC config has a negative weight (the stack node's bad-parameter check).
name: bad_weight_stack
vehicle: ../../config/evan.yaml
controller: {type: mpc, config: bad_weight_mpc.yaml}
