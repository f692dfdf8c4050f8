#include "autodrive/planning/hybrid_astar.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <queue>
#include <string>

#include "autodrive/core/error.hpp"
#include "autodrive/core/validate.hpp"
#include "autodrive/map/keep_out.hpp"
#include "autodrive/planning/reeds_shepp.hpp"

#include "escape.hpp"
#include "heuristics.hpp"
#include "smoother.hpp"

namespace autodrive::planning {

using detail::Lattice;

// ---------------------------------------------------------------------------
// Configuration

void PlannerCosts::validate() const {
  require::in_range(reverse_factor, 1.0, 100.0, "costs.reverse_factor");
  require::non_negative(gear_switch_m, "costs.gear_switch_m");
  require::non_negative(steering_factor, "costs.steering_factor");
  require::non_negative(steering_change_m, "costs.steering_change_m");
  require::non_negative(clearance_factor, "costs.clearance_factor");
  require::positive(clearance_ref_m, "costs.clearance_ref_m");
}

double PlannerConfig::min_turning_radius_m() const noexcept {
  return wheelbase_m / std::tan(path_steering_rad());
}

void PlannerConfig::validate() const {
  require::positive(wheelbase_m, "wheelbase_m");
  require::in_range(max_steering_rad, 0.05, 1.2, "max_steering_rad");
  require::in_range(steering_reserve, 0.0, 0.5, "steering_reserve");
  require::non_negative(xy_resolution_m, "xy_resolution_m");
  if (xy_resolution_m > 0.0) require::in_range(xy_resolution_m, 0.05, 5.0, "xy_resolution_m");
  if (heading_bins < 8 || heading_bins > 360) {
    throw Error("heading_bins", "is " + std::to_string(heading_bins) + ", expected 8..360");
  }
  if (steering_samples < 3 || steering_samples > 15 || steering_samples % 2 == 0) {
    throw Error("steering_samples", "is " + std::to_string(steering_samples) + ", expected an odd number 3..15");
  }
  if (start_steering_samples != 0 && (start_steering_samples <= steering_samples || start_steering_samples > 15 ||
                                      (start_steering_samples - 1) % (steering_samples - 1) != 0)) {
    throw Error("start_steering_samples", "is " + std::to_string(start_steering_samples) +
                                              ", expected 0 or at most 15, more than steering_samples (" +
                                              std::to_string(steering_samples) + ") and containing its angles");
  }
  require::non_negative(start_fine_radius_m, "start_fine_radius_m");
  require::non_negative(step_length_m, "step_length_m");
  require::in_range(path_spacing_m, 0.01, 0.2, "path_spacing_m");
  costs.validate();
  require::in_range(heuristic_weight, 1.0, 10.0, "heuristic_weight");
  require::positive(shot_distance_m, "shot_distance_m");
  require::non_negative(rs_table_radius_m, "rs_table_radius_m");
  require::non_negative(free_space_margin_m, "free_space_margin_m");
  require::in_range(smooth_waypoint_spacing_m, 0.2, 20.0, "smooth_waypoint_spacing_m");
  require::in_range(escape_trigger_m, 0.0, 10.0, "escape_trigger_m");
  require::positive(max_time_ms, "max_time_ms");
  if (max_expansions < 1) throw Error("max_expansions", "must be at least 1");
}

const char* to_string(PlanStatus s) noexcept {
  switch (s) {
    case PlanStatus::kSolved:
      return "solved";
    case PlanStatus::kNoPath:
      return "no_path";
    case PlanStatus::kTimeout:
      return "timeout";
    case PlanStatus::kCancelled:
      return "cancelled";
    case PlanStatus::kInvalidStart:
      return "invalid_start";
    case PlanStatus::kInvalidGoal:
      return "invalid_goal";
  }
  return "unknown";
}

// ---------------------------------------------------------------------------
// The search

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

std::string pose_text(const Pose2& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.3f, %.3f, %.3f rad)", p.x_m, p.y_m, p.yaw_rad);
  return buf;
}

struct Node {
  Pose2 pose;
  double g{0.0};
  double f{0.0};
  int parent{-1};
  std::uint32_t cell{0};
  std::int8_t steer{-1};  ///< index into the steering samples; -1 at the start
  std::int8_t dir{0};     ///< +1 forward, -1 reverse, 0 at the start
  bool closed{false};
};

struct HeapItem {
  double f;
  double h;  ///< ties broken towards the goal
  int node;
  bool operator>(const HeapItem& o) const noexcept { return f > o.f || (f == o.f && h > o.h); }
};

// A pose with its heading's cosine and sine: body points without trigonometry.
struct Frame {
  double x, y, c, s;
  explicit Frame(const Pose2& p) noexcept : x(p.x_m), y(p.y_m), c(std::cos(p.yaw_rad)), s(std::sin(p.yaw_rad)) {}
  Frame(double x_m, double y_m, double cos_yaw, double sin_yaw) noexcept : x(x_m), y(y_m), c(cos_yaw), s(sin_yaw) {}
  Point2 apply(Point2 b) const noexcept { return {x + c * b.x_m - s * b.y_m, y + s * b.x_m + c * b.y_m}; }
};

// The poses along an arc from one start (drive_arc's, without recomputing
// the start's heading), each with its frame.
class ArcFrom {
 public:
  ArcFrom(const Pose2& from, double k) noexcept
      : from_(from), k_(k), c0_(std::cos(from.yaw_rad)), s0_(std::sin(from.yaw_rad)) {}
  Pose2 at(double signed_length_m, Frame& f) const noexcept {
    const double s = signed_length_m, dyaw = k_ * s;
    const double sd = std::sin(dyaw), cd = std::cos(dyaw);
    double fx = s, fy = 0.0;  // displacement in the start frame
    if (std::abs(dyaw) > 1e-9) {
      fx = sd / k_;
      fy = (1.0 - cd) / k_;
    } else {
      fy = 0.5 * k_ * s * s;
    }
    const Pose2 p{from_.x_m + c0_ * fx - s0_ * fy, from_.y_m + s0_ * fx + c0_ * fy, wrap_angle(from_.yaw_rad + dyaw)};
    f = Frame(p.x_m, p.y_m, c0_ * cd - s0_ * sd, s0_ * cd + c0_ * sd);
    return p;
  }

 private:
  Pose2 from_;
  double k_, c0_, s0_;
};

