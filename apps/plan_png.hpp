#pragma once
// A drawing of a planning query: map, obstacles, search tree, path and
// footprints along it (PNG).

#include <string>

#include "autodrive/planning/hybrid_astar.hpp"

#include "planning_setup.hpp"

namespace autodrive::apps {

/// Throws autodrive::Error when the file cannot be written.
void draw_plan_png(const std::string& file, const PlanningWorld& world, const collision::FclCollisionChecker& checker,
                   const planning::PlanRequest& request, const planning::PlanResult& result);

}  // namespace autodrive::apps
