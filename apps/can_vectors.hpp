#pragma once
// `autodrive can vectors`: frames of every protocol message with random valid
// values, for scripts/cantools_crosscheck.py (an independent decoder).

#include <string>

namespace autodrive::apps {

int run_can_vectors(const std::string& dbc_file, const std::string& out_dir, int count, unsigned seed);

}  // namespace autodrive::apps

namespace autodrive::apps {

/// `autodrive canhub`: the socketcand-protocol bus server, until SIGINT/SIGTERM
/// (or for `seconds` > 0).
int run_canhub(const std::string& host, int port, const std::string& bus, double seconds);

/// `autodrive can echo`: joins a socketcand bus and answers each valid
/// STEER_CMD with an EPS_STATUS at the commanded angle (the rig's reply; used
/// by the python-can test). Exits after `frames` answers or `timeout_s` idle.
int run_can_echo(const std::string& dbc_file, const std::string& host, int port, int frames, double timeout_s);

}  // namespace autodrive::apps