// Convex zones bucketed on a 4 m grid (the zones whose bounding box may meet
// a box: the body's overlap test), their edges' outward normals, and a
// raster of a lower bound of the distance to the nearest zone (the covering
// circles' clearance in the search's inner loop: one look-up per circle).
class ZoneIndex {
 public:
  /// `reach_m`: distances are resolved up to this (0: no raster); the raster's cells are `cell_m`.
  void assign(const std::vector<map::Polygon>& zones, double reach_m, double cell_m) {
    if (zones == zones_ && reach_m == reach_m_ && cell_m == cell_m_) return;
    zones_ = zones;
    reach_m_ = reach_m;
    cell_m_ = cell_m;
    boxes_.clear();
    buckets_.clear();
    edges_.clear();
    first_edge_.assign(1, 0);
    field_.clear();
    nx_ = ny_ = fx_ = fy_ = 0;
    if (zones_.empty()) return;
    map::BoundingBox all = zones_.front().bounds();
    for (const map::Polygon& z : zones_) {
      boxes_.push_back(z.bounds());
      all.min = {std::min(all.min.x_m, boxes_.back().min.x_m), std::min(all.min.y_m, boxes_.back().min.y_m)};
      all.max = {std::max(all.max.x_m, boxes_.back().max.x_m), std::max(all.max.y_m, boxes_.back().max.y_m)};
      add_edges(z);
    }
    origin_ = all.min;
    nx_ = static_cast<int>((all.max.x_m - all.min.x_m) / kBucketM) + 1;
    ny_ = static_cast<int>((all.max.y_m - all.min.y_m) / kBucketM) + 1;
    buckets_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), {});
    for (std::size_t i = 0; i < zones_.size(); ++i) {
      const Range r = range(boxes_[i]);
      for (int y = r.y0; y <= r.y1; ++y) {
        for (int x = r.x0; x <= r.x1; ++x) buckets_[index(x, y)].push_back(static_cast<int>(i));
      }
    }
    if (reach_m_ > 0.0) rasterise(all);
  }
  bool empty() const noexcept { return zones_.empty(); }
  const std::vector<map::Polygon>& zones() const noexcept { return zones_; }
  /// Calls f(zone, its bounding box) for the zones bucketed where `box` is
  /// (a zone may come more than once) until f returns true.
  template <typename F>
  void near(const map::BoundingBox& box, F&& f) const {
    const Range r = range(box);
    for (int y = r.y0; y <= r.y1; ++y) {
      for (int x = r.x0; x <= r.x1; ++x) {
        for (const int zi : buckets_[index(x, y)]) {
          if (f(zones_[static_cast<std::size_t>(zi)], boxes_[static_cast<std::size_t>(zi)])) return;
        }
      }
    }
  }
  /// A lower bound of the distance from `p` to the nearest zone, at most the reach.
  double distance_lower_bound(Point2 p) const noexcept {
    const double fx = (p.x_m - field_origin_.x_m) / cell_m_, fy = (p.y_m - field_origin_.y_m) / cell_m_;
    if (!(fx >= 0.0 && fy >= 0.0 && fx < fx_ && fy < fy_)) return reach_m_;  // no zone within the reach
    return field_[static_cast<std::size_t>(fy) * static_cast<std::size_t>(fx_) + static_cast<std::size_t>(fx)];
  }

 private:
  static constexpr double kBucketM = 4.0;
  struct Edge {
    double nx, ny, offset;  ///< outward unit normal; the zone is where nx x + ny y <= offset
  };
  void add_edges(const map::Polygon& z) {
    const auto& v = z.vertices;
    const double orient = z.signed_area() >= 0.0 ? 1.0 : -1.0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Point2 a = v[i], b = v[(i + 1) % v.size()];
      const double len = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
      if (len <= 0.0) continue;
      const double nx = orient * (b.y_m - a.y_m) / len, ny = -orient * (b.x_m - a.x_m) / len;
      edges_.push_back({nx, ny, nx * a.x_m + ny * a.y_m});
    }
    first_edge_.push_back(edges_.size());
  }
  // The largest distance of `p` outside one of zone i's edge lines: a lower
  // bound of its distance to the (convex) zone, 0 inside.
  double outside(std::size_t i, Point2 p) const noexcept {
    double d = 0.0;
    for (std::size_t e = first_edge_[i]; e < first_edge_[i + 1]; ++e) {
      d = std::max(d, edges_[e].nx * p.x_m + edges_[e].ny * p.y_m - edges_[e].offset);
    }
    return d;
  }
  // Each cell holds the bound at its centre less half its diagonal (any
  // point of the cell is no farther from the centre), clamped to [0, reach].
  void rasterise(const map::BoundingBox& all) {
    const double half_diagonal = cell_m_ * std::sqrt(0.5);
    field_origin_ = {all.min.x_m - reach_m_ - cell_m_, all.min.y_m - reach_m_ - cell_m_};
    fx_ = static_cast<int>(std::ceil((all.max.x_m + reach_m_ + cell_m_ - field_origin_.x_m) / cell_m_));
    fy_ = static_cast<int>(std::ceil((all.max.y_m + reach_m_ + cell_m_ - field_origin_.y_m) / cell_m_));
    field_.assign(static_cast<std::size_t>(fx_) * static_cast<std::size_t>(fy_), static_cast<float>(reach_m_));
    const double grow = reach_m_ + half_diagonal;
    for (std::size_t i = 0; i < zones_.size(); ++i) {
      const map::BoundingBox& b = boxes_[i];
      const int x0 = std::max(0, static_cast<int>(std::floor((b.min.x_m - grow - field_origin_.x_m) / cell_m_)));
      const int y0 = std::max(0, static_cast<int>(std::floor((b.min.y_m - grow - field_origin_.y_m) / cell_m_)));
      const int x1 = std::min(fx_ - 1, static_cast<int>(std::floor((b.max.x_m + grow - field_origin_.x_m) / cell_m_)));
      const int y1 = std::min(fy_ - 1, static_cast<int>(std::floor((b.max.y_m + grow - field_origin_.y_m) / cell_m_)));
      for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
          const Point2 c{field_origin_.x_m + (x + 0.5) * cell_m_, field_origin_.y_m + (y + 0.5) * cell_m_};
          // Less a micrometre: a float of the bound stays one.
          const float d = static_cast<float>(std::max(0.0, outside(i, c) - half_diagonal - 1e-6));
          float& cell =
              field_[static_cast<std::size_t>(y) * static_cast<std::size_t>(fx_) + static_cast<std::size_t>(x)];
          cell = std::min(cell, d);
        }
      }
    }
  }
  int bucket(double v, double origin, int n) const noexcept {
    return std::clamp(static_cast<int>(std::floor((v - origin) / kBucketM)), 0, n - 1);
  }
  struct Range {
    int x0, x1, y0, y1;
  };
  Range range(const map::BoundingBox& box) const noexcept {  // the buckets `box` meets, clamped to the grid
    return {bucket(box.min.x_m, origin_.x_m, nx_), bucket(box.max.x_m, origin_.x_m, nx_),
            bucket(box.min.y_m, origin_.y_m, ny_), bucket(box.max.y_m, origin_.y_m, ny_)};
  }
  std::size_t index(int x, int y) const noexcept { return static_cast<std::size_t>(y) * nx_ + x; }
  std::vector<map::Polygon> zones_;
  std::vector<map::BoundingBox> boxes_;
  std::vector<Edge> edges_;
  std::vector<std::size_t> first_edge_{0};  ///< zone i's edges: [first_edge_[i], first_edge_[i + 1])
  Point2 origin_{};
  int nx_{0}, ny_{0};
  std::vector<std::vector<int>> buckets_;
  double reach_m_{0.0};
  double cell_m_{0.25};
  Point2 field_origin_{};
  int fx_{0}, fy_{0};
  std::vector<float> field_;
};

}  // namespace

