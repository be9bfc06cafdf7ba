// The simulator: lidar geometry and noise (eq 6), drive and odometry, path tracking, determinism
// and the golden hash of the flagship's readings. Refused world and map files are test_sim_input.cpp.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <numeric>
#include <optional>
#include <vector>

#include "harness/simulate/scenario.h"
#include "localizer/geometry.h"
#include "sim/lidar.h"
#include "sim/simulation.h"
#include "sim/world.h"
#include "sim/world_loader.h"
#include "test_support.h"
#include "test_world.h"

using namespace hallway;
using localizer::deg_to_rad;
using localizer::Pose2;

namespace {

// A closed room whose wall faces are x = ±hx and y = ±hy.
sim::WorldDef box_world(double hx, double hy) {
  sim::WorldDef w;
  w.name = "box";
  using Side = sim::WallDef::Side;
  sim::add_wall({{-hx, -hy}, {hx, -hy}, 0.2, Side::kRight, {}}, w.geometry);
  sim::add_wall({{hx, -hy - 0.2}, {hx, hy + 0.2}, 0.2, Side::kRight, {}}, w.geometry);
  sim::add_wall({{hx, hy}, {-hx, hy}, 0.2, Side::kRight, {}}, w.geometry);
  sim::add_wall({{-hx, hy + 0.2}, {-hx, -hy - 0.2}, 0.2, Side::kRight, {}}, w.geometry);
  return w;
}

// Distance from p along direction a to the faces of the box room.
double box_distance(const Eigen::Vector2d& p, double a, double hx, double hy) {
  const double c = std::cos(a), s = std::sin(a);
  double t = 1e9;
  if (c > 1e-12) t = std::min(t, (hx - p.x()) / c);
  if (c < -1e-12) t = std::min(t, (-hx - p.x()) / c);
  if (s > 1e-12) t = std::min(t, (hy - p.y()) / s);
  if (s < -1e-12) t = std::min(t, (-hy - p.y()) / s);
  return t;
}

// Sample mean and standard deviation.
std::pair<double, double> mean_and_std(const std::vector<double>& v) {
  const double m = std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
  double ss = 0.0;
  for (double e : v) ss += (e - m) * (e - m);
  return {m, std::sqrt(ss / double(v.size() - 1))};
}

struct Rig {
  b2World world{b2Vec2(0.0f, 0.0f)};
  std::mt19937_64 rng{1};
  std::optional<sim::RayCaster> caster;
  explicit Rig(const sim::WorldDef& w) {
    sim::add_static_geometry(world, w.geometry);
    caster.emplace(world);
  }
};

// Runs a simulation to its end; returns the last ground truth and odometry.
std::pair<Pose2, Pose2> drive(const sim::WorldDef& world, const sim::SimConfig& config, std::uint64_t seed) {
  sim::Simulation s(world, config, seed);
  sim::Reading r;
  Pose2 truth, odom;
  while (s.next(r)) {
    truth = r.truth;
    odom = r.odom;
  }
  return {truth, odom};
}

}  // namespace

TEST_CASE("noise-free lidar ranges equal the analytic distance to the walls within 1e-4 m", "[sim][lidar]") {
  const double hx = 6.0, hy = 4.0;
  Rig rig(box_world(hx, hy));
  sim::LidarDef def;
  def.range_sigma_m = 0.0;
  def.bearing_sigma_rad = 0.0;
  def.range_max_m = 20.0;
  sim::Lidar lidar(def, rig.rng);
  for (const Pose2& pose : {Pose2{0.3, -0.2, deg_to_rad(20.0)}, Pose2{-4.0, 2.5, deg_to_rad(-135.0)}}) {
    const localizer::LaserScan scan = lidar.scan(*rig.caster, pose, 0.0);
    REQUIRE(scan.ranges_m.size() == 541);
    const Pose2 laser = pose * def.T_base_laser;
    double worst = 0.0;
    for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
      const double expected = box_distance(laser.translation(), laser.theta + scan.bearing(i), hx, hy);
      worst = std::max(worst, std::abs(scan.ranges_m[i] - expected));
    }
    CHECK(worst < 1e-4);
  }
}

