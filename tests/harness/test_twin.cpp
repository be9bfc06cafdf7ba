// Tests of the twin (harness/twin/): the fits recover the parameters a simulated log was made
// with, the trajectory route follows its poses, a generic 180-beam lidar casts what it says, and
// `hallway twin` / `bench twin` write every file and key.
#include <box2d/box2d.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "cli_support.h"
#include "harness/bench/twin_bench.h"
#include "harness/figures/figures.h"
#include "harness/formats/dataset.h"
#include "harness/formats/json.h"
#include "harness/formats/trajectory_io.h"
#include "harness/simulate/scenario.h"
#include "harness/simulate/simulation_run.h"
#include "harness/twin/twin_dataset.h"
#include "harness/twin/twin_fit.h"
#include "room_log.h"
#include "sim/lidar.h"
#include "sim/simulation.h"
#include "sim/world_loader.h"
#include "temp_dir.h"

using namespace hallway;
namespace fs = std::filesystem;
using localizer::deg_to_rad;
using localizer::Pose2;

namespace {

const std::string kMapWorld = std::string(HALLWAY_SOURCE_DIR) + "/worlds/office_loop_map.yaml";

// One lap of the office loop's map world, with the given lidar and encoders blocks.
std::string office_scenario(const std::string& lidar, const std::string& encoders, const std::string& route) {
  return "world: " + kMapWorld +
         "\nseed: 1\nseeds: 1\nstart: [2.0, 2.0, 0.0]\n"
         "robot: {model: generic, max_speed_mps: 1.0}\n"
         "gyro: {noise_sigma_deg_s: 0, bias_deg_s: 0, bias_sigma_deg_s: 0}\n" +
         "lidar: " + lidar + "\nencoders: " + encoders + "\nroute: " + route + "\n";
}

// A "real" dataset of the simulated run's own stamps: keyframes every `every` s, relations between
// consecutive ones (write_twin_dataset carries them to the simulated scans, t0 = 0).
harness::Dataset timing_dataset(double duration_s, double every_s) {
  harness::Dataset d;
  d.name = "synthetic";
  for (double t = 0.5; t < duration_s; t += every_s) {
    harness::Keyframe k;
    k.stamp_s = t;
    d.keyframes.push_back(k);
    if (d.keyframes.size() > 1) {
      harness::Relation r;
      r.from_stamp_s = t - every_s;
      r.to_stamp_s = t;
      d.relations.push_back(r);
    }
  }
  return d;
}

}  // namespace