struct HybridAStar::Impl {
  Impl(const PlannerConfig& c, const collision::Footprint& fp, const map::OccupancyGrid& g,
       const std::vector<map::Polygon>& polys, const collision::CollisionOptions& co)
      : config(c), checker(fp, g, polys, co), grid(g), polygons(polys), rs(c.min_turning_radius_m()) {
    bounded = grid.width() > 0;
    res = config.xy_resolution_m > 0.0 ? config.xy_resolution_m : (bounded ? grid.resolution_m() : 0.25);
    step = config.step_length_m > 0.0 ? config.step_length_m : std::sqrt(2.0) * res;
    substeps = static_cast<int>(std::ceil(step / config.path_spacing_m - 1e-9));
    kappa_max = std::tan(config.path_steering_rad()) / config.wheelbase_m;
    // The finer set near the start holds the coarse one: every stride-th angle.
    const int samples = config.start_steering_samples > 0 ? config.start_steering_samples : config.steering_samples;
    const int stride = (samples - 1) / (config.steering_samples - 1);
    for (int j = 0; j < samples; ++j) {
      kappas.push_back(kappa_max * (2.0 * j / (samples - 1) - 1.0));
      kappa_coarse.push_back(j % stride == 0);
    }
    // The rear axle's clearance inside its own footprint: obstacles can come no nearer.
    axle_clearance = std::min(fp.half_width_m(), fp.rear_overhang_m + fp.margin_m);
    if (bounded) lattice_for_grid();
    if (config.rs_table_radius_m > 0.0) {
      rs_table = detail::ReedsSheppTable(rs, config.rs_table_radius_m, std::max(res, 0.5), config.heading_bins);
    }
    circles = fp.covering_circles(co.covering_circles);
    if (circles.size() > kMaxCircles) throw Error("collision.covering_circles", "more than 20");
    for (const collision::Circle& circle : circles) {
      circle_arm.push_back(std::hypot(circle.center.x_m, circle.center.y_m));
      circle_radius = std::max(circle_radius, circle.radius_m);
    }
    collision::Footprint bare = fp;
    bare.margin_m = 0.0;
    const map::Polygon outline = bare.polygon(Pose2{});
    for (std::size_t i = 0; i < 4; ++i) body_corners[i] = outline.vertices[i];
  }

  PlannerConfig config;
  collision::FclCollisionChecker checker;
  map::OccupancyGrid grid;
  std::vector<map::Polygon> polygons;
  ReedsShepp rs;
  bool bounded{false};
  double res{0.5};
  double step{0.7};
  int substeps{4};
  double kappa_max{0.2};
  std::vector<double> kappas;
  std::vector<bool> kappa_coarse;  ///< kappas[j] is one of steering_samples (else only near the start)
  double axle_clearance{0.9};
  std::vector<collision::Circle> circles;
  std::vector<double> circle_arm;  ///< each circle's centre's distance from the rear axle
  double circle_radius{0.0};       ///< the largest radius
  Lattice lattice;
  detail::ReedsSheppTable rs_table;
  /// The 2D heuristics of the last two distinct goals and zones: a planner
  /// asked alternately with and without zones (a query kept out of the
  /// spaces, then the same query through them) keeps both.
  std::array<detail::ObstacleHeuristic, 2> h2d_kept;
  std::size_t h2d_in_use{0};
  bool h2d_stale{false};
  const detail::ObstacleHeuristic& h2d() const noexcept { return h2d_kept[h2d_in_use]; }

  // Per-query scratch, kept between queries to avoid reallocation.
  detail::CellMap cell_node;
  std::vector<Node> nodes;

  // The query's keep-out zones (PlanRequest::keep_out); zone_cost 0: forbidden.
  std::array<Point2, 4> body_corners{};  ///< the bare body in the rear axle's frame
  ZoneIndex zones;
  double zone_cost{0.0};
  static constexpr double kZoneCellM = 0.25;  ///< the zone raster's cells

  /// True when the bare body at `f` enters a keep-out zone.
  bool in_zone(const Frame& f) const noexcept {
    if (zones.empty()) return false;
    std::array<Point2, 4> c;
    map::BoundingBox box{{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()},
                         {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}};
    for (std::size_t i = 0; i < 4; ++i) {
      c[i] = f.apply(body_corners[i]);
      box.min = {std::min(box.min.x_m, c[i].x_m), std::min(box.min.y_m, c[i].y_m)};
      box.max = {std::max(box.max.x_m, c[i].x_m), std::max(box.max.y_m, c[i].y_m)};
    }
    bool hit = false;
    zones.near(box, [&](const map::Polygon& z, const map::BoundingBox& b) {
      if (b.min.x_m >= box.max.x_m || b.max.x_m <= box.min.x_m || b.min.y_m >= box.max.y_m || b.max.y_m <= box.min.y_m)
        return false;
      hit = map::convex_overlap(c.data(), c.size(), z.vertices.data(), z.vertices.size());
      return hit;
    });
    return hit;
  }
  bool in_zone(const Pose2& p) const noexcept { return !zones.empty() && in_zone(Frame(p)); }
  /// Forbidden zones: the motion checks keep the body out of them.
  bool hard_zones() const noexcept { return zone_cost <= 0.0 && !zones.empty(); }

