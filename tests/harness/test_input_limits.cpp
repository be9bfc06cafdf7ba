// Memory and meaning bounded before anything is allocated or run: map images of any other format
// than PGM and PNG, a PGM's maxval, a fragmented map's Box2D boxes, a YAML file of too many nodes,
// a keyframe map spanning kilometres, sweep shards with fractional or negative figures, a laser
// line with no angular step, clutter and people on the robot or in a wall, and an oracle that would
// run for hours. Each is a refusal naming the file, line, key or option, never an allocation.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_support.h"
#include "config/config_error.h"
#include "harness/formats/carmen_log.h"
#include "harness/formats/errors.h"
#include "harness/replay/keyframe_map.h"
#include "short_scenario.h"
#include "sim/world_loader.h"
#include "test_support.h"

using namespace hallway;
using test::cli;

namespace {

// The ConfigError message of loading the world file `text` (with its image beside it), or "no error".
std::string world_error(const test::TempDir& dir, const std::string& image_name, const std::string& image_bytes) {
  test::write_file(dir.file(image_name), image_bytes);
  const std::string world = dir.file("map_world.yaml");
  test::write_file(world, "image: " + image_name +
                              "\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\n"
                              "free_thresh: 0.196\n");
  try {
    sim::load_world(world);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "no error";
}

// A binary PGM of w x h pixels, maxval m, value(x, y) per pixel.
template <typename Value>
std::string pgm(int w, int h, int maxval, Value value) {
  std::string s = "P5\n" + std::to_string(w) + " " + std::to_string(h) + "\n" + std::to_string(maxval) + "\n";
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) s += char(value(x, y));
  return s;
}

}  // namespace

TEST_CASE("a map image is a PGM or a PNG, read over its maxval, and a fragmented one is refused by count",
          "[harness][limits]") {
  test::TempDir dir("map_limits");
  // An RLE BMP claiming 20000 x 20000 (OpenCV would decode it: 3.2 GB) under a .pgm name.
  std::string bmp = "BM";
  bmp.resize(54, '\0');
  CHECK_THAT(world_error(dir, "big.pgm", bmp),
             Catch::Contains("map_world.yaml") && Catch::Contains("not a PGM (P2/P5) or PNG image"));
  CHECK_THAT(world_error(dir, "maxval.pgm", "P5\n4 4\n70000\n"), Catch::Contains("maxval 70000"));
  // Maxval 15: 15 is white (free), 0 black (occupied), as ROS's map_server reads it; read over 255,
  // 15 would be occupied.
  const std::string dark = pgm(40, 40, 15, [](int x, int y) { return (x == 0 || y == 0) ? 0 : 15; });
  test::write_file(dir.file("dark.pgm"), dark);
  const std::string world = dir.file("dark.yaml");
  test::write_file(world,
                   "image: dark.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\n"
                   "free_thresh: 0.196\n");
  const sim::WorldDef w = sim::load_world(world);
  REQUIRE(w.grid);
  CHECK(w.grid->occupied_count() == 79);  // the bottom row and the left column of 40 x 40
  // A checkerboard of 1000 x 1000: one Box2D box per occupied cell, 500,000 of them is the limit.
  const std::string board = pgm(1002, 1000, 255, [](int x, int y) { return (x + y) % 2 ? 0 : 254; });
  CHECK_THAT(world_error(dir, "board.pgm", board),
             Catch::Contains("501000 Box2D boxes") && Catch::Contains("at most 500000"));
}

TEST_CASE("a YAML file of more nodes than the limit is refused naming the line, before its tree is built",
          "[harness][limits]") {
  test::TempDir dir("yaml_nodes");
  std::string text = "world: ../worlds/corridor70.yaml\nstart: [1, 0, 0]\nroute:\n  waypoints:\n";
  for (int i = 0; i < 170000; ++i) text += "  - [1, 0]\n";  // three nodes each
  const std::string path = dir.file("many.yaml");
  test::write_file(path, text);
  const auto [code, err] = cli({"run", path, "--out", dir.file("out")});
  CHECK(code == 2);
  CHECK_THAT(err, Catch::Contains("many.yaml:") && Catch::Contains("more than 500000 YAML nodes"));
  // An alias counts as the nodes it stands for: one anchored wall of 20,000 openings, named 30
  // times, made 3 GB of walls though the file has few nodes.
  std::string walls = "walls:\n  - &w {from: [0, 0], to: [3000, 0], openings: [";
  for (int i = 0; i < 20000; ++i) walls += (i ? ", " : "") + std::string("{at: ") + std::to_string(1 + 0.07 * i) + "}";
  walls += "]}\n";
  for (int i = 0; i < 30; ++i) walls += "  - *w\n";
  test::write_file(dir.file("aliased.yaml"), walls);
  const std::string sc = dir.file("aliased_sc.yaml");
  test::write_file(sc, "world: aliased.yaml\nstart: [5, 1, 0]\nroute: {waypoints: [[6, 1]]}\n");
  const auto [alias_code, alias_err] = cli({"run", sc, "--out", dir.file("out")});
  CHECK(alias_code == 2);
  CHECK_THAT(alias_err, Catch::Contains("aliased.yaml:") && Catch::Contains("more than 500000 YAML nodes"));
}

