#pragma once
// `autodrive can vectors`: frames of every protocol message with random valid
// values, for scripts/cantools_crosscheck.py (an independent decoder).

#include <string>

namespace autodrive::apps {

int run_can_vectors(const std::string& dbc_file, const std::string& out_dir, int count, unsigned seed);

}  // namespace autodrive::apps
