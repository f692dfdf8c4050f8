# Two seeds of the obstacle scenario (test of autodrive sweep).
scenarios: [../../config/scenarios/aisle_obstacle.yaml]
seeds: [1, 2]
