#include "escape.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <queue>
#include <set>

#include "autodrive/core/angles.hpp"

namespace autodrive::planning::detail {

double free_length(const Pose2& from, double k, int dir, double cap_m, const EscapeLimits& limits) {
  const double res = limits.resolution_m;
  const int steps = static_cast<int>(std::floor(cap_m / res + 1e-9));
  // Coarse samples (coarse_steps apart) up to the first that collides, then
  // every resolution step after the last free one.
  const int coarse = std::max(1, static_cast<int>(std::lround(limits.coarse_spacing_m / res)));
  auto free_at = [&](int i) { return !limits.in_collision(drive_arc(from, k, dir * res * i)); };
  int free_steps = 0;
  // Poses up to `proven` steps are free without a check (the distance field's bound).
  int proven = limits.free_run ? static_cast<int>(std::floor(limits.free_run(from, k) / res)) : 0;
  while (free_steps < steps) {
    if (free_steps + 1 <= proven) {
      free_steps = std::min(proven, steps);
      continue;
    }
    const int next = std::min(steps, free_steps + coarse);
    const Pose2 q = drive_arc(from, k, dir * res * next);
    if (limits.in_collision(q)) {
      while (free_steps + 1 < next && free_at(free_steps + 1)) ++free_steps;
      break;
    }
    free_steps = next;
    if (limits.free_run) proven = free_steps + static_cast<int>(std::floor(limits.free_run(q, k) / res));
  }
  // The path samples this move at its own spacing: those poses must be free too.
  for (; free_steps > 0; --free_steps) {
    const double len = res * free_steps;
    const int n = static_cast<int>(std::ceil(len / limits.sample_spacing_m - 1e-9));
    bool ok = true;
    for (int i = 1; i < n && ok; ++i) ok = !limits.in_collision(drive_arc(from, k, dir * len * i / n));
    if (ok) return len;
  }
  return 0.0;
}

bool hemmed_in(const Pose2& p, const EscapeLimits& limits) {
  // Coarse samples only: this decides whether to look for escapes, the moves
  // themselves are found by free_length. Straight moves first: they end the
  // test soonest for a goal that is not hemmed in.
  const double kmax = limits.max_curvature_1pm, len = limits.trigger_m;
  const int n = std::max(1, static_cast<int>(std::ceil(len / limits.coarse_spacing_m - 1e-9)));
  for (double k : {0.0, kmax, -kmax}) {
    for (int dir : {1, -1}) {
      bool free = true;
      for (int i = 1; i <= n && free; ++i) free = !limits.in_collision(drive_arc(p, k, dir * len * i / n));
      if (free) return false;
    }
  }
  return true;
}

namespace {

struct Move {
  Pose2 pose;
  int parent{-1};
  ArcSegment arc;  ///< from the parent's pose to this one
  int depth{0};    ///< moves from the goal
};

struct Open {
  double clearance;
  int move;
  bool operator<(const Open& o) const noexcept {
    return clearance < o.clearance || (clearance == o.clearance && move > o.move);
  }
};

}  // namespace

std::vector<Staging> goal_escapes(const Pose2& goal, const EscapeLimits& limits) {
  std::vector<Staging> out;
  if (!hemmed_in(goal, limits)) return out;
  const double kmax = limits.max_curvature_1pm;
  std::vector<Move> moves{{goal, -1, {}, 0}};
  std::set<std::array<long, 3>> seen;
  auto key = [](const Pose2& p) {
    const double bin = deg_to_rad(0.5);
    return std::array<long, 3>{std::lround(p.x_m / 0.02), std::lround(p.y_m / 0.02),
                               std::lround(std::remainder(p.yaw_rad, kTwoPi) / bin)};
  };
  seen.insert(key(goal));
  std::priority_queue<Open> open;
  open.push({0.0, 0});
  int budget = limits.max_expansions;
  for (int expanded = 0; !open.empty() && expanded < budget; ++expanded) {
    const int cur = open.top().move;
    open.pop();
    const Pose2 p = moves[static_cast<std::size_t>(cur)].pose;
    std::vector<ArcSegment> children;
    bool free = false;
    for (int dir : {1, -1}) {
      for (double k : {kmax, 0.0, -kmax}) {
        const double len = free_length(p, k, dir, limits.trigger_m, limits);
        if (len >= limits.trigger_m - 1e-9) free = true;
        if (len >= limits.min_move_m) children.push_back({k, dir * len});
      }
    }
    if (free && cur > 0) {
      const bool near_one = std::any_of(out.begin(), out.end(), [&](const Staging& o) {
        return std::hypot(o.pose.x_m - p.x_m, o.pose.y_m - p.y_m) < limits.staging_spacing_m &&
               std::abs(std::remainder(o.pose.yaw_rad - p.yaw_rad, kTwoPi)) < limits.staging_spacing_rad;
      });
      if (near_one) continue;
      Staging s;
      s.pose = p;
      for (int m = cur; m > 0; m = moves[static_cast<std::size_t>(m)].parent) {
        const ArcSegment& a = moves[static_cast<std::size_t>(m)].arc;
        s.to_goal.push_back({a.steering_curvature_1pm, -a.length_m});
        s.length_m += std::abs(a.length_m);
        ++s.moves;
      }
      out.push_back(std::move(s));
      if (static_cast<int>(out.size()) >= limits.max_stagings) break;
      // Others are looked for only a little longer than the first took.
      if (out.size() == 1) budget = std::min(budget, expanded + 1 + limits.extra_expansions);
      continue;  // its moves lead out: no need to search on from here
    }
    const int depth = moves[static_cast<std::size_t>(cur)].depth + 1;
    for (const ArcSegment& c : children) {
      const Pose2 q = drive_arc(p, c.steering_curvature_1pm, c.length_m);
      if (!seen.insert(key(q)).second) continue;
      moves.push_back({q, cur, c, depth});
      open.push({limits.clearance_m(q) - limits.move_penalty_m * depth, static_cast<int>(moves.size()) - 1});
    }
  }
  return out;
}

}  // namespace autodrive::planning::detail
