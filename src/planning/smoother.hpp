#pragma once
// Path smoothing (private to planning): within each single-direction segment,
// the stretches between the kept parts (the ends, long full-lock arcs) are
// replaced by clamped cubic splines through every k-th of their points, end
// poses and headings kept; a spline is accepted only if every sampled pose is
// collision-free and within the curvature limit, else the stretch stays.

#include <functional>
#include <vector>

#include "autodrive/core/path.hpp"

namespace autodrive::planning::detail {

struct SmoothingLimits {
  double max_curvature_1pm{0.25};
  double spacing_m{0.1};                    ///< output spacing
  std::vector<double> waypoint_spacings_m;  ///< tried in order (coarsest first)
  std::function<bool(const Pose2&)> in_collision;
};

/// One segment (one direction, >= 2 points): the smoothed points, or the
/// input when no candidate passes. `smoothed` tells which.
std::vector<PathPoint> smooth_segment(const std::vector<PathPoint>& seg, const SmoothingLimits& limits, bool& smoothed);

/// The whole path, segment by segment; s is recomputed. Returns the number of
/// segments that were smoothed.
int smooth_path(Path& path, const SmoothingLimits& limits);

}  // namespace autodrive::planning::detail
