# A01 is occupied: the sweep must refuse it before running anything.
scenarios: [../../config/scenarios/reverse_parking.yaml]
targets: {spaces: [B05, A01]}
