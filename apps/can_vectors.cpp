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

#include <thread>

#include "autodrive/hil/protocol.hpp"
#include "autodrive/hil/transport.hpp"

#include "process.hpp"

namespace autodrive::apps {
int run_canhub(const std::string& host, int port, const std::string& bus, double seconds) {
  hil::CanHub hub(host, port, bus);
  std::printf("canhub: socketcand bus '%s' on %s:%d\n", bus.c_str(), host.c_str(), hub.port());
  std::fflush(stdout);
  const StopOnSignal stop;
  const auto t0 = std::chrono::steady_clock::now();
  while (!StopOnSignal::requested()) {
    if (seconds > 0.0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > seconds) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::printf("canhub: relayed %llu frames\n", static_cast<unsigned long long>(hub.frames_relayed()));
  return 0;
}

int run_can_echo(const std::string& dbc_file, const std::string& host, int port, int frames, double timeout_s) {
  hil::Protocol protocol(hil::DbcDatabase::load(dbc_file));
  auto bus = hil::open_socketcand(host, port, "can0");
  int answered = 0, rejected = 0;
  hil::CanFrame f;
  while (answered < frames && bus->receive(f, timeout_s)) {
    if (f.id != hil::Protocol::kSteerCmd) continue;
    const hil::FrameCheck c = protocol.check(f);
    if (c != hil::FrameCheck::kOk) {
      std::fprintf(stderr, "can echo: rejected a STEER_CMD: %s\n", hil::to_string(c));
      ++rejected;
      continue;
    }
    const hil::SteerCommand cmd = protocol.steer_command(f);
    bus->send(protocol.encode(hil::EpsStatus{cmd.angle_rad, 0.0, 0.0, false, 0}));
    ++answered;
  }
  std::printf("can echo: answered %d, rejected %d\n", answered, rejected);
  return answered == frames ? 0 : 1;
}

}  // namespace autodrive::apps
