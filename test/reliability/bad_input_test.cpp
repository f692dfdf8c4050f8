// Bad input, one row per case, across every loader and decoder: each must
// fail with an autodrive::Error (or a planner outcome) whose message names the
// file, line or field and what was expected; none may crash, hang or pass.
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "autodrive/control/config_io.hpp"
#include "autodrive/core/error.hpp"
#include "autodrive/hil/candump.hpp"
#include "autodrive/hil/dbc.hpp"
#include "autodrive/hil/protocol.hpp"
#include "autodrive/hil/transport.hpp"
#include "autodrive/map/map_io.hpp"
#include "autodrive/map/parking_lot.hpp"
#include "autodrive/map/route.hpp"
#include "autodrive/map/tpcap.hpp"
#include "autodrive/planning/config_io.hpp"
#include "autodrive/planning/hybrid_astar.hpp"
#include "autodrive/sim/runner.hpp"
#include "autodrive/sim/scenario.hpp"
#include "autodrive/vehicle/params.hpp"

namespace autodrive {
namespace {

const std::string kSrc = AUTODRIVE_SOURCE_DIR;
// One folder per process: ctest runs the rows as parallel processes.
const std::filesystem::path kDir =
    std::filesystem::temp_directory_path() / ("autodrive_bad_input_" + std::to_string(::getpid()));

std::string read(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

/// Writes `text` (with {SRC} replaced by the source tree) to kDir/name.
std::string file(const std::string& name, std::string text) {
  for (std::size_t p; (p = text.find("{SRC}")) != std::string::npos;) text.replace(p, 5, kSrc);
  std::filesystem::create_directories(kDir);
  const std::string path = (kDir / name).string();
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
  return path;
}

/// The shipped file with one line replaced (the first containing `from`).
std::string edited(const std::string& shipped, const std::string& from, const std::string& to) {
  std::string t = read(kSrc + "/" + shipped);
  const std::size_t p = t.find(from);
  if (p == std::string::npos) return "(pattern not in " + shipped + ": " + from + ")";
  const std::size_t e = t.find('\n', p);
  t.replace(p, e - p, to);
  return t;
}

struct Case {
  const char* name;
  std::function<void()> load;
  std::vector<std::string> expect;  ///< substrings of the error message: where, and what
};

const std::string kVan = kSrc + "/config/evan.yaml";
const std::string kThresholds = "occupied_thresh: 0.65\nfree_thresh: 0.196\n";

/// A planner outcome other than solved, as an error (the table's currency).
void plan_or_throw(const Pose2& start, const Pose2& goal) {
  const map::ParkingLot lot = map::load_parking_lot(kSrc + "/maps/parking_lot.lot.yaml");
  const map::OccupancyGrid grid = map::load_map(lot.map_file);
  const planning::PlannerConfig cfg = planning::load_planner_config(kSrc + "/config/planner.yaml");
  planning::HybridAStar planner(cfg, collision::Footprint{4.569, 1.844, 1.048, 0.0}, grid);
  const planning::PlanResult r = planner.plan(start, goal);
  if (r.status != planning::PlanStatus::kSolved) throw Error(planning::to_string(r.status), r.message);
}

std::vector<Case> cases() {
  using namespace std::string_literals;
  const auto vehicle = [](std::string text) {
    return [text] { (void)vehicle::parse_vehicle_params(text, "van.yaml"); };
  };
  const auto planner = [](std::string text) {
    return [text] { (void)planning::parse_planner_config(text, "planner.yaml"); };
  };
  const auto mpc = [](std::string text) { return [text] { (void)control::load_mpc_config(file("mpc.yaml", text)); }; };
  const auto map_yaml = [](std::string text) {
    return [text] { (void)map::load_map(file("map.yaml", text + "negate: 0\n")); };
  };
  const auto lot = [](std::string text) { return [text] { (void)map::load_parking_lot(file("lot.yaml", text)); }; };
  const auto route = [](std::string text) { return [text] { (void)map::load_route(file("route.yaml", text)); }; };
  const auto scenario = [](std::string text) {
    return [text] { (void)sim::load_scenario(file("scenario.yaml", text)); };
  };
  const auto tpcap = [](std::string text) { return [text] { (void)map::parse_tpcap(text, "case.csv"); }; };
  const auto dbc = [](std::string text) { return [text] { (void)hil::DbcDatabase::parse(text, "bus.dbc"); }; };
  const std::string lot_head = "name: l\nmap: {SRC}/maps/parking_lot.yaml\nentrance: {x: 7, y: 9.5, yaw: 0}\n";
  const std::string aisle = "aisles:\n  - {id: a, width_m: 7, centerline: [[6, 9.5], [61, 9.5]]}\n";
  const std::string space =
      "  - {id: A05, type: perpendicular, x: 25.25, y: 3.25, yaw: -1.57, length_m: 5.5, width_m: 2.5}\n";
  const std::string scen =
      "name: s\nmap: {SRC}/maps/parking_lot.lot.yaml\nvehicle: {SRC}/config/evan.yaml\n"
      "planner: {SRC}/config/planner.yaml\ncontroller: {type: pid, config: {SRC}/config/pid.yaml}\n";
  return {
      // vehicle parameters
      {"vehicle: empty file", vehicle(""), {"van.yaml", "expected"}},
      // Cut within a line: every leaf is a flow map {value, unit, source}.
      {"vehicle: truncated", vehicle(read(kVan).substr(0, 1500)), {"van.yaml", "line", "YAML syntax error"}},
      {"vehicle: wrong unit",
       vehicle(edited("config/evan.yaml", "  mass_kg:", "  mass_kg: {value: 3200, unit: lb, source: x}")),
       {"van.yaml", "inertia.mass_kg", "line", "expected unit 'kg', got 'lb'"}},
      {"vehicle: NaN",
       vehicle(edited("config/evan.yaml", "  mass_kg:", "  mass_kg: {value: .nan, unit: kg, source: x}")),
       {"inertia.mass_kg", "finite"}},
      {"vehicle: negative mass",
       vehicle(edited("config/evan.yaml", "  mass_kg:", "  mass_kg: {value: -5, unit: kg, source: x}")),
       {"mass_kg", "> 0"}},
      {"vehicle: infinite wheelbase",
       vehicle(edited("config/evan.yaml", "  wheelbase_m:", "  wheelbase_m: {value: .inf, unit: m, source: x}")),
       {"geometry.wheelbase_m", "finite"}},
      {"vehicle: unknown field",
       vehicle(read(kVan) + "\nturbo: {value: 1, unit: m, source: x}\n"),
       {"turbo", "line", "unknown group"}},
      {"vehicle: text for a number",
       vehicle(edited("config/evan.yaml", "  mass_kg:", "  mass_kg: {value: heavy, unit: kg, source: x}")),
       {"inertia.mass_kg", "expected a number, got 'heavy'"}},
      // planner config
      {"planner: negative step",
       planner("step_length_m: -1\n"),
       {"planner.yaml", "step_length_m", "expected a value >= 0, got -1"}},
      {"planner: zero headings",
       planner("heading_bins: 0\n"),
       {"planner.yaml", "heading_bins", "is 0, expected 8..360"}},
      {"planner: unknown field", planner("step_size: 1\n"), {"step_size", "unknown field"}},
      {"planner: NaN cost", planner("costs: {reverse_factor: .nan}\n"), {"reverse_factor", "finite"}},
      // MPC config
      {"mpc: negative weight", mpc("weights: {w_et: -1}\n"), {"w_et", ">= 0"}},
      {"mpc: horizon 1", mpc("horizon: 1\n"), {"mpc.horizon", "2..200"}},
      {"mpc: huge horizon", mpc("horizon: 1000000\n"), {"mpc.horizon", "2..200"}},
      {"mpc: unknown barrier rule",
       mpc("solver: {mu_strategy: fast}\n"),
       {"solver.mu_strategy", "line 1", "adaptive or monotone"}},
      {"mpc: infinite period", mpc("dt_s: .inf\n"), {"dt_s", "finite"}},
      // map YAML and image
      {"map: negative resolution",
       map_yaml("image: x.pgm\nresolution: -0.1\norigin: [0, 0, 0]\n" + kThresholds),
       {"map.yaml", "resolution", "> 0"}},
      {"map: missing image",
       map_yaml("image: nowhere.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n" + kThresholds),
       {"map.yaml", "nowhere.pgm", "does not exist"}},
      // A name the file system refuses (ENAMETOOLONG; found by fuzz_config_files).
      {"map: image name too long",
       map_yaml("image: " + std::string(300, 'n') + ".pgm\nresolution: 0.1\norigin: [0, 0, 0]\n" + kThresholds),
       {"map.yaml", "cannot be looked up"}},
      {"map: origin of two numbers",
       map_yaml("image: x.pgm\nresolution: 0.1\norigin: [0, 0]\n" + kThresholds),
       {"origin", "expected [x, y, yaw]"}},
      {"map: thresholds swapped",
       map_yaml("image: x.pgm\nresolution: 0.1\norigin: [0, 0, 0]\noccupied_thresh: 0.2\nfree_thresh: 0.6\n"),
       {"free_thresh", "occupied_thresh"}},
      {"map: corrupt image",
       [] {
         file("corrupt.pgm", "P5\n10 10\n255\nshort");
         (void)map::load_map(file(
             "map.yaml", "image: corrupt.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n" + kThresholds + "negate: 0\n"));
       },
       {"corrupt.pgm", "truncated", "10 x 10 pixels need 100 bytes"}},
      {"map: huge image header",
       [] {
         file("huge.pgm", "P5\n100000 100000\n255\n" + std::string(64, '\0'));
         (void)map::load_map(
             file("map.yaml", "image: huge.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n" + kThresholds + "negate: 0\n"));
       },
       {"huge.pgm", "100000 x 100000", "limit"}},
      // parking lot
      {"lot: aisle with one point",
       lot(lot_head + "aisles:\n  - {id: a, width_m: 7, centerline: [[6, 9.5]]}\nspaces:\n" + space),
       {"centerline", ">= 2 points"}},
      {"lot: no spaces", lot(lot_head + aisle + "spaces: []\n"), {"spaces", "non-empty"}},
      {"lot: unknown space type",
       lot(lot_head + aisle +
           "spaces:\n  - {id: A05, type: diagonal, x: 25, y: 3, yaw: 0, length_m: 5.5, width_m: 2.5}\n"),
       {"type", "perpendicular or parallel, got 'diagonal'"}},
      {"lot: negative width",
       lot(lot_head + aisle +
           "spaces:\n  - {id: A05, type: perpendicular, x: 25, y: 3, yaw: 0, length_m: 5.5, width_m: -2}\n"),
       {"width_m", "> 0"}},
      {"lot: duplicate space", lot(lot_head + aisle + "spaces:\n" + space + space), {"duplicate space id 'A05'"}},
      {"lot: unknown space id",
       [] { (void)map::load_parking_lot(kSrc + "/maps/parking_lot.lot.yaml").space("Z99"); },
       {"unknown parking space 'Z99'"}},
      // route
      {"route: one point",
       route("name: r\nmap: {SRC}/maps/route_loop.yaml\nclosed: false\nreference_speed_mps: 2\npoints: [[0, 0]]\n"),
       {"route.yaml", "points", ">= 2 points"}},
      {"route: negative speed",
       route("name: r\nmap: {SRC}/maps/route_loop.yaml\nclosed: false\nreference_speed_mps: -2\npoints: [[0, 0], [1, "
             "0]]\n"),
       {"route.yaml", "reference_speed_mps", "> 0"}},
      {"route: point of three numbers",
       route("name: r\nmap: {SRC}/maps/route_loop.yaml\nclosed: false\nreference_speed_mps: 2\npoints: [[0, 0], [1, 0, "
             "5]]\n"),
       {"route.yaml", "points[1]", "line 5", "expected [x, y]"}},
      // scenario
      {"scenario: misspelt field",
       scenario(scen + "target: {space: B05}\nduraton_s: 60\n"),
       {"scenario.yaml", "duraton_s", "unknown field"}},
      {"scenario: unknown space",
       [scen] { (void)sim::run_scenario(sim::load_scenario(file("scenario.yaml", scen + "target: {space: Z99}\n"))); },
       {"unknown parking space 'Z99'"}},
      {"scenario: missing map",
       [scen] {
         std::string t = scen + "target: {space: B05}\n";
         t.replace(t.find("{SRC}/maps/parking_lot.lot.yaml"), 31, "/nonexistent/lot.yaml");
         (void)sim::run_scenario(sim::load_scenario(file("scenario.yaml", t)));
       },
       {"/nonexistent/lot.yaml", "cannot open"}},
      {"scenario: localisation timeout within the GPS period",
       scenario(scen + "target: {space: B05}\nsafety: {localization_timeout_s: 0.5}\nsensors: {gps: {rate_hz: 1}}\n"),
       {"safety.localization_timeout_s", "must exceed the GPS period"}},
      {"scenario: unknown fault",
       scenario(scen + "target: {space: B05}\nfaults: [{type: meteor, start_s: 1, duration_s: 1}]\n"),
       {"faults[0].type", "line", "got 'meteor'"}},
      {"scenario: CAN fault without CAN",
       scenario(scen + "target: {space: B05}\nfaults: [{type: can_loss, start_s: 1, duration_s: 1}]\n"),
       {"faults[0].type", "can_loss needs the can section"}},
      {"scenario: negative duration",
       scenario(scen + "target: {space: B05}\nduration_s: -1\n"),
       {"scenario.yaml", "duration_s", "expected a value in [0.1, 36000], got -1"}},
      {"scenario: unknown controller",
       scenario(edited("config/scenarios/reverse_parking.yaml", "controller:", "controller: {type: fuzzy}")),
       {"scenario.yaml", "controller", "fuzzy"}},
      // start and goal (the planner's outcome carries the message)
      {"plan: start off the map",
       [] {
         plan_or_throw({-500.0, 0.0, 0.0}, {25.25, 5.0, -1.5708});
       },
       {"invalid_start", "outside the map"}},
      {"plan: start in a parked car",
       [] {
         plan_or_throw({15.25, 3.25, -1.5708}, {25.25, 5.0, -1.5708});
       },
       {"invalid_start", "collides"}},
      {"plan: goal in a parked car",
       [] {
         plan_or_throw({7.0, 9.5, 0.0}, {15.25, 3.25, -1.5708});
       },
       {"invalid_goal", "collides"}},
      {"plan: goal not finite",
       [] {
         plan_or_throw({7.0, 9.5, 0.0}, {std::nan(""), 3.25, 0.0});
       },
       {"invalid_goal", "not finite"}},
      // TPCAP benchmark case
      {"tpcap: truncated", tpcap("1.0,2.0,0.5,"), {"case.csv", "truncated", "needs 7 values, the file has 3"}},
      {"tpcap: NaN", tpcap("1.0,nan,0.5,3,4,0.1,2,1,0,0,1,1,0\n"), {"case.csv", "finite number"}},
      {"tpcap: text", tpcap("x,y,yaw\n"), {"case.csv", "expected a finite number, got 'x'"}},
      // CAN database and traffic
      {"dbc: number that is not one",
       dbc("BO_ 256 X: 8 A\n SG_ S : 0|8@1+ (1,0) [-+00|300] \"\" B\n"),
       {"bus.dbc: line 2", "the minimum", "'-+00'"}},
      {"dbc: signal beyond the frame",
       dbc("BO_ 256 X: 8 A\n SG_ S : 60|8@1+ (1,0) [0|1] \"\" B\n"),
       {"bus.dbc: line 2", "does not fit"}},
      {"can: frame of wrong length",
       [] {
         const auto db = hil::DbcDatabase::load(kSrc + "/config/evan.dbc");
         hil::CanFrame f;
         f.id = hil::Protocol::kSteerCmd;
         f.dlc = 3;
         (void)db.decode(f);
       },
       {"STEER_CMD", "DLC 3, expected 8"}},
      {"candump: not a line",
       [] { (void)hil::parse_candump_line("can0 100#ZZ", "bus.log:7"); },
       {"bus.log:7", "not a candump line"}},
      {"candump: odd payload",
       [] { (void)hil::parse_candump_line("(1.000000) can0 100#ABC", "bus.log:8"); },
       {"bus.log:8", "3 hex digits"}},
      {"socketcand: DLC 9",
       [] { (void)hil::parse_socketcand_send("< send 101 9 1 2 3 4 5 6 7 8 9 >"); },
       {"socketcand", "DLC 9 > 8"}},
      {"socketcand: no closing bracket",
       [] { (void)hil::parse_socketcand_send("< send 101 1 ff"); },
       {"socketcand", "no closing >"}},
      {"can bus: unknown scheme",
       [] { (void)hil::open_bus("vcan0"); },
       {"vcan0", "unknown scheme", "socketcand://HOST:PORT/BUS"}},
      {"can bus: port out of range",
       [] { (void)hil::open_bus("socketcand://127.0.0.1:70000/can0"); },
       {"socketcand://127.0.0.1:70000/can0", "port '70000'"}},
      {"can bus: no bus name",
       [] { (void)hil::open_bus("socketcand://127.0.0.1:29536"); },
       {"socketcand://127.0.0.1:29536", "no port or bus"}},
      // command line values
      {"cli: unknown direction",
       [] { (void)planning::parse_parking_choice("sideways", "--direction"); },
       {"--direction", "sideways"}},
  };
}

class BadInput : public ::testing::TestWithParam<std::size_t> {};

TEST_P(BadInput, IsAnErrorThatSaysWhatAndWhere) {
  static const std::vector<Case> all = cases();
  const Case& c = all[GetParam()];
  std::string message = "(no error)";
  try {
    c.load();
  } catch (const Error& e) {
    message = e.what();
  }
  RecordProperty("message", message);
  for (const std::string& s : c.expect) EXPECT_NE(message.find(s), std::string::npos) << c.name << ": " << message;
}

INSTANTIATE_TEST_SUITE_P(Table, BadInput, ::testing::Range<std::size_t>(0, cases().size()),
                         [](const ::testing::TestParamInfo<std::size_t>& param_info) {
                           std::string n = cases()[param_info.param].name;
                           for (char& ch : n) {
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           }
                           return n;
                         });

}  // namespace
}  // namespace autodrive
