#include "autodrive/core/error.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "autodrive/core/command.hpp"
#include "autodrive/core/validate.hpp"

namespace autodrive {

Error::Error(const std::string& where, const std::string& problem)
    : std::runtime_error(where.empty() ? problem : where + ": " + problem), where_(where), problem_(problem) {}

Error::~Error() = default;

Error Error::within(const std::string& outer) const {
  return Error(where_.empty() ? outer : outer + ": " + where_, problem_);
}

namespace detail {
void check_failed(const char* expr, const char* file, int line, const std::string& msg) {
  std::fprintf(stderr, "autodrive: check failed: %s at %s:%d: %s\n", expr, file, line, msg.c_str());
  std::abort();
}
}  // namespace detail

const char* to_string(Gear g) noexcept {
  switch (g) {
    case Gear::kPark:
      return "P";
    case Gear::kReverse:
      return "R";
    case Gear::kNeutral:
      return "N";
    case Gear::kDrive:
      return "D";
  }
  return "?";
}

namespace require {
namespace {
std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}
}  // namespace

void finite(double value, const std::string& field) {
  if (!std::isfinite(value)) throw Error(field, "expected a finite number, got " + num(value));
}
void positive(double value, const std::string& field) {
  finite(value, field);
  if (!(value > 0.0)) throw Error(field, "expected a value > 0, got " + num(value));
}
void non_negative(double value, const std::string& field) {
  finite(value, field);
  if (!(value >= 0.0)) throw Error(field, "expected a value >= 0, got " + num(value));
}
void in_range(double value, double lo, double hi, const std::string& field) {
  finite(value, field);
  if (!(value >= lo && value <= hi)) {
    throw Error(field, "expected a value in [" + num(lo) + ", " + num(hi) + "], got " + num(value));
  }
}
void less(double a, const std::string& field_a, double b, const std::string& field_b) {
  if (!(a < b)) {
    throw Error(field_a, "expected " + field_a + " (" + num(a) + ") < " + field_b + " (" + num(b) + ")");
  }
}
}  // namespace require

}  // namespace autodrive
