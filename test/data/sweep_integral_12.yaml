# The integral test (config/scenarios/integral.yaml) over its first 12 seeds:
# the cluster sweep's test (scripts/slurm_test.sh) runs it on one machine and
# as a Slurm array job, and compares the two tables.
name: integral_12
scenarios: [../../config/scenarios/integral.yaml]
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
