# A scenario whose lot file does not exist.
name: missing_map
map: ../../maps/no_such_lot.lot.yaml
vehicle: ../../config/evan.yaml
controller: {type: pid, config: ../../config/pid.yaml}
target: {space: B05}
