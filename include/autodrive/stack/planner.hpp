#pragma once
// The stack's planning: the margin planner, the controller it feeds, the speed
// caps near obstacles and the watch of the path ahead, made from a StackConfig.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "autodrive/collision/collision_checker.hpp"
#include "autodrive/collision/footprint.hpp"
#include "autodrive/control/controller.hpp"
#include "autodrive/map/occupancy_grid.hpp"
#include "autodrive/map/parking_lot.hpp"
#include "autodrive/planning/hybrid_astar.hpp"
#include "autodrive/stack/config.hpp"

namespace autodrive::stack {

/// The van's footprint from its geometry (margin 0).
collision::Footprint van_footprint(const vehicle::VehicleParams& params);

/// The footprint the planner plans with: the van's, grown by the safety margin.
collision::Footprint planning_footprint(const StackConfig& config);

/// The configured MPC or PID.
std::unique_ptr<control::Controller> make_controller(const StackConfig& config);

/// Speed caps along a planned path (one per point, for
/// control::ReferenceTrajectory) from the bare body's clearance to what
/// `body` knows (its distance field's bound, slightly below the truth): safety.close_speed_mps at contact rising to the
/// cruise speed at safety.close_clearance_m; empty when the path passes nothing that close (or the caps are off).
std::vector<double> close_speed_caps(const Path& path, const collision::FclCollisionChecker& body,
                                     const SafetyConfig& safety, double cruise_mps);

/// Where the path ahead of the van first collides on `checker` (every third
/// point from `from_index`, up to `lookahead_m` past arc length `s_now_m`).
struct Blocked {
  double ahead_m;  ///< from s_now_m (0 if the van stands in it)
  Pose2 pose;      ///< the path's pose there
};
std::optional<Blocked> first_blocked(const Path& path, std::size_t from_index, double s_now_m, double lookahead_m,
                                     const collision::FclCollisionChecker& checker);

/// The candidate goals of a space on `lot` (its direction choice), for the planning footprint.
std::vector<Pose2> space_goals(const StackConfig& config, const map::ParkingLot& lot, const std::string& space,
                               planning::ParkingChoice direction);

/// The spaces of `lot` (but `exempt` and pull-through bays) whose keep-out
/// zone `body` enters somewhere along `path`.
std::vector<std::string> spaces_crossed(const map::ParkingLot& lot, const Path& path, const collision::Footprint& body,
                                        const std::vector<std::string>& exempt);

/// The stack's planner: hybrid A* with the planning footprint (the van grown
/// by safety.planning_margin_m) and, where no path keeps that margin (a
/// parallel space by a wall, a van that swerved close to an obstacle), a
/// second attempt with the thinner safety.blocked_margin_m, as a driver
/// squeezes in slowly. Where even that footprint collides at the start (the
/// van stopped within the thin margin of an obstacle) or hems the van in (no
/// path after fewer than kHemmedExpansions expansions: leaving a parallel
/// space between two cars), a third attempt with the bare body when
/// `options.bare_body_escape` is on: a way out, to be replaced by a plan with the margins
/// once the van is clear, which the caller must do (stack::Supervisor does).
/// Further planners are made on first need.
/// The first two attempts run side by side (see race()): where the planning
/// margin leaves no way (out of a space between two cars) its search would
/// otherwise run to its budget (100,000 expansions, 5-7 s in the soak) before
/// the thin margin's found a path in a few hundred.
struct MarginPlannerOptions {
  bool bare_body_escape{false};  ///< the third, bare-body attempt (see MarginPlanner)
  bool record_tree{false};       ///< keep each search's tree in the result (PlannerConfig::record_tree)
  /// The lot the grid belongs to: its spaces are keep-out for the van (see
  /// map/keep_out.hpp and MarginPlanner::plan) unless its space_crossing is allow.
  std::optional<map::ParkingLot> lot;
};

class MarginPlanner {
 public:
  static constexpr long long kHemmedExpansions = 50;
  /// The planning margin's path is taken if its search needed at most the
  /// larger of these: kRaceFloorExpansions, or kRaceRatio times what the thin
  /// margin's needed; else the thin margin's path.
  static constexpr long long kRaceFloorExpansions = 20000;
  static constexpr long long kRaceRatio = 4;
  /// A start hemmed in by keep-out zones (no path after fewer than
  /// kHemmedExpansions) is planned again with the spaces within this of the
  /// van's body at the start exempt too (its neighbours).
  static constexpr double kLeavingReachM = 1.0;

  MarginPlanner(const StackConfig& config, const map::OccupancyGrid& grid, const MarginPlannerOptions& options = {});

  struct Outcome {
    planning::PlanResult result;
    double time_ms{0.0};   ///< all attempts
    double margin_m{0.0};  ///< the margin of the attempt that gave `result`
    std::string note;      ///< empty, or which margin planned and why
  };
  /// `request.cancel`, if set, is called from two threads at once (the race):
  /// it must be thread-safe (e.g. read an atomic flag).
  /// With a lot (MarginPlannerOptions::lot) every space is keep-out for the
  /// van's body (PlanRequest::keep_out) but the ones the goals and the start
  /// stand in (their footprints grown by the planning margin overlap them)
  /// and pull-through bays. space_crossing forbid: when no path keeps out,
  /// the search is repeated through the spaces, and if that finds a way the
  /// outcome is kNoPath with a message starting kBlockedBySpaces (the van
  /// waits for the aisle to clear; stack::Supervisor). cost: the zones cost
  /// crossing_cost_per_m per metre (a crossing is noted in Outcome::note).
  Outcome plan(const planning::PlanRequest& request);
  static constexpr const char* kBlockedBySpaces = "blocked: only through other spaces";

  /// The perceived map changed (same frame): every planner follows.
  void update_grid(const map::OccupancyGrid& grid, const std::vector<map::CellIndex>& changed);

 private:
  planning::HybridAStar& attempt(std::size_t i);  ///< the planner of margin i (made on first need)
  Outcome plan_margins(const planning::PlanRequest& request);
  /// Attempts 0 and 1 on two threads, decided by expansion counts (the run
  /// repeats exactly however the threads are scheduled).
  Outcome race(const planning::PlanRequest& request);

  planning::PlannerConfig config_;
  collision::Footprint van_;
  std::vector<double> margins_;                                   ///< of the attempts, decreasing
  std::size_t escape_{~std::size_t{0}};                           ///< index of the bare-body attempt, if any
  map::OccupancyGrid grid_;                                       // the latest map, for planners made later
  std::optional<map::ParkingLot> lot_;                            ///< none: no keep-out (or space_crossing allow)
  std::vector<std::unique_ptr<planning::HybridAStar>> planners_;  ///< one per margin, null until needed
};

}  // namespace autodrive::stack