  static constexpr std::size_t kMaxCircles = 20;  ///< CollisionOptions::covering_circles at most
  /// Each covering circle's clearance at a pose (lower bounds): to the
  /// obstacles (the distance field) and, with forbidden zones, to the zones
  /// (at most the zone raster's reach less its radius).
  struct Clearances {
    std::array<double, kMaxCircles> obstacle{};
    std::array<double, kMaxCircles> zone{};
  };
  Clearances clearances(const Frame& f) const noexcept {
    Clearances c;
    const bool hard = hard_zones();
    for (std::size_t i = 0; i < circles.size(); ++i) {
      const Point2 q = f.apply(circles[i].center);
      c.obstacle[i] = checker.distance_field().lower_bound_m(q) - circles[i].radius_m;
      c.zone[i] = hard ? zones.distance_lower_bound(q) - circles[i].radius_m : std::numeric_limits<double>::infinity();
    }
    return c;
  }
  /// How far the axle can drive with curvature k before a circle with these
  /// clearances can reach what they measure: a body point at distance b from
  /// the axle moves at most (1 + |k| b) per metre.
  double run(const std::array<double, kMaxCircles>& clearance, double k) const noexcept {
    double r = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < circles.size(); ++i) r = std::min(r, clearance[i] / circle_speed(i, k));
    return r;
  }
  /// The zones' run alone (run() of the zone clearances, without the distance field).
  double zone_run(const Frame& f, double k) const noexcept {
    double r = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < circles.size(); ++i) {
      const double c = zones.distance_lower_bound(f.apply(circles[i].center)) - circles[i].radius_m;
      r = std::min(r, c / circle_speed(i, k));
    }
    return r;
  }
  /// The obstacles' run alone.
  double obstacle_run(const Frame& f, double k) const noexcept {
    double r = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < circles.size(); ++i) {
      const double c = checker.distance_field().lower_bound_m(f.apply(circles[i].center)) - circles[i].radius_m;
      r = std::min(r, c / circle_speed(i, k));
    }
    return r;
  }

  /// Forbidden: a zone is as an obstacle.
  bool zone_blocks(const Pose2& p) const noexcept { return zone_cost <= 0.0 && in_zone(p); }

  void lattice_for_grid() {
    lattice.origin = grid.origin();
    lattice.res = res;
    lattice.nx = static_cast<int>(std::ceil(grid.width_m() / res - 1e-9));
    lattice.ny = static_cast<int>(std::ceil(grid.height_m() / res - 1e-9));
    lattice.bins = config.heading_bins;
  }

  void lattice_for_query(const Pose2& start, const std::vector<Pose2>& goals) {
    double x0 = start.x_m, y0 = start.y_m, x1 = start.x_m, y1 = start.y_m;
    auto grow = [&](Point2 p) {
      x0 = std::min(x0, p.x_m);
      y0 = std::min(y0, p.y_m);
      x1 = std::max(x1, p.x_m);
      y1 = std::max(y1, p.y_m);
    };
    for (const Pose2& g : goals) grow(g.position());
    for (const auto& poly : polygons) {
      for (const Point2& v : poly.vertices) grow(v);
    }
    const double m = config.free_space_margin_m;
    // Snap the origin to the cell size so that nearby queries share a lattice.
    lattice.origin = {std::floor((x0 - m) / res) * res, std::floor((y0 - m) / res) * res};
    lattice.res = res;
    lattice.nx = static_cast<int>(std::ceil((x1 + m - lattice.origin.x_m) / res));
    lattice.ny = static_cast<int>(std::ceil((y1 + m - lattice.origin.y_m) / res));
    lattice.bins = config.heading_bins;
  }

  bool in_lattice(const Pose2& p) const noexcept {
    int ix = 0, iy = 0;
    return lattice.cell_of(p.position(), ix, iy);
  }

  std::uint32_t cell_key(const Pose2& p) const noexcept {
    int ix = 0, iy = 0;
    lattice.cell_of(p.position(), ix, iy);
    return (static_cast<std::uint32_t>(iy) * static_cast<std::uint32_t>(lattice.nx) + static_cast<std::uint32_t>(ix)) *
               static_cast<std::uint32_t>(lattice.bins) +
           static_cast<std::uint32_t>(lattice.heading_bin(p.yaw_rad));
  }

  /// Problems with a pose as a start or goal; empty when it is usable.
  std::string pose_problem(const Pose2& p) const {
    if (!p.is_finite()) return "pose " + pose_text(p) + " is not finite";
    if (!in_lattice(p)) return "pose " + pose_text(p) + " is outside the map";
    if (checker.in_collision(p)) return "the footprint at " + pose_text(p) + " collides with an obstacle";
    if (zone_blocks(p)) return "the van's body at " + pose_text(p) + " is in a keep-out zone";
    return {};
  }

  /// The covering circles' clearance on the distance field (a lower bound of the body's).
  double body_clearance(const Pose2& p) const noexcept {
    const Frame f(p);
    double c = std::numeric_limits<double>::infinity();
    for (const auto& circle : circles) {
      c = std::min(c, checker.distance_field().distance_m(f.apply(circle.center)) - circle.radius_m);
    }
    return c;
  }

  double clearance_cost(const Pose2& p) const noexcept {
    if (config.costs.clearance_factor <= 0.0) return 0.0;
    const double c = body_clearance(p);
    const double ref = config.costs.clearance_ref_m;
    return config.costs.clearance_factor * std::max(0.0, (ref - c) / ref);
  }

  /// Cost of driving `len` (> 0) with steering curvature k in direction dir
  /// after a motion with (prev_k, prev_dir); prev_dir 0 at the start.
  double motion_cost(double len, double k, int dir, double prev_k, int prev_dir) const noexcept {
    const PlannerCosts& c = config.costs;
    double cost = len * (1.0 + c.steering_factor * std::abs(k) / kappa_max);
    if (dir < 0) cost *= c.reverse_factor;
    if (prev_dir != 0) {
      if (prev_dir != dir) cost += c.gear_switch_m;
      cost += c.steering_change_m * std::abs(k - prev_k) / (2.0 * kappa_max);
    }
    return cost;
  }

  /// goal_extra: the cost of a goal's tail (0 for a goal itself, the moves
  /// back into the slot for a staging pose).
  double heuristic(const Pose2& p, const std::vector<Pose2>& goals,
                   const std::vector<double>& goal_extra) const noexcept {
    double h_rs = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < goals.size(); ++i) {
      h_rs = std::min(h_rs, rs_table.distance(goals[i].relative(p), rs) + goal_extra[i]);
    }
    return config.heuristic_weight * std::max(h_rs, h2d().at(p.position()));
  }

  /// The goals the search aims at: the request's (those usable), or poses
  /// from which a tail of arcs leads into one of them.
  struct Targets {
    std::vector<Pose2> poses;
    std::vector<int> ids;                        ///< index into the request's goals
    std::vector<double> extra;                   ///< cost of the tail
    std::vector<std::vector<ArcSegment>> tails;  ///< arcs from the pose into the goal
    void add(const Pose2& p, int id, std::vector<ArcSegment> tail, double cost) {
      poses.push_back(p);
      ids.push_back(id);
      extra.push_back(cost);
      tails.push_back(std::move(tail));
    }
  };

  detail::EscapeLimits escape_limits() const {
    detail::EscapeLimits lim;
    lim.max_curvature_1pm = kappa_max;
    lim.trigger_m = config.escape_trigger_m;
    lim.sample_spacing_m = config.path_spacing_m;
    lim.in_collision = [this](const Pose2& q) { return !in_lattice(q) || checker.in_collision(q) || zone_blocks(q); };
    lim.clearance_m = [this](const Pose2& q) { return body_clearance(q); };
    lim.free_run = [this](const Pose2& q, double k) { return std::max(0.0, free_run(q, k)); };
    return lim;
  }

  /// Cost of driving `arcs` after a motion with (prev_k, prev_dir), plus
  /// `clearance_per_m` for every metre (a shot's clearance cost at its start).
  double arcs_cost(const std::vector<ArcSegment>& arcs, double prev_k, int prev_dir,
                   double clearance_per_m) const noexcept {
    double cost = 0.0;
    for (const ArcSegment& a : arcs) {
      const int dir = a.length_m < 0.0 ? -1 : 1;
      cost += motion_cost(std::abs(a.length_m), a.steering_curvature_1pm, dir, prev_k, prev_dir) +
              clearance_per_m * std::abs(a.length_m);
      prev_k = a.steering_curvature_1pm;
      prev_dir = dir;
    }
    return cost;
  }
  double tail_cost(const std::vector<ArcSegment>& tail) const noexcept { return arcs_cost(tail, 0.0, 0, 0.0); }

  /// PlanRequest::final_straight_m: each goal with room for at least half the
  /// straight ahead of or behind it becomes the poses that far out (up to
  /// the full length), with the straight move back in as their tail.
  Targets straight_approaches(const Targets& in, double length_m) const {
    const detail::EscapeLimits lim = escape_limits();
    Targets out;
    for (std::size_t i = 0; i < in.poses.size(); ++i) {
      const std::size_t before = out.poses.size();
      for (int dir : {1, -1}) {
        const double len = detail::free_length(in.poses[i], 0.0, dir, length_m, lim);
        if (len < 0.5 * length_m) continue;
        std::vector<ArcSegment> tail{{0.0, -dir * len}};
        const double cost = tail_cost(tail);
        out.add(drive_arc(in.poses[i], 0.0, dir * len), in.ids[i], std::move(tail), cost);
      }
      if (out.poses.size() == before) out.add(in.poses[i], in.ids[i], in.tails[i], in.extra[i]);
    }
    return out;
  }

  /// Staging poses of the hemmed-in goals with their tails (see
  /// PlannerConfig::escape_trigger_m), added to the targets.
  void add_escapes(Targets& t) const {
    if (config.escape_trigger_m <= 0.0) return;
    const detail::EscapeLimits lim = escape_limits();
    const std::size_t n = t.poses.size();
    for (std::size_t i = 0; i < n; ++i) {
      if (!t.tails[i].empty()) continue;  // a staging already
      for (detail::Staging& st : detail::goal_escapes(t.poses[i], lim)) {
        const double cost = tail_cost(st.to_goal);
        t.add(st.pose, t.ids[i], std::move(st.to_goal), cost);
      }
    }
  }

  /// How far [m] the rear axle can drive from `p` with steering curvature k
  /// before any covering circle of the footprint can reach an obstacle: a body
  /// point at distance b from the axle moves at most (1 + |k| b) per metre.
  /// Not positive when the pre-check cannot prove p free.
  double free_run(const Pose2& p, double k) const noexcept { return obstacle_run(Frame(p), k); }
  double circle_speed(std::size_t i, double k) const noexcept { return 1.0 + std::abs(k) * circle_arm[i]; }

  /// True when the body enters a zone somewhere on the arc from `p` (sampled at the path spacing).
  bool arc_in_zone(const Pose2& p, double k, double length_m) const noexcept {
    const int n = samples_for(length_m);
    for (int i = 1; i <= n; ++i) {
      if (in_zone(drive_arc(p, k, length_m * i / n))) return true;
    }
    return false;
  }

  int samples_for(double length_m) const noexcept {
    return std::max(1, static_cast<int>(std::ceil(std::abs(length_m) / config.path_spacing_m - 1e-9)));
  }

  /// True if every pose at length * i / n (i = 1..n) along the arc from
  /// `from` (whose clearances are `at_from`) is collision-free and, with
  /// forbidden zones, keeps the body out of them. Poses are proven free in
  /// runs by the distance field and the zone raster, and checked exactly
  /// only near obstacles and zones.
  bool motion_free(const Pose2& from, const Clearances& at_from, double k, double length_m, int n,
                   std::int64_t& checks) const noexcept {
    const double total = std::abs(length_m), sign = length_m < 0.0 ? -1.0 : 1.0;
    double proven = run(at_from.obstacle, k);  // `from` itself is known to be free
    double zone_proven = hard_zones() ? run(at_from.zone, k) : std::numeric_limits<double>::infinity();
    const ArcFrom arc(from, k);
    for (int i = 1; i <= n; ++i) {
      const double s = total * i / n;
      if (s <= proven && s <= zone_proven) continue;
      Frame f(0.0, 0.0, 1.0, 0.0);
      const Pose2 q = arc.at(sign * s, f);
      if (s > zone_proven) {
        const double r = zone_run(f, k);
        if (r > 0.0) {
          zone_proven = s + r;
        } else {
          if (in_zone(f)) return false;
          zone_proven = s;
        }
      }
      if (s <= proven) continue;
      const double r = obstacle_run(f, k);
      if (r > 0.0) {
        proven = s + r;
        continue;
      }
      ++checks;
      if (checker.in_collision_exact(q)) return false;
      proven = s;
    }
    return true;
  }

  /// The shot from `from` to `goal`: its arcs and the cost after (prev_k, prev_dir);
  /// false if any sampled pose collides.
  bool shot(const Pose2& from, const Pose2& goal, double prev_k, int prev_dir, std::vector<ArcSegment>& arcs,
            double& cost, std::int64_t& checks) const {
    arcs = rs.path(from, goal);
    cost = arcs_cost(arcs, prev_k, prev_dir, clearance_cost(from));
    Pose2 p = from;
    for (const ArcSegment& a : arcs) {
      if (!motion_free(p, clearances(Frame(p)), a.steering_curvature_1pm, a.length_m, samples_for(a.length_m), checks))
        return false;
      // A shot ends the search as soon as it is free, whatever it costs: at a
      // cost, only the search's own motions may cross a zone (and pay).
      if (zone_cost > 0.0 && arc_in_zone(p, a.steering_curvature_1pm, a.length_m)) return false;
      p = drive_arc(p, a.steering_curvature_1pm, a.length_m);
    }
    return true;
  }

  PlanResult plan(const PlanRequest& req);
  Path reconstruct(int last, const Pose2& shot_from, const std::vector<ArcSegment>& shot_arcs) const;
};

