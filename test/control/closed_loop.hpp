#pragma once
// A small closed loop for the control tests: the controller at 10 Hz, the
// four-wheel plant (a different model from the MPC's) at 2 ms.

#include <cmath>
#include <vector>

#include "autodrive/control/controller.hpp"
#include "autodrive/vehicle/plant.hpp"

namespace autodrive::control::testing {

struct Trace {
  std::vector<double> t, cross_track, heading_error, speed, ref_speed, lat_accel, steering, pedal, solve_ms;
  std::vector<ControlStatus> status;
  Pose2 final_pose;
  double final_speed{0.0};
  bool finished{false};

  double max_abs(const std::vector<double>& v, std::size_t from = 0) const {
    double m = 0.0;
    for (std::size_t i = from; i < v.size(); ++i) m = std::max(m, std::abs(v[i]));
    return m;
  }
  double rms(const std::vector<double>& v, std::size_t from = 0) const {
    double s = 0.0;
    for (std::size_t i = from; i < v.size(); ++i) s += v[i] * v[i];
    return v.size() > from ? std::sqrt(s / static_cast<double>(v.size() - from)) : 0.0;
  }
};

inline Trace run_closed_loop(Controller& c, const ReferenceTrajectory& ref, const vehicle::VehicleParams& p,
                             const VehicleState& start, double duration_s) {
  vehicle::VehiclePlant plant(p, vehicle::BodyModel::kFourWheel, start);
  Trace tr;
  const double dt = 0.1, plant_dt = 0.002;
  for (double t = 0.0; t < duration_s; t += dt) {
    const vehicle::PlantSnapshot s = plant.snapshot();
    const ControlOutput out = c.step(s.state, ref, t);
    tr.t.push_back(t);
    tr.cross_track.push_back(out.tracking.cross_track_m);
    tr.heading_error.push_back(out.tracking.heading_error_rad);
    tr.speed.push_back(s.state.vx_mps);
    tr.lat_accel.push_back(s.lat_accel_mps2);
    tr.steering.push_back(out.command.steering_rad);
    tr.pedal.push_back(out.command.signed_pedal_pct());
    tr.solve_ms.push_back(out.compute_time_ms);
    tr.status.push_back(out.status);
    tr.ref_speed.push_back(ref.window(out.tracking, 1, dt).front().v_mps);
    if (out.status == ControlStatus::kFinished) {
      tr.finished = true;
      break;
    }
    for (int i = 0; i < static_cast<int>(std::lround(dt / plant_dt)); ++i) plant.step(out.command, plant_dt);
  }
  tr.final_pose = plant.snapshot().state.pose;
  tr.final_speed = plant.snapshot().state.vx_mps;
  return tr;
}

inline Path straight_path(double length_m, Direction dir, double spacing_m = 0.1) {
  std::vector<Pose2> poses;
  std::vector<Direction> dirs;
  const double sgn = direction_sign(dir);
  for (double s = 0.0; s <= length_m + 1e-9; s += spacing_m) {
    poses.push_back({sgn * s, 0.0, 0.0});
    dirs.push_back(dir);
  }
  return Path::from_poses(poses, dirs);
}

/// The convergence run of the controller tests: from 1 m beside a 40 m
/// straight path (forward or in reverse) at 2 m/s, for 40 s.
inline Trace run_one_metre_offset(Controller& c, const vehicle::VehicleParams& p, Direction dir) {
  SpeedProfileConfig sp;
  sp.max_speed_mps = 2.0;
  const ReferenceTrajectory ref(straight_path(40.0, dir), sp);
  VehicleState s0;
  s0.pose = {0.0, 1.0, 0.0};
  return run_closed_loop(c, ref, p, s0, 40.0);
}

/// The farthest the vehicle got to the other side of the path (<= 0).
inline double overshoot_m(const Trace& tr) {
  double other_side = 0.0;
  for (double e : tr.cross_track) other_side = std::min(other_side, e);
  return other_side;
}

}  // namespace autodrive::control::testing
