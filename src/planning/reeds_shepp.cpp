#include "autodrive/planning/reeds_shepp.hpp"

#include <cmath>

#include <ompl/base/spaces/ReedsSheppStateSpace.h>

#include "autodrive/core/error.hpp"
#include "autodrive/core/validate.hpp"

namespace autodrive::planning {

namespace ob = ompl::base;

Pose2 drive_arc(const Pose2& from, double steering_curvature_1pm, double signed_length_m) noexcept {
  const double k = steering_curvature_1pm, s = signed_length_m;
  const double c0 = std::cos(from.yaw_rad), s0 = std::sin(from.yaw_rad);
  const double dyaw = k * s;
  double fx = s, fy = 0.0;  // displacement in the start frame
  if (std::abs(dyaw) > 1e-9) {
    fx = std::sin(dyaw) / k;
    fy = (1.0 - std::cos(dyaw)) / k;
  } else {
    fy = 0.5 * k * s * s;  // second-order term of the arc
  }
  return {from.x_m + c0 * fx - s0 * fy, from.y_m + s0 * fx + c0 * fy, wrap_angle(from.yaw_rad + dyaw)};
}

struct ReedsShepp::Impl {
  explicit Impl(double r) : space(std::make_shared<ob::ReedsSheppStateSpace>(r)) {}
  std::shared_ptr<ob::ReedsSheppStateSpace> space;

  // Two scratch states per call: allocation keeps the const methods thread-safe.
  struct States {
    explicit States(const ob::StateSpace& sp) : space(sp), a(sp.allocState()), b(sp.allocState()) {}
    ~States() {
      space.freeState(a);
      space.freeState(b);
    }
    States(const States&) = delete;
    States& operator=(const States&) = delete;
    const ob::StateSpace& space;
    ob::State* a;
    ob::State* b;
  };

  ob::ReedsSheppStateSpace::ReedsSheppPath solve(const Pose2& from, const Pose2& to) const {
    States st(*space);
    auto* a = st.a->as<ob::SE2StateSpace::StateType>();
    auto* b = st.b->as<ob::SE2StateSpace::StateType>();
    a->setXY(from.x_m, from.y_m);
    a->setYaw(from.yaw_rad);
    b->setXY(to.x_m, to.y_m);
    b->setYaw(to.yaw_rad);
    return space->reedsShepp(st.a, st.b);
  }
};

ReedsShepp::ReedsShepp(double turning_radius_m) : radius_m_(turning_radius_m) {
  require::positive(turning_radius_m, "ReedsShepp: turning_radius_m");
  impl_ = std::make_unique<Impl>(turning_radius_m);
}
ReedsShepp::~ReedsShepp() = default;
ReedsShepp::ReedsShepp(ReedsShepp&&) noexcept = default;
ReedsShepp& ReedsShepp::operator=(ReedsShepp&&) noexcept = default;

double ReedsShepp::distance(const Pose2& from, const Pose2& to) const noexcept {
  return radius_m_ * impl_->solve(from, to).length();
}

std::vector<ArcSegment> ReedsShepp::path(const Pose2& from, const Pose2& to) const {
  const auto rs = impl_->solve(from, to);
  std::vector<ArcSegment> out;
  for (int i = 0; i < 5; ++i) {
    const double len = rs.length_[i] * radius_m_;
    if (rs.type_[i] == ob::ReedsSheppStateSpace::RS_NOP || std::abs(len) < 1e-9) continue;
    double k = 0.0;
    if (rs.type_[i] == ob::ReedsSheppStateSpace::RS_LEFT) k = 1.0 / radius_m_;
    if (rs.type_[i] == ob::ReedsSheppStateSpace::RS_RIGHT) k = -1.0 / radius_m_;
    out.push_back({k, len});
  }
  return out;
}

}  // namespace autodrive::planning