TEST_CASE("twin: a simulated log from a known beam and odometry model is fitted back to it", "[twin][slow]") {
  test::TempDir dir("twin_fit_back");
  const std::string lidar =
      "{model: generic, resolution_deg: 1, fov_deg: 179, first_angle_deg: -90, rate_hz: 10, range_min_m: 0, "
      "range_max_m: 30, "
      "range_sigma_m: 0.02, range_sigma_per_m: 0.004, bearing_sigma_deg: 0, short_rate: 0.03, "
      "short_lambda_per_m: 0.5, random_rate: 0.02, dropout: 0.05, dropout_per_range: 0.3}";
  const std::string encoders =
      "{scale_sigma: 0, slip_sigma_sqrt_m: 0, rot_var_per_rad: 0.004, rot_var_per_m: 0.001, trans_var_per_m: "
      "0.002, trans_var_per_rad: 0.0, slip: 0.03}";
  const std::string route = "{speed_mps: 0.8, waypoints: [[38.0, 2.0], [38.0, 28.0], [2.0, 28.0], [2.0, 2.5]]}";
  test::write_file(dir.file("s.yaml"), office_scenario(lidar, encoders, route));
  const harness::Scenario sc = harness::load_scenario(dir.file("s.yaml"));
  const harness::Dataset timing = timing_dataset(sc.sim.max_duration_s, 1.5);
  const fs::path folder = fs::path(dir.file("sim")) / "synthetic";
  const harness::TwinDatasetInfo info = harness::write_twin_dataset(sc, timing, 0.0, 7, folder);
  REQUIRE(info.route_finished);
  const harness::Dataset d = harness::load_dataset(folder.string());
  REQUIRE(d.keyframes.size() > 60);

  SECTION("the beam model, cast in the world it was simulated in") {
    harness::TwinConfig config;
    config.max_fit_scans = 200;
    const harness::SensorFit s = harness::fit_sensor(d, *sc.world.grid, config);
    CHECK(s.beams == 180);
    CHECK(s.resolution_rad == Approx(deg_to_rad(1.0)).margin(1e-9));
    CHECK(s.first_angle_rad == Approx(deg_to_rad(-90.0)).margin(1e-9));
    CHECK(s.rate_hz == Approx(10.0).epsilon(0.01));
    CHECK(s.range_max_m == Approx(30.0));
    // Tolerances: the gate cuts the Gaussian's tails and takes the nearest short returns as hits.
    CHECK(s.range_sigma_m.value == Approx(0.02).margin(0.006));
    CHECK(s.range_sigma_per_m.value == Approx(0.004).margin(0.0015));
    CHECK(s.short_rate.value == Approx(0.03).margin(0.01));
    CHECK(s.short_lambda_per_m.value == Approx(0.5).epsilon(0.35));
    CHECK(s.random_rate.value == Approx(0.02).margin(0.008));
    CHECK(s.dropout.value == Approx(0.05).margin(0.02));
    CHECK(s.dropout_per_range.value == Approx(0.3).margin(0.1));
    CHECK(s.dropout_per_incidence.value < 0.05);
    // Spreads are stated, and the true value lies within a few of them.
    CHECK(s.range_sigma_m.spread > 0.0);
    CHECK(std::abs(s.short_rate.value - 0.03) < 5.0 * s.short_rate.spread + 0.003);
  }
  SECTION("the odometry model, from consecutive even keyframes") {
    const harness::OdometryFit o = harness::fit_odometry(d, 100);
    CHECK(o.pairs > 30);
    CHECK(o.slip.value == Approx(0.03).margin(0.006));
    CHECK(o.trans_var_per_m.value == Approx(0.002).margin(0.0012));
    // The heading terms: α1 from the four corners, α2 from the straights.
    CHECK(o.rot_var_per_rad.value + 0.3 * o.rot_var_per_m.value > 0.001);
    CHECK(o.rot_var_per_m.value == Approx(0.001).margin(0.0008));
  }
}

TEST_CASE("twin: a trajectory route follows its timed poses", "[twin]") {
  test::TempDir dir("twin_trajectory");
  // An S-curve at 0.4 m/s in the office loop's bottom corridor, one pose every 0.1 s.
  std::vector<double> t;
  std::vector<Pose2> poses;
  for (int i = 0; i <= 300; ++i) {
    const double s = 0.1 * i;
    const double x = 2.0 + 0.4 * s, y = 2.0 + 0.3 * std::sin(0.4 * s);
    const double heading = std::atan2(0.3 * 0.4 * std::cos(0.4 * s), 0.4);  // along dy/dt, dx/dt
    t.push_back(100.0 + s);  // the file's clock: the first pose is the run's start
    poses.push_back({x, y, heading});
  }
  test::write_file(dir.file("path.tum"), harness::tum_text(t, poses));
  test::write_file(dir.file("s.yaml"), office_scenario("{rate_hz: 25}", "{scale_sigma: 0}", "{trajectory: path.tum}"));
  const harness::Scenario sc = harness::load_scenario(dir.file("s.yaml"));
  REQUIRE(sc.sim.trajectory.size() == 301);
  CHECK(sc.sim.trajectory.front().t_s == 0.0);
  const harness::RecordedSimulation rec = harness::record_simulation(sc, 1);
  CHECK(rec.run.route_finished);
  sim::PathTracker reference(sc.sim.trajectory, sc.sim.tracker);
  // From rest to 0.4 m/s at the base's 1 m/s² the robot lags the reference by up to v²/2a = 0.08 m;
  // three seconds in, it is on the curve.
  double worst = 0.0, worst_after_start = 0.0;
  for (std::size_t i = 0; i < rec.run.stamps_s.size(); ++i) {
    const double e = (reference.reference(rec.run.stamps_s[i]).translation() - rec.run.truth[i].translation()).norm();
    worst = std::max(worst, e);
    if (rec.run.stamps_s[i] > 3.0) worst_after_start = std::max(worst_after_start, e);
  }
  CHECK(worst < 0.1);
  CHECK(worst_after_start < 0.015);
  CHECK(rec.run.stamps_s.back() == Approx(30.0).margin(0.1));
}

