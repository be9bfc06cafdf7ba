// A world that fights back (sim/disturbances.h): people, faults, clutter and the mapping drive's
// map, each checked against what it must do to the readings, and the scenario keys that set them.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "cli_support.h"
#include "harness/simulate/scenario.h"
#include "localizer/geometry.h"
#include "localizer/occupancy_grid.h"
#include "sim/disturbances.h"
#include "sim/mapping_drive.h"
#include "sim/simulation.h"
#include "sim/world.h"
#include "sim/world_loader.h"
#include "test_support.h"
#include "test_world.h"

using namespace hallway;
using localizer::Pose2;

namespace {

// A straight corridor 20 m long, wall faces at y = ±1, closed at both ends.
sim::WorldDef corridor() {
  sim::WorldDef w;
  using Side = sim::WallDef::Side;
  sim::add_wall({{0.0, -1.0}, {20.0, -1.0}, 0.2, Side::kRight, {}}, w.geometry);
  sim::add_wall({{0.0, 1.0}, {20.0, 1.0}, 0.2, Side::kLeft, {}}, w.geometry);
  sim::add_wall({{0.0, -1.2}, {0.0, 1.2}, 0.2, Side::kLeft, {}}, w.geometry);
  sim::add_wall({{20.0, -1.2}, {20.0, 1.2}, 0.2, Side::kRight, {}}, w.geometry);
  return w;
}

sim::SimConfig quiet() {
  sim::SimConfig c = test::noise_free_config();
  c.start = {2.0, 0.0, 0.0};
  return c;
}

bool occupied(const localizer::OccupancyGrid& g, const Eigen::Vector2d& p) {
  const Eigen::Vector2i c = g.cell_of(p);
  return g.inside(c.x(), c.y()) && g.at(c.x(), c.y()) == localizer::kOccupied;
}

// The beam of a scan closest to straight ahead.
double ahead(const localizer::LaserScan& s) {
  const auto i = std::size_t(std::lround(-s.angle_min_rad / s.angle_increment_rad));
  return s.ranges_m[i];
}

struct Drive {
  std::vector<sim::Reading> scans;
  Pose2 truth, odom;
};

Drive run(const sim::WorldDef& world, const sim::SimConfig& c, std::uint64_t seed = 1) {
  sim::Simulation s(world, c, seed);
  Drive d;
  sim::Reading r;
  while (s.next(r)) {
    d.truth = r.truth;
    d.odom = r.odom;
    if (r.kind == sim::Reading::Kind::kScan) d.scans.push_back(r);
  }
  return d;
}

}  // namespace

TEST_CASE("the lidar sees a person the map does not have, and the robot waits for one in its way", "[sim][people]") {
  sim::SimConfig c = quiet();
  c.waypoints = {{15.0, 0.0}};
  c.max_duration_s = 30.0;
  // A person standing in the robot's lane at x = 8 for the whole run (a walk with a long pause).
  sim::Pedestrian p;
  p.from = {8.0, 0.0};
  p.to = {8.0, 0.5};
  p.pause_s = 1e4;
  p.start_s = 1e4;
  c.people = {p};
  const Drive d = run(corridor(), c);
  // The first scan sees the person 8 - 2 - 0.1 (mount) - 0.25 (radius) = 5.65 m ahead, not the
  // end wall at 17.9 m.
  REQUIRE(!d.scans.empty());
  CHECK(ahead(*d.scans.front().scan) == Approx(5.65).margin(0.02));
  // The robot brakes once the gap between the bodies is 0.6 m (the stop distance; from 0.5 m/s at
  // 1 m/s^2 it needs 0.125 m more), and never reaches 15 m.
  const double gap = 8.0 - 0.25 - c.robot.body_radius_m - d.truth.x;
  CHECK(gap > 0.4);
  CHECK(gap <= 0.6);
}

