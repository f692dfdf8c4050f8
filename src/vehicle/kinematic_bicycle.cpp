#include "autodrive/vehicle/kinematic_bicycle.hpp"

#include <cmath>

namespace autodrive::vehicle {

KinematicBicycle::State KinematicBicycle::derivative(const State& x, const Input& u) const noexcept {
  const double v = u(kV), psi = x(kYaw);
  return State(v * std::cos(psi), v * std::sin(psi), v * std::tan(u(kDelta)) / wheelbase_m_);
}

Jacobians<3, 2> KinematicBicycle::linearize(const State& x, const Input& u) const noexcept {
  const double v = u(kV), psi = x(kYaw), delta = u(kDelta);
  const double c = std::cos(delta);
  Jacobians<3, 2> j;
  j.A << 0, 0, -v * std::sin(psi),                                 //
      0, 0, v * std::cos(psi),                                     //
      0, 0, 0;                                                     // eq. (15), A1(3,3) = 0
  j.B << std::cos(psi), 0,                                         //
      std::sin(psi), 0,                                            //
      std::tan(delta) / wheelbase_m_, v / (wheelbase_m_ * c * c);  // eq. (16)
  return j;
}

}  // namespace autodrive::vehicle
