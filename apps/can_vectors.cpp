#include "can_vectors.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include <nlohmann/json.hpp>

#include "autodrive/core/error.hpp"
#include "autodrive/hil/candump.hpp"
#include "autodrive/hil/dbc.hpp"

namespace autodrive::apps {

int run_can_vectors(const std::string& dbc_file, const std::string& out_dir, int count, unsigned seed) {
  const hil::DbcDatabase db = hil::DbcDatabase::load(dbc_file);
  std::filesystem::create_directories(out_dir);
  std::ofstream vectors(out_dir + "/vectors.jsonl"), log(out_dir + "/can.log");
  if (!vectors || !log) throw Error(out_dir, "cannot write the vectors");
  std::mt19937 gen(seed);
  double t = 1700000000.0;
  int n = 0;
  for (const hil::DbcMessage& m : db.messages()) {
    for (int k = 0; k < count; ++k) {
      hil::SignalValues v;
      for (const hil::DbcSignal& s : m.signals) {
        std::uniform_real_distribution<double> d(s.minimum, s.maximum);
        v[s.name] = d(gen);
      }
      hil::CanFrame f = db.encode(m.name, v);
      f.data[7] = hil::crc8_j1850(f.data.data(), 7);  // the protocol's CRC (a signal like any other)
      const hil::SignalValues decoded = db.decode(f);
      char hex[17];
      for (int i = 0; i < 8; ++i) std::snprintf(hex + 2 * i, 3, "%02x", f.data[static_cast<std::size_t>(i)]);
      vectors << nlohmann::json{{"message", m.name}, {"id", m.id}, {"hex", hex}, {"values", decoded}}.dump() << "\n";
      log << hil::candump_line(t, "can0", f) << "\n";
      t += 0.01;
      ++n;
    }
  }
  std::printf("wrote %d frames of %zu messages to %s (vectors.jsonl, can.log)\n", n, db.messages().size(),
              out_dir.c_str());
  return 0;
}

}  // namespace autodrive::apps