TEST_CASE("a keyframe map that would span kilometres is refused naming the keyframes file", "[harness][limits]") {
  harness::CarmenLog log;
  harness::CarmenScan s;
  s.scan.angle_min_rad = -1.5;
  s.scan.angle_increment_rad = 0.1;
  s.scan.range_max_m = 50.0;
  s.scan.ranges_m.assign(31, 5.0f);
  log.scans = {s, s};
  std::vector<harness::Keyframe> keyframes(2);
  keyframes[0].scan_index = 0;
  keyframes[1].scan_index = 1;
  keyframes[1].pose = {9000.0, 9000.0, 0.0};  // within the ±10000 m a keyframe may have
  try {
    harness::keyframe_map(log, keyframes, {}, "kf.keyframes.txt");
    FAIL("no refusal");
  } catch (const harness::LogError& e) {
    CHECK_THAT(std::string(e.what()),
               Catch::Contains("kf.keyframes.txt: the map keyframes'") && Catch::Contains("at most 1e+08"));
  }
}

TEST_CASE("a laser line without an angular step is refused naming file and line", "[harness][limits]") {
  test::TempDir dir("laser_step");
  // ROBOTLASER1 type start fov resolution max_range accuracy remission n r1 r2 r3 k laser(3) robot(3)
  // tv rv fsd ssd turn_axis ipc host logger
  const std::string line = "ROBOTLASER1 0 -1.57 3.14 0 50 0.01 0 3 1 1 1 0 0 0 0 0 0 0 0 0 0 0 0 1.0 h 1.0\n";
  test::write_file(dir.file("zero.clf"), line);
  try {
    harness::read_carmen_log(dir.file("zero.clf"));
    FAIL("no refusal");
  } catch (const harness::LogError& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains("zero.clf:1:") && Catch::Contains("angular_resolution 0"));
  }
}

TEST_CASE("clutter on the robot and people in a wall or on the robot are refused naming the key", "[harness][limits]") {
  test::TempDir dir("bodies");
  struct Case {
    std::string extra, message;
  };
  const Case cases[] = {
      {"clutter:\n  boxes: [{center: [2.1, 2.0], size: [0.2, 0.2]}]\n", "shape 1 lies on the robot at its start"},
      {"people: [{from: [2.1, 2.0], to: [6, 2]}]\n", "on the robot at its start"},
      {"people: [{from: [6, 2], to: [6, 1.1]}]\n", "inside an obstacle of the world"},
      {"clutter:\n  boxes: [{center: [6, 2], size: [0.4, 0.4]}]\npeople: [{from: [6, 2.1], to: [7, 2]}]\n",
       "inside the scenario's clutter"},
      {"people: [{from: [6, 2], to: [2.1, 2.0]}]\n", "on the robot at its start"},
      {"people: [{from: [5, 2], to: [6, 2], start_s: 100}]\nkidnap: [{at_s: 3, pose: [5.0, 2.0, 0]}]\n",
       "where kidnap 1 puts the robot"},
  };
  for (const Case& c : cases) {
    const std::string sc = test::short_scenario(dir, "bodies", c.extra);
    const auto [code, err] = cli({"run", sc, "--out", dir.file("out")});
    INFO(c.extra);
    CHECK(code == 2);
    CHECK_THAT(err, Catch::Contains("bodies.yaml:") && Catch::Contains(c.message));
  }
  // A start 0.1 m from the south wall: the body (radius 0.178 m) overlaps it.
  const std::string sc = test::short_scenario(dir, "near_wall");
  std::string text = test::read_file(sc);
  text.replace(text.find("start: [2.0, 2.0, 0.0]"), 22, "start: [2.0, 1.1, 0.0]");
  test::write_file(sc, text);
  const auto [code, err] = cli({"run", sc, "--out", dir.file("out")});
  CHECK(code == 2);
  CHECK_THAT(err, Catch::Contains("'start'") && Catch::Contains("inside an obstacle of the world"));
}

