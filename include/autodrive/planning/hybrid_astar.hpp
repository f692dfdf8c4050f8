#pragma once
// Hybrid A* (paper, sec. 3; Dolgov et al., 2010): a search over the rear-axle
// pose (x, y, yaw) on a lattice of cells and heading bins that keeps one
// continuous state per lattice cell (the cheaper wins), expands the van's
// motion primitives (full left / straight / full right, forward and reverse;
// more steering values optionally), is guided by the larger of a Reeds-Shepp
// and a 2D obstacle-aware heuristic, and ends with an exact Reeds-Shepp shot
// to the goal.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "autodrive/collision/collision_checker.hpp"
#include "autodrive/core/path.hpp"
#include "autodrive/map/occupancy_grid.hpp"
#include "autodrive/map/parking_lot.hpp"
#include "autodrive/map/polygon.hpp"

namespace autodrive::planning {

/// Cost terms. The unit of cost is the metre of forward driving.
struct PlannerCosts {
  double reverse_factor{1.5};      ///< cost per metre of reversing (forward is 1)
  double gear_switch_m{4.0};       ///< added at every cusp
  double steering_factor{0.1};     ///< extra cost per metre at full lock, scaled by |delta| / delta_max
  double steering_change_m{0.25};  ///< added per change of steering from full left to full right, scaled
  double clearance_factor{0.0};    ///< extra cost per metre when clearance is below clearance_ref_m (0 = off)
  double clearance_ref_m{1.0};     ///< clearance at which the clearance cost vanishes

  void validate() const;
};

struct PlannerConfig {
  double wheelbase_m{2.472};
  double max_steering_rad{0.60};  ///< the vehicle's steering lock
  /// Fraction of the lock left to the path-tracking controller: paths curve at
  /// most tan((1 - reserve) max_steering_rad) / wheelbase, so a van that has
  /// fallen behind on an arc can still catch up (0 = plan at full lock).
  double steering_reserve{0.0};
  /// Lattice cell size; 0 uses the map's resolution (or 0.25 m without a map).
  double xy_resolution_m{0.0};
  int heading_bins{72};
  int steering_samples{3};  ///< odd, >= 3: full left .. straight .. full right
  /// Near the start of a request with PlanRequest::fine_start the lattice
  /// steers finer: within start_fine_radius_m of the start's position the
  /// primitives use start_steering_samples angles (odd, more than
  /// steering_samples, and containing them: (start - 1) a multiple of
  /// (steering_samples - 1)). A van stopped close before an obstacle passes
  /// it with a small swerve that full-lock arcs do not make
  /// (config/planner.yaml). 0 = steering_samples everywhere.
  int start_steering_samples{0};
  double start_fine_radius_m{0.0};
  double step_length_m{0};     ///< length of a motion primitive; 0 = sqrt(2) x cell size
  double path_spacing_m{0.1};  ///< output spacing; every output pose is collision-checked
  bool allow_reverse{true};
  PlannerCosts costs;
  /// Weighted A*: > 1 trades path cost for search speed. On the 24 lot
  /// queries of `autodrive bench planner`, 2.0 against 1.0: paths 2.1 % longer
  /// in the median (12.8 % at most), planning 8.5x faster in the median.
  double heuristic_weight{2.0};
  /// Analytic expansion: a Reeds-Shepp shot is tried every k-th expansion with
  /// k = 1 + floor(h / shot_distance_m), so every expansion near the goal.
  double shot_distance_m{5.0};
  /// The Reeds-Shepp heuristic is tabulated (built once per planner) within
  /// this distance of the goal and computed by OMPL beyond it; 0 = never tabulate.
  double rs_table_radius_m{16.0};
  /// Without a map the lattice spans the obstacles, start and goals plus this.
  double free_space_margin_m{6.0};
  double max_time_ms{1000.0};
  int max_expansions{500000};
  bool record_tree{false};  ///< keep the search tree in the result (for drawings)
  /// Smoothing: each single-direction segment becomes a cubic spline through
  /// its points every `smooth_waypoint_spacing_m` (then half that), ends and
  /// end headings kept, accepted only if every pose is collision-free and
  /// within the curvature limit; otherwise the segment stays as searched.
  bool smooth{true};
  double smooth_waypoint_spacing_m{2.0};
  /// A goal is hemmed in when no straight or full-lock move from it, forward
  /// or in reverse, gets `escape_trigger_m` far (a parallel slot barely
  /// longer than the van). For such a goal the search also aims at the poses
  /// of pull-out manoeuvres driven backwards from it (moves forward and in
  /// reverse, at full lock or straight, each as far as the body stays free)
  /// and appends the moves back into the slot (TPCAP case 7: a slot 0.46 m
  /// longer than the van, 19 cusps). 0 turns this off.
  double escape_trigger_m{0.5};

