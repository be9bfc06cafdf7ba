// The options of a replay: --set KEY=VALUE against the localizer key table (localizer_settings.h:
// every key accepted and read back, every accepted key in the table, degrees converted, errors
// naming option, key and what is allowed), and the fault options (--every, --beam-dropout, ...),
// on the synthetic room log of room_log.h.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <string>
#include <tuple>
#include <variant>
#include <vector>

#include "cli_support.h"
#include "config/config_error.h"
#include "harness/run/localizer_settings.h"
#include "room_log.h"
#include "test_support.h"

using namespace hallway;
namespace fs = std::filesystem;
using test::cli;
using test::RoomLog;
using test::write_room_dataset;

// ---- --set KEY=VALUE and the key table (localizer_settings.h) ----

namespace {

// The value a key's example reads back as.
harness::SettingValue parsed_example(const harness::SettingValue& like, const std::string& text) {
  if (std::holds_alternative<bool>(like)) return text == "true";
  if (std::holds_alternative<double>(like)) return std::stod(text);
  return text;
}

bool same_value(const harness::SettingValue& a, const harness::SettingValue& b) {
  if (a.index() != b.index()) return false;
  if (const double* x = std::get_if<double>(&a)) return std::abs(*x - std::get<double>(b)) <= 1e-9 * std::abs(*x);
  return a == b;
}

std::string config_error(const std::vector<std::string>& sets) {
  try {
    harness::apply_localizer_settings(sets, {});
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "no error";
}

// The keys the reader allows in `localizer.<section>` (section empty: the block itself), from
// its unknown-key message.
std::vector<std::string> allowed_keys(const std::string& section) {
  const std::string probe = "localizer." + (section.empty() ? "" : section + ".") + "no_such_key=1";
  return test::allowed_here(config_error({probe}));
}

}  // namespace

TEST_CASE("every key of the key table is accepted by --set and reads back what was set", "[settings]") {
  const harness::LocalizerBlock defaults;
  REQUIRE(harness::localizer_keys().size() > 40);
  for (const harness::LocalizerKey& k : harness::localizer_keys()) {
    INFO(k.key << "=" << k.example);
    const harness::SettingValue before = k.get(defaults);
    const harness::LocalizerBlock set = harness::apply_localizer_settings({k.key + "=" + k.example}, defaults);
    const harness::SettingValue after = k.get(set);
    CHECK(same_value(after, parsed_example(before, k.example)));
    CHECK_FALSE(same_value(after, before));  // the example does change the setting
    // ... and no other: each key is bound to a member of its own.
    for (const harness::LocalizerKey& other : harness::localizer_keys())
      if (other.key != k.key) CHECK(other.same(set, defaults));
    // The written form reads back too (what metrics.json records can be given to --set).
    const harness::LocalizerBlock again =
        harness::apply_localizer_settings({k.key + "=" + harness::setting_text(after)}, defaults);
    CHECK(same_value(k.get(again), after));
  }
}

TEST_CASE("every key the --set reader accepts has a row in the key table", "[settings]") {
  std::set<std::string> rows;
  for (const auto& k : harness::localizer_keys()) rows.insert(k.key);
  const std::vector<std::string> top = allowed_keys("");
  REQUIRE(top.size() >= 9);
  std::size_t leaves = 0;
  for (const std::string& key : top) {
    const std::string full = "localizer." + key;
    const bool section =
        std::any_of(rows.begin(), rows.end(), [&](const std::string& r) { return r.rfind(full + ".", 0) == 0; });
    if (!section) {
      INFO(full << " is read by read_localizer but has no row in localizer_keys()");
      CHECK(rows.count(full) == 1);
      ++leaves;
      continue;
    }
    for (const std::string& leaf : allowed_keys(key)) {
      INFO("localizer." << key << "." << leaf << " is read but has no row in localizer_keys()");
      CHECK(rows.count(full + "." + leaf) == 1);
      ++leaves;
    }
  }
  CHECK(leaves == rows.size());  // and no row names a key the reader does not read
}

TEST_CASE("settings given with --set convert degrees, apply in order and names option, key and what is allowed",
          "[settings]") {
  harness::LocalizerBlock b = harness::apply_localizer_settings(
      {"localizer.csm.angular_window_deg=10", "localizer.fusion.p=0.5", "localizer.fusion.p=0.7",
       "localizer.map_resolution_m=0.1", "localizer.environment.pairing=longest"},
      {});
  CHECK(b.config.csm.angular_window_rad == Approx(localizer::deg_to_rad(10.0)));
  CHECK(b.config.fusion.p == 0.7);
  CHECK(b.map_resolution_m == 0.1);
  CHECK(b.config.environment.pairing == localizer::LinePairing::kLongestAndNeighbours);
  // A later --set keeps what an earlier one set in the same sub-map.
  b = harness::apply_localizer_settings({"localizer.environment.d_m=0.4"}, b);
  CHECK(b.config.environment.pairing == localizer::LinePairing::kLongestAndNeighbours);
  CHECK(b.config.csm.angular_window_rad == Approx(localizer::deg_to_rad(10.0)));

  CHECK(config_error({"localizer.csm.linear_window_m=9"}) ==
        "option --set localizer.csm.linear_window_m=9: key 'localizer.csm.linear_window_m': expected a number in "
        "[0, 5], got 9");
  CHECK_THAT(config_error({"localizer.csm.linear_window=0.4"}),
             Catch::StartsWith("option --set localizer.csm.linear_window=0.4: key 'localizer.csm.linear_window': "
                               "unknown key; allowed here: ") &&
                 Catch::Contains("linear_window_m"));
  CHECK_THAT(config_error({"localizer.environment.pairing=best"}),
             Catch::Contains("key 'localizer.environment.pairing': expected one of adjacent, longest, got 'best'"));
  CHECK_THAT(config_error({"localizer.fusion.p"}), Catch::Contains("expected KEY=VALUE"));
  CHECK_THAT(config_error({"csm.linear_window_m=0.4"}), Catch::Contains("start with 'localizer.'"));
  CHECK_THAT(config_error({"localizer.csm=0.4"}), Catch::Contains("key 'localizer.csm': expected a map"));
  CHECK_THAT(config_error({"localizer.csm..x=1"}), Catch::Contains("empty name"));
}

TEST_CASE("replay and bench keyframes take --set, a bad one is exit 2 naming it, the JSON records every key",
          "[settings][cli]") {
  test::TempDir dir("replay_set");
  const RoomLog room = write_room_dataset(dir, 40);
  const fs::path out = dir.path() / "out";
  const auto [code, err] =
      cli({"replay", room.folder, "--out", out.string(), "--no-figures", "--variants", "csm", "--set",
           "localizer.csm.linear_window_m=0.4", "--set", "localizer.csm.angular_window_deg=10"});
  INFO(err);
  REQUIRE(code == 0);
  const std::string metrics = test::read_file((out / "room/metrics.json").string());
  CHECK_THAT(metrics, Catch::Contains("\"localizer.csm.linear_window_m\": 0.4,") &&
                          Catch::Contains("\"localizer.csm.angular_window_deg\": 10,") &&
                          Catch::Contains("\"faults\": {") && Catch::Contains("\"any\": false"));
  for (const auto& k : harness::localizer_keys()) CHECK_THAT(metrics, Catch::Contains("\"" + k.key + "\": "));

  const auto [bad, bad_err] =
      cli({"replay", room.folder, "--out", out.string(), "--no-figures", "--set", "localizer.csm.linear_window_m=-1"});
  CHECK(bad == 2);
  CHECK_THAT(bad_err, Catch::Contains("option --set localizer.csm.linear_window_m=-1") &&
                          Catch::Contains("expected a number in [0, 5]"));

  const fs::path json = dir.path() / "kf.json";
  const auto [kf, kf_err] = cli({"bench", "keyframes", room.folder, "--matchers", "csm", "--repeat", "1", "--out",
                                 json.string(), "--set", "localizer.csm.linear_window_m=0.2"});
  INFO(kf_err);
  CHECK(kf == 0);
  const std::string bench = test::read_file(json.string());
  CHECK_THAT(bench, Catch::Contains("\"localizer_config\": {") &&
                        Catch::Contains("\"localizer.csm.linear_window_m\": 0.2,") &&
                        Catch::Contains("\"localizer.csm.angular_window_deg\": 15,"));  // the protocol's window
  CHECK(cli({"bench", "keyframes", room.folder, "--set", "localizer.nope=1"}).first == 2);
}

// ---- Faults on a replay (log_faults.h) ----

TEST_CASE("a replay with --every scores only the replayed keyframes and relations and says which scans ran",
          "[faults][cli]") {
  test::TempDir dir("replay_every");
  const RoomLog room = write_room_dataset(dir, 60);  // keyframes at scans 2, 6, 10, ...: every 4th
  const fs::path out = dir.path() / "out";
  const auto [code, err] = cli({"replay", room.folder, "--out", out.string(), "--no-figures", "--variants",
                                "odometry,csm", "--every", "8", "--beam-dropout", "0.2", "--fault-seed", "3"});
  INFO(err);
  REQUIRE(code == 0);
  const std::string metrics = test::read_file((out / "room/metrics.json").string());
  // From scan 2, every 8th scan: 2, 10, 18, ...; the held-out keyframes (6, 14, 22, ...) all
  // dropped; of the relations, only the first keyframe to the last (2 -> 58) is not replayed.
  CHECK_THAT(metrics, Catch::Contains("\"scans\": 8,") && Catch::Contains("\"every\": 8,") &&
                          Catch::Contains("\"beam_dropout\": 0.2,") && Catch::Contains("\"fault_seed\": 3,") &&
                          Catch::Contains("\"any\": true") && Catch::Contains("\"ape_count\": 0"));
  const std::string per_scan = test::read_file((out / "room/per_scan.csv").string());
  CHECK_THAT(per_scan, Catch::Contains("\n2,10.4") && Catch::Contains("\n10,12.0") && Catch::Contains("\n58,21.6"));
  CHECK_THAT(test::read_file((out / "room/timing.csv").string()), Catch::Contains("\n18,"));

  // --every 4 keeps every keyframe's scan: every held-out keyframe is scored.
  const auto [code4, err4] = cli({"replay", room.folder, "--out", out.string(), "--no-figures", "--variants", "csm",
                                  "--every", "4", "--start-offset", "0.05,-0.05,1", "--odometry-bias", "0.02"});
  INFO(err4);
  REQUIRE(code4 == 0);
  const std::string m4 = test::read_file((out / "room/metrics.json").string());
  CHECK_THAT(m4, Catch::Contains("\"ape_count\": " + std::to_string(room.keyframes / 2)) &&
                     Catch::Contains("\"odometry_bias\": 0.02,") && Catch::Contains("\"start_offset\": [") &&
                     Catch::Contains("\"range_max_m\": null"));
}

TEST_CASE("fault options out of range are exit 2 naming the option and the range", "[faults][cli]") {
  test::TempDir dir("replay_fault_args");
  const RoomLog room = write_room_dataset(dir, 20);
  const auto replay = [&](const std::string& option, const std::string& value) {
    return cli({"replay", room.folder, "--out", dir.file("out"), "--no-figures", option, value});
  };
  for (const auto& [option, value, range] :
       std::vector<std::tuple<std::string, std::string, std::string>>{{"--every", "0", "[1, 1000]"},
                                                                      {"--beam-dropout", "1", "[0, 1)"},
                                                                      {"--beam-dropout", "-0.1", "[0"},
                                                                      {"--range-max", "0", "(0, 1000]"},
                                                                      {"--odometry-bias", "0.9", "[-0.5"},
                                                                      {"--start-offset", "1,2", "DX,DY,DTHETA_DEG"},
                                                                      {"--start-offset", "1,2,200", "[-180"},
                                                                      {"--fault-seed", "x", "whole number"}}) {
    INFO(option << " " << value);
    const auto [code, err] = replay(option, value);
    CHECK(code == 2);
    CHECK_THAT(err, Catch::Contains("option " + option) && Catch::Contains(range));
  }
  CHECK_FALSE(fs::exists(dir.file("out")));
}
