// A scenario file as input (harness/simulate/scenario.h): bad input is exit 2 with a message naming
// file, line and key and nothing written; a world that is a folder, a key that is a list, a start
// inside a wall or outside the world, a map past 10^8 cells, YAML nested a thousand deep and the
// largest seeds are each refused or handled by name.
#include <sys/stat.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "cli_support.h"
#include "config/config_error.h"
#include "harness/simulate/scenario.h"
#include "short_scenario.h"
#include "test_support.h"

using namespace hallway;
namespace fs = std::filesystem;

namespace {

using test::cli;
using test::short_scenario;

// The message of the ConfigError that loading the scenario at path throws, or "" when it loads.
std::string load_error(const std::string& path) {
  try {
    harness::load_scenario(path);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("bad scenario input is rejected with exit 2, a message naming file, line and key, and nothing written",
          "[harness][loader]") {
  test::TempDir dir("loader");
  struct Case {
    std::string name, extra, route, expect_in_message;
  };
  const std::string ok_route = "  speed_mps: 0.5\n  waypoints: [[8.0, 2.0]]\n";
  const std::vector<Case> cases{
      {"unknown_key", "no_such_key_here: 1\n", ok_route, "no_such_key_here"},
      {"malformed", "localizer: {csm: [1, 2\n", ok_route, "YAML syntax error"},
      {"wrong_type", "seeds: many\n", ok_route, "seeds"},
      {"negative_resolution", "localizer:\n  map_resolution_m: -0.05\n", ok_route, "map_resolution_m"},
      // A search that would be hours per scan: 2.9e10 poses at 5 mm.
      {"search_too_wide",
       "localizer:\n  map_resolution_m: 0.005\n  csm: {linear_window_m: 5, angular_window_deg: 180}\n", ok_route,
       "poses per scan"},
      {"lost_search_too_wide", "localizer:\n  map_resolution_m: 0.01\n", ok_route, "gate.lost_linear_window_m"},
      {"zero_beams", "lidar:\n  fov_deg: 0\n", ok_route, "fov_deg"},
      {"bad_rate", "lidar:\n  rate_hz: 30\n", ok_route, "rate_hz"},
      {"speed_above_limit", "", "  speed_mps: 1.5\n  waypoints: [[8.0, 2.0]]\n", "speed_mps"},
      {"unknown_variant", "expect:\n  ratios:\n    - {variant: magic, over: csm, max_translation: 1}\n", ok_route,
       "magic"},
      {"nested_unknown_key", "localizer:\n  csm:\n    linear_windw_m: 0.3\n", ok_route, "linear_windw_m"},
  };
  for (const auto& c : cases) {
    INFO(c.name);
    const std::string path = short_scenario(dir, c.name, c.extra, c.route);
    const std::string message = load_error(path);
    CHECK_THAT(message, Catch::Contains(c.expect_in_message));
    CHECK_THAT(message, Catch::Contains(path));
    CHECK(std::regex_search(message, std::regex("\\.yaml:[0-9]+:")));
    const fs::path out = dir.path() / ("out_" + c.name);
    const auto [code, err] = cli({"run", path, "--out", out.string(), "--no-figures"});
    CHECK(code == 2);
    CHECK_THAT(err, Catch::Contains(c.expect_in_message));
    CHECK((!fs::exists(out) || fs::is_empty(out)));
  }
  SECTION("a missing world file is named") {
    const std::string path = dir.file("missing_world.yaml");
    test::write_file(path, "world: nowhere.yaml\nstart: [0, 0, 0]\nroute:\n  waypoints: [[1, 0]]\n");
    CHECK_THAT(load_error(path), Catch::Contains("nowhere.yaml") && Catch::Contains("does not exist"));
  }
  SECTION("a bad world key is named with the world's file and line") {
    const std::string world = dir.file("bad_world.yaml");
    test::write_file(world, "walls:\n  - {from: [0, 0], to: [1, 0], thickness: -0.2}\n");
    const std::string path = dir.file("uses_bad_world.yaml");
    test::write_file(path, "world: bad_world.yaml\nstart: [0, 0, 0]\nroute:\n  waypoints: [[1, 0]]\n");
    const std::string message = load_error(path);
    CHECK_THAT(message, Catch::Contains("bad_world.yaml:2:") && Catch::Contains("thickness"));
  }
  SECTION("command-line errors exit 2") {
    CHECK(cli({"run"}).first == 2);
    CHECK(cli({"run", dir.file("nope.yaml")}).first == 2);
    CHECK(cli({"run", short_scenario(dir, "fine"), "--seeds", "zero"}).first == 2);
    CHECK(cli({"run", short_scenario(dir, "fine"), "--variants", "csm,warp"}).first == 2);
    CHECK(cli({"frobnicate"}).first == 2);
    CHECK(cli({"--help"}).first == 0);
    CHECK(cli({"--version"}).first == 0);
  }
}

TEST_CASE("the largest allowed seed with several seeds does not overflow", "[harness][loader]") {
  test::TempDir dir("seed_overflow");
  const auto sc = harness::load_scenario(short_scenario(dir, "seeds", "seed: 2147483647\nseeds: 3\n"));
  REQUIRE(sc.seeds.size() == 3);
  CHECK(sc.seeds[0] == 2147483647ull);
  CHECK(sc.seeds[2] == 2147483649ull);
}

TEST_CASE("a world that is a folder, a key that is a list and an oversized file name the file", "[harness][loader]") {
  test::TempDir dir("yaml_edges");
  const std::string folder_world = dir.file("worlds_folder");
  std::filesystem::create_directories(folder_world);
  const std::string a = dir.file("a.yaml");
  test::write_file(a, "world: " + folder_world + "\nstart: [0, 0, 0]\nroute:\n  waypoints: [[1, 0]]\n");
  CHECK(load_error(a).find("is a folder") != std::string::npos);
  const std::string b = short_scenario(dir, "b", "[x, y]: 1\n");
  const std::string eb = load_error(b);
  INFO(eb);
  CHECK(eb.find(b + ":") != std::string::npos);
  CHECK(eb.find("plain name") != std::string::npos);
  const std::string c = short_scenario(dir, "c", "# " + std::string(17u << 20, 'x') + "\n");
  const std::string ec = load_error(c);
  CHECK(ec.find(c) != std::string::npos);
  CHECK(ec.find("at most") != std::string::npos);
}

TEST_CASE("a start inside a wall or outside the world, and a waypoint far outside, are exit 2", "[harness][loader]") {
  test::TempDir dir("route_in_world");
  const std::string world = test::source_path("worlds/office_loop.yaml");
  auto scenario = [&](const std::string& name, const std::string& start, const std::string& waypoint) {
    const std::string path = dir.file(name + ".yaml");
    test::write_file(path, "world: " + world + "\nstart: " + start + "\nroute:\n  waypoints: [" + waypoint + "]\n");
    return path;
  };
  const std::string in_wall = scenario("in_wall", "[10.0, 0.9, 0]", "[12.0, 2.0]");
  CHECK(load_error(in_wall).find("inside an obstacle") != std::string::npos);
  CHECK(load_error(in_wall).find("'start'") != std::string::npos);
  CHECK(load_error(scenario("outside", "[-50.0, 2.0, 0]", "[12.0, 2.0]")).find("outside the world") !=
        std::string::npos);
  const std::string far = load_error(scenario("far", "[2.0, 2.0, 0]", "[1e300, 2.0]"));
  CHECK(far.find("waypoint 1 is outside the world") != std::string::npos);
  CHECK(load_error(scenario("fine", "[2.0, 2.0, 0]", "[12.0, 2.0]")).empty());
}

TEST_CASE("a world whose map would pass 10^8 cells is refused naming the world key", "[scenario][robust]") {
  test::TempDir dir("huge_world");
  test::write_file(dir.file("w.yaml"), "name: big\nwalls:\n  - {from: [-10000, -10000], to: [10000, 10000]}\n");
  test::write_file(dir.file("s.yaml"), "world: w.yaml\nstart: [0.5, -0.5, 0]\nroute: {waypoints: [[1, -1]]}\n");
  const std::string message = load_error(dir.file("s.yaml"));
  INFO(message);
  CHECK(message.find("s.yaml:1") != std::string::npos);
  CHECK(message.find("'world'") != std::string::npos);
  CHECK(message.find("100,000,000") != std::string::npos);
  // The same world at 1 m per cell is 20002 x 20002 cells: too many still; a 2 km world at 1 m is not.
  test::write_file(dir.file("w.yaml"), "name: big\nwalls:\n  - {from: [-1000, -1000], to: [1000, 1000]}\n");
  test::write_file(dir.file("s.yaml"),
                   "world: w.yaml\nstart: [0.5, -0.5, 0]\nroute: {waypoints: [[1, -1]]}\n"
                   "localizer: {map_resolution_m: 1.0}\n");
  CHECK(load_error(dir.file("s.yaml")).empty());
}

TEST_CASE("YAML nested a thousand levels deep is refused with a message that says so", "[scenario][robust]") {
  test::TempDir dir("deep_yaml");
  test::write_file(dir.file("s.yaml"), "a: " + std::string(1200, '[') + std::string(1200, ']') + "\n");
  const std::string message = load_error(dir.file("s.yaml"));
  INFO(message);
  CHECK(message.find("s.yaml:1") != std::string::npos);
  CHECK(message.find("nested too deep") != std::string::npos);
  CHECK(message.find("bad file") == std::string::npos);
}

TEST_CASE("a key given twice, a second YAML document and a pipe as a file are exit 2 naming the line",
          "[scenario][robust]") {
  test::TempDir dir("yaml_twice");
  const std::string twice = short_scenario(dir, "twice", "seed: 1\nseed: 7\n");
  const std::string e1 = load_error(twice);
  INFO(e1);
  CHECK(e1.find("twice.yaml:8: key 'seed' is given twice") != std::string::npos);
  CHECK(e1.find("first at line 7") != std::string::npos);
  // In a nested map too (two csm: bounds).
  const std::string nested = short_scenario(
      dir, "nested", "expect:\n  csm: {max_rmse_translation_m: 1}\n  csm: {max_rmse_translation_m: 2}\n");
  CHECK(load_error(nested).find("key 'csm' is given twice") != std::string::npos);
  // A variant listed twice ran twice, with duplicated columns.
  test::write_file(dir.file("dup.yaml"),
                   "world: " + test::source_path("worlds/office_loop.yaml") +
                       "\nstart: [2, 2, 0]\nroute:\n  waypoints: [[8, 2]]\nvariants: [csm, csm]\n");
  CHECK(load_error(dir.file("dup.yaml")).find("'csm' is listed twice") != std::string::npos);
  const std::string second = short_scenario(dir, "second", "---\nseed: 3\n");
  const std::string e2 = load_error(second);
  INFO(e2);
  CHECK(e2.find("second.yaml:") != std::string::npos);
  CHECK(e2.find("a second YAML document") != std::string::npos);
  // A FIFO would block the reader for ever: refused before it is opened.
  const std::string fifo = dir.file("fifo.yaml");
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  const auto [code, err] = cli({"run", fifo, "--out", dir.file("out")});
  CHECK(code == 2);
  CHECK(err.find("not a regular file") != std::string::npos);
}

TEST_CASE("an empty option value is exit 2, not the option left out", "[harness][cli]") {
  test::TempDir dir("empty_values");
  const std::string s = short_scenario(dir, "s");
  const std::vector<std::vector<std::string>> commands = {{"run", s, "--out", ""},
                                                          {"run", s, "--variants", ""},
                                                          {"run", s, "--junit", ""},
                                                          {"replay", dir.file("no_dataset"), "--expect", ""},
                                                          {"sweep", s, "--set", "seed=1,2", "--out", ""}};
  for (const auto& args : commands) {
    INFO(args[0] << " " << args[args.size() - 2]);
    const auto [code, err] = cli(args);
    CHECK(code == 2);
    CHECK(err.find(args[args.size() - 2] + ": an empty value") != std::string::npos);
  }
  CHECK_FALSE(std::filesystem::exists(dir.file("results")));
}

TEST_CASE("a start, kidnap or drive yaw past 360 deg and a mount off the robot are exit 2, not an abort",
          "[scenario][robust]") {
  test::TempDir dir("pose_ranges");
  const std::string route = "  waypoints: [[8.0, 2.0]]\n";
  const std::string world = test::source_path("worlds/office_loop.yaml");
  auto scenario = [&](const std::string& name, const std::string& body) {
    test::write_file(dir.file(name + ".yaml"), "world: " + world + "\nvariants: [odometry]\n" + body);
    return dir.file(name + ".yaml");
  };
  const std::string yaw = scenario("yaw", "start: [2.0, 2.0, 1e300]\nroute:\n" + route);
  const std::string kidnap =
      scenario("kidnap", "start: [2.0, 2.0, 0]\nroute:\n" + route + "kidnap: [{at_s: 1, pose: [3, 2, -400]}]\n");
  const std::string drive = scenario(
      "drive", "start: [2.0, 2.0, 0]\nroute:\n" + route + "map: {source: mapping_drive, start: [2, 2, 1e300]}\n");
  const std::string mount =
      scenario("mount", "start: [2.0, 2.0, 0]\nroute:\n" + route + "lidar: {mount: [1e300, 0, 0]}\n");
  for (const std::string& f : {yaw, kidnap, drive, mount}) {
    const std::string message = load_error(f);
    INFO(f << ": " << message);
    CHECK(message.find(f + ":") != std::string::npos);
    CHECK(message.find("|yaw_deg| <= 360") != std::string::npos);
  }
  CHECK(load_error(mount).find("<= 2 m") != std::string::npos);
}

TEST_CASE("a world memo reads each world once, gives what load_world gives and repeats a refusal",
          "[harness][loader]") {
  test::TempDir dir("world_memo");
  const std::string world = dir.file("w.yaml");
  const std::string wall = "  - {from: [0, 0], to: [4, 0], thickness: 0.2}\n";
  test::write_file(world, "name: w\nwalls:\n" + wall + wall);
  harness::WorldMemo memo(1);
  const sim::WorldDef first = memo(world);
  REQUIRE(first.geometry.polygons.size() == sim::load_world(world).geometry.polygons.size());
  // Read once: the file changed on disk is not read again for the remembered path.
  test::write_file(world, "name: w\nwalls:\n" + wall);
  REQUIRE(sim::load_world(world).geometry.polygons.size() != first.geometry.polygons.size());
  CHECK(memo(world).geometry.polygons.size() == first.geometry.polygons.size());
  // Past its capacity it reads afresh, and a refusal is the loader's own message, each time.
  const std::string bad = dir.file("bad.yaml");
  test::write_file(bad, "name: w\nwalls: 3\n");
  const std::string expected = [&] {
    try {
      sim::load_world(bad);
    } catch (const config::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  }();
  REQUIRE(expected != "no error");
  for (int i = 0; i < 2; ++i) CHECK_THROWS_WITH(memo(bad), expected);
  harness::WorldMemo roomy;
  for (int i = 0; i < 2; ++i) CHECK_THROWS_WITH(roomy(bad), expected);
}
