#pragma once
// Four-wheel cornering model of the seed paper, eq. (9)-(12): per-wheel
// longitudinal and lateral forces, load transfer and the yaw moment. It is the
// simulator's default plant (the MPC predicts with the simpler bicycles, so a
// tracking result is not the model checking itself).

#include <array>

#include <Eigen/Core>

#include "autodrive/vehicle/params.hpp"

namespace autodrive::vehicle {

enum Wheel { kFrontLeft = 0, kFrontRight = 1, kRearLeft = 2, kRearRight = 3 };

/// Forces on one wheel, in its own (steered) frame, and its normal load [N].
struct WheelForce {
  double longitudinal_n{0.0};
  double lateral_n{0.0};
  double normal_n{0.0};
  double slip_angle_rad{0.0};
  double steer_rad{0.0};
};

class FourWheelModel {
 public:
  static constexpr int kStates = 6;
  enum StateIndex { kVx = 0, kVy = 1, kYawRate = 2, kX = 3, kY = 4, kYaw = 5 };
  /// [v_x, v_y (centre of mass, body frame), yaw rate, X, Y (rear-axle
  /// centre), yaw].
  using State = Eigen::Matrix<double, kStates, 1>;

  struct Input {
    double steering_rad{0.0};               ///< bicycle-equivalent road-wheel angle; the wheels get Ackermann angles
    std::array<double, 4> wheel_force_n{};  ///< longitudinal tyre force demand per wheel (drive + brake), wheel frame
  };

  explicit FourWheelModel(const VehicleParams& params) noexcept : p_(params) {}

  State derivative(const State& x, const Input& u) const noexcept;

  /// The per-wheel forces behind derivative(), for inspection and plots.
  std::array<WheelForce, 4> wheel_forces(const State& x, const Input& u) const noexcept;

  /// Ackermann angles of the front wheels for a bicycle-equivalent steering
  /// angle: the inner wheel steers more so that both roll about the rear-axle
  /// turning centre.
  std::array<double, 2> ackermann_angles(double steering_rad) const noexcept;

  const VehicleParams& params() const noexcept { return p_; }

 private:
  VehicleParams p_;
};

}  // namespace autodrive::vehicle
