#include "autodrive/collision/footprint.hpp"

#include <cmath>

#include "autodrive/core/validate.hpp"

namespace autodrive::collision {

void Footprint::validate() const {
  require::positive(length_m, "footprint.length_m");
  require::positive(width_m, "footprint.width_m");
  require::in_range(rear_overhang_m, 0.0, length_m, "footprint.rear_overhang_m");
  require::non_negative(margin_m, "footprint.margin_m");
}

double Footprint::circumscribed_radius_m() const noexcept {
  return std::hypot(half_length_m(), half_width_m());
}

std::vector<Circle> Footprint::covering_circles(int n) const {
  std::vector<Circle> out;
  if (n < 1) n = 1;
  const double seg = 2.0 * half_length_m() / n;
  const double r = std::hypot(0.5 * seg, half_width_m());
  const double x0 = rear_axle_to_center_m() - half_length_m();
  for (int i = 0; i < n; ++i) out.push_back({{x0 + (i + 0.5) * seg, 0.0}, r});
  return out;
}

}  // namespace autodrive::collision
