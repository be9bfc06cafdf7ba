// The map, the likelihood field and correlative scan matching (Algorithm 1), on the localizer alone:
// the worlds, maps and LMS111 scans are tests/localizer/scan_builder.h's, drawn in code with no
// simulator. Map making and map files (the mapping and sim libraries) are tested in
// test_localizer_sim.cpp, and the builder against the simulator there.
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <random>
#include <string>

#include "localizer/branch_and_bound.h"
#include "localizer/correlative_scan_matcher.h"
#include "localizer/geometry.h"
#include "localizer/laser_scan.h"
#include "localizer/likelihood_field.h"
#include "localizer/occupancy_grid.h"
#include "localizer/pose_refinement.h"
#include "test_support.h"
#include "tests/localizer/scan_builder.h"

using namespace hallway;
using localizer::deg_to_rad;
using localizer::Pose2;

namespace {

using test::scans::Bench;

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
  for (const std::string name : {"corridor70", "corridor70_bare", "office_loop"}) {
    Bench b(name);
    // Predictions off the truth and answers at it. The bare corridor's axis is unobservable (the
    // covariance test), so there only the cross-axis error counts.
    int off_truth = 0, recovered = 0;
    const double along = name == "corridor70_bare" ? 0.0 : 1.0;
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
      // The equality is worth something where the window holds a peak that the scan puts at the
      // truth (the scan and the map agree) away from the prediction, so that the search must find it.
      auto at_truth = [&](const Pose2& p) {
        return std::hypot(along * (p.x - truth.x), p.y - truth.y) <= 0.05 &&
               std::abs(localizer::wrap_angle(p.theta - truth.theta)) <= deg_to_rad(0.5);
      };
      if (!at_truth(predicted)) {
        ++off_truth;
        recovered += at_truth(oracle.pose);
      }
    }
    INFO(name << ": " << recovered << " of the " << off_truth << " predictions off the truth were brought to it");
    CHECK(off_truth >= 30);  // the perturbations mostly exceed the tolerance
    CHECK(recovered >= 0.9 * off_truth);
  }
}