TEST_CASE("merge refuses a shard number or a figure that is not what a sweep writes", "[harness][limits]") {
  test::TempDir dir("shard_values");
  const std::string sc = test::short_scenario(dir, "sh");
  const std::string shard = dir.file("s1.json");
  const auto [code, err] = cli({"sweep", sc, "--set", "seed=1", "--shard", "1/1", "--out", shard});
  INFO(err);
  REQUIRE(code == 0);
  const nlohmann::json good = nlohmann::json::parse(test::read_file(shard));
  auto merge_error = [&](const nlohmann::json& j) {
    test::write_file(shard, j.dump());
    return cli({"merge", shard, "--out", dir.file("merged.json")});
  };
  nlohmann::json fractional = good;
  fractional["sweep_shard"]["shard"] = 1.7;
  const auto [c1, e1] = merge_error(fractional);
  CHECK(c1 == 2);
  CHECK_THAT(e1, Catch::Contains("s1.json") && Catch::Contains("sweep_shard.shard is 1.7"));
  nlohmann::json negative = good;
  negative["tasks"][0]["variants"]["csm"]["rmse_translation_m"] = -0.5;
  const auto [c2, e2] = merge_error(negative);
  CHECK(c2 == 2);
  CHECK_THAT(e2, Catch::Contains("csm.rmse_translation_m is -0.5"));
  nlohmann::json many = good;
  many["grid"]["seed_count"][0] = -1;
  CHECK(merge_error(many).first == 2);
  CHECK(merge_error(good).first == 0);
}

TEST_CASE("bench csm refuses windows beyond the scenarios' search limit and an oracle of hours", "[harness][limits]") {
  const std::string sc = test::source_path("scenarios/corridor70.yaml");
  const auto [code, err] =
      cli({"bench", "csm", "--scenario", sc, "--linear-window-m", "5", "--angular-window-deg", "180"});
  CHECK(code == 2);
  CHECK_THAT(err, Catch::Contains("--linear-window-m") && Catch::Contains("poses per scan"));
  const auto [code2, err2] =
      cli({"bench", "csm", "--scenario", sc, "--angular-window-deg", "180", "--oracle-scans", "100000"});
  CHECK(code2 == 2);
  CHECK_THAT(err2, Catch::Contains("--oracle-scans"));
}

// [slow]: four whole drives (44 s under the sanitizers); the Release build runs it.
TEST_CASE("a world far from the origin is simulated as precisely as the same world at the origin",
          "[harness][limits][slow]") {
  test::TempDir dir("far_world");
  // Box2D keeps positions in float32: at +5000 m (0.5 mm steps) this corridor gave 2x the
  // odometry error and 25x csm's before the simulation ran about the robot's start.
  auto rmse = [&](int x0) {
    const std::string w = dir.file("w" + std::to_string(x0) + ".yaml");
    auto at = [&](double x) { return std::to_string(x0 + x); };
    test::write_file(w, "walls:\n  - {from: [" + at(0) + ", -1], to: [" + at(30) + ", -1]}\n  - {from: [" + at(0) +
                            ", 1], to: [" + at(30) + ", 1]}\n  - {from: [" + at(0) + ", -1], to: [" + at(0) +
                            ", 1]}\nboxes: [{center: [" + at(12) + ", 0.8], size: [0.3, 0.3]}]\n");
    const std::string sc = dir.file("s" + std::to_string(x0) + ".yaml");
    test::write_file(sc, "world: " + w + "\nstart: [" + at(1) + ", 0, 0]\nroute: {waypoints: [[" + at(28) +
                             ", 0]]}\nvariants: [odometry, csm]\n");
    const auto [code, err] = cli({"run", sc, "--out", dir.file("out"), "--no-figures"});
    INFO(err);
    REQUIRE(code == 0);
    const auto m = nlohmann::json::parse(test::read_file(dir.file("out/s" + std::to_string(x0) + "/metrics.json")));
    return std::make_pair(m["variants"]["odometry"]["rmse_translation_m"].get<double>(),
                          m["variants"]["csm"]["rmse_translation_m"].get<double>());
  };
  const auto [odometry0, csm0] = rmse(0);
  // 5120 m is a multiple of the frame's 512 m step: Box2D sees exactly the world at the origin.
  const auto [odometry_5120, csm_5120] = rmse(5120);
  CHECK(odometry_5120 == odometry0);
  CHECK(csm_5120 == csm0);
  // At 5000 m Box2D's frame sits 120 m off the world: other roundings, a run as good (a run's
  // csm figure moves by some 25 % with any change of the trajectory's rounding).
  const auto [odometry_far, csm_far] = rmse(5000);
  CHECK(odometry_far == Approx(odometry0).epsilon(0.05));
  CHECK(csm_far < 2.0 * csm0);
}

TEST_CASE("a sweep's message names the scenario's own line, as a run's does", "[harness][limits]") {
  test::TempDir dir("sweep_lines");
  // Line 8 holds the bad value; the sweep sets another key (YAML::Clone dropped the marks: line 1).
  const std::string sc = test::short_scenario(dir, "lines", "seed: 1\nmax_duration_s: -5\n");
  const auto [code, err] = cli({"sweep", sc, "--set", "seed=1,2", "--out", dir.file("s.json")});
  CHECK(code == 2);
  CHECK_THAT(err, Catch::Contains("lines.yaml:8:") && Catch::Contains("max_duration_s"));
}
