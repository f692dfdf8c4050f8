#pragma once
// The two admissible parts of the hybrid A* heuristic (private to planning).

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "autodrive/collision/distance_field.hpp"
#include "autodrive/core/pose.hpp"
#include "autodrive/map/polygon.hpp"
#include "autodrive/planning/reeds_shepp.hpp"

namespace autodrive::planning::detail {

/// The search lattice: nx x ny cells of `res` from `origin`, `bins` headings.
struct Lattice {
  Point2 origin;
  double res{0.5};
  int nx{0};
  int ny{0};
  int bins{72};

  bool operator==(const Lattice& o) const noexcept {
    return origin.x_m == o.origin.x_m && origin.y_m == o.origin.y_m && res == o.res && nx == o.nx && ny == o.ny &&
           bins == o.bins;
  }
  bool cell_of(Point2 p, int& ix, int& iy) const noexcept;
  int heading_bin(double yaw) const noexcept;
  Point2 cell_center(int ix, int iy) const noexcept {
    return {origin.x_m + (ix + 0.5) * res, origin.y_m + (iy + 0.5) * res};
  }
  std::size_t cells() const noexcept { return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny); }
};

/// Lattice cell key -> node index, open addressing; memory grows with the
/// nodes a search creates, not with the lattice (a fine TPCAP lattice has
/// millions of cells x headings).
class CellMap {
 public:
  void clear();
  int find(std::uint32_t key) const noexcept;  ///< -1 when absent
  void set(std::uint32_t key, int node);

 private:
  static constexpr std::uint32_t kEmpty = 0xffffffffu;
  std::size_t slot(std::uint32_t key) const noexcept {
    return (key * 2654435761u) & (keys_.size() - 1);  // Knuth's multiplicative hash
  }
  void grow();
  std::vector<std::uint32_t> keys_;
  std::vector<int> values_;
  std::size_t used_{0};
};

/// Reeds-Shepp distance to the goal from a pose in the goal's frame,
/// tabulated on one quadrant (the distance is symmetric under
/// (x, y, yaw) -> (x, -y, -yaw) and (-x, y, -yaw)), each entry computed by
/// OMPL when first read; beyond the table's radius the straight-line distance
/// (a lower bound: the 2D heuristic dominates there).
class ReedsSheppTable {
 public:
  ReedsSheppTable() = default;
  ReedsSheppTable(const ReedsShepp& rs, double radius_m, double spacing_m, int bins);

  /// Distance from `pose` to the goal at the origin with yaw 0.
  double distance(const Pose2& pose_in_goal_frame, const ReedsShepp& rs) const noexcept;
  double build_ms() const noexcept { return build_ms_; }  ///< its set-up (entries are filled on use)

 private:
  double radius_m_{0.0};
  double spacing_m_{1.0};
  int n_{0};
  int bins_{1};
  static constexpr float kUnset = -1.0f;
  /// Shared by planners with the same parameters (also across threads),
  /// filled on first use.
  std::shared_ptr<std::vector<std::atomic<float>>> table_;
  double build_ms_{0.0};
};

/// Length of the shortest 8-connected path of the rear axle from each lattice
/// cell to the nearest goal, through cells in which the rear axle can be
/// (its clearance can reach `axle_clearance_m`); +inf where unreachable.
struct ObstacleHeuristic {
  Lattice lattice;
  std::vector<Pose2> goals;
  std::vector<float> dist_m;
  std::vector<std::uint8_t> blocked;
  std::vector<map::Polygon> keep_out;  ///< the zones it was computed with

  /// `keep_out`: zones the body may not enter (PlanRequest::keep_out); a cell
  /// wholly inside one, deeper than the axle's clearance, cannot hold the axle.
  void compute(const Lattice& l, const std::vector<Pose2>& goals, const collision::DistanceField& field,
               double axle_clearance_m, bool bounded_world, const std::vector<map::Polygon>& keep_out = {});
  /// A lower bound of the 2D distance from p.
  double at(Point2 p) const noexcept;
  bool valid_for(const Lattice& l, const std::vector<Pose2>& g,
                 const std::vector<map::Polygon>& keep_out = {}) const noexcept;
};

}  // namespace autodrive::planning::detail
