#include "autodrive/map/tpcap.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "autodrive/core/angles.hpp"
#include "autodrive/core/error.hpp"

#include "util/files.hpp"
#include "util/numbers.hpp"

namespace autodrive::map {

TpcapCase parse_tpcap(const std::string& text, const std::string& origin) {
  std::vector<double> v;
  std::string token;
  std::size_t index = 0;
  auto flush = [&] {
    // trim
    const auto b = token.find_first_not_of(" \t\r");
    const auto e = token.find_last_not_of(" \t\r");
    const std::string t = b == std::string::npos ? "" : token.substr(b, e - b + 1);
    token.clear();
    if (t.empty()) return;
    ++index;
    const auto d = util::to_double(t);
    if (!d || !std::isfinite(*d)) {
      throw Error(origin + ": value " + std::to_string(index), "expected a finite number, got '" + t + "'");
    }
    v.push_back(*d);
  };
  for (char c : text) {
    if (c == ',' || c == '\n') {
      flush();
    } else {
      token.push_back(c);
    }
  }
  flush();

  auto need = [&](std::size_t n, const std::string& what) {
    if (v.size() < n) {
      throw Error(origin, "truncated: " + what + " needs " + std::to_string(n) + " values, the file has " +
                              std::to_string(v.size()));
    }
  };
  need(7, "start, goal and the obstacle count");
  const double n_obs_d = v[6];
  if (n_obs_d < 0 || n_obs_d != std::floor(n_obs_d) || n_obs_d > 10000) {
    throw Error(origin + ": value 7", "expected a non-negative integer obstacle count, got " + std::to_string(n_obs_d));
  }
  const std::size_t n_obs = static_cast<std::size_t>(n_obs_d);
  need(7 + n_obs, "the vertex counts of " + std::to_string(n_obs) + " obstacles");
  std::size_t expected = 7 + n_obs;
  std::vector<std::size_t> counts(n_obs);
  for (std::size_t i = 0; i < n_obs; ++i) {
    const double c = v[7 + i];
    if (c < 3 || c != std::floor(c) || c > 100000) {
      throw Error(
          origin + ": value " + std::to_string(8 + i),
          "obstacle " + std::to_string(i + 1) + ": expected an integer vertex count >= 3, got " + std::to_string(c));
    }
    counts[i] = static_cast<std::size_t>(c);
    expected += 2 * counts[i];
  }
  if (v.size() != expected) {
    throw Error(origin,
                "the counts imply " + std::to_string(expected) + " values, the file has " + std::to_string(v.size()));
  }

  TpcapCase out;
  out.name = std::filesystem::path(origin).stem().string();
  out.offset = {v[0], v[1]};
  auto local = [&](double x, double y) { return Point2{x - out.offset.x_m, y - out.offset.y_m}; };
  out.start = {0.0, 0.0, wrap_angle(v[2])};
  const Point2 g = local(v[3], v[4]);
  out.goal = {g.x_m, g.y_m, wrap_angle(v[5])};
  std::size_t k = 7 + n_obs;
  for (std::size_t i = 0; i < n_obs; ++i) {
    Polygon p;
    for (std::size_t j = 0; j < counts[i]; ++j, k += 2) p.vertices.push_back(local(v[k], v[k + 1]));
    p.validate(origin + ": obstacle " + std::to_string(i + 1));
    out.obstacles.push_back(std::move(p));
  }
  return out;
}

TpcapCase load_tpcap(const std::string& path) {
  return parse_tpcap(util::read_text_file(path, "TPCAP case file"), path);
}

}  // namespace autodrive::map