PlanResult HybridAStar::Impl::plan(const PlanRequest& req) {
  const auto t0 = Clock::now();
  PlanResult out;
  auto finish = [&](PlanStatus s, std::string msg) {
    out.status = s;
    out.message = std::move(msg);
    out.stats.time_ms = ms_since(t0);
    return out;
  };

  if (req.goals.empty()) return finish(PlanStatus::kInvalidGoal, "no goal given");
  for (std::size_t i = 0; i < req.keep_out.size(); ++i) {
    if (req.keep_out[i].vertices.size() < 3 || !req.keep_out[i].is_convex()) {
      return finish(PlanStatus::kInvalidGoal, "keep_out[" + std::to_string(i) + "] is not a convex polygon");
    }
  }
  if (!(req.keep_out_cost_per_m >= 0.0) || !std::isfinite(req.keep_out_cost_per_m)) {
    return finish(PlanStatus::kInvalidGoal, "keep_out_cost_per_m must be finite and >= 0");
  }
  zone_cost = req.keep_out_cost_per_m;
  // The raster resolves the distances a motion primitive's runs need.
  zones.assign(req.keep_out, zone_cost > 0.0 ? 0.0 : 2.0 * step + circle_radius, kZoneCellM);
  if (!bounded) lattice_for_query(req.start, req.goals);
  if (const std::string p = pose_problem(req.start); !p.empty()) {
    return finish(PlanStatus::kInvalidStart, "start: " + p);
  }
  Targets targets;
  std::string goal_problems;
  for (std::size_t i = 0; i < req.goals.size(); ++i) {
    const std::string p = pose_problem(req.goals[i]);
    if (p.empty()) {
      targets.add(req.goals[i], static_cast<int>(i), {}, 0.0);
    } else {
      goal_problems += (goal_problems.empty() ? "" : "; ") + std::string("goal ") + std::to_string(i) + ": " + p;
    }
  }
  if (targets.poses.empty()) return finish(PlanStatus::kInvalidGoal, goal_problems);
  if (req.final_straight_m > 0.0) targets = straight_approaches(targets, req.final_straight_m);
  add_escapes(targets);
  const std::vector<Pose2>& goals = targets.poses;
  const std::vector<double>& goal_extra = targets.extra;

  if (static_cast<double>(lattice.cells()) * lattice.bins >= 4.0e9) {
    return finish(PlanStatus::kInvalidStart, "the search lattice (" + std::to_string(lattice.nx) + " x " +
                                                 std::to_string(lattice.ny) + " cells x " +
                                                 std::to_string(lattice.bins) +
                                                 " headings) is too large; use a coarser xy_resolution_m");
  }

  // 2D heuristic, on cells of at least 0.5 m (it only guides the search):
  // reused for the same goals and zones unless the map lost obstacles.
  Lattice coarse = lattice;
  coarse.res = std::max(lattice.res, 0.5);
  coarse.nx = static_cast<int>(std::ceil(lattice.nx * lattice.res / coarse.res));
  coarse.ny = static_cast<int>(std::ceil(lattice.ny * lattice.res / coarse.res));
  coarse.bins = 1;
  // Forbidden zones block the heuristic's cells; zones at a cost do not (a lower bound).
  static const std::vector<map::Polygon> kNoZones;
  const std::vector<map::Polygon>& h_zones = zone_cost > 0.0 ? kNoZones : zones.zones();
  std::size_t slot = h2d_kept.size();
  for (std::size_t i = 0; i < h2d_kept.size() && !h2d_stale; ++i) {
    if (h2d_kept[i].valid_for(coarse, goals, h_zones)) slot = i;
  }
  if (slot < h2d_kept.size()) {
    out.stats.heuristic_reused = true;
  } else {
    const auto th = Clock::now();
    slot = 1 - h2d_in_use;  // the older one goes
    if (h2d_stale) h2d_kept[h2d_in_use] = {};
    h2d_kept[slot].compute(coarse, goals, checker.distance_field(), axle_clearance, bounded, h_zones);
    h2d_stale = false;
    out.stats.heuristic_time_ms = ms_since(th);
  }
  h2d_in_use = slot;
  if (!std::isfinite(h2d().at(req.start.position()))) {
    return finish(PlanStatus::kNoPath, "no corridor wide enough for the van connects the start to " +
                                           std::string(goals.size() == 1 ? "the goal" : "any goal") +
                                           (goal_problems.empty() ? "" : " (" + goal_problems + ")"));
  }

  cell_node.clear();
  nodes.clear();
  auto node_at = [&](std::uint32_t key) { return cell_node.find(key); };
  auto set_node = [&](std::uint32_t key, int idx) { cell_node.set(key, idx); };

  std::priority_queue<HeapItem, std::vector<HeapItem>, std::greater<>> open;
  {
    Node s;
    s.pose = req.start;
    s.cell = cell_key(req.start);
    if (req.moving) s.dir = static_cast<std::int8_t>(direction_sign(*req.moving));
    const double h = heuristic(req.start, goals, goal_extra);
    s.f = h;
    nodes.push_back(s);
    set_node(s.cell, 0);
    open.push({s.f, h, 0});
  }

  const double budget_ms = req.max_time_ms >= 0.0 ? req.max_time_ms : config.max_time_ms;
  const int dirs = config.allow_reverse ? 2 : 1;
  std::int64_t since_shot = std::numeric_limits<std::int32_t>::max();
  std::vector<ArcSegment> arcs;

  while (!open.empty()) {
    const HeapItem top = open.top();
    open.pop();
    Node& cur_ref = nodes[static_cast<std::size_t>(top.node)];
    if (cur_ref.closed || top.f != cur_ref.f || node_at(cur_ref.cell) != top.node) continue;
    cur_ref.closed = true;
    const Node cur = cur_ref;  // nodes may reallocate below
    ++out.stats.expansions;

    if ((out.stats.expansions & 31) == 0) {
      if (req.cancel && req.cancel()) return finish(PlanStatus::kCancelled, "cancelled by the caller");
      if (ms_since(t0) > budget_ms) {
        char msg[80];
        std::snprintf(msg, sizeof msg, "no path within the time budget of %.0f ms", budget_ms);
        return finish(PlanStatus::kTimeout, msg);
      }
    }
    if (out.stats.expansions > config.max_expansions) {
      return finish(PlanStatus::kTimeout, "no path within " + std::to_string(config.max_expansions) + " expansions");
    }

    // Analytic expansion, more often near the goal.
    const double h_cur = top.h / config.heuristic_weight;
    const std::int64_t interval = 1 + static_cast<std::int64_t>(h_cur / config.shot_distance_m);
    if (++since_shot >= interval) {
      since_shot = 0;
      const double prev_k = cur.steer >= 0 ? kappas[static_cast<std::size_t>(cur.steer)] : 0.0;
      // Goals in order of their Reeds-Shepp distance (one goal needs no order).
      std::vector<std::pair<double, int>> order;
      for (std::size_t i = 0; i < goals.size(); ++i) {
        order.emplace_back(goals.size() > 1 ? rs.distance(cur.pose, goals[i]) + goal_extra[i] : 0.0, int(i));
      }
      std::sort(order.begin(), order.end());
      for (const auto& [d, gi] : order) {
        ++out.stats.shots_tried;
        double cost = 0.0;
        if (shot(cur.pose, goals[static_cast<std::size_t>(gi)], prev_k, cur.dir, arcs, cost,
                 out.stats.collision_checks)) {
          const auto& tail = targets.tails[static_cast<std::size_t>(gi)];
          arcs.insert(arcs.end(), tail.begin(), tail.end());
          cost += goal_extra[static_cast<std::size_t>(gi)];
          out.raw_path = reconstruct(top.node, cur.pose, arcs);
          out.path = out.raw_path;
          out.stats.segments = static_cast<int>(out.path.cusp_count()) + 1;
          if (config.smooth) {
            detail::SmoothingLimits lim;
            lim.max_curvature_1pm = kappa_max;
            lim.spacing_m = config.path_spacing_m;
            lim.waypoint_spacings_m = {config.smooth_waypoint_spacing_m, 0.5 * config.smooth_waypoint_spacing_m};
            lim.in_collision = [this](const Pose2& q) {
              return (!bounded && !in_lattice(q)) || checker.in_collision(q) || zone_blocks(q);
            };
            out.stats.smoothed_segments = detail::smooth_path(out.path, lim);
          }
          out.goal_index = targets.ids[static_cast<std::size_t>(gi)];
          out.cost = cur.g + cost;
          finish(PlanStatus::kSolved, goal_problems.empty() ? "" : "unusable goals skipped: " + goal_problems);
          return out;
        }
      }
    }

    // Motion primitives.
    const Clearances at_cur = clearances(Frame(cur.pose));
    const bool fine =
        req.fine_start && distance(cur.pose.position(), req.start.position()) <= config.start_fine_radius_m;
    for (int di = 0; di < dirs; ++di) {
      const int dir = di == 0 ? 1 : -1;
      for (std::size_t j = 0; j < kappas.size(); ++j) {
        if (!fine && !kappa_coarse[j]) continue;
        const double k = kappas[j];
        const Pose2 end = drive_arc(cur.pose, k, dir * step);
        if (!in_lattice(end)) continue;
        // The motion is checked last: most ends that no node takes are found cheaply.
        const std::uint32_t key = cell_key(end);
        if (key == cur.cell) continue;
        const int existing = node_at(key);
        if (existing >= 0 && nodes[static_cast<std::size_t>(existing)].closed) continue;
        const double prev_k = cur.steer >= 0 ? kappas[static_cast<std::size_t>(cur.steer)] : 0.0;
        double g = cur.g + motion_cost(step, k, dir, prev_k, cur.dir) + clearance_cost(end) * step;
        if (zone_cost > 0.0 && in_zone(end)) g += zone_cost * step;
        if (existing >= 0 && nodes[static_cast<std::size_t>(existing)].g <= g) continue;
        if (!motion_free(cur.pose, at_cur, k, dir * step, substeps, out.stats.collision_checks)) continue;
        Node n;
        n.pose = end;
        n.g = g;
        const double h = heuristic(end, goals, goal_extra);
        if (!std::isfinite(h)) continue;
        n.f = g + h;
        n.parent = top.node;
        n.cell = key;
        n.steer = static_cast<std::int8_t>(j);
        n.dir = static_cast<std::int8_t>(dir);
        const int idx = static_cast<int>(nodes.size());
        nodes.push_back(n);
        set_node(key, idx);
        open.push({n.f, h, idx});
        ++out.stats.nodes_generated;
        if (config.record_tree) out.tree.push_back({cur.pose.position(), end.position()});
      }
    }
  }
  return finish(PlanStatus::kNoPath, "the search space is exhausted: no collision-free path reaches " +
                                         std::string(goals.size() == 1 ? "the goal" : "any goal"));
}