TEST_CASE("twin: trajectory files that are not timed poses in the world are refused", "[twin]") {
  test::TempDir dir("twin_trajectory_bad");
  test::write_file(dir.file("back.tum"), "0 2 2 0 0 0 0 1\n1 3 2 0 0 0 0 1\n1 4 2 0 0 0 0 1\n");
  test::write_file(dir.file("out.tum"), "0 2 2 0 0 0 0 1\n1 3000 2 0 0 0 0 1\n");
  test::write_file(dir.file("bad.tum"), "0 2 2 0 0 0 0 1\n1 x 2 0 0 0 0 1\n");
  for (const auto& [file, words] :
       std::vector<std::pair<std::string, std::string>>{{"back.tum", "pose 3 is not later"},
                                                        {"out.tum", "outside the world"},
                                                        {"bad.tum", "not a number"},
                                                        {"missing.tum", "not a regular file"}}) {
    test::write_file(dir.file("s.yaml"), office_scenario("{}", "{}", "{trajectory: " + file + "}"));
    try {
      harness::load_scenario(dir.file("s.yaml"));
      FAIL("accepted " << file);
    } catch (const config::ConfigError& e) {
      CHECK_THAT(e.what(), Catch::Contains(words) && Catch::Contains("route.trajectory"));
    }
  }
  test::write_file(dir.file("s.yaml"),
                   office_scenario("{resolution_deg: 1}", "{}", "{speed_mps: 0.5, waypoints: [[3, 2]]}"));
  CHECK_THROWS_WITH(harness::load_scenario(dir.file("s.yaml")),
                    Catch::Contains("0.25 or 0.5") && Catch::Contains("model: generic"));
}

TEST_CASE("twin: a generic lidar of 180 beams over 180 deg casts the beams it says", "[twin]") {
  b2World world(b2Vec2(0.0f, 0.0f));
  localizer::Geometry g;
  g.polygons.push_back({{{-10.0, 3.0}, {10.0, 3.0}, {10.0, 3.2}, {-10.0, 3.2}}});  // a wall 3 m to the left
  sim::add_static_geometry(world, g);
  sim::LidarDef def;
  def.resolution_rad = deg_to_rad(1.0);
  def.fov_rad = deg_to_rad(179.0);
  def.first_angle_rad = deg_to_rad(-90.0);
  def.range_max_m = 80.0;
  def.range_sigma_m = 0.0;
  def.bearing_sigma_rad = 0.0;
  def.T_base_laser = {};
  std::mt19937_64 rng(1);
  sim::Lidar lidar(def, rng);
  sim::RayCaster caster(world);
  const localizer::LaserScan s = lidar.scan(caster, {0.0, 0.0, 0.0}, 1.0);
  REQUIRE(s.ranges_m.size() == 180);
  CHECK(s.angle_min_rad == Approx(deg_to_rad(-90.0)));
  CHECK(s.angle_increment_rad == Approx(deg_to_rad(1.0)));
  // Beam i at -90 + i deg: the wall at y = 3 is seen by beams 1..179 at 3 / sin(bearing).
  for (int i = 30; i < 150; ++i) {
    const double bearing = deg_to_rad(-90.0 + i);
    // The wall ends at x = ±10 m: beams above 17 deg hit it, those below zero see nothing.
    if (bearing > deg_to_rad(20.0)) CHECK(s.ranges_m[std::size_t(i)] == Approx(3.0 / std::sin(bearing)).margin(1e-3));
    if (bearing < -0.05) CHECK(s.ranges_m[std::size_t(i)] == Approx(80.0));
  }
}

