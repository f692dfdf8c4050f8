#include "autodrive/stack/supervisor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "autodrive/core/angles.hpp"
#include "autodrive/planning/reeds_shepp.hpp"
#include "autodrive/stack/planner.hpp"

namespace autodrive::stack {

const char* to_string(Mode m) noexcept {
  switch (m) {
    case Mode::kManual:
      return "MANUAL";
    case Mode::kAuto:
      return "AUTO";
    case Mode::kEmergencyStop:
      return "EMERGENCY_STOP";
    case Mode::kParked:
      return "PARKED";
  }
  return "?";
}

const char* to_string(PlanReason r) noexcept {
  switch (r) {
    case PlanReason::kStart:
      return "start";
    case PlanReason::kResume:
      return "resume";
    case PlanReason::kBlocked:
      return "blocked";
    case PlanReason::kEscaped:
      return "escaped";
    case PlanReason::kStalled:
      return "stalled";
    case PlanReason::kOffTarget:
      return "off_target";
  }
  return "?";
}

const char* to_string(End e) noexcept {
  switch (e) {
    case End::kNone:
      return "";
    case End::kParked:
      return "parked";
    case End::kFinished:
      return "finished";
    case End::kFinishedOffTarget:
      return "finished_off_target";
    case End::kNoPath:
      return "no_path";
    case End::kBlocked:
      return "blocked";
  }
  return "?";
}

Supervisor::Supervisor(const StackConfig& config, const collision::FclCollisionChecker* body,
                       const collision::FclCollisionChecker* blocked)
    : safety_(config.safety),
      parked_(config.parked),
      rules_(config.supervisor),
      wheelbase_m_(config.vehicle.geometry.wheelbase_m),
      control_dt_s_(config.control_dt_s),
      full_brake_decel_mps2_(config.vehicle.brakes.max_decel_mps2),
      body_(body),
      blocked_(blocked) {}

void Supervisor::set_goals(std::vector<Pose2> goals, bool route) {
  goals_ = std::move(goals);
  route_ = route;
}

void Supervisor::event(double t, std::string type, std::string detail) {
  events_.push_back({t, std::move(type), std::move(detail)});
}

std::vector<Event> Supervisor::take_events() {
  std::vector<Event> out;
  out.swap(events_);
  return out;
}

void Supervisor::set_mode(Mode m, double t) {
  mode_ = m;
  event(t, "mode", to_string(m));
}

std::optional<PlanRequest> Supervisor::start(Mode mode, double t_s) {
  set_mode(mode, t_s);
  if (mode != Mode::kAuto || goals_.empty()) return std::nullopt;
  pending_ = true;
  return PlanRequest{PlanReason::kStart, 0.0, emergency_stops_};
}

std::optional<PlanRequest> Supervisor::retarget(std::vector<Pose2> goals, double t_s) {
  if (pending_ || route_ || goals.empty()) return std::nullopt;
  goals_ = std::move(goals);
  if (mode_ == Mode::kManual) return std::nullopt;
  end_ = End::kNone;
  corrections_ = 0;
  blocked_since_ = -1.0;
  next_retry_ = t_s;  // a new target is planned for as soon as the van may
  event(t_s, "target", std::to_string(goals_.size()) + " goal poses");
  // Stopped: the stop's own rules (standstill, localised) re-plan, to the new goals.
  if (mode_ == Mode::kEmergencyStop) return std::nullopt;
  planned_ = false;
  full_brake_ = false;
  stalled_since_ = deviating_since_ = asking_since_ = -1.0;
  if (mode_ != Mode::kAuto) set_mode(Mode::kAuto, t_s);
  pending_ = true;
  transition_t_ = t_s;
  return PlanRequest{PlanReason::kStart, 0.0, emergency_stops_};
}

std::optional<PlanRequest> Supervisor::engage(double t_s) {
  if (mode_ != Mode::kManual) return std::nullopt;
  return start(Mode::kAuto, t_s);
}

void Supervisor::emergency_stop(double t, const std::string& why, bool full_brake) {
  full_brake_ = full_brake;
  ++emergency_stops_;
  event(t, "emergency_stop", why);
  set_mode(Mode::kEmergencyStop, t);
  stopped_since_ = -1.0;
  transition_t_ = t;
}

std::optional<PlanRequest> Supervisor::ask(PlanReason reason, double t, double final_straight_m) {
  if (reason != PlanReason::kStart) ++replans_;
  if (reason == PlanReason::kStalled || reason == PlanReason::kOffTarget) ++corrections_;
  transition_t_ = t;
  pending_ = true;
  return PlanRequest{reason, final_straight_m, emergency_stops_};
}

std::pair<double, double> goal_error(const std::vector<Pose2>& goals, const Pose2& p) {
  std::pair<double, double> best{std::numeric_limits<double>::infinity(), 0.0};
  for (const Pose2& g : goals) {
    const double d = distance(p, g);
    if (d < best.first) best = {d, std::abs(angle_diff(p.yaw_rad, g.yaw_rad))};
  }
  return best;
}

std::optional<PlanRequest> Supervisor::watch(const SupervisorInput& in, const control::ControlOutput& out) {
  const double t = in.t_s;
  const double v = in.speed_mps, speed = std::abs(v);
  const control::Tracking& tr = out.tracking;

  // Timers first: they follow the van whichever monitor fires.
  const double asked = out.command.steering_rad - in.steering_rad;  // the command beyond the measured angle
  const double deviation = std::abs(asked);
  const bool watching_steering = speed > rules_.monitor_speed_mps;
  if (watching_steering && deviation > safety_.max_steering_deviation_rad) {
    if (deviating_since_ < 0.0) deviating_since_ = t;
  } else {
    deviating_since_ = -1.0;
  }
  // Following: asked one way, the measured angle moves that way by half the
  // threshold within the fault time, or the watch starts again from here.
  const double asked_sign = asked > 0.0 ? 1.0 : -1.0;
  if (!watching_steering || std::abs(asked) < safety_.steering_follow_rad ||
      (asking_since_ >= 0.0 && asked_sign != asked_sign_)) {
    asking_since_ = -1.0;
  } else if (asking_since_ < 0.0 ||
             asked_sign_ * (in.steering_rad - asked_from_rad_) >= 0.5 * safety_.steering_follow_rad) {
    asking_since_ = t;
    asked_sign_ = asked_sign;
    asked_from_rad_ = in.steering_rad;
  }
  const bool standing = speed < rules_.standstill_mps;
  if (!route_ && out.status != control::ControlStatus::kFinished && standing) {
    if (stalled_since_ < 0.0) stalled_since_ = t;
  } else {
    stalled_since_ = -1.0;
  }

  // Collision imminent: the van's own motion (its speed and actual steering,
  // whatever the plan says) over its stopping distance plus a margin, against
  // what the sensors saw (the bare body). Catches an actuator that does not
  // follow and any deviation from the checked path; the van then brakes with
  // all it has (other stops brake at safety.emergency_decel_mps2).
  if (body_ && speed > rules_.monitor_speed_mps) {
    // What the van covers before it can stand: one control period to the
    // next check, then its stopping distance. The margin beyond that not past
    // the segment's end, where the van stops anyway (a space's end, a cusp);
    // the distance it cannot help covering always (a controller that comes
    // to the end too fast overshoots it).
    const double must_cover = speed * control_dt_s_ + v * v / (2.0 * safety_.emergency_decel_mps2);
    const double reach =
        std::max(must_cover, std::min(must_cover + rules_.imminent_margin_m, tr.remaining_in_segment_m));
    const double kappa = std::tan(in.steering_rad) / wheelbase_m_;
    const double sign = v > 0.0 ? 1.0 : -1.0;
    for (double ahead = 0.0; ahead < reach - 1e-9;) {
      const double s = std::min(ahead + rules_.imminent_step_m, reach);
      ahead = s;
      if (body_->in_collision(planning::drive_arc(in.pose, kappa, sign * s))) {
        char b[128];
        std::snprintf(b, sizeof b, "collision imminent %.2f m ahead at steering %.2f rad (command %.2f)", s,
                      in.steering_rad, out.command.steering_rad);
        emergency_stop(t, b, true);
        return std::nullopt;
      }
    }
  }
  if (std::abs(tr.cross_track_m) > safety_.max_tracking_error_m) {
    char b[96];
    std::snprintf(b, sizeof b, "tracking error %.2f m (limit %.2f m)", tr.cross_track_m, safety_.max_tracking_error_m);
    emergency_stop(t, b);
    return std::nullopt;
  }
  if (deviating_since_ >= 0.0 && t - deviating_since_ >= safety_.steering_fault_time_s) {
    char b[112];
    std::snprintf(b, sizeof b, "steering actuator: %.2f rad from the command for %.1f s", deviation,
                  t - deviating_since_);
    deviating_since_ = -1.0;
    emergency_stop(t, b);
    return std::nullopt;
  }
  if (asking_since_ >= 0.0 && t - asking_since_ >= safety_.steering_fault_time_s) {
    char b[144];
    std::snprintf(b, sizeof b, "steering actuator: not following, asked %.2f rad, moved %.2f rad towards it in %.1f s",
                  asked, asked_sign_ * (in.steering_rad - asked_from_rad_), t - asking_since_);
    asking_since_ = -1.0;
    emergency_stop(t, b);
    return std::nullopt;
  }

  // The path ahead against what the sensors saw (a way out planned with the
  // bare body: against the bare body).
  if (body_ && blocked_ && in.path) {
    const bool escaping = plan_margin_m_ < safety_.blocked_margin_m;
    const auto blocked = first_blocked(*in.path, tr.index, tr.s_m, safety_.lookahead_m, escaping ? *body_ : *blocked_);
    if (!blocked && escaping && !pending_ && t >= next_retry_ && tr.s_m >= rules_.escape_out_m &&
        !blocked_->in_collision(in.pose)) {
      // Out and clear of the thin margin: the rest of the way with the
      // margins, or a stop (the way out is not a way to the goal).
      event(t, "escaped", "clear of the thin margin: planning with the margins");
      return ask(PlanReason::kEscaped, t);
    }
    if (blocked) {
      const double stop = speed * speed / (2.0 * safety_.emergency_decel_mps2) + safety_.stop_margin_m;
      char b[160];
      std::snprintf(b, sizeof b, "path blocked %.1f m ahead (pose %.2f, %.2f) at %.2f m/s", blocked->ahead_m,
                    blocked->pose.x_m, blocked->pose.y_m, speed);
      if (blocked->ahead_m <= stop) {
        emergency_stop(t, b);
        return std::nullopt;
      }
      if (pending_) return std::nullopt;    // a plan is coming (from farther back): the watch goes on
      return ask(PlanReason::kBlocked, t);  // around it, on the move
    }
  }

  // Stalled: standing still without finishing (e.g. stopped beside the goal
  // with a lateral offset the tracker cannot remove): a new plan from here, a
  // few times. (A route is not corrected: its run ends by timeout instead.)
  if (pending_) return std::nullopt;
  if (stalled_since_ >= 0.0 && t - stalled_since_ >= rules_.stall_time_s && corrections_ < rules_.max_corrections) {
    stalled_since_ = -1.0;
    char b[64];
    std::snprintf(b, sizeof b, "standing still for %.0f s without arriving", rules_.stall_time_s);
    event(t, "stalled", b);
    return ask(PlanReason::kStalled, t);
  }

  if (out.status != control::ControlStatus::kFinished) return std::nullopt;
  if (route_) {
    end_ = End::kFinished;
    event(t, "finished", "end of the route");
    transition_t_ = t;
    return std::nullopt;
  }
  const auto [pos_err, yaw_err] = goal_error(goals_, in.pose);
  if (pos_err <= parked_.position_m && yaw_err <= parked_.yaw_rad && speed <= parked_.speed_mps) {
    end_ = End::kParked;
    event(t, "parked");
    set_mode(Mode::kParked, t);
    transition_t_ = t;
    return std::nullopt;
  }
  if (speed > parked_.speed_mps) return std::nullopt;
  // Stopped at the end of the path but outside the tolerance: a driver would
  // pull forward and try again; so does a new plan from here.
  if (corrections_ >= rules_.max_corrections) {
    end_ = End::kFinishedOffTarget;
    transition_t_ = t;
    return std::nullopt;
  }
  char b[96];
  std::snprintf(b, sizeof b, "stopped %.2f m / %.1f deg from the goal", pos_err, yaw_err * 180.0 / M_PI);
  event(t, "off_target", b);
  return ask(PlanReason::kOffTarget, t, rules_.correction_straight_m);
}

SupervisorOutput Supervisor::step(const SupervisorInput& in) {
  SupervisorOutput o;
  const double t = in.t_s;
  if (mode_ == Mode::kAuto && planned_ && end_ == End::kNone) {
    if (!in.localized) {
      char b[96];
      std::snprintf(b, sizeof b, "localization lost: no accepted GPS fix for %.1f s", t - in.last_fix_s);
      emergency_stop(t, b);
    } else if (in.control) {
      gear_ = in.control->command.gear;
      o.plan = watch(in, *in.control);
    }
  }
  if (mode_ == Mode::kEmergencyStop) {
    const double pct =
        full_brake_ ? 100.0 : std::min(100.0, 100.0 * safety_.emergency_decel_mps2 / full_brake_decel_mps2_);
    o.command = Command{in.steering_rad, 0.0, pct, gear_};
    if (std::abs(in.speed_mps) < rules_.standstill_mps) {
      if (stopped_since_ < 0.0) stopped_since_ = t;
      if (end_ == End::kNone && !pending_ && transition_t_ != t && t - stopped_since_ >= safety_.resume_delay_s &&
          t >= next_retry_ && in.localized) {
        o.plan = ask(PlanReason::kResume, t);
      }
    }
  }
  o.mode = mode_;
  return o;
}

bool Supervisor::on_plan(const PlanRequest& request, bool solved, double margin_m, double t_s, bool blocked_by_spaces) {
  pending_ = false;
  const bool asked_in_auto = request.reason != PlanReason::kStart && request.reason != PlanReason::kResume;
  if (asked_in_auto && request.epoch != emergency_stops_) return false;  // stopped since: stale
  const double retry_s = blocked_by_spaces ? rules_.blocked_wait_s : rules_.retry_s;
  if (solved) {
    planned_ = true;
    plan_margin_m_ = margin_m;
    blocked_since_ = -1.0;
  } else if (blocked_by_spaces && request.reason != PlanReason::kStart) {
    if (blocked_since_ < 0.0) blocked_since_ = t_s;
  }
  switch (request.reason) {
    case PlanReason::kStart:
      if (!solved) {
        planned_ = false;
        end_ = End::kNoPath;
      }
      break;
    case PlanReason::kResume:
      if (solved) {
        full_brake_ = false;  // the next stop that is not an emergency stop brakes as configured
        set_mode(Mode::kAuto, t_s);
      } else {
        next_retry_ = t_s + retry_s;
      }
      break;
    case PlanReason::kEscaped:
      // The way out is kept to stand on; the stop re-plans when it may.
      if (!solved) {
        emergency_stop(t_s, "no path with the margins from where the way out led");
        next_retry_ = t_s + retry_s;
      }
      break;
    case PlanReason::kBlocked:
    case PlanReason::kStalled:
      if (!solved) {
        planned_ = false;
        emergency_stop(t_s, blocked_by_spaces ? "no way along the aisles: waiting for it to clear"
                            : request.reason == PlanReason::kBlocked ? "no path around the blocked path"
                                                                     : "no path from where the van stalled");
        next_retry_ = t_s + retry_s;
      }
      break;
    case PlanReason::kOffTarget:
      if (!solved) {
        planned_ = false;
        end_ = End::kFinishedOffTarget;
      }
      break;
  }
  // Waited long enough for the aisle: the operator is asked for another
  // space (the van stands braked, in EMERGENCY_STOP, until one comes).
  if (!solved && blocked_by_spaces && blocked_since_ >= 0.0 && end_ == End::kNone &&
      t_s - blocked_since_ >= rules_.blocked_give_up_s - 1e-9) {
    planned_ = false;
    end_ = End::kBlocked;
    char b[128];
    std::snprintf(b, sizeof b, "no way along the aisles for %.0f s: pick another space or clear the aisle",
                  t_s - blocked_since_);
    event(t_s, "blocked", b);
  }
  return true;
}

}  // namespace autodrive::stack
