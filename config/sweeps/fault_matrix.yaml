# The fault matrix of the reliability issue: each scenario injects one kind of
# fault (config/scenarios/fault_*.yaml, their headers say what and when); each
# run must end without a collision, and after the fault, parked.
# Run: autodrive sweep config/sweeps/fault_matrix.yaml --out runs/faults
# Report: python3 scripts/report_experiments.py sweep runs/faults --name fault_matrix --min-success 1.0
name: fault_matrix
scenarios: [../scenarios/fault_gps_dropout.yaml, ../scenarios/fault_gps_jump.yaml, ../scenarios/fault_mpc_timeout.yaml,
            ../scenarios/fault_steering_rate.yaml, ../scenarios/fault_sensor_miss.yaml, ../scenarios/fault_can_loss.yaml,
            ../scenarios/fault_steering_stuck.yaml, ../scenarios/fault_can_corrupt.yaml, ../scenarios/fault_can_delay.yaml]