Path HybridAStar::Impl::reconstruct(int last, const Pose2& shot_from, const std::vector<ArcSegment>& shot_arcs) const {
  std::vector<int> chain;
  for (int i = last; i >= 0; i = nodes[static_cast<std::size_t>(i)].parent) chain.push_back(i);
  std::reverse(chain.begin(), chain.end());

  // Arc length is accumulated exactly (ds per sample), not from chords.
  std::vector<PathPoint> pts;
  auto emit = [&](const Pose2& p, double k, int dir, double ds) {
    PathPoint q;
    q.pose = p;
    q.direction = dir < 0 ? Direction::kReverse : Direction::kForward;
    q.curvature_1pm = dir * k;  // driven curvature
    if (!pts.empty()) q.s_m = pts.back().s_m + ds;
    pts.push_back(q);
  };
  // The start takes the direction and curvature of the first motion.
  int first_dir = 1;
  double first_k = 0.0;
  if (chain.size() > 1) {
    const Node& n1 = nodes[static_cast<std::size_t>(chain[1])];
    first_dir = n1.dir;
    first_k = kappas[static_cast<std::size_t>(n1.steer)];
  } else if (!shot_arcs.empty()) {
    first_dir = shot_arcs.front().length_m < 0.0 ? -1 : 1;
    first_k = shot_arcs.front().steering_curvature_1pm;
  }
  emit(nodes[static_cast<std::size_t>(chain[0])].pose, first_k, first_dir, 0.0);
  const double ds = step / substeps;
  for (std::size_t c = 1; c < chain.size(); ++c) {
    const Node& n = nodes[static_cast<std::size_t>(chain[c])];
    const Pose2& from = nodes[static_cast<std::size_t>(n.parent)].pose;
    const double k = kappas[static_cast<std::size_t>(n.steer)];
    for (int i = 1; i < substeps; ++i) emit(drive_arc(from, k, n.dir * ds * i), k, n.dir, ds);
    emit(n.pose, k, n.dir, ds);
  }
  Pose2 p = shot_from;
  for (const ArcSegment& a : shot_arcs) {
    const int dir = a.length_m < 0.0 ? -1 : 1;
    const int n = samples_for(a.length_m);
    for (int i = 1; i <= n; ++i) {
      emit(drive_arc(p, a.steering_curvature_1pm, a.length_m * i / n), a.steering_curvature_1pm, dir,
           std::abs(a.length_m) / n);
    }
    p = drive_arc(p, a.steering_curvature_1pm, a.length_m);
  }
  return Path(std::move(pts));
}