TEST_CASE("csm recovers the true pose from perturbed starts in office_loop, in both directions of each offset",
          "[localizer][csm]") {
  Bench b("office_loop");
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
    Bench b("corridor70_bare");
    const localizer::CorrelativeScanMatcher matcher(b.field, config);
    const Pose2 truth{35.0, 0.1, deg_to_rad(2.0)};
    const auto r = matcher.match(b.scan(truth), {35.05, 0.12, deg_to_rad(2.5)});
    INFO("cov xx " << r.covariance(0, 0) << " yy " << r.covariance(1, 1));
    CHECK(r.covariance(0, 0) >= 10.0 * r.covariance(1, 1));
  }
  SECTION("office_loop corner: ratio of the principal variances below 3") {
    // At the south-east corner, looking diagonally across the junction into both corridor arms:
    // the west arm's walls fix y, the north arm's walls fix x.
    Bench b("office_loop");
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

TEST_CASE("the likelihood peaks on wall faces, not inside thick walls", "[localizer][field]") {
  localizer::Geometry g;
  g.polygons.push_back(localizer::make_box({0.0, 0.5}, {4.0, 1.0}, 0.0));  // face at y = 0, 1 m thick
  const auto grid = test::scans::rasterize(g, 0.05, 0.5);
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

TEST_CASE("the likelihood field is the Gaussian smear of the distance to the nearest occupied cell",
          "[localizer][field]") {
  localizer::OccupancyGrid grid = localizer::make_grid({0.0, 0.0}, {1.0, 1.0}, 0.05, 0.0);
  grid.at(10, 10) = localizer::kOccupied;
  const auto field = localizer::make_likelihood_field(grid, {0.1});
  CHECK(field.likelihood_at(10, 10) == Approx(1.0));
  CHECK(field.distance_at(13, 14) == Approx(0.25).margin(1e-4));
  CHECK(field.likelihood_at(13, 14) == Approx(std::exp(-0.25 * 0.25 / (2 * 0.01))).margin(1e-4));
  // The refinement's smear: σ of one cell unless set.
  CHECK(field.refinement_at(10, 10) == Approx(1.0));
  CHECK(field.refinement_at(11, 10) == Approx(std::exp(-0.5)).margin(1e-4));
  CHECK(field.refinement_at(13, 14) == Approx(std::exp(-0.25 * 0.25 / (2 * 0.0025))).margin(1e-6));
  const auto wider = localizer::make_likelihood_field(grid, {0.1, 0.08});
  CHECK(wider.refinement_at(13, 14) == Approx(std::exp(-0.25 * 0.25 / (2 * 0.0064))).margin(1e-4));
}

TEST_CASE("the refinement crosses into the neighbouring cell and heading step when its reach allows",
          "[localizer][csm][refinement]") {
  Bench b("office_loop");
  const Pose2 truth{36.5, 2.2, deg_to_rad(30.0)};
  const auto points = localizer::scan_points_in_base(b.scan(truth));
  const double step = deg_to_rad(0.5);
  // A lattice winner 0.04 m and 0.03 m off, and 1.2 heading steps: outside its own cell and step.
  localizer::RefinementProblem problem;
  problem.lattice_pose = {truth.x + 0.04, truth.y - 0.03, truth.theta + 1.2 * step};
  problem.predicted = problem.lattice_pose;
  localizer::CsmConfig defaults;
  problem.reach_m = defaults.refinement_reach_cells * 0.05;
  problem.reach_rad = defaults.refinement_reach_steps * step;
  const auto wide = localizer::refine_pose(b.field, points, problem);
  INFO("wide " << wide.pose.x << "," << wide.pose.y << "," << wide.pose.theta);
  CHECK(wide.improved);
  CHECK_THAT(wide.pose, test::pose_near(truth, 0.015, deg_to_rad(0.15)));
  // Held to half a cell and half a step, it stops at the bound, short of the truth.
  problem.reach_m = 0.025;
  problem.reach_rad = 0.5 * step;
  const auto narrow = localizer::refine_pose(b.field, points, problem);
  INFO("narrow " << narrow.pose.x << "," << narrow.pose.y << "," << narrow.pose.theta);
  CHECK(std::abs(localizer::wrap_angle(narrow.pose.theta - truth.theta)) >= 0.7 * step - 1e-9);
  CHECK(narrow.objective < wide.objective);
}

TEST_CASE("the search equals the oracle for every rotation group and block size, at the coarse heading step",
          "[localizer][csm][slow]") {
  Bench b("corridor70");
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
  Bench b("office_loop");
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

TEST_CASE("the voxel filter keeps the first point of each voxel, in order, and drops what is not finite",
          "[localizer][csm]") {
  const double nan = std::nan("");
  const std::vector<Eigen::Vector2d> points{{0.01, 0.01}, {0.12, 0.02}, {0.09, 0.09}, {0.01, 0.0},  {nan, 0.0},
                                            {1e30, 0.0},  {1e30, 1.0},  {-0.01, 0.0}, {0.02, 0.03}, {-1e30, -1e30}};
  const auto kept = localizer::voxel_filter(points, 0.1);
  // Voxels of 0.1 m: (0,0) first at 0.01, (1,0) at 0.12; 1e30 in x clamps to one column that
  // 0.0 and 1.0 in y split in two voxels; (-1,0) at -0.01; the far corner its own.
  const std::vector<Eigen::Vector2d> expected{{0.01, 0.01}, {0.12, 0.02}, {1e30, 0.0},
                                              {1e30, 1.0},  {-0.01, 0.0}, {-1e30, -1e30}};
  REQUIRE(kept.size() == expected.size());
  for (std::size_t i = 0; i < kept.size(); ++i) CHECK(kept[i] == expected[i]);
  CHECK(localizer::voxel_filter(points, 0.0).size() == points.size() - 1);  // all finite ones
}

TEST_CASE("a voxel-filtered search scores fewer endpoints and reports the score of every endpoint",
          "[localizer][csm]") {
  Bench b("office_loop");
  localizer::CsmConfig filtered;
  filtered.search_voxel_cells = 3.0;
  localizer::CsmConfig every = filtered;
  every.search_voxel_cells = 0.0;
  every.refine = false;
  const localizer::CorrelativeScanMatcher matcher(b.field, filtered), plain(b.field, every);
  std::mt19937_64 rng(5);
  for (int k = 0; k < 10; ++k) {
    const Pose2 truth = random_pose("office_loop", rng);
    const auto scan = b.scan(truth);
    const auto r = matcher.match(scan, {truth.x + 0.08, truth.y - 0.06, truth.theta + 0.02});
    REQUIRE(r.ok);
    CHECK(r.points == int(localizer::scan_points_in_base(scan).size()));
    CHECK(r.searched_points < r.points);
    CHECK(r.searched_points ==
          int(localizer::voxel_filter(localizer::scan_points_in_base(scan), 3.0 * b.field.resolution_m).size()));
    // Every endpoint's mean likelihood at the lattice winner: what an unfiltered match with no
    // window from that pose scores (that pose's own rounding may move an endpoint or two a cell).
    localizer::MatchOptions at;
    at.linear_window_m = 1e-12;  // ± 0 cells and steps
    at.angular_window_rad = 1e-12;
    const auto there = plain.match(scan, r.lattice_pose, at);
    CHECK(there.lattice_pose.x == r.lattice_pose.x);
    CHECK(std::abs(there.score - r.score) <= 2.0 / r.points);
  }
}
