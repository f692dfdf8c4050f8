#pragma once
// Whole-file reads for the loaders (private to the library).

#include <fstream>
#include <sstream>
#include <string>

#include "autodrive/core/error.hpp"

namespace autodrive::util {

/// The file's contents; throws autodrive::Error "<path>: cannot open <what>".
inline std::string read_text_file(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, "cannot open " + what);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace autodrive::util
