// The map, the likelihood field and correlative scan matching (Algorithm 1).
#include <Eigen/Eigenvalues>
#include <array>
#include <catch2/catch.hpp>
#include <chrono>
#include <random>

#include "harness/simulate/scenario.h"
#include "localizer/correlative_scan_matcher.h"
#include "localizer/likelihood_field.h"
#include "localizer/occupancy_grid.h"
#include "mapping/log_odds_map.h"
#include "mapping/rasterize.h"
#include "sim/lidar.h"
#include "sim/map_server.h"
#include "sim/simulation.h"
#include "sim/world_loader.h"
#include "test_support.h"
#include "test_world.h"

using namespace hallway;
using localizer::deg_to_rad;
using localizer::Pose2;

namespace {

using test::Bench;

// Free poses along the corridor centre lines of each world.
Pose2 random_pose(const std::string& world, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double th = (u(rng) - 0.5) * 2.0 * localizer::kPi;
  if (world == "office_loop") {
    const int side = int(u(rng) * 4.0);
    const double t = 3.0 + 32.0 * u(rng), s = 3.0 + 22.0 * u(rng), lat = (u(rng) - 0.5) * 0.8;
    if (side == 0) return {t, 2.0 + lat, th};
    if (side == 1) return {38.0 + lat, s, th};
    if (side == 2) return {t, 28.0 + lat, th};
    return {2.0 + lat, s, th};
  }
  return {2.0 + 66.0 * u(rng), (u(rng) - 0.5) * 0.8, th};
}

}  // namespace

TEST_CASE("the multi-resolution search returns the oracle's pose and score (100+ random cases)", "[localizer][csm]") {
  int cases = 0;
  for (const std::string name : {"corridor70", "corridor70_bare", "office_loop"}) {
    Bench b("worlds/" + name + ".yaml");
    localizer::CsmConfig config;
    config.linear_window_m = 0.25;
    config.angular_window_rad = deg_to_rad(5.0);
    const localizer::CorrelativeScanMatcher matcher(b.field, config);
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> dxy(-0.2, 0.2), dth(-0.07, 0.07);
    for (int k = 0; k < 40; ++k) {
      const Pose2 truth = random_pose(name, rng);
      const auto scan = b.scan(truth);
      const Pose2 predicted{truth.x + dxy(rng), truth.y + dxy(rng), truth.theta + dth(rng)};
      const auto fast = matcher.match(scan, predicted);
      const auto oracle = matcher.match_exhaustive(scan, predicted);
      INFO(name << " case " << k);
      REQUIRE(fast.ok);
      CHECK(fast.pose.x == oracle.pose.x);
      CHECK(fast.pose.y == oracle.pose.y);
      CHECK(fast.pose.theta == oracle.pose.theta);
      CHECK(fast.score == oracle.score);
      CHECK(fast.candidates < oracle.candidates);
      ++cases;
    }
  }
  CHECK(cases >= 100);
}

TEST_CASE("csm recovers the true pose from perturbed starts in office_loop, in both directions of each offset",
          "[localizer][csm]") {
  Bench b("worlds/office_loop.yaml");
  localizer::CsmConfig config;
  config.linear_window_m = 0.35;
  config.angular_window_rad = deg_to_rad(10.0);
  const localizer::CorrelativeScanMatcher matcher(b.field, config);
  // Near the south-east corner and beside the south rooms: places with structure in both axes.
  for (const Pose2 truth : {Pose2{36.5, 2.2, deg_to_rad(30.0)}, Pose2{10.5, 2.0, deg_to_rad(-10.0)}}) {
    const auto scan = b.scan(truth);
    for (const Pose2 offset : {Pose2{0.25, 0.0, 0.0}, Pose2{0.0, 0.25, 0.0}, Pose2{0.0, 0.0, deg_to_rad(8.0)},
                               Pose2{0.18, -0.18, deg_to_rad(5.0)}}) {
      for (const double sign : {1.0, -1.0}) {
        const Pose2 start{truth.x + sign * offset.x, truth.y + sign * offset.y, truth.theta + sign * offset.theta};
        const auto r = matcher.match(scan, start);
        INFO("truth " << truth.x << "," << truth.y << " offset " << sign * offset.x << "," << sign * offset.y << ","
                      << sign * offset.theta << " -> " << r.pose.x << "," << r.pose.y << "," << r.pose.theta);
        CHECK_THAT(r.pose, test::pose_near(truth, 0.05, deg_to_rad(0.5)));
      }
    }
  }
}

