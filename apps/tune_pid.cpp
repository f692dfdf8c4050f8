#include "tune_pid.hpp"

#include <cmath>
#include <cstdio>

#include "autodrive/control/pid.hpp"
#include "autodrive/map/route.hpp"
#include "autodrive/vehicle/params.hpp"
#include "autodrive/vehicle/plant.hpp"

namespace autodrive::apps {
namespace {

struct Result {
  double rms_cross_track{0.0}, max_cross_track{0.0}, peak_lat_accel{0.0}, min_cross_track{0.0};
};

Result drive(control::Controller& c, const control::ReferenceTrajectory& ref, const vehicle::VehicleParams& p,
             const VehicleState& start, double duration_s) {
  vehicle::VehiclePlant plant(p, vehicle::BodyModel::kFourWheel, start);
  Result r;
  double sum2 = 0.0;
  int n = 0;
  for (double t = 0.0; t < duration_s; t += 0.1) {
    const vehicle::PlantSnapshot s = plant.snapshot();
    const control::ControlOutput out = c.step(s.state, ref, t);
    const double e = out.tracking.cross_track_m;
    sum2 += e * e;
    ++n;
    r.max_cross_track = std::max(r.max_cross_track, std::abs(e));
    r.min_cross_track = std::min(r.min_cross_track, e);
    r.peak_lat_accel = std::max(r.peak_lat_accel, std::abs(s.lat_accel_mps2));
    if (out.status == control::ControlStatus::kFinished) break;
    for (int i = 0; i < 50; ++i) plant.step(out.command, 0.002);
  }
  r.rms_cross_track = n ? std::sqrt(sum2 / n) : 0.0;
  return r;
}

}  // namespace

int run_pid_tuning(const std::string& source_dir) {
  const vehicle::VehicleParams p = vehicle::load_vehicle_params(source_dir + "/config/evan.yaml");
  const map::Route route = map::load_route(source_dir + "/maps/route_loop.route.yaml");
  const auto loop = control::ReferenceTrajectory::constant_speed(route.to_path(), route.reference_speed_mps);
  std::vector<Pose2> poses;
  std::vector<Direction> dirs;
  for (double x = 0.0; x <= 40.0 + 1e-9; x += 0.1) {
    poses.push_back({x, 0.0, 0.0});
    dirs.push_back(Direction::kForward);
  }
  control::SpeedProfileConfig sp;
  sp.max_speed_mps = 2.0;
  const control::ReferenceTrajectory line(Path::from_poses(poses, dirs), sp);
  VehicleState step_start;
  step_start.pose = {0.0, 1.0, 0.0};
  VehicleState loop_start;
  loop_start.pose = {route.points[0].x_m, route.points[0].y_m, 0.0};
  loop_start.vx_mps = route.reference_speed_mps;

  std::printf("score = loop RMS cross-track + 0.5 * step overshoot + 0.02 * loop peak lateral acceleration\n");
  std::printf("%6s %5s %6s | %9s | %8s %8s %8s | %7s\n", "kp", "zeta", "kd", "overshoot", "rms", "max", "ay", "score");
  double best = 1e300, best_kp = 0.0, best_zeta = 0.0;
  for (double kp : {0.1, 0.2, 0.3, 0.5, 0.8, 1.2}) {
    for (double zeta : {0.7, 0.9, 1.1, 1.4}) {
      control::PidConfig c;
      c.lateral_kp = kp;
      c.lateral_kd = 2.0 * zeta * std::sqrt(kp);
      c.lateral_ki = 0.02 * kp;
      control::PidController a(p, c), b(p, c);
      const Result step = drive(a, line, p, step_start, 40.0);
      const Result lp = drive(b, loop, p, loop_start, 60.0);
      const double score = lp.rms_cross_track + 0.5 * -step.min_cross_track + 0.02 * lp.peak_lat_accel;
      std::printf("%6.2f %5.1f %6.2f | %9.3f | %8.3f %8.3f %8.2f | %7.4f%s\n", kp, zeta, c.lateral_kd,
                  -step.min_cross_track, lp.rms_cross_track, lp.max_cross_track, lp.peak_lat_accel, score,
                  score < best ? " *" : "");
      if (score < best) {
        best = score;
        best_kp = kp;
        best_zeta = zeta;
      }
    }
  }
  std::printf("best: kp %.2f, zeta %.1f (kd %.3f, ki %.4f), score %.4f\n", best_kp, best_zeta,
              2.0 * best_zeta * std::sqrt(best_kp), 0.02 * best_kp, best);
  return 0;
}

}  // namespace autodrive::apps
