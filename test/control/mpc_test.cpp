#include "autodrive/control/mpc.hpp"

#include <gtest/gtest.h>

#include "closed_loop.hpp"

namespace autodrive::control {
using testing::run_closed_loop;
using testing::straight_path;

TEST(MpcExplore, StraightLineFromOneMetreOffset) {
  const vehicle::VehicleParams p;
  for (Direction dir : {Direction::kForward, Direction::kReverse}) {
    MpcConfig cfg;
    cfg.model = PredictionModel::kKinematic;
    cfg.scales.cross_track_m = std::getenv("CT_SCALE") ? std::atof(std::getenv("CT_SCALE")) : 1.0;
    MpcController mpc(p, cfg);
    SpeedProfileConfig sp;
    sp.max_speed_mps = 2.0;
    const ReferenceTrajectory ref(straight_path(40.0, dir), sp);
    VehicleState s0;
    s0.pose = {0.0, 1.0, 0.0};
    const auto tr = run_closed_loop(mpc, ref, p, s0, 40.0);
    double min_ct = 0;
    for (double e : tr.cross_track) min_ct = std::min(min_ct, e);
    std::printf("dir %d: steps %zu, final ct %.3f, overshoot %.3f, final pose %.2f %.2f, finished %d, max solve %.2f ms, median-ish %.2f\n",
                static_cast<int>(dir), tr.t.size(), tr.cross_track.back(), min_ct, tr.final_pose.x_m, tr.final_pose.y_m,
                tr.finished, tr.max_abs(tr.solve_ms), tr.solve_ms[tr.solve_ms.size() / 2]);
    std::printf("last iterations %d\n", mpc.last_solution().iterations);
    for (std::size_t i = 0; i < tr.t.size(); i += 20) {
      std::printf("  t %.1f ct %.3f he %.3f v %.2f vref %.2f steer %.3f pedal %.1f st %s solve %.2f\n", tr.t[i],
                  tr.cross_track[i], tr.heading_error[i], tr.speed[i], tr.ref_speed[i], tr.steering[i], tr.pedal[i],
                  to_string(tr.status[i]), tr.solve_ms[i]);
    }
  }
}

}  // namespace autodrive::control