TEST_CASE("csm covariance: long along a bare corridor, round in a corner", "[localizer][csm][covariance]") {
  localizer::CsmConfig config;
  config.linear_window_m = 0.3;
  SECTION("corridor70_bare, mid-corridor: along-axis variance >= 10x the cross-axis one") {
    Bench b("worlds/corridor70_bare.yaml");
    const localizer::CorrelativeScanMatcher matcher(b.field, config);
    const Pose2 truth{35.0, 0.1, deg_to_rad(2.0)};
    const auto r = matcher.match(b.scan(truth), {35.05, 0.12, deg_to_rad(2.5)});
    INFO("cov xx " << r.covariance(0, 0) << " yy " << r.covariance(1, 1));
    CHECK(r.covariance(0, 0) >= 10.0 * r.covariance(1, 1));
  }
  SECTION("office_loop corner: ratio of the principal variances below 3") {
    // At the south-east corner, looking diagonally across the junction into both corridor arms:
    // the west arm's walls fix y, the north arm's walls fix x.
    Bench b("worlds/office_loop.yaml");
    const localizer::CorrelativeScanMatcher matcher(b.field, config);
    const Pose2 truth{38.0, 2.0, deg_to_rad(135.0)};
    const auto r = matcher.match(b.scan(truth), {38.03, 1.98, deg_to_rad(135.3)});
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(r.covariance.topLeftCorner<2, 2>());
    INFO("eigenvalues " << eig.eigenvalues().transpose());
    CHECK(eig.eigenvalues()(1) < 3.0 * eig.eigenvalues()(0));
  }
}

TEST_CASE("the coarse tables bound the fine one and the pooled hierarchy equals the direct max-pool",
          "[localizer][csm]") {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> u(0, 65535);
  const int w = 37, h = 23;
  localizer::ScoreTable fine(std::size_t(w * h));
  for (auto& v : fine) v = std::uint16_t(u(rng));
  localizer::ScoreTable level = fine;
  for (int half = 1; half <= 8; half *= 2) {
    level = localizer::max_pool_step(level, w, h, half);
    CHECK(level == localizer::max_pool_forward(fine, w, h, 2 * half));
  }
}

TEST_CASE("rasterization puts a known wall into exactly the cells it covers", "[localizer][map]") {
  localizer::Geometry g;
  // A wall from x = 1.0 to 3.0 between y = 0.5 and 0.7. Cell centres lie on multiples of 0.05, so
  // the faces run through the centres of the outermost cells: 41 x 5 cells overlap the wall.
  g.polygons.push_back(localizer::make_box({2.0, 0.6}, {2.0, 0.2}, 0.0));
  const auto grid = mapping::rasterize(g, 0.05, 0.5);
  int occupied = 0, wrong = 0;
  for (int iy = 0; iy < grid.height; ++iy) {
    for (int ix = 0; ix < grid.width; ++ix) {
      const Eigen::Vector2d c = grid.center_of(ix, iy);
      const bool overlaps = std::abs(c.x() - 2.0) < 1.0 + 0.025 && std::abs(c.y() - 0.6) < 0.1 + 0.025;
      const bool occ = grid.at(ix, iy) == localizer::kOccupied;
      occupied += occ;
      wrong += occ != overlaps;
    }
  }
  CHECK(occupied == 41 * 5);
  CHECK(wrong == 0);
  const Eigen::Vector2i corner = grid.cell_of({1.0, 0.5});
  CHECK(grid.center_of(corner.x(), corner.y()).x() == Approx(1.0));
  CHECK(grid.center_of(corner.x(), corner.y()).y() == Approx(0.5));
}

TEST_CASE("the likelihood peaks on wall faces, not inside thick walls", "[localizer][field]") {
  localizer::Geometry g;
  g.polygons.push_back(localizer::make_box({0.0, 0.5}, {4.0, 1.0}, 0.0));  // face at y = 0, 1 m thick
  const auto grid = mapping::rasterize(g, 0.05, 0.5);
  const auto field = localizer::make_likelihood_field(grid, {0.1});
  auto at = [&](double y) {
    const auto c = grid.cell_of({0.0, y});
    return field.likelihood_at(c.x(), c.y());
  };
  CHECK(at(0.0) == Approx(1.0));
  CHECK(at(0.1) < 0.7);   // two cells behind the face
  CHECK(at(-0.1) < 0.7);  // two cells in front of it
  CHECK(at(0.1) == Approx(at(-0.1)));
}

