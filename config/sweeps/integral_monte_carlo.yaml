# The integral test (config/scenarios/integral.yaml) over 50 seeds: each seed
# draws the sensor noise, the start pose, the box's position and its trigger
# radius (the scenario's `randomize`). Report: success rate and KPI spread.
# Run: autodrive sweep config/sweeps/integral_monte_carlo.yaml --out runs/integral_mc
name: integral_monte_carlo
scenarios: [../scenarios/integral.yaml]
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25,
        26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50]
