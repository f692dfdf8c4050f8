#include "conversions.hpp"

#include <array>
#include <cmath>
#include <cstdio>

#include <sensor_msgs/point_cloud2_iterator.h>

#include "autodrive/core/angles.hpp"
#include "autodrive/core/error.hpp"
#include "autodrive/map/keep_out.hpp"

namespace autodrive::ros_bridge {

geometry_msgs::Pose to_msg(const Pose2& p) {
  geometry_msgs::Pose m;
  m.position.x = p.x_m;
  m.position.y = p.y_m;
  m.orientation.z = std::sin(0.5 * p.yaw_rad);
  m.orientation.w = std::cos(0.5 * p.yaw_rad);
  return m;
}

Pose2 to_pose2(const geometry_msgs::Pose& p) {
  const auto& q = p.orientation;
  const double yaw = std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
  return {p.position.x, p.position.y, yaw};
}

nav_msgs::Path to_msg(const Path& path, const std::string& frame, const ros::Time& stamp) {
  nav_msgs::Path m;
  m.header.frame_id = frame;
  m.header.stamp = stamp;
  for (std::size_t i = 0; i < path.size(); ++i) {
    geometry_msgs::PoseStamped ps;
    ps.header = m.header;
    ps.pose = to_msg(path[i].pose);
    m.poses.push_back(ps);
  }
  return m;
}

Path to_path(const nav_msgs::Path& msg) {
  std::vector<Pose2> poses;
  for (const auto& ps : msg.poses) poses.push_back(to_pose2(ps.pose));
  // Each pose's direction is that of the step arriving at it (the first
  // pose's: of the step leaving it), so that a cusp pose ends its segment, as
  // in the core's paths. Zero steps (a repeated pose) keep the direction.
  std::vector<Direction> dirs(poses.size(), Direction::kForward);
  auto step_direction = [&](std::size_t from, std::size_t to, Direction keep) {
    const Pose2& a = poses[from];
    const Pose2& b = poses[to];
    const double along = (b.x_m - a.x_m) * std::cos(b.yaw_rad) + (b.y_m - a.y_m) * std::sin(b.yaw_rad);
    if (std::abs(along) < 1e-9) return keep;
    return along < 0.0 ? Direction::kReverse : Direction::kForward;
  };
  if (poses.size() > 1) dirs[0] = step_direction(0, 1, Direction::kForward);
  for (std::size_t i = 1; i < poses.size(); ++i) dirs[i] = step_direction(i - 1, i, dirs[i - 1]);
  return Path::from_poses(poses, dirs);
}

autodrive::DrivePath to_drive_msg(const Path& path, const std::string& frame, const ros::Time& stamp) {
  autodrive::DrivePath m;
  m.header.frame_id = frame;
  m.header.stamp = stamp;
  for (std::size_t i = 0; i < path.size(); ++i) {
    geometry_msgs::Pose2D p;
    p.x = path[i].pose.x_m;
    p.y = path[i].pose.y_m;
    p.theta = path[i].pose.yaw_rad;
    m.poses.push_back(p);
    m.s_m.push_back(path[i].s_m);
    m.curvature_1pm.push_back(path[i].curvature_1pm);
    m.reverse.push_back(path[i].direction == Direction::kReverse);
  }
  return m;
}

Path to_path(const autodrive::DrivePath& m) {
  const std::size_t n = m.poses.size();
  if (m.s_m.size() != n || m.curvature_1pm.size() != n || m.reverse.size() != n) {
    throw Error("DrivePath",
                "poses, s_m, curvature_1pm and reverse must have the same length (" + std::to_string(n) + " poses)");
  }
  std::vector<PathPoint> pts(n);
  for (std::size_t i = 0; i < n; ++i) {
    PathPoint& p = pts[i];
    p.pose = {m.poses[i].x, m.poses[i].y, m.poses[i].theta};
    p.s_m = m.s_m[i];
    p.curvature_1pm = m.curvature_1pm[i];
    p.direction = m.reverse[i] ? Direction::kReverse : Direction::kForward;
    if (!p.pose.is_finite() || !std::isfinite(p.s_m) || !std::isfinite(p.curvature_1pm)) {
      throw Error("DrivePath: point " + std::to_string(i), "not finite");
    }
    if (i > 0 && p.s_m < pts[i - 1].s_m) throw Error("DrivePath: s_m[" + std::to_string(i) + "]", "decreases");
  }
  return Path(std::move(pts));
}

nav_msgs::OccupancyGrid to_msg(const map::OccupancyGrid& grid, const std::string& frame, const ros::Time& stamp) {
  nav_msgs::OccupancyGrid m;
  m.header.frame_id = frame;
  m.header.stamp = stamp;
  m.info.map_load_time = stamp;
  m.info.resolution = static_cast<float>(grid.resolution_m());
  m.info.width = static_cast<std::uint32_t>(grid.width());
  m.info.height = static_cast<std::uint32_t>(grid.height());
  m.info.origin = to_msg(Pose2{grid.origin().x_m, grid.origin().y_m, 0.0});
  m.data.resize(grid.data().size());
  for (int iy = 0; iy < grid.height(); ++iy) {
    for (int ix = 0; ix < grid.width(); ++ix) {
      const std::int8_t v = grid.at(ix, iy);
      const std::size_t k =
          static_cast<std::size_t>(iy) * static_cast<std::size_t>(grid.width()) + static_cast<std::size_t>(ix);
      m.data[k] = v == map::OccupancyGrid::kUnknown ? -1 : (grid.is_obstacle(ix, iy) ? 100 : 0);
    }
  }
  return m;
}

nav_msgs::Odometry to_odometry(const VehicleState& s, const std::string& frame, const std::string& child,
                               const ros::Time& stamp) {
  nav_msgs::Odometry o;
  o.header.frame_id = frame;
  o.header.stamp = stamp;
  o.child_frame_id = child;
  o.pose.pose = to_msg(s.pose);
  o.twist.twist.linear.x = s.vx_mps;
  o.twist.twist.linear.y = s.vy_mps;
  o.twist.twist.angular.z = s.yaw_rate_radps;
  return o;
}

VehicleState to_state(const nav_msgs::Odometry& odom, double steering_rad) {
  VehicleState s;
  s.pose = to_pose2(odom.pose.pose);
  s.vx_mps = odom.twist.twist.linear.x;
  s.vy_mps = odom.twist.twist.linear.y;
  s.yaw_rate_radps = odom.twist.twist.angular.z;
  s.steering_rad = steering_rad;
  return s;
}

nav_msgs::Odometry to_wheel_odometry(double speed_mps, double yaw_rate_radps, double lateral_mps,
                                     const ros::Time& stamp) {
  nav_msgs::Odometry o;
  o.header.frame_id = "base_link";
  o.header.stamp = stamp;
  o.child_frame_id = "base_link";
  o.pose.pose.orientation.w = 1.0;
  o.twist.twist.linear.x = speed_mps;
  o.twist.twist.linear.y = lateral_mps;
  o.twist.twist.angular.z = yaw_rate_radps;
  return o;
}

sensor_msgs::Imu to_imu(const VehicleState& s, const ros::Time& stamp) {
  sensor_msgs::Imu m;
  m.header.frame_id = "base_link";
  m.header.stamp = stamp;
  m.orientation_covariance[0] = -1.0;  // no orientation (REP-145)
  m.angular_velocity.z = s.yaw_rate_radps;
  m.linear_acceleration.x = s.ax_mps2;
  return m;
}

stack::Measurements to_measurements(const nav_msgs::Odometry& wheels, const sensor_msgs::Imu* imu, double steering_rad,
                                    double lr_m) {
  stack::Measurements m;
  m.t_s = wheels.header.stamp.toSec();
  m.speed_mps = wheels.twist.twist.linear.x;
  m.yaw_rate_radps = wheels.twist.twist.angular.z;
  m.lateral_mps = wheels.twist.twist.linear.y;
  const double yaw_rate = imu ? imu->angular_velocity.z : m.yaw_rate_radps;
  m.motion.vx_mps = m.speed_mps;
  m.motion.yaw_rate_radps = yaw_rate;
  m.motion.vy_mps = m.lateral_mps + lr_m * yaw_rate;
  m.motion.ax_mps2 = imu ? imu->linear_acceleration.x : 0.0;
  m.motion.steering_rad = steering_rad;
  return m;
}

sensor_msgs::PointCloud2 to_cloud(const stack::Scan& scan, const std::string& frame, const ros::Time& stamp) {
  sensor_msgs::PointCloud2 c;
  c.header.frame_id = frame;
  c.header.stamp = stamp;
  sensor_msgs::PointCloud2Modifier mod(c);
  mod.setPointCloud2FieldsByString(1, "xyz");
  mod.resize(scan.hits.size());
  sensor_msgs::PointCloud2Iterator<float> x(c, "x"), y(c, "y"), z(c, "z");
  for (const Point2& h : scan.hits) {
    *x = static_cast<float>(h.x_m);
    *y = static_cast<float>(h.y_m);
    *z = 0.5f;
    ++x, ++y, ++z;
  }
  return c;
}

stack::Scan to_scan(const sensor_msgs::PointCloud2& cloud, const Point2& origin) {
  stack::Scan scan;
  scan.origin = origin;
  if (cloud.width * cloud.height == 0) return scan;
  scan.hits.reserve(cloud.width * cloud.height);
  for (sensor_msgs::PointCloud2ConstIterator<float> x(cloud, "x"), y(cloud, "y"); x != x.end(); ++x, ++y) {
    if (std::isfinite(*x) && std::isfinite(*y)) scan.hits.push_back({*x, *y});
  }
  return scan;
}

std::string to_line(const stack::Event& e) {
  char t[32];
  std::snprintf(t, sizeof t, "%.2f ", e.t_s);
  std::string line = t + e.type;
  if (!e.detail.empty()) line += " " + e.detail;
  return line;
}

stack::Event event_from_line(const std::string& line) {
  stack::Event e;
  const std::size_t a = line.find(' ');
  if (a == std::string::npos || a == 0) throw Error("stack event '" + line + "'", "expected '<t_s> <type>[ <detail>]'");
  try {
    std::size_t used = 0;
    e.t_s = std::stod(line.substr(0, a), &used);
    if (used != a) throw std::invalid_argument("time");
  } catch (const std::exception&) {
    throw Error("stack event '" + line + "'", "the time is not a number");
  }
  const std::size_t b = line.find(' ', a + 1);
  e.type = line.substr(a + 1, b == std::string::npos ? std::string::npos : b - a - 1);
  if (e.type.empty()) throw Error("stack event '" + line + "'", "no type");
  if (b != std::string::npos) e.detail = line.substr(b + 1);
  return e;
}

autodrive::DriveCommand to_msg(const Command& c, const std::string& mode, const ros::Time& stamp) {
  autodrive::DriveCommand m;
  m.header.stamp = stamp;
  m.steering_rad = c.steering_rad;
  m.pedal_pct = c.pedal_pct;
  m.brake_pct = c.brake_pct;
  m.gear = static_cast<std::uint8_t>(c.gear);
  m.mode = mode;
  return m;
}

Command to_command(const autodrive::DriveCommand& m) {
  Command c;
  // A message from outside: clamp what the actuators cannot do, never trust NaN.
  auto finite_or = [](double v, double fallback) { return std::isfinite(v) ? v : fallback; };
  c.steering_rad = finite_or(m.steering_rad, 0.0);
  c.pedal_pct = std::clamp(finite_or(m.pedal_pct, 0.0), 0.0, 100.0);
  c.brake_pct = std::clamp(finite_or(m.brake_pct, 100.0), 0.0, 100.0);
  c.gear = m.gear <= 3 ? static_cast<Gear>(m.gear) : Gear::kPark;
  return c;
}

autodrive::ParkingSpaceArray to_msg(const map::ParkingLot& lot, const std::string& frame, const ros::Time& stamp) {
  autodrive::ParkingSpaceArray m;
  m.header.frame_id = frame;
  m.header.stamp = stamp;
  for (const map::ParkingSpace& s : lot.spaces) {
    autodrive::ParkingSpace p;
    p.id = s.id;
    p.type = s.type == map::SpaceType::kParallel ? "parallel" : "perpendicular";
    p.pose.x = s.center.x_m;
    p.pose.y = s.center.y_m;
    p.pose.theta = s.center.yaw_rad;
    p.length_m = s.length_m;
    p.width_m = s.width_m;
    p.occupied = s.occupied;
    m.spaces.push_back(p);
  }
  return m;
}

namespace {

geometry_msgs::Point point(const Point2& p, double z = 0.0) {
  geometry_msgs::Point g;
  g.x = p.x_m;
  g.y = p.y_m;
  g.z = z;
  return g;
}

// A line marker (LINE_LIST or LINE_STRIP) without points, identity pose.
visualization_msgs::Marker line_marker(const std::string& ns, int type, double width, std::array<float, 4> rgba,
                                       const std::string& frame, const ros::Time& stamp) {
  visualization_msgs::Marker m;
  m.header.frame_id = frame;
  m.header.stamp = stamp;
  m.ns = ns;
  m.type = type;
  m.pose.orientation.w = 1.0;
  m.scale.x = width;
  m.color.r = rgba[0], m.color.g = rgba[1], m.color.b = rgba[2], m.color.a = rgba[3];
  return m;
}

void outline(visualization_msgs::Marker& m, const map::Polygon& poly) {
  for (std::size_t i = 0; i < poly.vertices.size(); ++i) {
    m.points.push_back(point(poly.vertices[i], 0.02));
    m.points.push_back(point(poly.vertices[(i + 1) % poly.vertices.size()], 0.02));
  }
}

}  // namespace

visualization_msgs::MarkerArray space_markers(const map::ParkingLot& lot, const std::string& selected,
                                              const std::string& frame, const ros::Time& stamp) {
  visualization_msgs::MarkerArray arr;
  int id = 0;
  for (const map::ParkingSpace& s : lot.spaces) {
    visualization_msgs::Marker box;
    box.header.frame_id = frame;
    box.header.stamp = stamp;
    box.ns = "spaces";
    box.id = id++;
    box.type = visualization_msgs::Marker::LINE_LIST;
    box.action = visualization_msgs::Marker::ADD;
    box.pose.orientation.w = 1.0;
    box.scale.x = s.id == selected ? 0.15 : 0.06;
    box.color.a = 1.0;
    if (s.id == selected) {
      box.color.r = 1.0f, box.color.g = 0.55f, box.color.b = 0.0f;
    } else if (s.occupied) {
      box.color.r = 0.5f, box.color.g = 0.5f, box.color.b = 0.5f;
    } else {
      box.color.r = 0.1f, box.color.g = 0.8f, box.color.b = 0.2f;
    }
    outline(box, s.outline());
    arr.markers.push_back(box);
    visualization_msgs::Marker text = box;
    text.ns = "space_ids";
    text.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    text.points.clear();
    text.pose = to_msg(s.center);
    text.pose.position.z = 0.3;
    text.scale.z = 0.8;
    text.text = s.id;
    text.color.r = 0.15f, text.color.g = 0.35f, text.color.b = 0.95f;  // readable on free (white) and occupied (black)
    arr.markers.push_back(text);
  }
  // The keep-out zones (the lot's space_crossing): translucent red beyond
  // each other space's mouth strip; none when crossing is allowed.
  visualization_msgs::Marker zones;
  zones.header.frame_id = frame;
  zones.header.stamp = stamp;
  zones.ns = "keep_out";
  zones.id = 0;
  zones.type = visualization_msgs::Marker::TRIANGLE_LIST;
  zones.action = visualization_msgs::Marker::ADD;
  zones.pose.orientation.w = 1.0;
  zones.scale.x = zones.scale.y = zones.scale.z = 1.0;
  zones.color.r = 0.9f, zones.color.g = 0.2f, zones.color.b = 0.2f, zones.color.a = 0.25f;
  const std::vector<std::string> exempt =
      selected.empty() ? std::vector<std::string>{} : std::vector<std::string>{selected};
  for (const map::Polygon& z : map::keep_out_zones(lot, exempt)) {
    for (std::size_t i = 1; i + 1 < z.vertices.size(); ++i) {
      for (const Point2& v : {z.vertices[0], z.vertices[i], z.vertices[i + 1]}) {
        geometry_msgs::Point p;
        p.x = v.x_m;
        p.y = v.y_m;
        p.z = 0.02;
        zones.points.push_back(p);
      }
    }
  }
  if (zones.points.empty()) zones.action = visualization_msgs::Marker::DELETE;
  arr.markers.push_back(zones);
  return arr;
}

visualization_msgs::Marker footprint_markers(const Path& path, const collision::Footprint& fp, double every_m,
                                             const std::string& frame, const ros::Time& stamp) {
  visualization_msgs::Marker m =
      line_marker("footprints", visualization_msgs::Marker::LINE_LIST, 0.03, {0.2f, 0.5f, 1.0f, 0.8f}, frame, stamp);
  double next = 0.0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (path[i].s_m + 1e-9 < next && i + 1 != path.size()) continue;
    outline(m, fp.polygon(path[i].pose));
    next = path[i].s_m + every_m;
  }
  return m;
}

visualization_msgs::Marker tree_marker(const std::vector<planning::TreeEdge>& tree, const std::string& frame,
                                       const ros::Time& stamp) {
  visualization_msgs::Marker m =
      line_marker("search_tree", visualization_msgs::Marker::LINE_LIST, 0.03, {0.6f, 0.6f, 0.6f, 0.6f}, frame, stamp);
  for (const planning::TreeEdge& e : tree) {
    m.points.push_back(point(e.from, 0.02));
    m.points.push_back(point(e.to, 0.02));
  }
  return m;
}

visualization_msgs::Marker prediction_marker(const std::vector<Pose2>& poses, const std::string& frame,
                                             const ros::Time& stamp) {
  visualization_msgs::Marker m = line_marker("mpc_prediction", visualization_msgs::Marker::LINE_STRIP, 0.12,
                                             {1.0f, 0.1f, 0.8f, 1.0f}, frame, stamp);
  for (const Pose2& p : poses) m.points.push_back(point(p.position(), 0.05));
  return m;
}

}  // namespace autodrive::ros_bridge