// ---------------------------------------------------------------------------

HybridAStar::HybridAStar(const PlannerConfig& config, const collision::Footprint& footprint,
                         const map::OccupancyGrid& grid, const std::vector<map::Polygon>& polygons,
                         const collision::CollisionOptions& collision) {
  try {
    config.validate();
  } catch (const Error& e) {
    throw e.within("PlannerConfig");
  }
  impl_ = std::make_unique<Impl>(config, footprint, grid, polygons, collision);
}

HybridAStar::~HybridAStar() = default;

PlanResult HybridAStar::plan(const PlanRequest& request) {
  return impl_->plan(request);
}

PlanResult HybridAStar::plan(const Pose2& start, const Pose2& goal) {
  PlanRequest r;
  r.start = start;
  r.goals = {goal};
  return impl_->plan(r);
}

void HybridAStar::update_grid(const map::OccupancyGrid& grid, const std::vector<map::CellIndex>& changed) {
  if (!impl_->bounded) throw Error("HybridAStar::update_grid", "the planner was built without a grid");
  const bool unknown_is_obstacle = true;
  for (const map::CellIndex& c : changed) {
    if (!grid.in_bounds(c.x, c.y)) continue;
    const bool was = impl_->grid.is_obstacle(c.x, c.y, unknown_is_obstacle);
    const bool now = grid.is_obstacle(c.x, c.y, unknown_is_obstacle);
    if (was && !now) impl_->h2d_stale = true;  // a freed cell may shorten 2D paths
  }
  impl_->checker.update_grid(grid, changed);
  impl_->grid = grid;
}

