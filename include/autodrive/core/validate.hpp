#pragma once
// Helpers for config validate() functions: each throws autodrive::Error naming
// the field, the value found and what is allowed.

#include <string>

namespace autodrive::require {

void finite(double value, const std::string& field);
void positive(double value, const std::string& field);                                  ///< finite and > 0
void non_negative(double value, const std::string& field);                              ///< finite and >= 0
void in_range(double value, double lo, double hi, const std::string& field);            ///< finite, lo <= v <= hi
void less(double a, const std::string& field_a, double b, const std::string& field_b);  ///< a < b

}  // namespace autodrive::require
