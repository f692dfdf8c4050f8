#pragma once
// Pull-out manoeuvres from a hemmed-in goal (private to planning). A goal in a
// slot barely longer than the van (a tight parallel space) is out of reach of
// the lattice's primitives and of a single Reeds-Shepp shot: getting in takes
// many short moves. Driven backwards from the goal, those moves are easy to
// find: forward and in reverse, at full lock or straight, each as far as the
// body stays free, until the van can leave. The poses where it can leave
// become extra goals of the search, each with the moves back into the slot
// as its tail.

#include <functional>
#include <vector>

#include "autodrive/core/pose.hpp"
#include "autodrive/planning/reeds_shepp.hpp"

namespace autodrive::planning::detail {

struct EscapeLimits {
  double max_curvature_1pm{0.25};  ///< the full-lock curvature of the moves
  /// A pose is hemmed in when no straight or full-lock move from it, forward
  /// or in reverse, gets this far; only a hemmed-in goal gets escapes.
  double trigger_m{1.0};
  double min_move_m{0.02};        ///< shorter moves are not made
  double resolution_m{0.01};      ///< move lengths are multiples of this
  double coarse_spacing_m{0.05};  ///< moves are scanned at this spacing, then at resolution_m before a collision
  double sample_spacing_m{0.1};   ///< the path's spacing: these poses are checked too
  int max_expansions{3000};       ///< poses whose moves are tried, per goal
  /// The search takes the pose of the most clearance less this per move
  /// first. On TPCAP case 7: 0 gives 29 moves, 0.01 gives 21 (found in 40 % less time).
  double move_penalty_m{0.01};
  int max_stagings{4};               ///< the search stops after this many
  int extra_expansions{100};         ///< or this many expansions after the first
  double staging_spacing_m{0.3};     ///< a staging this near one already found ...
  double staging_spacing_rad{0.09};  ///< ... and this near in heading is dropped
  std::function<bool(const Pose2&)> in_collision;
  std::function<double(const Pose2&)> clearance_m;  ///< of the body at a pose (a lower bound is fine)
  /// Optional: how far [m] the arc with curvature k from a free pose is
  /// proven free without checks (0 when unknown).
  std::function<double(const Pose2&, double)> free_run;
};

/// A pose the search may aim at instead of the goal, and the arcs that lead
/// from it into the goal (the poses at the path's sample spacing on them
/// checked free).
struct Staging {
  Pose2 pose;
  std::vector<ArcSegment> to_goal;
  double length_m{0.0};  ///< of to_goal
  int moves{0};
};

/// The farthest free length (a multiple of resolution_m, at most cap_m) of the
/// arc from `from` with curvature k in direction dir (+1 / -1), found at
/// coarse_spacing_m and refined at resolution_m; the poses at the path's
/// sample spacing along it are checked too. `from` is free.
double free_length(const Pose2& from, double k, int dir, double cap_m, const EscapeLimits& limits);

/// True when no straight or full-lock move from `p` reaches limits.trigger_m.
bool hemmed_in(const Pose2& p, const EscapeLimits& limits);

/// Staging poses for a hemmed-in goal (empty otherwise), found by a
/// best-first search from the goal over moves forward and in reverse at full
/// lock either way or straight, each as far as the body stays free, the pose
/// of the most clearance first (poses within 2 cm and 0.5 deg of one already
/// reached are dropped); every pose reached that is not hemmed in is a
/// staging, the first max_stagings are returned.
std::vector<Staging> goal_escapes(const Pose2& goal, const EscapeLimits& limits);

}  // namespace autodrive::planning::detail