const PlannerConfig& HybridAStar::config() const noexcept {
  return impl_->config;
}
const collision::FclCollisionChecker& HybridAStar::checker() const noexcept {
  return impl_->checker;
}
double HybridAStar::rs_table_build_ms() const noexcept {
  return impl_->rs_table.build_ms();
}

// ---------------------------------------------------------------------------

ParkingChoice parse_parking_choice(const std::string& s, const std::string& where) {
  if (s == "auto") return ParkingChoice::kAuto;
  if (s == "forward") return ParkingChoice::kForwardIn;
  if (s == "reverse") return ParkingChoice::kReverseIn;
  throw Error(where, "expected auto, forward or reverse, got '" + s + "'");
}

std::vector<Pose2> parking_goals(const map::ParkingSpace& space, ParkingChoice choice,
                                 const collision::Footprint& footprint) {
  if (space.occupied) throw Error("parking space '" + space.id + "'", "is occupied");
  const double d = footprint.rear_axle_to_center_m();
  std::vector<Pose2> out;
  if (choice != ParkingChoice::kReverseIn)
    out.push_back(map::parking_goal(space, map::ParkingDirection::kForwardIn, d));
  if (choice != ParkingChoice::kForwardIn)
    out.push_back(map::parking_goal(space, map::ParkingDirection::kReverseIn, d));
  return out;
}

std::vector<std::string> spaces_in_use(const map::ParkingLot& lot, const collision::Footprint& footprint,
                                       const Pose2& start, const std::vector<Pose2>& goals) {
  std::vector<std::string> ids = map::spaces_overlapped(lot, footprint.polygon(start));
  for (const Pose2& g : goals) {
    for (std::string& id : map::spaces_overlapped(lot, footprint.polygon(g))) ids.push_back(std::move(id));
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

std::vector<map::Polygon> lot_keep_out(const map::ParkingLot& lot, const collision::Footprint& footprint,
                                       const Pose2& start, const std::vector<Pose2>& goals) {
  return map::keep_out_zones(lot, spaces_in_use(lot, footprint, start, goals));
}

PathCheck check_path(const Path& path, const collision::FclCollisionChecker& checker, bool exact) {
  PathCheck r;
  r.min_clearance_m = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Pose2& p = path[i].pose;
    const bool hit = exact ? checker.in_collision_exact(p) : checker.in_collision(p);
    if (hit && r.collision_free) {
      r.collision_free = false;
      r.first_collision = i;
    }
    r.min_clearance_m = std::min(r.min_clearance_m, checker.clearance_m(p));
    r.max_curvature_1pm = std::max(r.max_curvature_1pm, std::abs(path[i].curvature_1pm));
    if (i > 0) r.max_spacing_m = std::max(r.max_spacing_m, distance(path[i - 1].pose, p));
  }
  if (path.empty()) r.min_clearance_m = 0.0;
  return r;
}

}  // namespace autodrive::planning