TEST_CASE("the map_server loader honours origin, resolution and negate", "[localizer][map]") {
  test::TempDir dir("mapserver");
  // 4 x 3 image, row 0 at the top: one black (occupied) pixel at column 1, row 0 (the top row).
  std::string pgm = "P5\n4 3\n255\n";
  const unsigned char px[12] = {254, 0, 254, 254, 254, 254, 205, 254, 254, 254, 254, 254};
  pgm.append(reinterpret_cast<const char*>(px), 12);
  test::write_file(dir.file("m.pgm"), pgm);
  test::write_file(dir.file("m.yaml"),
                   "image: m.pgm\nresolution: 0.5\norigin: [-1.0, 2.0, 0.0]\nnegate: 0\n"
                   "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const auto grid = sim::load_ros_map(dir.file("m.yaml"));
  REQUIRE(grid.width == 4);
  REQUIRE(grid.height == 3);
  CHECK(grid.resolution_m == 0.5);
  CHECK(grid.origin_m.x() == -1.0);
  CHECK(grid.origin_m.y() == 2.0);
  CHECK(grid.at(1, 2) == localizer::kOccupied);  // the top row of the image is the highest y
  CHECK(grid.at(2, 1) == localizer::kUnknown);   // 205 is between the thresholds
  CHECK(grid.at(0, 0) == localizer::kFree);
  const Eigen::Vector2d c = grid.center_of(1, 2);
  CHECK(c.x() == Approx(-0.25));
  CHECK(c.y() == Approx(3.25));
  test::write_file(dir.file("n.yaml"), "image: m.pgm\nresolution: 0.5\norigin: [-1.0, 2.0, 0.0]\nnegate: 1\n");
  const auto negated = sim::load_ros_map(dir.file("n.yaml"));
  CHECK(negated.at(1, 2) == localizer::kFree);
  CHECK(negated.at(0, 0) == localizer::kOccupied);
}

TEST_CASE("a map written in map_server format reads back as the same grid, and scale or raw mode is refused",
          "[localizer][map]") {
  test::TempDir dir("mapserver_roundtrip");
  localizer::OccupancyGrid grid = localizer::make_grid({-1.3, 0.4}, {0.9, 1.6}, 0.05, 0.0);
  std::mt19937 rng(7);
  for (auto& c : grid.cells) c = std::array{localizer::kFree, localizer::kOccupied, localizer::kUnknown}[rng() % 3];
  test::write_file(dir.file("map.pgm"), sim::map_server_pgm(grid));
  test::write_file(dir.file("map.yaml"), sim::map_server_yaml(grid, "map.pgm"));
  const auto back = sim::load_ros_map(dir.file("map.yaml"));
  CHECK(back.width == grid.width);
  CHECK(back.height == grid.height);
  CHECK(back.resolution_m == Approx(grid.resolution_m).margin(1e-6));
  CHECK(back.origin_m.x() == Approx(grid.origin_m.x()).margin(1e-6));
  CHECK(back.origin_m.y() == Approx(grid.origin_m.y()).margin(1e-6));
  CHECK(back.cells == grid.cells);
  for (const char* mode : {"scale", "raw"}) {
    test::write_file(dir.file("mode.yaml"), sim::map_server_yaml(grid, "map.pgm") + "mode: " + mode + "\n");
    CHECK_THROWS_WITH(sim::load_ros_map(dir.file("mode.yaml")),
                      Catch::Contains("mode") && Catch::Contains("trinary") && Catch::Contains(mode));
  }
}

TEST_CASE("the likelihood field is the Gaussian smear of the distance to the nearest occupied cell",
          "[localizer][field]") {
  localizer::OccupancyGrid grid = localizer::make_grid({0.0, 0.0}, {1.0, 1.0}, 0.05, 0.0);
  grid.at(10, 10) = localizer::kOccupied;
  const auto field = localizer::make_likelihood_field(grid, {0.1});
  CHECK(field.likelihood_at(10, 10) == Approx(1.0));
  CHECK(field.distance_at(13, 14) == Approx(0.25).margin(1e-4));
  CHECK(field.likelihood_at(13, 14) == Approx(std::exp(-0.25 * 0.25 / (2 * 0.01))).margin(1e-4));
}

TEST_CASE("log-odds mapping from scans at known poses puts the walls of a box room in the right cells",
          "[localizer][map]") {
  Bench b("worlds/corridor70_bare.yaml");
  std::vector<localizer::LaserScan> scans;
  std::vector<mapping::ScanAtPose> at;
  for (double x = 20.0; x <= 30.0; x += 1.0) scans.push_back(b.scan({x, 0.0, 0.0}));
  for (std::size_t k = 0; k < scans.size(); ++k) at.push_back({&scans[k], {20.0 + double(k), 0.0, 0.0}});
  const auto grid = mapping::build_from_scans(at, 0.05);
  // The wall faces are y = ±1: the cells just outside are occupied, the corridor centre free.
  auto value = [&](double x, double y) {
    const auto c = grid.cell_of({x, y});
    return grid.at(c.x(), c.y());
  };
  CHECK(value(25.0, 1.02) == localizer::kOccupied);
  CHECK(value(25.0, -1.02) == localizer::kOccupied);
  CHECK(value(25.0, 0.0) == localizer::kFree);
  CHECK(value(25.0, 0.9) == localizer::kFree);
}

TEST_CASE("the search equals the oracle for every rotation group and block size, at the coarse heading step",
          "[localizer][csm][slow]") {
  Bench b("worlds/corridor70.yaml");
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> dxy(-0.3, 0.3), dth(-0.2, 0.2);
  for (const int group : {1, 3, 16, 64}) {
    for (const int coarse : {2, 8, 32}) {
      localizer::CsmConfig config;
      config.linear_window_m = 0.4;
      config.angular_window_rad = deg_to_rad(15.0);
      config.rotation_group = group;
      config.coarse_cells = coarse;
      const localizer::CorrelativeScanMatcher matcher(b.field, config);
      for (int k = 0; k < 4; ++k) {
        const Pose2 truth = random_pose("corridor70", rng);
        const auto scan = b.scan(truth);
        const Pose2 predicted{truth.x + dxy(rng), truth.y + dxy(rng), truth.theta + dth(rng)};
        const auto fast = matcher.match(scan, predicted);
        const auto oracle = matcher.match_exhaustive(scan, predicted);
        INFO("group " << group << ", coarse " << coarse << ", case " << k);
        REQUIRE(fast.ok);
        CHECK(fast.angular_step_rad >= config.min_angular_step_rad);
        CHECK(fast.lattice_pose.x == oracle.lattice_pose.x);
        CHECK(fast.lattice_pose.y == oracle.lattice_pose.y);
        CHECK(fast.lattice_pose.theta == oracle.lattice_pose.theta);
        CHECK(fast.score == oracle.score);
      }
    }
  }
}

TEST_CASE("a profiled match gives the same answer, and its phases add up to at most its time", "[localizer][csm]") {
  Bench b("worlds/office_loop.yaml");
  const localizer::CorrelativeScanMatcher matcher(b.field, localizer::CsmConfig{});
  const Pose2 truth{10.0, 2.1, 0.3};
  const auto scan = b.scan(truth);
  const Pose2 predicted{10.1, 2.0, 0.33};
  localizer::MatchOptions profiled;
  profiled.profile = true;
  const auto plain = matcher.match(scan, predicted);
  const auto t0 = std::chrono::steady_clock::now();
  const auto timed = matcher.match(scan, predicted, profiled);
  const double outside_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  CHECK(timed.pose.x == plain.pose.x);
  CHECK(timed.pose.y == plain.pose.y);
  CHECK(timed.pose.theta == plain.pose.theta);
  const auto& t = timed.timings;
  for (const double v : {t.setup_ms, t.rotation_ms, t.search_ms, t.refinement_ms, t.covariance_ms}) CHECK(v >= 0.0);
  CHECK(t.rotation_ms > 0.0);
  CHECK(t.search_ms > 0.0);
  // The phases lie inside the call (the matcher no longer reports its own total: the harness times it).
  CHECK(t.setup_ms + t.rotation_ms + t.search_ms + t.refinement_ms + t.covariance_ms <= outside_ms + 1e-9);
  CHECK(plain.timings.search_ms == 0.0);
  CHECK(plain.timings.rotation_ms == 0.0);
}
