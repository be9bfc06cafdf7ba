// The localizer's map inputs made outside the localizer, and the test data of test_localizer.cpp:
// rasterizing a world's geometry and log-odds maps from scans (mapping/), the map_server files
// (sim/map_server.h), and tests/localizer/scan_builder.h's worlds, maps and scans against the
// simulator's (worlds/*.yaml through sim::load_world, sim::world_map and sim::Lidar), so the
// localizer's own tests run on the worlds the scenarios drive in.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <string>

#include "localizer/geometry.h"
#include "localizer/occupancy_grid.h"
#include "mapping/log_odds_map.h"
#include "mapping/rasterize.h"
#include "sim/map_server.h"
#include "test_support.h"
#include "test_world.h"
#include "tests/localizer/scan_builder.h"

using namespace hallway;
using localizer::Pose2;

TEST_CASE("the scan builder's worlds have the simulator's shapes, map and LMS111 scans",
          "[localizer][map][scan_builder]") {
  for (const std::string name : {"corridor70", "corridor70_bare", "office_loop"}) {
    INFO(name);
    test::Bench sim_bench("worlds/" + name + ".yaml");
    test::scans::Bench built(name);
    const localizer::Geometry& a = sim_bench.world.geometry;
    const localizer::Geometry& g = built.world;
    REQUIRE(g.polygons.size() == a.polygons.size());
    REQUIRE(g.circles.size() == a.circles.size());
    double worst_vertex = 0.0;
    for (std::size_t i = 0; i < a.polygons.size(); ++i) {
      REQUIRE(g.polygons[i].vertices.size() == a.polygons[i].vertices.size());
      for (std::size_t j = 0; j < a.polygons[i].vertices.size(); ++j)
        worst_vertex = std::max(worst_vertex, (g.polygons[i].vertices[j] - a.polygons[i].vertices[j]).norm());
    }
    for (std::size_t i = 0; i < a.circles.size(); ++i) {
      worst_vertex = std::max(worst_vertex, (g.circles[i].center - a.circles[i].center).norm());
      CHECK(g.circles[i].radius_m == a.circles[i].radius_m);
    }
    CHECK(worst_vertex < 1e-12);
    CHECK(built.grid.width == sim_bench.grid.width);
    CHECK(built.grid.height == sim_bench.grid.height);
    CHECK(built.grid.origin_m == sim_bench.grid.origin_m);
    CHECK(built.grid.cells == sim_bench.grid.cells);
    // The same poses and the same noise draws (seed 11 both). Box2D casts in float, the builder in
    // double: far beams on cylinders differ by up to about 1 mm, a tenth of the range noise.
    int beams = 0, far = 0, returns = 0;
    for (int k = 0; k < 20; ++k) {
      const Pose2 pose = name == "office_loop" ? Pose2{3.0 + 1.7 * k, 2.0 + 0.02 * k, 0.37 * k}
                                               : Pose2{2.0 + 3.3 * k, 0.03 * k - 0.3, 0.41 * k};
      const auto expected = sim_bench.scan(pose);
      const auto got = built.scan(pose);
      REQUIRE(got.ranges_m.size() == expected.ranges_m.size());
      CHECK(got.angle_min_rad == expected.angle_min_rad);
      CHECK(got.angle_increment_rad == expected.angle_increment_rad);
      CHECK(got.range_min_m == expected.range_min_m);
      CHECK(got.range_max_m == expected.range_max_m);
      CHECK(got.T_base_laser.x == expected.T_base_laser.x);
      for (std::size_t i = 0; i < got.ranges_m.size(); ++i) {
        ++beams;
        far += std::abs(got.ranges_m[i] - expected.ranges_m[i]) > 1e-3f;
        returns += expected.valid(i);
      }
    }
    INFO(far << " of " << beams << " beams differ by over 1 mm, " << returns << " returns");
    CHECK(far <= beams / 1000);
    CHECK(returns >= beams / 2);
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

TEST_CASE("log-odds mapping from scans at known poses puts the walls of a box room in the right cells",
          "[localizer][map]") {
  test::Bench b("worlds/corridor70_bare.yaml");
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
