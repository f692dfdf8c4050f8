# Every free space of the lot, forward-in and reverse-in, from the entrance,
# with the MPC (forward_parking.yaml's set-up): the parking success rate.
# Run: autodrive sweep config/sweeps/parking_all_spaces.yaml --out runs/parking
name: parking_all_spaces
scenarios: [../scenarios/forward_parking.yaml]
targets: {spaces: free, directions: [forward, reverse]}
