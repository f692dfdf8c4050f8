#include "plan_png.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <stb_image_write.h>

#include "autodrive/core/error.hpp"

namespace autodrive::apps {
namespace {

using Rgb = std::array<std::uint8_t, 3>;

class Canvas {
 public:
  Canvas(map::BoundingBox box, double px_per_m) : box_(box), scale_(px_per_m) {
    w_ = std::max(1, static_cast<int>(std::ceil((box.max.x_m - box.min.x_m) * scale_)));
    h_ = std::max(1, static_cast<int>(std::ceil((box.max.y_m - box.min.y_m) * scale_)));
    px_.assign(static_cast<std::size_t>(w_) * h_ * 3, 255);
  }
  double px(double x) const { return (x - box_.min.x_m) * scale_; }
  double py(double y) const { return (box_.max.y_m - y) * scale_; }  // image rows grow downwards

  void dot(int x, int y, Rgb c) {
    if (x < 0 || y < 0 || x >= w_ || y >= h_) return;
    std::uint8_t* p = &px_[(static_cast<std::size_t>(y) * w_ + x) * 3];
    p[0] = c[0];
    p[1] = c[1];
    p[2] = c[2];
  }
  void line(Point2 a, Point2 b, Rgb c, int thick = 1) {
    const double x0 = px(a.x_m), y0 = py(a.y_m), x1 = px(b.x_m), y1 = py(b.y_m);
    const int n = std::max(1, static_cast<int>(std::ceil(std::max(std::abs(x1 - x0), std::abs(y1 - y0)))));
    for (int i = 0; i <= n; ++i) {
      const double t = static_cast<double>(i) / n;
      const int x = static_cast<int>(x0 + t * (x1 - x0)), y = static_cast<int>(y0 + t * (y1 - y0));
      for (int dx = 0; dx < thick; ++dx) {
        for (int dy = 0; dy < thick; ++dy) dot(x + dx, y + dy, c);
      }
    }
  }
  void outline(const map::Polygon& p, Rgb c, int thick = 1) {
    for (std::size_t i = 0; i < p.vertices.size(); ++i)
      line(p.vertices[i], p.vertices[(i + 1) % p.vertices.size()], c, thick);
  }
  void fill(const map::Polygon& p, Rgb c) {
    const map::BoundingBox b = p.bounds();
    const int x0 = std::max(0, static_cast<int>(px(b.min.x_m))), x1 = std::min(w_ - 1, static_cast<int>(px(b.max.x_m)));
    const int y0 = std::max(0, static_cast<int>(py(b.max.y_m))), y1 = std::min(h_ - 1, static_cast<int>(py(b.min.y_m)));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const Point2 w{box_.min.x_m + (x + 0.5) / scale_, box_.max.y_m - (y + 0.5) / scale_};
        if (p.contains(w)) dot(x, y, c);
      }
    }
  }
  void save(const std::string& file) const {
    if (stbi_write_png(file.c_str(), w_, h_, 3, px_.data(), w_ * 3) == 0) throw Error(file, "cannot write the PNG");
  }

 private:
  map::BoundingBox box_;
  double scale_;
  int w_{0};
  int h_{0};
  std::vector<std::uint8_t> px_;
};

}  // namespace

void draw_plan_png(const std::string& file, const PlanningWorld& world, const collision::FclCollisionChecker& checker,
                   const planning::PlanRequest& request, const planning::PlanResult& result) {
  map::BoundingBox box;
  if (world.grid.width() > 0) {
    box = {world.grid.origin(),
           {world.grid.origin().x_m + world.grid.width_m(), world.grid.origin().y_m + world.grid.height_m()}};
  } else {
    const auto& raster = checker.distance_field().obstacles();
    box = {raster.origin(), {raster.origin().x_m + raster.width_m(), raster.origin().y_m + raster.height_m()}};
  }
  const double extent = std::max(box.max.x_m - box.min.x_m, box.max.y_m - box.min.y_m);
  Canvas cv(box, std::clamp(1600.0 / extent, 5.0, 60.0));

  const Rgb obstacle{60, 60, 60}, unknown{170, 170, 170}, tree{170, 200, 235}, fwd{210, 30, 30}, rev{30, 60, 200},
      body{120, 120, 120}, start{20, 150, 20}, goal{230, 140, 0}, space{200, 200, 200}, keep_out{250, 225, 225};
  for (const auto& z : request.keep_out) cv.fill(z, keep_out);  // under the obstacles
  const auto& g = world.grid;
  for (int iy = 0; iy < g.height(); ++iy) {
    for (int ix = 0; ix < g.width(); ++ix) {
      const std::int8_t v = g.at(ix, iy);
      if (v != map::OccupancyGrid::kUnknown && v < map::OccupancyGrid::kObstacleThreshold) continue;
      const Point2 c = g.cell_center(ix, iy);
      cv.fill(map::Polygon::rectangle({c.x_m, c.y_m, 0.0}, g.resolution_m(), g.resolution_m()),
              v == map::OccupancyGrid::kUnknown ? unknown : obstacle);
    }
  }
  for (const auto& s : world.lot.spaces) cv.outline(s.outline(), space);
  for (const auto& p : world.polygons) cv.fill(p, obstacle);
  for (const auto& e : result.tree) cv.line(e.from, e.to, tree);

  const auto& fp = checker.footprint();
  cv.outline(fp.polygon(request.start), start, 2);
  for (const Pose2& gp : request.goals) cv.outline(fp.polygon(gp), goal, 2);
  const auto& pts = result.path.points();
  double next_body = 0.0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (pts[i].s_m >= next_body) {
      cv.outline(fp.polygon(pts[i].pose), body);
      next_body = pts[i].s_m + 2.0;
    }
    if (i > 0)
      cv.line(pts[i - 1].pose.position(), pts[i].pose.position(), pts[i].direction == Direction::kForward ? fwd : rev,
              2);
  }
  cv.save(file);
}

}  // namespace autodrive::apps
