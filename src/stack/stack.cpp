#include "autodrive/stack/stack.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "autodrive/core/error.hpp"
#include "autodrive/core/validate.hpp"

namespace autodrive::stack {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace

Stack::Stack(const StackConfig& config, const map::OccupancyGrid& static_map, Task task, const Pose2& start,
             Mode initial, double t0_s, const StackOptions& options)
    : config_(config),
      options_(options),
      task_(std::move(task)),
      speed_(task_.is_route() ? config.speed : planned_speed_profile(config.speed, config.vehicle)),
      static_map_(static_map),
      localizer_(start, config.localizer, config.safety, t0_s),
      perception_(static_map, config.safety, config.range_noise_m),
      controller_(make_controller(config)),
      supervisor_(config, nullptr, nullptr),
      footprint_(van_footprint(config.vehicle)),
      last_t_(t0_s) {
  config_.validate();
  require::in_range(options_.plan_latency_s, 0.0, 60.0, "StackOptions::plan_latency_s");
  if (!task_.is_route()) {
    planner_.emplace(config_, static_map, MarginPlannerOptions{/*bare_body_escape=*/true, false, options_.lot});
    collision::Footprint f = footprint_;
    f.margin_m = config_.safety.blocked_margin_m;
    blocked_checker_.emplace(f, static_map, std::vector<map::Polygon>{});
    f.margin_m = 0.0;
    body_checker_.emplace(f, static_map, std::vector<map::Polygon>{});
    supervisor_ = Supervisor(config_, &*body_checker_, &*blocked_checker_);
  }
  supervisor_.set_goals(task_.is_route() ? std::vector<Pose2>{task_.route.back().pose} : task_.goals, task_.is_route());
  if (const auto request = supervisor_.start(initial, t0_s)) {
    drain_supervisor();
    plan(*request, t0_s, 0.0);
  }
  drain_supervisor();
}

Stack::~Stack() {
  cancel_.store(true);
  if (search_) search_->outcome.wait();
}

bool Stack::set_goals(std::vector<Pose2> goals, double t_s) {
  if (task_.is_route() || goals.empty() || supervisor_.planning()) return false;
  task_.goals = goals;
  const auto request = supervisor_.retarget(std::move(goals), t_s);
  drain_supervisor();
  if (request) plan(*request, t_s, last_speed_mps_);
  drain_supervisor();
  return true;
}

void Stack::drain_supervisor() {
  for (Event& e : supervisor_.take_events()) events_.push_back(std::move(e));
}

std::vector<Event> Stack::take_events() {
  std::vector<Event> out;
  out.swap(events_);
  return out;
}

std::vector<PlanReport> Stack::take_plans() {
  std::vector<PlanReport> out;
  out.swap(plans_);
  return out;
}

void Stack::localize(const Measurements& m) {
  const double t = m.t_s;
  if (stepped_) localizer_.predict(m.speed_mps, m.lateral_mps, m.yaw_rate_radps, t - last_t_);
  if (m.gps) {
    const Localizer::FixOutcome o = localizer_.offer_fix(t, *m.gps);
    if (o.accepted) {
      rejecting_ = false;
    } else {
      ++gps_rejected_;
      if (!rejecting_) {
        char b[96];
        std::snprintf(b, sizeof b, "fix %.2f m from the estimate (gate %.2f m)", o.offset_m, o.gate_m);
        events_.push_back({t, "gps_rejected", b});
      }
      rejecting_ = true;
    }
  }
  const bool localized = localizer_.localized(t);
  if (localized != was_localized_) events_.push_back({t, localized ? "localized" : "localization_lost", ""});
  was_localized_ = localized;
}

void Stack::perceive(const Measurements& m) {
  if (m.scans.empty()) return;
  for (const Scan& scan : m.scans) perception_.insert(scan, m.t_s);
  const map::Polygon body = footprint_.polygon(localizer_.pose());  // where the van stands is free
  const std::vector<map::CellIndex> changed = perception_.project(&body);
  if (changed.empty() || !planner_) return;
  const map::OccupancyGrid& perceived = perception_.perceived();
  if (search_) {  // the planner is searching: it follows when done
    unseen_changes_.insert(unseen_changes_.end(), changed.begin(), changed.end());
  } else {
    planner_->update_grid(perceived, changed);
  }
  blocked_checker_->update_grid(perceived, changed);
  body_checker_->update_grid(perceived, changed);
  if (!detected_reported_) {
    std::string cells;
    for (std::size_t i = 0; i < std::min<std::size_t>(changed.size(), 4); ++i) {
      const Point2 c = static_map_.cell_center(changed[i].x, changed[i].y);
      char b[48];
      std::snprintf(b, sizeof b, " (%.2f, %.2f)", c.x_m, c.y_m);
      cells += b;
    }
    events_.push_back({m.t_s, "obstacle_detected", std::to_string(changed.size()) + " cells:" + cells});
    detected_reported_ = true;
  }
}

void Stack::plan(const PlanRequest& request, double t, double speed_mps) {
  if (task_.is_route()) {
    // A route is followed as it is: its reference is the plan.
    reference_ = control::ReferenceTrajectory(task_.route, speed_);
    events_.push_back({t, "plan", "route " + task_.route_name + ": " + std::to_string(task_.route.length_m()) + " m"});
    supervisor_.on_plan(request, true, 0.0, t);
    PlanReport report;
    report.t_s = t;
    report.reason = request.reason;
    report.solved = true;
    plans_.push_back(std::move(report));
    return;
  }
  planning::PlanRequest req;
  req.start = localizer_.pose();
  req.goals = task_.goals;
  req.final_straight_m = request.final_straight_m;
  req.fine_start = request.reason != PlanReason::kStart;  // from where the van was stopped or turned back
  if (std::abs(speed_mps) > config_.supervisor.plan_on_move_mps) {
    req.moving = speed_mps > 0.0 ? Direction::kForward : Direction::kReverse;
  }
  if (!options_.plan_async && options_.plan_latency_s <= 0.0) {
    take(request, t, speed_mps, planner_->plan(req), t);
    return;
  }
  Search s{request, t, speed_mps, {}, t + options_.plan_latency_s - 1e-9};
  if (options_.plan_async) {
    req.cancel = [this] { return cancel_.load(); };
    s.outcome = std::async(std::launch::async, [this, req] { return planner_->plan(req); });
  } else {
    std::promise<MarginPlanner::Outcome> made;
    made.set_value(planner_->plan(req));
    s.outcome = made.get_future();
  }
  search_ = std::move(s);
}

void Stack::take(const PlanRequest& request, double t, double speed_mps, MarginPlanner::Outcome planned, double now) {
  const planning::PlanResult& r = planned.result;
  PlanReport report;
  report.t_s = now;
  report.reason = request.reason;
  report.time_ms = planned.time_ms;
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s: %.1f m, %zu cusps, %lld expansions", planning::to_string(r.status),
                r.path.length_m(), r.path.cusp_count(), static_cast<long long>(r.stats.expansions));
  std::string detail = std::string(buf) + (r.solved() ? "" : ": " + r.message) + planned.note;
  if (now != t) {
    std::snprintf(buf, sizeof buf, " (asked at %.2f s)", t);
    detail += buf;
  }
  events_.push_back({now, plan_count_ == 0 ? "plan" : "replan", std::move(detail)});
  const bool blocked_by_spaces = r.message.rfind(MarginPlanner::kBlockedBySpaces, 0) == 0;
  if (!supervisor_.on_plan(request, r.solved(), planned.margin_m, now, blocked_by_spaces)) {
    events_.push_back({now, "plan_dropped", "the van stopped while it was planned"});
    return;
  }
  report.solved = r.solved();
  if (report.solved) {
    ++plan_count_;
    // The speed caps near obstacles are part of making the plan (timed with it).
    const auto caps_start = Clock::now();
    const std::vector<double> caps = close_speed_caps(r.path, *body_checker_, config_.safety, speed_.max_speed_mps);
    report.time_ms += ms_since(caps_start);
    // On the move in the path's first direction: its profile starts at the van's speed.
    const bool same_way = (speed_mps > 0.0) == (r.path.front().direction == Direction::kForward);
    reference_ = control::ReferenceTrajectory(r.path, speed_, caps, same_way ? std::abs(speed_mps) : 0.0);
    controller_->new_reference();
    report.path = r.path;
  }
  plans_.push_back(std::move(report));
}

