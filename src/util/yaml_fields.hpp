#pragma once
// Typed access to YAML fields with autodrive::Error messages that name the
// file, the field path and the line. Private to the library's loaders.

#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "autodrive/core/error.hpp"
#include "autodrive/core/pose.hpp"

#include "util/numbers.hpp"

namespace autodrive::util {

inline std::string yaml_line(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return m.line >= 0 ? " (line " + std::to_string(m.line + 1) + ")" : "";
}

/// Parses YAML text; syntax errors become autodrive::Error with the line.
inline YAML::Node parse_yaml(const std::string& text, const std::string& origin) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(origin + ": line " + std::to_string(e.mark.line + 1), "YAML syntax error: " + e.msg);
  }
}

inline YAML::Node load_yaml_file(const std::string& path, const std::string& what) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw Error(path, "cannot open " + what);
  } catch (const YAML::Exception& e) {
    throw Error(path + ": line " + std::to_string(e.mark.line + 1), "YAML syntax error: " + e.msg);
  }
}

/// A required child; `where` is the dotted path used in messages.
inline YAML::Node require_field(const YAML::Node& parent, const std::string& key, const std::string& where) {
  if (!parent.IsMap()) throw Error(where + yaml_line(parent), "expected a map");
  const YAML::Node n = parent[key];
  if (!n) throw Error(where.empty() ? key : where + "." + key, "missing field");
  return n;
}

/// A file named in `file`: relative names are relative to `file`'s folder.
inline std::string resolve_beside(const std::string& file, const std::string& name) {
  std::filesystem::path p = name;
  if (p.is_relative()) p = std::filesystem::path(file).parent_path() / p;
  return p.string();
}

inline double as_number(const YAML::Node& n, const std::string& where) {
  if (!n.IsScalar()) throw Error(where + yaml_line(n), "expected a number");
  const std::string& t = n.Scalar();
  if (t == ".nan" || t == ".NaN" || t == "nan" || t == "NaN") return std::numeric_limits<double>::quiet_NaN();
  if (t == ".inf" || t == "inf" || t == "+.inf") return std::numeric_limits<double>::infinity();
  if (t == "-.inf" || t == "-inf") return -std::numeric_limits<double>::infinity();
  if (const auto d = to_double(t)) return *d;
  throw Error(where + yaml_line(n), "expected a number, got '" + t + "'");
}

/// A finite number.
inline double as_finite(const YAML::Node& n, const std::string& where) {
  const double d = as_number(n, where);
  if (!std::isfinite(d)) throw Error(where + yaml_line(n), "expected a finite number, got '" + n.Scalar() + "'");
  return d;
}

/// A point written as [x, y] with finite coordinates.
inline Point2 as_point(const YAML::Node& n, const std::string& where) {
  if (!n.IsSequence() || n.size() != 2) throw Error(where + yaml_line(n), "expected [x, y]");
  return {as_finite(n[0], where + "[0]"), as_finite(n[1], where + "[1]")};
}

inline std::string as_string(const YAML::Node& n, const std::string& where) {
  if (!n.IsScalar()) throw Error(where + yaml_line(n), "expected a string");
  return n.Scalar();
}

inline bool as_bool(const YAML::Node& n, const std::string& where) {
  if (n.IsScalar()) {
    const std::string& t = n.Scalar();
    if (t == "true" || t == "True" || t == "1") return true;
    if (t == "false" || t == "False" || t == "0") return false;
  }
  throw Error(where + yaml_line(n), "expected true/false (or 1/0)");
}

inline int as_int(const YAML::Node& n, const std::string& where) {
  const double d = as_finite(n, where);
  if (d != std::floor(d) || std::abs(d) > 1e9) throw Error(where + yaml_line(n), "expected an integer");
  return static_cast<int>(d);
}

/// Config loaders: a table from field name to a setter; apply_fields() runs
/// the setters of a YAML map and rejects any field not in the table.
using FieldSetter = std::function<void(const YAML::Node&, const std::string&)>;
using FieldTable = std::map<std::string, FieldSetter>;

inline void apply_fields(const YAML::Node& node, const std::string& prefix, const FieldTable& table) {
  if (!node.IsMap()) throw Error(prefix + yaml_line(node), "expected a map");
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    const std::string where = prefix.empty() ? key : prefix + "." + key;
    const auto it = table.find(key);
    if (it == table.end()) throw Error(where + yaml_line(kv.first), "unknown field");
    it->second(kv.second, where);
  }
}

inline FieldSetter set_number(double& target) {
  return [&target](const YAML::Node& n, const std::string& w) { target = as_finite(n, w); };
}
inline FieldSetter set_int(int& target) {
  return [&target](const YAML::Node& n, const std::string& w) { target = as_int(n, w); };
}
inline FieldSetter set_bool(bool& target) {
  return [&target](const YAML::Node& n, const std::string& w) { target = as_bool(n, w); };
}
/// A name from a fixed list, stored as its value; anything else is
/// "expected a, b or c, got 'x'" with the field and line.
template <typename T>
FieldSetter set_choice(T& target, std::vector<std::pair<std::string, T>> choices) {
  return [&target, choices = std::move(choices)](const YAML::Node& n, const std::string& w) {
    const std::string v = as_string(n, w);
    std::string names;
    for (std::size_t i = 0; i < choices.size(); ++i) {
      if (choices[i].first == v) {
        target = choices[i].second;
        return;
      }
      names += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i].first;
    }
    throw Error(w + yaml_line(n), "expected " + names + ", got '" + v + "'");
  };
}
/// A pose written as {x, y, yaw} (all three required).
inline Pose2 as_pose(const YAML::Node& n, const std::string& where) {
  Pose2 p;
  const FieldTable t = {{"x", set_number(p.x_m)}, {"y", set_number(p.y_m)}, {"yaw", set_number(p.yaw_rad)}};
  for (const char* k : {"x", "y", "yaw"}) require_field(n, k, where);
  apply_fields(n, where, t);
  return p;
}
inline FieldSetter set_pose(Pose2& target) {
  return [&target](const YAML::Node& n, const std::string& w) { target = as_pose(n, w); };
}
/// A field that documents the file (name, description) and sets nothing.
inline FieldSetter ignore_field() {
  return [](const YAML::Node&, const std::string&) {};
}
/// A nested map with its own table.
inline FieldSetter nested(const FieldTable& table) {
  return [&table](const YAML::Node& n, const std::string& w) { apply_fields(n, w, table); };
}

}  // namespace autodrive::util
