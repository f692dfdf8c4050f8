#pragma once
// Time is injected: algorithms take a time stamp or a Clock, and never read a
// wall clock except to measure their own compute time.

namespace autodrive {

/// Source of the current time in seconds. Implementations: ManualClock for
/// simulation and tests; the ROS layer wraps ros::Time.
class Clock {
 public:
  virtual ~Clock() = default;
  virtual double now_s() const noexcept = 0;
};

/// A clock that only moves when told to (simulated time).
class ManualClock final : public Clock {
 public:
  explicit ManualClock(double start_s = 0.0) noexcept : now_s_(start_s) {}
  double now_s() const noexcept override { return now_s_; }
  void advance(double dt_s) noexcept { now_s_ += dt_s; }
  void set(double t_s) noexcept { now_s_ = t_s; }

 private:
  double now_s_;
};

}  // namespace autodrive