StackOutput Stack::step(const Measurements& m) {
  controller_->begin_step(Clock::now());  // the step's deadline covers the sensing and perception below
  const double t = m.t_s;
  localize(m);
  perceive(m);
  stepped_ = true;
  last_t_ = t;
  last_speed_mps_ = m.speed_mps;
  if (search_ && t >= search_->take_at_s &&
      search_->outcome.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
    Search done = std::move(*search_);
    search_.reset();
    MarginPlanner::Outcome planned = done.outcome.get();
    if (!unseen_changes_.empty()) {
      planner_->update_grid(perception_.perceived(), unseen_changes_);
      unseen_changes_.clear();
    }
    take(done.request, done.t_s, done.speed_mps, std::move(planned), t);
    drain_supervisor();
  }
  if (m.handover && supervisor_.mode() == Mode::kManual) {
    if (const auto request = supervisor_.engage(t)) {
      drain_supervisor();
      plan(*request, t, m.speed_mps);
    }
  }

  StackOutput out;
  VehicleState estimate = m.motion;
  estimate.pose = localizer_.pose();
  estimate.vx_mps = m.speed_mps;
  const bool localized = localizer_.localized(t);
  if (supervisor_.may_drive(localized)) {
    out.control = controller_->step(estimate, reference_, t);
    out.controlled = true;
    if (out.control.status != last_status_) {
      // The controller's fallbacks (shifted plan, controlled stop) are causes worth a line.
      if (out.control.status != control::ControlStatus::kFinished) {
        events_.push_back({t, "controller", control::to_string(out.control.status)});
      }
      last_status_ = out.control.status;
    }
  }
  SupervisorInput in;
  in.t_s = t;
  in.pose = localizer_.pose();
  in.speed_mps = m.speed_mps;
  in.steering_rad = m.motion.steering_rad;
  in.localized = localized;
  in.last_fix_s = localizer_.last_fix_s();
  in.control = out.controlled ? &out.control : nullptr;
  in.path = reference_.path().empty() ? nullptr : &reference_.path();
  const SupervisorOutput so = supervisor_.step(in);
  drain_supervisor();
  if (so.plan) {
    plan(*so.plan, t, m.speed_mps);
    drain_supervisor();
  }
  out.mode = supervisor_.mode();
  if (out.mode != Mode::kManual) {
    if (so.command) {
      out.command = so.command;
    } else if (out.controlled) {
      out.command = out.control.command;
    } else {  // parked or ended: hold the brake
      out.command = Command{m.motion.steering_rad, 0.0, config_.supervisor.hold_brake_pct, Gear::kDrive};
    }
  }
  out.plans = take_plans();
  out.events = take_events();
  return out;
}

}  // namespace autodrive::stack
