#include "autodrive/vehicle/plant.hpp"

#include <algorithm>
#include <cmath>

#include "autodrive/vehicle/dynamic_bicycle.hpp"
#include "autodrive/vehicle/integrator.hpp"
#include "autodrive/vehicle/longitudinal.hpp"

namespace autodrive::vehicle {

VehiclePlant::VehiclePlant(const VehicleParams& params, BodyModel model, const VehicleState& initial)
    : p_(params), model_(model), four_wheel_(params), powertrain_(params) {
  p_.validate();
  x_.setZero();
  x_(kVx) = initial.vx_mps;
  x_(kVy) = initial.vy_mps;
  x_(kYawRate) = initial.yaw_rate_radps;
  x_(kX) = initial.pose.x_m;
  x_(kY) = initial.pose.y_m;
  x_(kYaw) = initial.pose.yaw_rad;
  x_(kSteer) = initial.steering_rad;
}

FourWheelModel::Input VehiclePlant::wheel_inputs(const PowertrainOutput& pt, double steer, double vx) const noexcept {
  FourWheelModel::Input in;
  in.steering_rad = steer;
  const double sgn = motion_sign(p_, vx);
  const double brake_n = pt.friction_brake_force_n * sgn;
  const bool rear_drive = p_.powertrain.drive_axle == DriveAxle::kRear;
  const double fb = p_.brakes.front_bias;
  for (int i = 0; i < 4; ++i) {
    const bool front = i < 2;
    const double drive = (front != rear_drive) ? 0.5 * pt.drive_force_n : 0.0;
    const double brake = 0.5 * brake_n * (front ? fb : 1.0 - fb);
    in.wheel_force_n[i] = drive - brake;
  }
  return in;
}

VehiclePlant::Vector VehiclePlant::derivative(const Vector& x, const Command& cmd) const noexcept {
  Vector dx = Vector::Zero();
  // Actuators: EPS rate limit and first-order lag; pedal lag.
  const double lock = p_.steering.max_angle_rad;
  const double steer_cmd = std::clamp(cmd.steering_rad, -lock, lock);
  dx(kSteer) = std::clamp((steer_cmd - x(kSteer)) / p_.steering.time_constant_s, -p_.steering.max_rate_radps,
                          p_.steering.max_rate_radps);
  dx(kPedal) = (std::clamp(cmd.pedal_pct, 0.0, 100.0) - x(kPedal)) / p_.powertrain.pedal_lag_s;
  dx(kBrake) = (std::clamp(cmd.brake_pct, 0.0, 100.0) - x(kBrake)) / p_.powertrain.pedal_lag_s;

  const double vx = x(kVx), steer = x(kSteer);
  const PowertrainOutput pt = powertrain_.evaluate(x(kPedal), x(kBrake), cmd.gear, vx);
  dx(kEnergyWh) = pt.battery_power_w / 3600.0;

  switch (model_) {
    case BodyModel::kFourWheel: {
      FourWheelModel::State s;
      s << vx, x(kVy), x(kYawRate), x(kX), x(kY), x(kYaw);
      const FourWheelModel::State ds = four_wheel_.derivative(s, wheel_inputs(pt, steer, vx));
      dx(kVx) = ds(FourWheelModel::kVx);
      dx(kVy) = ds(FourWheelModel::kVy);
      dx(kYawRate) = ds(FourWheelModel::kYawRate);
      dx(kX) = ds(FourWheelModel::kX);
      dx(kY) = ds(FourWheelModel::kY);
      dx(kYaw) = ds(FourWheelModel::kYaw);
      break;
    }
    case BodyModel::kDynamicBicycle: {
      const DynamicBicycle model(p_);
      DynamicBicycle::State z;
      z << x(kVy), vx, x(kYaw), x(kYawRate), x(kY), x(kX);
      const double force_n = pt.drive_force_n - pt.friction_brake_force_n * motion_sign(p_, vx);
      const DynamicBicycle::State dz = model.derivative(z, DynamicBicycle::Input(steer, force_n / p_.inertia.mass_kg));
      dx(kVx) = dz(DynamicBicycle::kVx);
      dx(kVy) = dz(DynamicBicycle::kVy);
      dx(kYawRate) = dz(DynamicBicycle::kYawRate);
      dx(kX) = dz(DynamicBicycle::kX);
      dx(kY) = dz(DynamicBicycle::kY);
      dx(kYaw) = dz(DynamicBicycle::kYaw);
      break;
    }
    case BodyModel::kKinematic: {
      // Eq. (5) with the longitudinal dynamics of eq. (8); the lateral states
      // are the no-slip values.
      const double force_n = pt.drive_force_n - pt.friction_brake_force_n * motion_sign(p_, vx);
      const double r = vx * std::tan(steer) / p_.geometry.wheelbase_m;
      dx(kVx) = longitudinal_accel_mps2(p_, force_n, vx);
      dx(kX) = vx * std::cos(x(kYaw));
      dx(kY) = vx * std::sin(x(kYaw));
      dx(kYaw) = r;
      const double tau = p_.low_speed.relax_time_s;
      dx(kYawRate) = (r - x(kYawRate)) / tau;
      dx(kVy) = (p_.geometry.lr_m * r - x(kVy)) / tau;
      break;
    }
  }
  return dx;
}

void VehiclePlant::step(const Command& cmd, double dt_s) noexcept {
  auto f = [this](const Vector& x, const Command& c) { return derivative(x, c); };
  x_ = rk4_step(f, x_, cmd, dt_s);
  x_(kYaw) = wrap_angle(x_(kYaw));
  last_cmd_ = cmd;
  stepped_ = true;
  t_s_ += dt_s;
}

PlantSnapshot VehiclePlant::snapshot() const noexcept {
  PlantSnapshot s;
  // Accelerations from the state derivative under the last command, computed
  // here rather than in every integration step.
  const Vector dx = stepped_ ? derivative(x_, last_cmd_) : Vector::Zero();
  s.state.pose = {x_(kX), x_(kY), x_(kYaw)};
  s.state.vx_mps = x_(kVx);
  s.state.vy_mps = x_(kVy);
  s.state.yaw_rate_radps = x_(kYawRate);
  s.state.steering_rad = x_(kSteer);
  s.state.ax_mps2 = dx(kVx) - x_(kVy) * x_(kYawRate);
  s.lat_accel_mps2 = dx(kVy) + x_(kVx) * x_(kYawRate);
  s.pedal_pct = x_(kPedal);
  s.brake_pct = x_(kBrake);
  s.energy_used_wh = x_(kEnergyWh);
  s.soc =
      std::clamp((p_.battery.capacity_wh * p_.battery.initial_soc - x_(kEnergyWh)) / p_.battery.capacity_wh, 0.0, 1.0);
  s.powertrain = powertrain_.evaluate(x_(kPedal), x_(kBrake), last_cmd_.gear, x_(kVx));
  return s;
}

}  // namespace autodrive::vehicle