TEST_CASE("lidar range and bearing noise have the configured standard deviations (eq 6)", "[sim][lidar]") {
  const double hx = 5.0, hy = 50.0;  // the wall x = 5 is the only one within range of the beams used
  Rig rig(box_world(hx, hy));
  const Pose2 pose{0.0, 0.0, 0.0};

  SECTION("range: 10,000+ beams, sample std within 5 % of ε_ρ, mean near 0") {
    sim::LidarDef def;
    def.range_sigma_m = 0.012;
    def.bearing_sigma_rad = 0.0;
    def.T_base_laser = {};
    sim::Lidar lidar(def, rig.rng);
    std::vector<double> err;
    for (int k = 0; k < 50; ++k) {
      const auto scan = lidar.scan(*rig.caster, pose, 0.0);
      for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
        const double b = scan.bearing(i);
        if (std::abs(b) > deg_to_rad(60.0)) continue;
        err.push_back(scan.ranges_m[i] - hx / std::cos(b));
      }
    }
    REQUIRE(err.size() >= 10000);
    const auto [m, sd] = mean_and_std(err);
    CHECK(std::abs(sd - 0.012) < 0.05 * 0.012);
    CHECK(std::abs(m) < 0.001);
  }

  SECTION("bearing: 10,000+ beams, sample std within 5 % of ε_β") {
    sim::LidarDef def;
    def.range_sigma_m = 0.0;
    def.bearing_sigma_rad = deg_to_rad(0.2);
    def.T_base_laser = {};
    sim::Lidar lidar(def, rig.rng);
    std::vector<double> err;
    for (int k = 0; k < 120; ++k) {
      const auto scan = lidar.scan(*rig.caster, pose, 0.0);
      for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
        const double b = scan.bearing(i);
        if (b < deg_to_rad(20.0) || b > deg_to_rad(70.0)) continue;
        // The beam left at b + ε_β and hit the wall x = 5: cos(b + ε_β) = 5 / r.
        err.push_back(std::acos(hx / scan.ranges_m[i]) - b);
      }
    }
    REQUIRE(err.size() >= 10000);
    const double sd = mean_and_std(err).second;
    CHECK(std::abs(sd - deg_to_rad(0.2)) < 0.05 * deg_to_rad(0.2));
  }
}

TEST_CASE("lidar reports no-return beyond 20 m and below 0.5 m", "[sim][lidar]") {
  sim::WorldDef w;
  w.geometry.polygons.push_back(localizer::make_box({25.0, 0.0}, {0.2, 4.0}, 0.0));  // 24.9 m ahead
  w.geometry.polygons.push_back(localizer::make_box({0.0, 0.4}, {2.0, 0.2}, 0.0));   // 0.3 m to the left
  Rig rig(w);
  sim::LidarDef def;
  def.T_base_laser = {};
  sim::Lidar lidar(def, rig.rng);
  const auto scan = lidar.scan(*rig.caster, {0.0, 0.0, 0.0}, 0.0);
  const std::size_t ahead = 270, left = 450;  // bearings 0 and +90 deg
  CHECK(scan.bearing(ahead) == Approx(0.0).margin(1e-12));
  CHECK(scan.bearing(left) == Approx(deg_to_rad(90.0)));
  CHECK(scan.ranges_m[ahead] == Approx(20.0));
  CHECK_FALSE(scan.valid(ahead));
  CHECK(scan.ranges_m[left] == Approx(20.0));
  CHECK_FALSE(scan.valid(left));
}

TEST_CASE("noise-free drive: 10 m straight and a full turn end within 1 cm and 0.5 deg", "[sim][drive]") {
  const sim::WorldDef open = box_world(50.0, 50.0);
  sim::SimConfig c = test::noise_free_config();
  c.start = {-20.0, 0.0, 0.0};
  SECTION("straight") {
    c.commands = {{20.0, 0.5, 0.0}, {2.0, 0.0, 0.0}};
    const auto [truth, odom] = drive(open, c, 1);
    CHECK_THAT(truth, test::pose_near({-10.0, 0.0, 0.0}, 0.01, deg_to_rad(0.5)));
    CHECK_THAT(odom, test::pose_near({10.0, 0.0, 0.0}, 0.01, deg_to_rad(0.5)));
  }
  SECTION("turn in place") {
    c.commands = {{8.0, 0.0, localizer::kPi / 4.0}, {2.0, 0.0, 0.0}};
    const auto [truth, odom] = drive(open, c, 1);
    CHECK_THAT(truth, test::pose_near(c.start, 0.01, deg_to_rad(0.5)));
    CHECK_THAT(odom, test::pose_near({}, 0.01, deg_to_rad(0.5)));
  }
}

