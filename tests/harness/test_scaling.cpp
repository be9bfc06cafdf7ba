// Cost and correctness that must not change with the size of the world: the exact distance
// transform under the likelihood field, and maps far longer than corridor70.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <random>

#include "config/config_error.h"
#include "harness/bench/scaling_bench.h"
#include "harness/eval/metrics.h"
#include "harness/run/run_loop.h"
#include "harness/simulate/scenario.h"
#include "harness/simulate/simulation_run.h"
#include "localizer/distance_transform.h"
#include "localizer/likelihood_field.h"
#include "localizer/occupancy_grid.h"
#include "test_support.h"

using namespace hallway;

namespace {

// The definition: the distance from each cell to the nearest source, by trying every source.
std::vector<float> brute_force(const std::vector<std::uint8_t>& source, int width, int height) {
  std::vector<float> out(source.size(), std::numeric_limits<float>::infinity());
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      std::int64_t best = -1;
      for (int sy = 0; sy < height; ++sy)
        for (int sx = 0; sx < width; ++sx) {
          if (!source[std::size_t(sy) * width + sx]) continue;
          const std::int64_t d2 = std::int64_t(sx - x) * (sx - x) + std::int64_t(sy - y) * (sy - y);
          if (best < 0 || d2 < best) best = d2;
        }
      if (best >= 0) out[std::size_t(y) * width + x] = float(std::sqrt(double(best)));
    }
  return out;
}

}  // namespace

TEST_CASE("the distance transform equals the brute-force distance on 200 random grids", "[localizer][field]") {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const int width = 1 + int(rng() % 23), height = 1 + int(rng() % 17);
    const double density = std::uniform_real_distribution<double>(0.0, 0.3)(rng);
    std::vector<std::uint8_t> source(std::size_t(width) * height);
    for (auto& s : source) s = std::uniform_real_distribution<double>(0.0, 1.0)(rng) < density;
    INFO("trial " << trial << ": " << width << " x " << height);
    const auto got = localizer::euclidean_distance_transform(source, width, height);
    const auto want = brute_force(source, width, height);
    for (std::size_t i = 0; i < got.size(); ++i) REQUIRE(got[i] == want[i]);
  }
}

TEST_CASE("the distance transform gives OpenCV's exact floats where OpenCV's is exact", "[localizer][field]") {
  std::mt19937 rng(5);
  const int width = 640, height = 180;
  std::vector<std::uint8_t> source(std::size_t(width) * height);
  cv::Mat src(height, width, CV_8UC1);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const bool s = rng() % 500 == 0;
      source[std::size_t(y) * width + x] = s;
      src.at<std::uint8_t>(y, x) = s ? 0 : 255;
    }
  cv::Mat dist;
  cv::distanceTransform(src, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  const auto got = localizer::euclidean_distance_transform(source, width, height);
  int differ = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) differ += got[std::size_t(y) * width + x] != dist.at<float>(y, x);
  CHECK(differ == 0);
}

TEST_CASE("a corridor map 120,000 cells long has a finite, correct likelihood field to its far end",
          "[localizer][field][scaling][slow]") {
  // 6 km at 0.05 m: two walls 2 m apart. OpenCV's precise transform gave NaN beyond 46,341 cells.
  localizer::OccupancyGrid grid;
  grid.width = 120000;
  grid.height = 61;
  grid.resolution_m = 0.05;
  grid.cells.assign(std::size_t(grid.width) * grid.height, localizer::kFree);
  for (int x = 0; x < grid.width; ++x) {
    grid.cells[std::size_t(10) * grid.width + x] = localizer::kOccupied;
    grid.cells[std::size_t(50) * grid.width + x] = localizer::kOccupied;
  }
  const auto field = localizer::make_likelihood_field(grid, {0.10});
  for (const int x : {0, 33107, 46341, 60000, 119999}) {
    INFO("column " << x);
    CHECK(field.distance_at(x, 10) == 0.0f);
    CHECK(field.distance_at(x, 30) == Approx(20 * 0.05));
    CHECK(field.distance_at(x, 0) == Approx(10 * 0.05));
    CHECK(field.likelihood_at(x, 11) == Approx(std::exp(-0.05 * 0.05 / (2 * 0.01))));
  }
}

TEST_CASE("csm tracks at the far end of a corridor 104,000 cells long as well as in a short one",
          "[harness][scaling][slow]") {
  // Before the exact transform a 2.8 km corridor matched 0 % of its endpoints and csm dead-reckoned.
  harness::Scenario sc = harness::load_scenario(HALLWAY_SOURCE_DIR "/scenarios/corridor70.yaml");
  sc.sim.kidnaps.clear();
  auto track = [&](double length_m) {
    sc.world = harness::long_corridor(length_m);
    sc.sim.start = {length_m - 12.0, 0.0, 0.0};
    sc.sim.waypoints = {Eigen::Vector2d(length_m - 2.0, 0.0)};
    const auto grid = sim::world_map(sc.world, sc.map_resolution_m);
    const auto field = localizer::make_likelihood_field(grid, sc.localizer.field);
    const harness::RunRecord run = harness::run_simulation(sc, 1, {"odometry", "csm"}, {field, nullptr});
    const auto m = harness::score_run(run);
    return std::make_pair(grid.width, m);
  };
  const auto [short_width, short_run] = track(70.0);
  const auto [long_width, long_run] = track(5200.0);
  CHECK(long_width > 100000);
  CHECK(short_width < 2000);
  const auto& csm = long_run.variants.at("csm");
  CHECK(long_run.variants.at("odometry").matching_rate > 0.5);
  CHECK(csm.matching_rate > 0.95);
  CHECK(csm.rmse_translation_m < 2.0 * short_run.variants.at("csm").rmse_translation_m + 0.005);
  CHECK(csm.rmse_translation_m < 0.5 * long_run.variants.at("odometry").rmse_translation_m);
}

TEST_CASE("a world whose map would not fit is refused by name, with the limit", "[harness][scaling]") {
  test::TempDir dir("huge_world");
  test::write_file(dir.file("huge.yaml"),
                   "name: huge\nwalls:\n  - {from: [0, 0], to: [9000, 0]}\n  - {from: [0, 0], to: [0, 9000]}\n");
  test::write_file(dir.file("sc.yaml"),
                   "world: huge.yaml\nstart: [1, 1, 0]\nroute: {waypoints: [[5, 1]]}\nvariants: [csm]\n");
  try {
    (void)harness::load_scenario(dir.file("sc.yaml"));
    FAIL("a 180,000 x 180,000-cell map was accepted");
  } catch (const config::ConfigError& e) {
    CHECK_THAT(e.what(),
               Catch::Contains("sc.yaml") && Catch::Contains("world") && Catch::Contains("at most 100,000,000"));
  }
}
