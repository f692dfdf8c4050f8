#pragma once
// Shared helpers for the vehicle tests.

#include <cmath>
#include <string>

#include <Eigen/Core>

#include "autodrive/vehicle/params.hpp"

namespace autodrive::vehicle::testing {

inline std::string evan_yaml() {
  return std::string(AUTODRIVE_SOURCE_DIR) + "/config/evan.yaml";
}

/// Understeer gradient of a linear bicycle with axle cornering stiffnesses,
/// K = m / L (l_r / C_f - l_f / C_r) [rad / (m/s^2)] (e.g. Rajamani, Vehicle
/// Dynamics and Control, eq. 3.17, with C per axle).
inline double understeer_gradient(const VehicleParams& p) {
  return p.inertia.mass_kg / p.geometry.wheelbase_m *
         (p.geometry.lr_m / p.tyres.cornering_stiffness_front_npr -
          p.geometry.lf_m / p.tyres.cornering_stiffness_rear_npr);
}

/// The e-van with a softer front axle: a clear understeerer for tests of the
/// models themselves (K about 4.4e-3 rad/(m/s^2)).
inline VehicleParams understeering_van() {
  VehicleParams p;
  p.tyres.cornering_stiffness_front_npr = 100000.0;
  p.tyres.cornering_stiffness_rear_npr = 200000.0;
  return p;
}

}  // namespace autodrive::vehicle::testing