TEST_CASE("a robot driven into a wall stops there while its odometry keeps counting", "[sim][drive]") {
  const sim::WorldDef room = box_world(2.0, 2.0);
  sim::SimConfig c = test::noise_free_config();
  c.start = {0.0, 0.0, 0.0};
  c.commands = {{15.0, 0.4, 0.0}};
  const auto [truth, odom] = drive(room, c, 1);
  const double radius = c.robot.body_radius_m;
  CHECK(truth.x <= 2.0 - radius + 0.01);
  CHECK(truth.x >= 2.0 - radius - 0.05);
  CHECK(odom.x > 5.5);  // 15 s at 0.4 m/s is 6 m of wheel travel
}

TEST_CASE("odometry drift grows with the configured slip noise", "[sim][odometry][slow]") {
  const sim::WorldDef open = box_world(50.0, 50.0);
  auto mean_drift = [&](double slip) {
    double total = 0.0;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      sim::SimConfig c = test::noise_free_config();
      c.encoders.slip_sigma_sqrt_m = slip;
      c.heading = sim::HeadingSource::kWheels;
      c.start = {};
      c.waypoints = {{20.0, 0.0}, {20.0, 20.0}, {0.0, 20.0}, {0.0, 0.0}};
      const auto [truth, odom] = drive(open, c, seed);
      total += std::hypot(truth.x - odom.x, truth.y - odom.y);
    }
    return total / 10.0;
  };
  const double low = mean_drift(0.002), mid = mean_drift(0.01), high = mean_drift(0.05);
  CHECK(low < mid);
  CHECK(mid < high);
  CHECK(high > 5.0 * low);
}

TEST_CASE("the path tracker reaches every waypoint of the flagship route", "[sim][tracker]") {
  const harness::Scenario sc = harness::load_scenario(test::source_path("scenarios/corridor70.yaml"));
  sim::Simulation s(sc.world, sc.sim, 1);
  sim::Reading r;
  double max_lateral = 0.0;
  while (s.next(r)) max_lateral = std::max(max_lateral, std::abs(r.truth.y));
  CHECK(s.route_finished());
  CHECK(s.waypoints_reached() == sc.sim.waypoints.size());
  CHECK(s.time_s() < sc.sim.max_duration_s);
  CHECK(max_lateral < 0.3);  // stays near the centre line of the 2 m corridor
}

TEST_CASE("the simulator is deterministic: same seed same readings, another seed differs", "[sim][determinism]") {
  const harness::Scenario sc = harness::load_scenario(test::source_path("scenarios/office_loop.yaml"));
  auto hash_run = [&](std::uint64_t seed) {
    sim::SimConfig c = sc.sim;
    c.max_duration_s = 30.0;
    sim::Simulation s(sc.world, c, seed);
    sim::Reading r;
    std::uint64_t h = 1469598103934665603ull;
    auto mix = [&](double v) {
      std::uint64_t bits;
      std::memcpy(&bits, &v, sizeof bits);
      h = (h ^ bits) * 1099511628211ull;
    };
    while (s.next(r)) {
      mix(r.truth.x), mix(r.truth.y), mix(r.truth.theta), mix(r.odom.x), mix(r.odom.theta);
      if (r.scan)
        for (float v : r.scan->ranges_m) mix(v);
    }
    return h;
  };
  CHECK(hash_run(3) == hash_run(3));
  CHECK(hash_run(3) != hash_run(4));
}

namespace {

// FNV-1a, 64 bits, over the exact bytes of the values mixed in.
class Fnv1a64 {
 public:
  template <typename T>
  void mix(T v) {
    unsigned char bytes[sizeof v];
    std::memcpy(bytes, &v, sizeof v);
    for (const unsigned char b : bytes) h_ = (h_ ^ b) * 1099511628211ull;
  }
  void mix(const Pose2& p) { mix(p.x), mix(p.y), mix(p.theta); }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 14695981039346656037ull;
};

// The hash of the flagship's (scenarios/corridor70.yaml) first `scans` lidar readings for seed: of
// each, the stamp, the ground-truth pose, the odometry pose (doubles) and every range (floats).
std::uint64_t flagship_readings_hash(std::uint64_t seed, std::size_t scans) {
  const harness::Scenario sc = harness::load_scenario(test::source_path("scenarios/corridor70.yaml"));
  sim::Simulation s(sc.world, sc.sim, seed);
  sim::Reading r;
  Fnv1a64 h;
  std::size_t n = 0;
  while (n < scans && s.next(r)) {
    if (r.kind != sim::Reading::Kind::kScan) continue;
    ++n;
    h.mix(r.stamp_s);
    h.mix(r.truth);
    h.mix(r.odom);
    if (!r.scan) FAIL("scan reading " << n << " without its scan");
    for (const float v : r.scan->ranges_m) h.mix(v);
  }
  REQUIRE(n == scans);
  return h.value();
}

}  // namespace

