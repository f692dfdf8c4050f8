#include "autodrive/stack/planner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <future>
#include <string>

#include "autodrive/control/mpc.hpp"
#include "autodrive/control/pid.hpp"
#include "autodrive/map/keep_out.hpp"

namespace autodrive::stack {

collision::Footprint van_footprint(const vehicle::VehicleParams& params) {
  const auto& g = params.geometry;
  return collision::Footprint::from_dimensions(g.wheelbase_m, g.front_overhang_m(), g.rear_overhang_m, g.width_m);
}

collision::Footprint planning_footprint(const StackConfig& config) {
  collision::Footprint f = van_footprint(config.vehicle);
  f.margin_m = config.safety.planning_margin_m;
  return f;
}

std::unique_ptr<control::Controller> make_controller(const StackConfig& config) {
  if (config.controller == ControllerType::kMpc) {
    return std::make_unique<control::MpcController>(config.vehicle, config.mpc);
  }
  control::PidConfig c = config.pid;
  if (config.controller == ControllerType::kPurePursuit) c.lateral_law = control::LateralLaw::kPurePursuit;
  return std::make_unique<control::PidController>(config.vehicle, c);
}

std::optional<Blocked> first_blocked(const Path& path, std::size_t from_index, double s_now_m, double lookahead_m,
                                     const collision::FclCollisionChecker& checker) {
  for (std::size_t i = from_index; i < path.size(); i += 3) {
    const double ahead = path[i].s_m - s_now_m;
    if (ahead > lookahead_m) break;
    if (checker.in_collision(path[i].pose)) return Blocked{std::max(0.0, ahead), path[i].pose};
  }
  return std::nullopt;
}

std::vector<double> close_speed_caps(const Path& path, const collision::FclCollisionChecker& body,
                                     const SafetyConfig& safety, double cruise_mps) {
  const double near = safety.close_clearance_m;
  if (near <= 0.0 || safety.close_speed_mps >= cruise_mps) return {};
  std::vector<double> caps(path.size(), cruise_mps);
  bool any = false;
  for (std::size_t i = 0; i < path.size(); ++i) {
    // The distance field's bound (never above the truth, within about 0.2 m
    // of it): an FCL distance query per point would cost a plan 0.1-0.3 s.
    const double c = body.clearance_bound_m(path[i].pose);
    if (c >= near) continue;
    caps[i] = safety.close_speed_mps + (cruise_mps - safety.close_speed_mps) * c / near;
    any = true;
  }
  if (!any) caps.clear();
  return caps;
}

std::vector<Pose2> space_goals(const StackConfig& config, const map::ParkingLot& lot, const std::string& space,
                               planning::ParkingChoice direction) {
  return planning::parking_goals(lot.space(space), direction, planning_footprint(config));
}

MarginPlanner::MarginPlanner(const StackConfig& config, const map::OccupancyGrid& grid,
                             const MarginPlannerOptions& options)
    : config_(config.planner), van_(van_footprint(config.vehicle)), grid_(grid), lot_(options.lot) {
  if (lot_ && lot_->space_crossing == map::SpaceCrossing::kAllow) lot_.reset();
  config_.record_tree = config_.record_tree || options.record_tree;
  margins_.push_back(config.safety.planning_margin_m);
  if (config.safety.blocked_margin_m < margins_.back()) margins_.push_back(config.safety.blocked_margin_m);
  if (options.bare_body_escape && margins_.back() > 0.0) {
    escape_ = margins_.size();
    margins_.push_back(0.0);
  }
  planners_.resize(margins_.size());
  collision::Footprint f = van_;
  f.margin_m = margins_.front();
  planners_.front() = std::make_unique<planning::HybridAStar>(config_, f, grid_);
}

planning::HybridAStar& MarginPlanner::attempt(std::size_t i) {
  if (!planners_[i]) {
    collision::Footprint f = van_;
    f.margin_m = margins_[i];
    planners_[i] = std::make_unique<planning::HybridAStar>(config_, f, grid_);
  }
  return *planners_[i];
}

namespace {

std::string join(const std::vector<std::string>& ids) {
  std::string out;
  for (const std::string& id : ids) out += (out.empty() ? "" : ", ") + id;
  return out.empty() ? std::string("no space") : out;
}

// The search polls its cancel function every 32 expansions.
constexpr long long kPollExpansions = 32;

std::string attempt_note(double margin_m, double previous_m, const planning::PlanResult& previous) {
  char b[200];
  std::snprintf(b, sizeof b, " (margin %.2f m; with %.2f m: %s)", margin_m, previous_m,
                previous.message.empty() ? planning::to_string(previous.status) : previous.message.c_str());
  return b;
}

}  // namespace

MarginPlanner::Outcome MarginPlanner::race(const planning::PlanRequest& request) {
  // The rule, on expansion counts only (so that a run repeats exactly however
  // the threads are scheduled): the planning margin's path wins if it took at
  // most max(kRaceFloorExpansions, kRaceRatio x the thin margin's count).
  // Each search is cancelled as soon as it can no longer change the outcome.
  planning::HybridAStar& wide = attempt(0);
  planning::HybridAStar& thin = attempt(1);
  std::atomic<long long> wide_solved_at{-1}, thin_solved_at{-1};
  std::atomic<bool> abandon{false};
  const auto t0 = std::chrono::steady_clock::now();
  auto caller_cancelled = [&request] { return request.cancel && request.cancel(); };
  planning::PlanRequest thin_request = request;
  thin_request.cancel = [&, polls = 0LL]() mutable {
    if (abandon.load() || caller_cancelled()) return true;
    const long long done = ++polls * kPollExpansions, w = wide_solved_at.load();
    return w >= 0 && (w <= kRaceFloorExpansions || kRaceRatio * done > w);
  };
  std::future<planning::PlanResult> thin_future =
      std::async(std::launch::async, [&thin, &thin_request, &thin_solved_at] {
        planning::PlanResult r = thin.plan(thin_request);
        if (r.solved()) thin_solved_at.store(r.stats.expansions);
        return r;
      });
  planning::PlanRequest wide_request = request;
  wide_request.cancel = [&, polls = 0LL]() mutable {
    if (caller_cancelled()) return true;
    const long long done = ++polls * kPollExpansions, e = thin_solved_at.load();
    return e >= 0 && done > std::max(kRaceFloorExpansions, kRaceRatio * e);
  };
  planning::PlanResult w;
  try {
    w = wide.plan(wide_request);
  } catch (...) {
    abandon.store(true);
    thin_future.wait();
    throw;
  }
  if (w.solved()) wide_solved_at.store(w.stats.expansions);
  planning::PlanResult t = thin_future.get();
  Outcome o;
  o.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const bool wide_wins = w.solved() && (!t.solved() || w.stats.expansions <= std::max(kRaceFloorExpansions,
                                                                                      kRaceRatio * t.stats.expansions));
  // Without a thin path the wide search was cancelled only by the caller.
  if (wide_wins || (w.status == planning::PlanStatus::kCancelled && !t.solved())) {
    o.result = std::move(w);
    o.margin_m = margins_[0];
    return o;
  }
  if (w.status == planning::PlanStatus::kCancelled || w.solved()) {
    w.message = "no path within " + std::to_string(std::max(kRaceFloorExpansions, kRaceRatio * t.stats.expansions)) +
                " expansions (the larger of " + std::to_string(kRaceFloorExpansions) + " and " +
                std::to_string(kRaceRatio) + "x the thinner margin's " + std::to_string(t.stats.expansions) + ")";
  }
  o.note = attempt_note(margins_[1], margins_[0], w);
  o.result = std::move(t);
  o.margin_m = margins_[1];
  return o;
}

MarginPlanner::Outcome MarginPlanner::plan(const planning::PlanRequest& request) {
  if (!lot_) return plan_margins(request);
  // The spaces the goals and the start stand in are the van's to use.
  collision::Footprint f = van_;
  f.margin_m = margins_.front();
  const std::vector<std::string> exempt = planning::spaces_in_use(*lot_, f, request.start, request.goals);
  planning::PlanRequest kept = request;
  kept.keep_out = map::keep_out_zones(*lot_, exempt);
  if (lot_->space_crossing == map::SpaceCrossing::kCost) {
    kept.keep_out_cost_per_m = lot_->crossing_cost_per_m;
    Outcome o = plan_margins(kept);
    if (o.result.solved()) {
      const std::vector<std::string> crossed = spaces_crossed(*lot_, o.result.path, van_, exempt);
      if (!crossed.empty()) o.note += " (through spaces " + join(crossed) + ", at a cost)";
    }
    return o;
  }
  Outcome o = plan_margins(kept);
  const planning::PlanStatus s = o.result.status;
  if (o.result.solved() || s == planning::PlanStatus::kCancelled || s == planning::PlanStatus::kInvalidGoal ||
      s == planning::PlanStatus::kInvalidStart) {
    return o;
  }
  // Hemmed in where it stands (a bay between two others: every first move
  // reaches a neighbour's zone): a van leaves a space over its neighbours'
  // ends, so they are the van's to use too, for this way out.
  if (s == planning::PlanStatus::kNoPath && o.result.stats.expansions < kHemmedExpansions) {
    collision::Footprint reach = van_;
    reach.margin_m = kLeavingReachM;
    std::vector<std::string> leaving = planning::spaces_in_use(*lot_, reach, request.start, {});
    leaving.insert(leaving.end(), exempt.begin(), exempt.end());
    planning::PlanRequest out = request;
    out.keep_out = map::keep_out_zones(*lot_, leaving);
    Outcome left = plan_margins(out);
    left.time_ms += o.time_ms;
    if (left.result.solved()) {
      left.note += " (leaving over the neighbours of the space it stood in)";
      return left;
    }
  }
  // No way that keeps out of the spaces: is there one through them? Then the
  // van waits (the aisle may clear) instead of cutting across the rows.
  const Outcome through = plan_margins(request);
  o.time_ms += through.time_ms;
  if (through.result.solved()) {
    o.result.status = planning::PlanStatus::kNoPath;
    o.result.message = std::string(kBlockedBySpaces) + " (the way found, " +
                       std::to_string(static_cast<int>(std::lround(through.result.path.length_m()))) + " m, crosses " +
                       join(spaces_crossed(*lot_, through.result.path, van_, exempt)) + ")";
  }
  return o;
}

MarginPlanner::Outcome MarginPlanner::plan_margins(const planning::PlanRequest& request) {
  // The planning margin and the thin one search side by side (two cores: the
  // wall time of the faster that wins); the bare body only after both.
  const bool racing = margins_.size() > 1 && escape_ != 1;
  Outcome o;
  if (racing) {
    o = race(request);
  } else {
    o.result = attempt(0).plan(request);
    o.time_ms = o.result.stats.time_ms;
    o.margin_m = margins_[0];
  }
  for (std::size_t i = racing ? 2 : 1; i < margins_.size() && !o.result.solved(); ++i) {
    const planning::PlanStatus last = o.result.status;
    // The bare body only to get out of where the thin margin touches or
    // hems the van in (the search ended within a few expansions).
    const bool hemmed = last == planning::PlanStatus::kInvalidStart ||
                        (last == planning::PlanStatus::kNoPath && o.result.stats.expansions < kHemmedExpansions);
    if (last == planning::PlanStatus::kCancelled || (i == escape_ && !hemmed)) break;
    o.note = attempt_note(margins_[i], margins_[i - 1], o.result) + o.note;
    o.result = attempt(i).plan(request);
    o.time_ms += o.result.stats.time_ms;
    o.margin_m = margins_[i];
  }
  return o;
}

void MarginPlanner::update_grid(const map::OccupancyGrid& grid, const std::vector<map::CellIndex>& changed) {
  grid_ = grid;
  for (auto& p : planners_) {
    if (p) p->update_grid(grid, changed);
  }
}

std::vector<std::string> spaces_crossed(const map::ParkingLot& lot, const Path& path, const collision::Footprint& body,
                                        const std::vector<std::string>& exempt) {
  std::vector<std::string> ids;
  for (const map::ParkingSpace& s : lot.spaces) {
    if (s.pull_through || std::find(exempt.begin(), exempt.end(), s.id) != exempt.end()) continue;
    const std::vector<Point2> zone = map::keep_out_zone(lot, s, lot.neighbour_mouth_m);
    if (zone.empty()) continue;
    const map::Polygon z{zone};
    for (const PathPoint& p : path.points()) {
      if (map::convex_overlap(z, body.polygon(p.pose))) {
        ids.push_back(s.id);
        break;
      }
    }
  }
  return ids;
}

}  // namespace autodrive::stack
