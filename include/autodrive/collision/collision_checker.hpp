#pragma once
// "Is the van free here, and how far is the nearest obstacle?" -- the seam
// between the world and the planner, simulator and KPIs.

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "autodrive/collision/distance_field.hpp"
#include "autodrive/collision/footprint.hpp"
#include "autodrive/map/occupancy_grid.hpp"
#include "autodrive/map/polygon.hpp"

namespace autodrive::collision {

/// Interface. Implementations are safe to query from several threads at once
/// (const methods); updating the world is not concurrent with queries.
class CollisionChecker {
 public:
  virtual ~CollisionChecker() = default;
  /// True if the footprint at this rear-axle pose touches an obstacle or
  /// leaves the map.
  virtual bool in_collision(const Pose2& rear_axle) const noexcept = 0;
  /// Distance [m] from the footprint to the nearest obstacle (or the map's
  /// edge); 0 in collision.
  virtual double clearance_m(const Pose2& rear_axle) const noexcept = 0;
};

struct CollisionOptions {
  /// Target cell size of the pre-check's distance field: a grid coarser than
  /// this is resampled by an integer factor (0.5 m map -> 0.1 m field).
  double distance_field_resolution_m{0.1};
  /// The distance field's cap [m]: the pre-check needs distances up to the
  /// covering circles' radius, the planner's free runs a few metres; a cap
  /// lets a map update recompute only the field around the changed cells.
  double distance_field_max_m{5.0};
  int covering_circles{3};  ///< circles covering the footprint in the pre-check
  bool unknown_is_obstacle{true};
  double touch_tolerance_m{1e-6};  ///< shapes closer than this are in contact
  double obstacle_height_m{2.0};   ///< extrusion of 2D obstacles for FCL
  /// The exact check: false = 2D tests of the footprint grown by
  /// touch_tolerance_m (grid: the cells under it, row by row; polygons: edge
  /// crossings and containment), true = FCL's box against the octree and the
  /// extruded meshes. The same answers (tests compare them on the lot and on
  /// every TPCAP case); the 2D tests are 10-18x faster (bench_collision).
  /// clearance_m always uses FCL.
  bool exact_through_fcl{false};

  /// Throws autodrive::Error naming the field.
  void validate() const;
};

struct CollisionStats {
  std::uint64_t queries{0};
  std::uint64_t precheck_free{0};  ///< answered by the distance field alone
  std::uint64_t exact{0};          ///< went to the exact check
};

/// The footprint against the grid's obstacle cells (kept in an OctoMap
/// octree for FCL) and obstacle polygons (extruded triangle meshes for FCL):
/// a pre-check on the distance field (covering circles), then the exact
/// check, by 2D tests or by FCL (CollisionOptions::exact_through_fcl);
/// distances by FCL.
class FclCollisionChecker final : public CollisionChecker {
 public:
  /// `grid` may be empty (0 x 0) when the world is polygons only; then the
  /// map is unbounded. Throws autodrive::Error on invalid input.
  FclCollisionChecker(const Footprint& footprint, const map::OccupancyGrid& grid,
                      const std::vector<map::Polygon>& polygons, const CollisionOptions& options = {});
  ~FclCollisionChecker() override;
  FclCollisionChecker(const FclCollisionChecker&) = delete;
  FclCollisionChecker& operator=(const FclCollisionChecker&) = delete;

  bool in_collision(const Pose2& rear_axle) const noexcept override;
  double clearance_m(const Pose2& rear_axle) const noexcept override;

  /// The exact answer without the pre-check.
  bool in_collision_exact(const Pose2& rear_axle) const noexcept;
  /// True when the distance field alone proves the pose free.
  bool precheck_free(const Pose2& rear_axle) const noexcept;
  /// A lower bound of clearance_m from the distance field alone, within
  /// about two field cells of it (the footprint's outline sampled at half a
  /// field cell; a few hundred look-ups instead of an FCL distance query);
  /// at most the field's cap, 0 in contact.
  double clearance_bound_m(const Pose2& rear_axle) const noexcept;

  /// Replaces the grid (e.g. static map plus the obstacle layer's projection);
  /// only `changed` cells are updated in the octree and, within the field's
  /// cap of them, in the distance field. Same size, resolution and origin as
  /// before.
  void update_grid(const map::OccupancyGrid& grid, const std::vector<map::CellIndex>& changed);

  const Footprint& footprint() const noexcept { return footprint_; }
  const DistanceField& distance_field() const noexcept { return field_; }
  CollisionStats stats() const noexcept;

 private:
  // The 2D exact tests (CollisionOptions::exact_through_fcl false).
  bool cells_in_contact(const Pose2& rear_axle) const noexcept;
  bool polygons_in_contact(const Pose2& rear_axle) const noexcept;

  struct Impl;
  Footprint footprint_;
  CollisionOptions options_;
  map::OccupancyGrid grid_;
  std::vector<map::Polygon> polygons_;
  std::vector<map::BoundingBox> polygon_boxes_;
  DistanceField field_;
  std::vector<Circle> circles_;
  std::unique_ptr<Impl> impl_;
  mutable std::atomic<std::uint64_t> queries_{0}, precheck_free_{0}, exact_{0};
};

}  // namespace autodrive::collision
