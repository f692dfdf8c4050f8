#pragma once
// Shared by the libFuzzer targets: the contract under test is that a parser
// either returns or throws autodrive::Error. Any other exception is a finding
// (abort, so libFuzzer saves the input); so are crashes, leaks and UB, which
// ASan and UBSan turn into aborts.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "autodrive/core/error.hpp"

namespace autodrive::fuzz {

template <typename F>
void expect_value_or_error(F&& f) {
  try {
    f();
  } catch (const autodrive::Error&) {
    // the documented outcome for bad input
  } catch (const std::exception& e) {
    std::fprintf(stderr, "finding: a parser threw something other than autodrive::Error: %s\n", e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "finding: a parser threw a non-std exception\n");
    std::abort();
  }
}

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// A file of this process under the temp directory, rewritten per input (the
/// loaders under test take paths).
inline std::string write_temp(const std::string& name, const std::string& content) {
  const auto dir = std::filesystem::temp_directory_path() / ("autodrive_fuzz_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path, std::ios::binary | std::ios::trunc) << content;
  return path.string();
}

}  // namespace autodrive::fuzz
