scenarios: [../../config/scenarios/aisle_obstacle.yaml]
seed: [1]
