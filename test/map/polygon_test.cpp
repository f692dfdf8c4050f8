#include "autodrive/map/polygon.hpp"

#include <gtest/gtest.h>

#include "autodrive/core/error.hpp"

namespace autodrive::map {

namespace {
// An L-shaped (non-convex) polygon of area 3.
Polygon l_shape() {
  return Polygon{{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}};
}
}  // namespace

TEST(Polygon, AreaContainmentAndDistance) {
  const Polygon l = l_shape();
  EXPECT_DOUBLE_EQ(l.signed_area(), 3.0);
  EXPECT_FALSE(l.is_convex());
  EXPECT_TRUE(l.contains({0.5, 1.5}));
  EXPECT_FALSE(l.contains({1.5, 1.5}));  // the notch
  EXPECT_TRUE(l.contains({2.0, 0.5}));   // boundary counts
  EXPECT_NEAR(l.signed_distance({1.5, 1.5}), 0.5, 1e-12);
  EXPECT_NEAR(l.signed_distance({0.5, 0.5}), -0.5, 1e-12);
  const Polygon r = Polygon::rectangle({1, 1, kPi / 2}, 4.0, 2.0);
  EXPECT_NEAR(std::abs(r.signed_area()), 8.0, 1e-12);
  EXPECT_TRUE(r.is_convex());
  EXPECT_TRUE(r.contains({1.0, 2.9}));
  EXPECT_FALSE(r.contains({1.9 + 0.2, 1.0}));
}

TEST(Polygon, TriangulationCoversTheAreaOfANonConvexPolygon) {
  const Polygon l = l_shape();
  const auto tris = l.triangulate();
  ASSERT_EQ(tris.size(), 4u);
  double area = 0.0;
  for (const auto& t : tris) {
    const Polygon tri{{l.vertices[t[0]], l.vertices[t[1]], l.vertices[t[2]]}};
    EXPECT_GT(tri.signed_area(), 0.0);  // counter-clockwise
    area += tri.signed_area();
  }
  EXPECT_NEAR(area, 3.0, 1e-12);
}

TEST(Polygon, IntersectionAndDistanceBetweenPolygons) {
  const Polygon a = Polygon::rectangle({0, 0, 0}, 2, 2);
  EXPECT_TRUE(polygons_intersect(a, Polygon::rectangle({1.5, 0, 0.3}, 2, 2)));
  EXPECT_TRUE(polygons_intersect(a, Polygon::rectangle({2.0, 0, 0}, 2, 2)));    // touching edges
  EXPECT_TRUE(polygons_intersect(a, Polygon::rectangle({0, 0, 0}, 0.5, 0.5)));  // contained
  EXPECT_FALSE(polygons_intersect(a, Polygon::rectangle({2.01, 0, 0}, 2, 2)));
  EXPECT_NEAR(polygon_distance(a, Polygon::rectangle({2.01, 0, 0}, 2, 2)), 0.01, 1e-12);
  EXPECT_EQ(polygon_distance(a, Polygon::rectangle({1.0, 1.0, 0}, 2, 2)), 0.0);
}

TEST(Polygon, ValidationNamesTheProblem) {
  EXPECT_THROW((Polygon{{{0, 0}, {1, 0}}}.validate("obstacle 3")), Error);
  EXPECT_THROW((Polygon{{{0, 0}, {1, 0}, {2, 0}}}.validate("obstacle 3")), Error);  // zero area
  try {
    Polygon{{{0, 0}, {1, std::nan("")}, {0, 1}}}.validate("obstacle 3");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "obstacle 3: vertex 1: expected finite coordinates");
  }
}

}  // namespace autodrive::map
