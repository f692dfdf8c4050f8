#pragma once
// The comparison planner of `autodrive bench planner`: OMPL's RRT* on the same
// Reeds-Shepp space (same turning radius) with the same validity checker.

#include "autodrive/collision/collision_checker.hpp"
#include "autodrive/core/pose.hpp"
#include "autodrive/map/polygon.hpp"

namespace autodrive::apps {

struct OmplRun {
  bool solved{false};              ///< an exact solution (within 0.05 of the goal in the space's metric)
  double first_solution_ms{-1.0};  ///< wall time until the first solution; -1 if none
  double length_m{0.0};            ///< of the best path at the end of the budget
};

/// Runs RRT* for `time_s`, with motions checked every ~0.1 m inside `bounds`.
OmplRun run_rrtstar(const collision::CollisionChecker& checker, const map::BoundingBox& bounds, double turning_radius_m,
                    const Pose2& start, const Pose2& goal, double time_s, unsigned seed);

}  // namespace autodrive::apps
