#pragma once
// The simulated van: a body model (four-wheel by default), the EPS and pedal
// actuators (rate limit and lag), the powertrain with brake blending, and the
// battery energy, integrated together with RK4.

#include <array>

#include "autodrive/core/command.hpp"
#include "autodrive/core/state.hpp"
#include "autodrive/vehicle/four_wheel.hpp"
#include "autodrive/vehicle/params.hpp"
#include "autodrive/vehicle/powertrain.hpp"

namespace autodrive::vehicle {

enum class BodyModel { kFourWheel, kDynamicBicycle, kKinematic };

struct PlantSnapshot {
  VehicleState state;           ///< rear-axle pose, velocities, actual steering, acceleration
  double pedal_pct{0.0};        ///< actual accelerator position after the lag
  double brake_pct{0.0};        ///< actual brake position after the lag
  double lat_accel_mps2{0.0};   ///< body-frame lateral acceleration of the centre of mass
  double energy_used_wh{0.0};   ///< battery energy drawn since the start (net of regeneration)
  double soc{0.0};              ///< battery state of charge 0..1
  PowertrainOutput powertrain;  ///< at the end of the last step
};

class VehiclePlant {
 public:
  VehiclePlant(const VehicleParams& params, BodyModel model, const VehicleState& initial);

  /// Advances by dt_s holding the command (steering is clamped to the lock and
  /// followed with the EPS rate limit and lag; pedals with their lag).
  /// Precondition: dt_s > 0; integrate at 1-10 ms for accuracy.
  void step(const Command& cmd, double dt_s) noexcept;

  PlantSnapshot snapshot() const noexcept;
  double time_s() const noexcept { return t_s_; }
  BodyModel model() const noexcept { return model_; }
  const VehicleParams& params() const noexcept { return p_; }

  /// Full state vector (see kIndex* below).
  static constexpr int kSize = 10;
  using Vector = Eigen::Matrix<double, kSize, 1>;
  enum Index { kVx = 0, kVy, kYawRate, kX, kY, kYaw, kSteer, kPedal, kBrake, kEnergyWh };
  const Vector& vector() const noexcept { return x_; }

 private:
  Vector derivative(const Vector& x, const Command& cmd) const noexcept;
  FourWheelModel::Input wheel_inputs(const PowertrainOutput& pt, double steer, double vx) const noexcept;

  VehicleParams p_;
  BodyModel model_;
  FourWheelModel four_wheel_;
  Powertrain powertrain_;
  Vector x_;
  Command last_cmd_{};
  bool stepped_{false};  ///< accelerations are reported from the first step on
  double t_s_{0.0};
};

}  // namespace autodrive::vehicle