  double path_steering_rad() const noexcept { return (1.0 - steering_reserve) * max_steering_rad; }
  double min_turning_radius_m() const noexcept;  ///< of the paths: wheelbase / tan(path_steering_rad())
  void validate() const;
};

enum class PlanStatus { kSolved, kNoPath, kTimeout, kCancelled, kInvalidStart, kInvalidGoal };
const char* to_string(PlanStatus s) noexcept;

struct SearchStats {
  std::int64_t expansions{0};
  std::int64_t nodes_generated{0};
  std::int64_t collision_checks{0};
  std::int64_t shots_tried{0};
  double time_ms{0.0};            ///< the whole plan() call
  double heuristic_time_ms{0.0};  ///< of which the 2D heuristic (0 when reused)
  bool heuristic_reused{false};
  int segments{0};           ///< single-direction segments of the path
  int smoothed_segments{0};  ///< of which the smoother replaced
};

struct TreeEdge {
  Point2 from;
  Point2 to;
};

struct PlanResult {
  PlanStatus status{PlanStatus::kNoPath};
  std::string message;
  Path path;           ///< rear-axle poses at path_spacing_m, with direction, curvature and arc length
  Path raw_path;       ///< the path as searched, before smoothing
  int goal_index{-1};  ///< which of the candidate goals was reached
  double cost{0.0};
  SearchStats stats;
  std::vector<TreeEdge> tree;  ///< when record_tree

  bool solved() const noexcept { return status == PlanStatus::kSolved; }
  /// The path split into single-direction segments at cusps.
  std::vector<Path> segments() const { return path.split_at_cusps(); }
};

struct PlanRequest {
  Pose2 start;
  std::vector<Pose2> goals;      ///< one or more candidates; the search reaches one of them exactly
  std::function<bool()> cancel;  ///< polled during the search; true stops it
  /// The van moves this way at the start (a re-plan on the move): a path
  /// that starts the other way pays a gear switch (costs.gear_switch_m).
  std::optional<Direction> moving;
  /// Steer finer near the start (PlannerConfig::start_steering_samples): the
  /// stack's re-plans, which start where something stopped the van.
  bool fine_start{false};
  double max_time_ms{-1.0};  ///< overrides the config's budget when >= 0
  /// > 0: the path ends with a straight move of up to this length into its
  /// goal (a driver's second try: pull out straight and come back in with the
  /// heading settled). A goal with less than half of it free ahead and
  /// behind is aimed at as it is.
  double final_straight_m{0.0};
  /// Zones the van's body (the footprint without its margin) keeps out of:
  /// convex polygons, e.g. a lot's other parking spaces (map::keep_out_zones).
  /// Every pose of the path is kept out, and the 2D heuristic routes round them.
  std::vector<map::Polygon> keep_out;
  /// > 0: the zones are not forbidden but cost this much per metre driven
  /// with the body in one (the heuristic then ignores them).
  double keep_out_cost_per_m{0.0};
};

class HybridAStar {
 public:
  /// The world: a grid (may be empty, 0 x 0, when obstacles are polygons
  /// only; then the world is unbounded) and obstacle polygons. Throws
  /// autodrive::Error on an invalid config, footprint or map.
  HybridAStar(const PlannerConfig& config, const collision::Footprint& footprint, const map::OccupancyGrid& grid,
              const std::vector<map::Polygon>& polygons = {}, const collision::CollisionOptions& collision = {});
  ~HybridAStar();
  HybridAStar(const HybridAStar&) = delete;
  HybridAStar& operator=(const HybridAStar&) = delete;

  /// Plans; never throws for a bad start or goal (see PlanStatus).
  PlanResult plan(const PlanRequest& request);
  PlanResult plan(const Pose2& start, const Pose2& goal);

  /// The obstacle map changed (same geometry): `changed` cells are updated in
  /// the collision checker; the cached 2D heuristic is kept when every change
  /// only adds obstacles (it stays a lower bound), recomputed otherwise.
  void update_grid(const map::OccupancyGrid& grid, const std::vector<map::CellIndex>& changed);

  const PlannerConfig& config() const noexcept;
  const collision::FclCollisionChecker& checker() const noexcept;
  double rs_table_build_ms() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// How to enter a parking space.
enum class ParkingChoice { kAuto, kForwardIn, kReverseIn };

/// "auto", "forward" or "reverse"; anything else throws autodrive::Error naming `where`.
ParkingChoice parse_parking_choice(const std::string& s, const std::string& where);

/// The candidate goal poses for a space: both directions for kAuto, else the
/// forced one. Throws autodrive::Error if the space is occupied.
std::vector<Pose2> parking_goals(const map::ParkingSpace& space, ParkingChoice choice,
                                 const collision::Footprint& footprint);

/// The spaces of `lot` a query uses: those the footprint (with its margin)
/// overlaps at the start and at the goals.
std::vector<std::string> spaces_in_use(const map::ParkingLot& lot, const collision::Footprint& footprint,
                                       const Pose2& start, const std::vector<Pose2>& goals);
/// The keep-out zones of such a query (map::keep_out_zones): every space but
/// those in use and pull-through bays; none with space_crossing allow.
std::vector<map::Polygon> lot_keep_out(const map::ParkingLot& lot, const collision::Footprint& footprint,
                                       const Pose2& start, const std::vector<Pose2>& goals);

struct PathCheck {
  bool collision_free{true};
  std::size_t first_collision{0};  ///< index of the first pose in collision
  double min_clearance_m{0.0};
  double max_curvature_1pm{0.0};
  double max_spacing_m{0.0};
};

/// Checks every pose of a path exactly (the checker without its pre-check
/// shortcut when `exact`) and measures clearance, curvature and spacing.
PathCheck check_path(const Path& path, const collision::FclCollisionChecker& checker, bool exact = true);

}  // namespace autodrive::planning
