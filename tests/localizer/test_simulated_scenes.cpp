// The localizer's estimators on simulated scans (sim/): the scene judgement of corridor70's
// straight part and office_loop's corners and doorways, ICP against CSM from small and large
// offsets, every variant built with its scene report, and the scenario loader's fusion settings.
// The estimators on synthetic scans are test_localizer_fusion.cpp.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "config/config_error.h"
#include "harness/simulate/scenario.h"
#include "localizer/environment_measure.h"
#include "localizer/icp_matcher.h"
#include "localizer/likelihood_field.h"
#include "localizer/variants.h"
#include "sim/simulation.h"
#include "sim/world.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;
using namespace hallway::localizer;
using hallway::harness::Scenario;
using hallway::test::pose_near;

// ---------------------------------------------------------------------------------------------
// Simulator-driven scenes. One simulation per scenario and seed, cached across test cases.

struct SimScan {
  LaserScan scan;
  Pose2 truth;
  Pose2 odom;
};

struct SimRun {
  Scenario scenario;
  std::vector<SimScan> scans;  // every scan of the run
  LikelihoodField field;
};

const SimRun& simulated(const std::string& name, std::uint64_t seed = 1) {
  static std::map<std::string, SimRun> cache;
  const std::string key = name + "#" + std::to_string(seed);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  SimRun run;
  run.scenario = hallway::harness::load_scenario(std::string(HALLWAY_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
  hallway::sim::Simulation sim(run.scenario.world, run.scenario.sim, seed);
  hallway::sim::Reading r;
  while (sim.next(r))
    if (r.kind == hallway::sim::Reading::Kind::kScan) run.scans.push_back({*r.scan, r.truth, r.odom});
  run.field = make_likelihood_field(hallway::sim::world_map(run.scenario.world, run.scenario.map_resolution_m),
                                    run.scenario.localizer.field);
  return cache.emplace(key, std::move(run)).first->second;
}

struct Rate {
  int hits = 0, total = 0;
  double value() const { return total == 0 ? 0.0 : double(hits) / double(total); }
};

// Fraction of the selected scans that the weighted-line measure judges long straight.
Rate long_straight_rate(const SimRun& run, const std::function<bool(const Pose2&)>& select,
                        const LocalizerConfig& config) {
  Rate rate;
  for (const SimScan& s : run.scans) {
    if (!select(s.truth)) continue;
    ++rate.total;
    rate.hits += evaluate_scene_weighted(s.scan, config.segmentation, config.linefit, config.environment).long_straight;
  }
  return rate;
}

bool near_office_corner(const Pose2& t) {
  for (const Eigen::Vector2d& c :
       {Eigen::Vector2d(2, 2), Eigen::Vector2d(38, 2), Eigen::Vector2d(38, 28), Eigen::Vector2d(2, 28)})
    if ((t.translation() - c).norm() <= 1.0) return true;
  return false;
}

bool at_office_doorway(const Pose2& t) {
  for (double x : {5.5, 10.5, 15.5})
    if (std::abs(t.y - 2.0) < 0.5 && std::abs(t.x - x) <= 1.0) return true;
  for (double x : {24.5, 29.5, 34.5})
    if (std::abs(t.y - 28.0) < 0.5 && std::abs(t.x - x) <= 1.0) return true;
  return false;
}

TEST_CASE("scans from the straight part of corridor70_bare are judged long straight", "[slow]") {
  const SimRun& run = simulated("corridor70_bare");
  const Rate rate = long_straight_rate(
      run, [](const Pose2& t) { return t.x >= 5.0 && t.x <= 65.0; }, run.scenario.localizer);
  INFO(rate.hits << " of " << rate.total);
  REQUIRE(rate.total > 5000);
  CHECK(rate.value() >= 0.95);  // measured 98.2 % (seeds 1-3: 98.2-98.3 %)
}

TEST_CASE("scans at office_loop corners and open doorways are judged feature-rich") {
  const SimRun& run = simulated("office_loop");
  const Rate corners = long_straight_rate(run, near_office_corner, run.scenario.localizer);
  const Rate doorways = long_straight_rate(run, at_office_doorway, run.scenario.localizer);
  INFO("corners " << corners.hits << " of " << corners.total << ", doorways " << doorways.hits << " of "
                  << doorways.total);
  REQUIRE(corners.total > 100);
  REQUIRE(doorways.total > 100);
  // Measured (seeds 1-3): corners 0.2-1.2 % long straight, doorways 22.2-22.7 %. A doorway whose
  // room shows no angled face reads only its 0.2 m jambs, D = 0.2 m < d = 0.3 m.
  CHECK(corners.value() <= 0.05);
  CHECK(doorways.value() <= 0.30);
}

// Scans of office_loop spread over the lap, with their true poses.
std::vector<const SimScan*> office_samples(int count) {
  const SimRun& run = simulated("office_loop");
  std::vector<const SimScan*> out;
  const std::size_t step = run.scans.size() / std::size_t(count);
  for (std::size_t i = step / 2; i < run.scans.size() && int(out.size()) < count; i += step)
    out.push_back(&run.scans[i]);
  return out;
}

// Offsets in x, y and θ of the given sizes, every sign combination (8 per pose).
std::vector<Pose2> signed_offsets(double t_m, double r_rad) {
  std::vector<Pose2> out;
  for (int sx : {-1, 1})
    for (int sy : {-1, 1})
      for (int sr : {-1, 1}) out.push_back({sx * t_m, sy * t_m, sr * r_rad});
  return out;
}

struct Recovery {
  Rate icp, csm;
  Rate icp_cross;  // ICP back within tolerance across the robot's heading and in heading
};

Recovery recovery_rates(double t_m, double r_rad, int poses) {
  const SimRun& run = simulated("office_loop");
  const IcpMatcher icp(run.field, IcpConfig{});
  const CorrelativeScanMatcher csm(run.field, CsmConfig{});
  Recovery rec;
  for (const SimScan* s : office_samples(poses)) {
    for (const Pose2& off : signed_offsets(t_m, r_rad)) {
      const Pose2 start{s->truth.x + off.x, s->truth.y + off.y, wrap_angle(s->truth.theta + off.theta)};
      ++rec.icp.total;
      ++rec.csm.total;
      ++rec.icp_cross.total;
      const Pose2 by_icp = icp.match(s->scan, start).pose;
      rec.icp.hits += pose_near(s->truth, 0.05, deg_to_rad(1.0)).match(by_icp);
      rec.csm.hits += pose_near(s->truth, 0.05, deg_to_rad(1.0)).match(csm.match(s->scan, start).pose);
      const Pose2 err = between(s->truth, by_icp);  // in the robot frame: y is across the heading
      rec.icp_cross.hits += std::abs(err.y) <= 0.05 && std::abs(err.theta) <= deg_to_rad(1.0);
    }
  }
  return rec;
}

// 60 poses over the lap, 8 sign combinations each; success: within 5 cm and 1 deg of the truth.
TEST_CASE("icp recovers small offsets (0.1 m, 3 deg) in office_loop") {
  const Recovery rec = recovery_rates(0.1, deg_to_rad(3.0), 60);
  INFO("icp " << rec.icp.hits << " of " << rec.icp.total << " (across and heading " << rec.icp_cross.hits << "), csm "
              << rec.csm.hits << " of " << rec.csm.total);
  // Measured 97.5 % across the heading and in heading, 77.5 % in full: ICP's failures are offsets
  // along a corridor that it keeps (or drags further) where few points constrain that axis.
  CHECK(rec.icp_cross.value() >= 0.93);
  CHECK(rec.icp.value() >= 0.70);
}

TEST_CASE("icp fails more often than csm from large offsets (0.25 m, 5 deg) in office_loop") {
  const Recovery rec = recovery_rates(0.25, deg_to_rad(5.0), 60);
  INFO("icp " << rec.icp.hits << " of " << rec.icp.total << ", csm " << rec.csm.hits << " of " << rec.csm.total);
  // Measured: csm 98.3 %, icp 60.8 %.
  CHECK(rec.csm.value() >= 0.93);
  CHECK(rec.icp.value() <= rec.csm.value() - 0.20);
}

// ---------------------------------------------------------------------------------------------
// Variants.

TEST_CASE("every variant builds, and the scene-judging ones report ℑ, D and the decision", "[slow]") {
  const SimRun& run = simulated("corridor70_bare");
  for (const std::string& name : variant_names()) {
    INFO(name);
    auto loc = make_localizer(name, run.scenario.localizer, run.field);
    REQUIRE(loc->name() == name);
    loc->reset(run.scans.front().truth, run.scans.front().odom);
    int straight = 0;
    for (std::size_t i = 0; i < 400; ++i) {
      const Estimate e = loc->update(run.scans[i].scan, run.scans[i].odom);
      straight += e.long_straight;
      CHECK(e.env_measure >= 0.0);
      CHECK(e.env_measure <= 1.0);
      CHECK(e.env_distance_m >= 0.0);
    }
    const bool judges = name == "csm_linefit" || name == "icp_ransac" || name == "csm_info";
    if (judges) CHECK(straight >= 380);  // the start of the bare corridor
    if (!judges) CHECK(straight == 0);
  }
}

TEST_CASE("csm_linefit and csm_info stay within 0.5 m on the first leg of the bare corridor", "[slow]") {
  // Along a bare corridor the scan does not constrain the axis: the estimate there is odometry,
  // whatever the matcher makes of the flat score.
  const SimRun& run = simulated("corridor70_bare");
  std::map<std::string, double> worst;
  for (const std::string name : {"csm_linefit", "csm_info"}) {
    auto loc = make_localizer(name, run.scenario.localizer, run.field);
    loc->reset(run.scenario.sim.start, Pose2{});
    double w = 0.0;
    for (const SimScan& s : run.scans) {
      if (s.truth.x > 60.0) break;  // the first leg
      const Estimate e = loc->update(s.scan, s.odom);
      w = std::max(w, std::hypot(e.pose.x - s.truth.x, e.pose.y - s.truth.y));
    }
    worst[name] = w;
  }
  INFO("worst error on the first leg: csm_linefit " << worst["csm_linefit"] << " m, csm_info " << worst["csm_info"]
                                                    << " m");
  CHECK(worst["csm_linefit"] < 0.5);
  CHECK(worst["csm_info"] < 0.5);
}

// Its speed is measured by `hallway bench`, not asserted here (no wall clock in unit tests).
TEST_CASE("line fitting and the environment measure see walls in every office_loop scan, the same on every call") {
  const SimRun& run = simulated("office_loop");
  const LocalizerConfig& config = run.scenario.localizer;
  for (std::size_t i = 0; i < run.scans.size(); i += 10) {
    const EnvironmentMeasure m =
        evaluate_scene_weighted(run.scans[i].scan, config.segmentation, config.linefit, config.environment);
    const EnvironmentMeasure again =
        evaluate_scene_weighted(run.scans[i].scan, config.segmentation, config.linefit, config.environment);
    INFO("scan " << i);
    CHECK(m.lines >= 1);  // a room's walls are always in view
    CHECK(again.lines == m.lines);
    CHECK(again.long_straight == m.long_straight);
  }
}

// ---------------------------------------------------------------------------------------------
// YAML.

std::string write_scenario(const hallway::test::TempDir& dir, const std::string& file,
                           const std::string& localizer_block) {
  const fs::path p = dir.path() / file;
  std::ofstream(p) << "world: " << HALLWAY_SOURCE_DIR << "/worlds/corridor70_bare.yaml\n"
                   << "start: [1.0, 0.0, 0.0]\n"
                   << "route:\n  waypoints: [[5.0, 0.0]]\n"
                   << "localizer:\n"
                   << localizer_block;
  return p.string();
}

TEST_CASE("the scenario loader reads the fusion settings, converts degrees once and rejects unknown keys") {
  const hallway::test::TempDir dir("fusion_yaml");
  const std::string ok = write_scenario(dir, "ok.yaml",
                                        "  environment: {varsigma: 0.7, d_m: 0.5, max_range_m: 8.0, pairing: longest}\n"
                                        "  fusion: {p: 0.2, csm_rotation_floor_deg: 0.5}\n"
                                        "  segmentation: {breakpoint_lambda_deg: 10.0, min_points: 6}\n"
                                        "  linefit: {bearing_sigma_deg: 0.1}\n"
                                        "  ransac: {seed: 42, inlier_distance_m: 0.05}\n"
                                        "  icp: {max_iterations: 12, rotation_tolerance_deg: 0.01}\n");
  const Scenario sc = hallway::harness::load_scenario(ok);
  const LocalizerConfig& c = sc.localizer;
  CHECK(c.environment.varsigma == 0.7);
  CHECK(c.environment.d_m == 0.5);
  CHECK(c.environment.max_range_m == 8.0);
  CHECK(c.environment.pairing == LinePairing::kLongestAndNeighbours);
  CHECK(c.fusion.p == 0.2);
  CHECK(c.fusion.csm_rotation_floor_rad == Approx(deg_to_rad(0.5)));
  CHECK(c.segmentation.breakpoint_lambda_rad == Approx(deg_to_rad(10.0)));
  CHECK(c.segmentation.min_points == 6);
  CHECK(c.linefit.bearing_sigma_rad == Approx(deg_to_rad(0.1)));
  CHECK(c.ransac.seed == 42u);
  CHECK(c.icp.max_iterations == 12);
  CHECK(c.icp.rotation_tolerance_rad == Approx(deg_to_rad(0.01)));
  CHECK_THROWS_AS(
      hallway::harness::load_scenario(write_scenario(dir, "typo.yaml", "  environment: {varsigmaa: 0.7}\n")),
      hallway::config::ConfigError);
  CHECK_THROWS_AS(hallway::harness::load_scenario(write_scenario(dir, "range.yaml", "  fusion: {p: 1.5}\n")),
                  hallway::config::ConfigError);
}

}  // namespace
