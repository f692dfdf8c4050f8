# Two spaces of the lot, reverse-in (test of autodrive sweep's targets).
scenarios: [../../config/scenarios/reverse_parking.yaml]
targets: {spaces: [B05, A06], directions: [reverse]}
