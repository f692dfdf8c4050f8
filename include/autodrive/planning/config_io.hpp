#pragma once
// Planner configuration files (YAML; format in config/planner.yaml).

#include <string>

#include "autodrive/planning/hybrid_astar.hpp"

namespace autodrive::planning {

/// Loads and validates; throws autodrive::Error naming the file, the field
/// and the line for an unknown field, a wrong type or a value out of range.
PlannerConfig load_planner_config(const std::string& path);
PlannerConfig parse_planner_config(const std::string& yaml_text, const std::string& origin);

}  // namespace autodrive::planning