TEST_CASE("a person walks its path both ways and leaves the robot's lane free", "[sim][people]") {
  sim::SimConfig c = quiet();
  c.waypoints = {{15.0, 0.0}};
  sim::Pedestrian p;
  p.from = {14.0, 0.55};
  p.to = {4.0, 0.55};
  c.people = {p};
  const Drive d = run(corridor(), c);
  CHECK(d.truth.x == Approx(15.0).margin(0.15));  // passed the person, who kept to its lane
  // Some scan has returns off the person: endpoints inside the corridor, between its surface
  // (y = 0.30 on the robot's side) and the north wall's face (y = 1).
  std::size_t seen = 0;
  for (const auto& r : d.scans) {
    const auto& s = *r.scan;
    const Pose2 laser = r.truth * s.T_base_laser;
    for (std::size_t i = 0; i < s.ranges_m.size(); ++i) {
      if (s.ranges_m[i] >= float(s.range_max_m)) continue;
      const double a = laser.theta + s.angle_min_rad + double(i) * s.angle_increment_rad;
      const double y = laser.y + s.ranges_m[i] * std::sin(a), x = laser.x + s.ranges_m[i] * std::cos(a);
      if (x > 0.5 && x < 19.5 && y > 0.28 && y < 0.9) ++seen;
    }
  }
  CHECK(seen > 100);
}

TEST_CASE("a blind lidar reports only no-returns, dust only short returns, both only in their window",
          "[sim][faults]") {
  sim::SimConfig c = quiet();
  c.commands = {{6.0, 0.0, 0.0}};
  c.faults.lidar_blind = {{1.0, 1.0}};
  c.faults.dust = {{{3.0, 1.0}, 0.5, 1.5}};
  const Drive d = run(corridor(), c);
  int blind = 0, dusty = 0;
  for (const auto& r : d.scans) {
    const auto& s = *r.scan;
    std::size_t no_return = 0, short_return = 0;
    for (float v : s.ranges_m) {
      no_return += v >= float(s.range_max_m);
      short_return += v < 1.5f && v >= float(s.range_min_m);
    }
    if (r.stamp_s >= 1.0 && r.stamp_s < 2.0) {
      CHECK(no_return == s.ranges_m.size());
      ++blind;
    } else if (r.stamp_s >= 3.0 && r.stamp_s < 4.0) {
      // Half the beams, give or take: the corridor's own returns within 1.5 m are the side walls
      // near ±90 deg (about a third of the beams), so more than 0.5 of the beams are short.
      CHECK(double(short_return) > 0.55 * double(s.ranges_m.size()));
      ++dusty;
    } else {
      CHECK(no_return < s.ranges_m.size() / 2);
    }
  }
  CHECK(blind == 25);
  CHECK(dusty == 25);
}

TEST_CASE("under wheel slip the encoders count more than the body moves", "[sim][faults]") {
  sim::SimConfig c = quiet();
  c.commands = {{4.0, 0.5, 0.0}};
  sim::SimConfig slipping = c;
  slipping.faults.wheel_slip = {{{1.0, 2.0}, 0.5}};
  const Drive plain = run(corridor(), c);
  const Drive slip = run(corridor(), slipping);
  // The wheels turn the same; the body makes half of 2 s at 0.5 m/s less.
  CHECK(slip.odom.x == Approx(plain.odom.x).margin(0.01));
  CHECK(plain.truth.x - slip.truth.x == Approx(0.5).margin(0.03));
}

TEST_CASE("a push drives the robot against the wall while its odometry keeps counting", "[sim][faults]") {
  sim::SimConfig c = quiet();
  c.commands = {{6.0, 0.0, 0.0}};
  c.faults.push = {{{0.0, 6.0}, 0.3, 0.0}};
  c.start = {2.0, 0.0, localizer::kPi / 2};  // facing the north wall, 1 m away
  const Drive d = run(corridor(), c);
  CHECK(d.truth.y == Approx(1.0 - c.robot.body_radius_m).margin(0.03));
  CHECK(std::hypot(d.odom.x, d.odom.y) > 1.6);  // 6 s at 0.3 m/s of wheel travel
}

TEST_CASE("clutter is in the simulated world and not in the scenario's map", "[sim][clutter]") {
  test::TempDir dir("clutter");
  test::write_file(dir.file("s.yaml"), "world: " + test::source_path("worlds/corridor70_bare.yaml") +
                                           "\nstart: [1, 0, 0]\nroute: {waypoints: [[3, 0]]}\n"
                                           "clutter:\n  boxes: [{center: [6.0, 0.0], size: [0.4, 0.4]}]\n");
  const harness::Scenario sc = harness::load_scenario(dir.file("s.yaml"));
  REQUIRE(sc.sim.clutter.polygons.size() == 1);
  const auto map = harness::scenario_map(sc);
  CHECK(!occupied(map, {6.0, 0.0}));
  CHECK(occupied(map, {6.0, 1.02}));  // the corridor's wall is
  sim::SimConfig c = sc.sim;
  const Drive d = run(sc.world, c);
  // 6 - 0.2 - 1 - 0.1 = 4.7 m ahead at the start.
  CHECK(ahead(*d.scans.front().scan) == Approx(4.7).margin(0.03));
}