// Golden values, as Box2D's determinism test keeps them: the simulator's readings must not change
// unnoticed. They are the hashes of the Release build (the flags of CMakeLists.txt, x86-64) with
// Debian 12's Box2D 2.4.1, Boost 1.74's normal generator and glibc's libm, the same with g++ 12.2
// and with clang 14.0.6 (re-recorded on 2026-12-21 for sim/ray_caster.h). Other flags (-ffast-math, -march=native with
// FMA contraction), another libm or another compiler may round differently: where __GNUC__ is not defined (neither g++
// nor clang) the test only checks that two runs in one process hash equal. To update them deliberately: a change to
// sim/ (or to the flagship scenario or its world) that changes readings updates these constants in the same commit,
// saying why in its message; the new values are in this test's failure message (`tests/test_sim "[golden]"` in a
// Release build).
TEST_CASE("the flagship's first 1000 lidar readings hash to the committed golden values per seed",
          "[sim][determinism][golden]") {
  constexpr std::size_t kScans = 1000;
  struct Golden {
    std::uint64_t seed;
    std::uint64_t hash;
  };
  std::vector<std::uint64_t> hashes;
  for (const Golden& g : {Golden{1, 0x4b281dbce31db5b8ull}, Golden{2, 0x41538c707a770ddbull}}) {
    const std::uint64_t hash = flagship_readings_hash(g.seed, kScans);
    hashes.push_back(hash);
    char hex[32];
    std::snprintf(hex, sizeof hex, "0x%016llxull", static_cast<unsigned long long>(hash));
    INFO("seed " << g.seed << ": hash " << hex);
#if defined(__GNUC__)  // g++ and clang
    CHECK(hash == g.hash);
#else
    CHECK(flagship_readings_hash(g.seed, kScans) == hash);
#endif
  }
  CHECK(hashes[0] != hashes[1]);  // the seed reaches the readings
}

TEST_CASE("a map_server world becomes static geometry the lidar sees where the map has walls", "[sim][world]") {
  const sim::WorldDef w = sim::load_world(test::source_path("worlds/office_loop_map.yaml"));
  REQUIRE(w.grid.has_value());
  CHECK(w.geometry.polygons.size() > 100);
  Rig rig(w);
  sim::LidarDef def;
  def.range_sigma_m = 0.0;
  def.bearing_sigma_rad = 0.0;
  def.T_base_laser = {};
  sim::Lidar lidar(def, rig.rng);
  // In the south corridor (centre line y = 2, walls at y = 1 and y = 3) every beam straight to the
  // side ends on a wall cell: 0.975 m to the right edge of the cells holding y = 1, 0.975 m left.
  const auto scan = lidar.scan(*rig.caster, {20.0, 2.0, 0.0}, 0.0);
  CHECK(scan.ranges_m[90] == Approx(0.975).margin(1e-3));   // bearing -90 deg
  CHECK(scan.ranges_m[450] == Approx(0.975).margin(1e-3));  // bearing +90 deg
}

TEST_CASE("a kidnap moves the body at rest and the odometry does not see it", "[sim][kidnap]") {
  const sim::WorldDef room = box_world(8.0, 8.0);
  sim::SimConfig c = test::noise_free_config();
  c.start = {-4.0, -4.0, 0.0};
  c.commands = {{4.0, 0.3, 0.0}};
  sim::SimConfig kidnapped = c;
  kidnapped.kidnaps = {{2.0, {3.0, 3.0, localizer::kPi / 2.0}, std::nullopt}};
  const auto [truth_plain, odom_plain] = drive(room, c, 1);
  const auto [truth, odom] = drive(room, kidnapped, 1);
  // The odometry is the same drive with and without the kidnap: 4 s at 0.3 m/s along x.
  CHECK(odom.x == Approx(odom_plain.x).margin(1e-3));
  CHECK(odom.y == Approx(odom_plain.y).margin(1e-3));
  CHECK(odom.x == Approx(1.2).margin(0.05));
  // The body was carried to (3, 3) facing +y at 2 s, and drove on from there (about 2 s at 0.3 m/s;
  // the kidnap stops it, so it accelerates again).
  CHECK(truth.x == Approx(3.0).margin(0.01));
  CHECK(truth.y > 3.3);
  CHECK(truth.y < 3.0 + 0.62);
  CHECK(truth.theta == Approx(localizer::kPi / 2.0).margin(0.01));
  CHECK(truth_plain.x == Approx(-4.0 + 1.2).margin(0.05));
}