TEST_CASE("twin: hallway twin writes a scenario that runs, and bench twin every key", "[twin]") {
  test::TempDir dir("twin_command");
  const test::RoomLog room = test::write_room_dataset(dir, 160);
  const auto [code, out] = test::cli({"twin", room.folder, "--out", dir.file("twin")});
  INFO(out);
  REQUIRE(code == 0);
  for (const char* f : {"twin.yaml", "twin.json", "world.yaml", "map.pgm", "trajectory.tum"})
    CHECK(fs::exists(dir.file(std::string("twin/") + f)));
  const harness::Scenario sc = harness::load_scenario(dir.file("twin/twin.yaml"));
  CHECK(sc.sim.lidar.beams() == 180);
  CHECK(!sc.sim.trajectory.empty());
  const harness::Json twin = harness::Json::parse(test::read_file(dir.file("twin/twin.json")));
  for (const char* k : {"range_sigma_m", "short_rate", "random_rate", "dropout_per_range"})
    CHECK(twin["beam_model"][k].contains("spread"));

  harness::TwinBenchConfig config;
  config.seeds = 2;
  config.variants = {"csm", "icp_ransac"};
  config.conditions = {"clean", "every_4"};
  if (harness::figures_built()) config.figure = dir.file("twin.png");
  const harness::TwinBenchResult r = harness::run_twin_bench(room.folder, config);
  REQUIRE(r.cells.size() == 4);
  if (harness::figures_built()) CHECK(fs::file_size(dir.file("twin.png")) > 1000);
  const harness::Json j = harness::twin_bench_json(r);
  for (const char* k :
       {"dataset", "twin", "seeds", "cells", "kendall_tau", "within_factor_2", "sim_wall_s", "seed_wall_s", "wall_s"})
    CHECK(j.contains(k));
  for (const auto& c : j["cells"]) {
    for (const char* k : {"condition", "variant", "real_ape_m", "sim_ape_m", "sim_mean_m", "sim_spread_m", "ratio"})
      CHECK(c.contains(k));
    CHECK(c["sim_ape_m"].size() == 2);
    CHECK(std::isfinite(c["sim_mean_m"].get<double>()));
  }
  // The figure redrawn from the JSON; a JSON of something else is refused by name.
  test::write_file(dir.file("bench.json"), harness::dump_json(j));
  test::write_file(dir.file("other.json"), "{\"variants\": []}");
  if (harness::figures_built()) {
    fs::create_directories(dir.file("fig"));
    CHECK(test::cli({"figures", "--twin", dir.file("bench.json"), "--out", dir.file("fig")}).first == 0);
    CHECK(fs::exists(dir.file("fig/twin.png")));
  }
  const auto [bad, why] = test::cli({"figures", "--twin", dir.file("other.json"), "--out", dir.file("fig")});
  CHECK(bad == 2);
  CHECK_THAT(why, Catch::Contains("other.json") && Catch::Contains("bench twin"));
  CHECK(harness::kendall_tau_b({1, 2, 3, 4}, {10, 20, 30, 40}) == Approx(1.0));
  CHECK(harness::kendall_tau_b({1, 2, 3, 4}, {40, 30, 20, 10}) == Approx(-1.0));
  CHECK(harness::kendall_tau_b({1, 2, 3}, {1, 3, 2}) == Approx(1.0 / 3.0));
}
