#include "autodrive/collision/footprint.hpp"

#include <random>

#include <gtest/gtest.h>

#include "autodrive/core/error.hpp"

namespace autodrive::collision {

TEST(Footprint, RectangleIsReferencedToTheRearAxle) {
  const Footprint f = Footprint::from_dimensions(2.8, 0.96, 0.929, 1.942);  // TPCAP's vehicle
  EXPECT_NEAR(f.length_m, 4.689, 1e-12);
  const map::Polygon p = f.polygon({0.0, 0.0, 0.0});
  const auto b = p.bounds();
  EXPECT_NEAR(b.min.x_m, -0.929, 1e-12);
  EXPECT_NEAR(b.max.x_m, 2.8 + 0.96, 1e-12);
  EXPECT_NEAR(b.max.y_m, 0.971, 1e-12);
  const Footprint m{4.0, 2.0, 1.0, 0.1};
  EXPECT_NEAR(m.polygon({0, 0, 0}).bounds().min.x_m, -1.1, 1e-12);
  EXPECT_NEAR(m.inscribed_radius_m(), 1.1, 1e-12);
  EXPECT_NEAR(m.circumscribed_radius_m(), std::hypot(2.1, 1.1), 1e-12);
}

TEST(Footprint, CoveringCirclesCoverTheInflatedRectangle) {
  const Footprint f{4.569, 1.844, 1.048, 0.2};
  std::mt19937 rng(3);
  for (int n : {1, 3, 5}) {
    const auto circles = f.covering_circles(n);
    ASSERT_EQ(circles.size(), static_cast<std::size_t>(n));
    std::uniform_real_distribution<double> ux(-f.rear_overhang_m - f.margin_m,
                                              f.length_m - f.rear_overhang_m + f.margin_m);
    std::uniform_real_distribution<double> uy(-f.half_width_m(), f.half_width_m());
    for (int i = 0; i < 5000; ++i) {
      const Point2 q{ux(rng), uy(rng)};
      bool covered = false;
      for (const Circle& c : circles) covered = covered || distance(q, c.center) <= c.radius_m + 1e-12;
      ASSERT_TRUE(covered) << n << " circles miss " << q.x_m << ", " << q.y_m;
    }
  }
}

TEST(Footprint, ValidationRejectsNonsense) {
  EXPECT_THROW((Footprint{-1.0, 1.8, 1.0, 0.0}).validate(), Error);
  EXPECT_THROW((Footprint{4.0, 1.8, 1.0, -0.1}).validate(), Error);
  EXPECT_THROW((Footprint{4.0, std::nan(""), 1.0, 0.0}).validate(), Error);
}

}  // namespace autodrive::collision