TEST_CASE("a mapping drive's map has the world's walls, bent by its pose error, and is deterministic",
          "[sim][mapping]") {
  const sim::WorldDef world = corridor();
  sim::SimConfig c = quiet();
  sim::MappingDrive drive;
  drive.start = {1.0, 0.0, 0.0};
  drive.waypoints = {{19.0, 0.0}};
  const auto exact = sim::world_map(world, 0.05);
  sim::MappingDrive perfect = drive;
  perfect.translation_sigma_m = 0.0;
  perfect.rotation_sigma_rad = 0.0;
  drive.translation_sigma_m = 0.05;
  drive.rotation_sigma_rad = localizer::deg_to_rad(0.5);
  const auto clean = sim::map_from_mapping_drive(world, c, perfect, 0.05);
  const auto bent = sim::map_from_mapping_drive(world, c, drive, 0.05);
  const auto again = sim::map_from_mapping_drive(world, c, drive, 0.05);
  CHECK(bent.cells == again.cells);
  // Without pose error the wall cells at x = 10 are where the world has them; with it, some
  // column of the north wall moved off y = 1.
  auto north_wall_row = [](const localizer::OccupancyGrid& g, double x) {
    for (double y = 0.5; y < 1.5; y += 0.01)
      if (occupied(g, {x, y})) return y;
    return 9.0;
  };
  CHECK(north_wall_row(clean, 10.0) == Approx(north_wall_row(exact, 10.0)).margin(0.051));
  double moved = 0.0;
  for (double x = 2.0; x < 18.0; x += 0.5)
    moved = std::max(moved, std::abs(north_wall_row(bent, x) - north_wall_row(clean, x)));
  CHECK(moved >= 0.05);
  CHECK(moved < 0.5);
}

TEST_CASE("people, faults and map keys out of range are exit 2 naming the key", "[harness][config]") {
  test::TempDir dir("disturbance_keys");
  const std::string head =
      "world: " + test::source_path("worlds/corridor70.yaml") + "\nstart: [1, 0, 0]\nroute: {waypoints: [[3, 0]]}\n";
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"people: [{from: [35.0, -1.1], to: [30.0, 0.0]}]\n", "from"},  // inside the south wall
      {"people: [{from: [1.0, 0.5], to: [900.0, 0.0]}]\n", "to"},     // outside the world
      {"people: [{from: [1.0, 0.5], to: [2.0, 0.5], speed_mps: 0}]\n", "speed_mps"},
      {"faults: {wheel_slip: [{at_s: 1, duration_s: 1, slip: 1.5}]}\n", "slip"},
      {"faults: {lidar_blind: [{at_s: 1}]}\n", "duration_s"},
      {"faults: {dust: [{at_s: 1, duration_s: 1, fraction: nan}]}\n", "fraction"},
      {"faults: {beam_dropout: 1.0}\n", "beam_dropout"},
      {"faults: {sandstorm: []}\n", "sandstorm"},
      {"clutter: {boxes: [{center: [5, 0], size: [1e-9, 1]}]}\n", "size"},
      {"map: {source: slam}\n", "source"},
      {"map: {source: mapping_drive, rotation_sigma_deg: 45}\n", "rotation_sigma_deg"},
      {"expect: {csm: {max_ended_lost: 2}}\n", "max_ended_lost"},
  };
  for (const auto& [text, key] : bad) {
    INFO(text);
    test::write_file(dir.file("s.yaml"), head + text);
    const auto [code, err] = test::cli({"run", dir.file("s.yaml"), "--out", dir.file("out"), "--no-figures"});
    CHECK(code == 2);
    CHECK(err.find("s.yaml") != std::string::npos);
    CHECK(err.find(key) != std::string::npos);
  }
}
