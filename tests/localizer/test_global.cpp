// Whole-map search and its verdict (localizer/global_localization.h).
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "harness/eval/metrics.h"
#include "harness/run/run_loop.h"
#include "harness/simulate/scenario.h"
#include "harness/simulate/simulation_run.h"
#include "localizer/global_localization.h"
#include "sim/world_loader.h"
#include "test_world.h"

using namespace hallway;
using localizer::deg_to_rad;
using localizer::GlobalVerdict;
using localizer::Pose2;

namespace {

sim::LidarDef noiseless() {
  sim::LidarDef d;
  d.range_sigma_m = 0.0;
  d.bearing_sigma_rad = 0.0;
  return d;
}

std::vector<Eigen::Vector2d> cloud_of(const localizer::LaserScan& scan) {
  return localizer::query_cloud({&scan}, {Pose2{}}, 0);
}

double translation_error(const Pose2& a, const Pose2& b) { return std::hypot(a.x - b.x, a.y - b.y); }
double rotation_error_deg(const Pose2& a, const Pose2& b) {
  return localizer::rad_to_deg(std::abs(localizer::wrap_angle(a.theta - b.theta)));
}

}  // namespace

TEST_CASE("the whole-map branch and bound equals the exhaustive oracle (2 worlds, random poses)", "[global]") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const std::string name : {"office_loop", "corridor70"}) {
    test::Bench bench("worlds/" + name + ".yaml", noiseless());
    localizer::GlobalSearchConfig config;
    config.resolution_m = 0.3;  // a coarse lattice keeps the oracle's every pose affordable
    const localizer::GlobalLocalizer global(bench.grid, {}, {}, config);
    for (int trial = 0; trial < 4; ++trial) {
      const Pose2 truth = name == "office_loop" ? Pose2{4.0 + 30.0 * u(rng), 2.0 + 0.6 * (u(rng) - 0.5), 6.0 * u(rng)}
                                                : Pose2{3.0 + 64.0 * u(rng), 0.6 * (u(rng) - 0.5), 6.0 * u(rng)};
      const auto cloud = cloud_of(bench.scan(truth));
      const localizer::GlobalResult fast = global.locate(cloud, nullptr);
      const localizer::GlobalResult oracle = global.locate_exhaustive(cloud);
      INFO(name << " trial " << trial);
      CHECK(fast.verdict == oracle.verdict);
      CHECK(fast.lattice_pose.x == oracle.lattice_pose.x);
      CHECK(fast.lattice_pose.y == oracle.lattice_pose.y);
      CHECK(fast.lattice_pose.theta == oracle.lattice_pose.theta);
      CHECK(fast.score == oracle.score);
      REQUIRE(fast.hypotheses.size() == oracle.hypotheses.size());
      for (std::size_t h = 0; h < fast.hypotheses.size(); ++h) {
        CHECK(fast.hypotheses[h].score == oracle.hypotheses[h].score);
        CHECK(fast.hypotheses[h].pose.x == oracle.hypotheses[h].pose.x);
        CHECK(fast.hypotheses[h].pose.theta == oracle.hypotheses[h].pose.theta);
      }
      CHECK(fast.leaves < oracle.leaves / 10);  // the bounds prune
    }
  }
}

TEST_CASE("a scan at a known place of office_loop is found there from any heading", "[global]") {
  test::Bench bench("worlds/office_loop.yaml", noiseless());
  const localizer::GlobalLocalizer global(bench.grid, {}, {});
  for (int deg = 0; deg < 360; deg += 45) {
    const Pose2 truth{10.5, 4.0, deg_to_rad(deg)};  // in a south room, before its skewed desk
    const localizer::LaserScan scan = bench.scan(truth);
    const localizer::GlobalResult r = global.locate(cloud_of(scan), &scan);
    INFO("heading " << deg << " verdict " << localizer::global_verdict_name(r.verdict) << " at " << r.pose.x << ", "
                    << r.pose.y << ", score " << r.score);
    for (const auto& h : r.hypotheses)
      UNSCOPED_INFO("hyp " << h.refined_pose.x << " " << h.refined_pose.y << " " << h.refined_pose.theta << " "
                           << h.refined_score);
    CHECK(r.verdict == GlobalVerdict::kFound);
    CHECK(translation_error(r.pose, truth) < 0.05);
    CHECK(rotation_error_deg(r.pose, truth) < 0.5);
    CHECK(r.runner_up_score < r.refined_score - global.config().found_margin);
  }
}

TEST_CASE("a refinement that reverses a clear search order, or a scan that does not confirm the cloud, conflicts",
          "[global]") {
  test::Bench bench("worlds/office_loop.yaml", noiseless());
  const localizer::GlobalLocalizer global(bench.grid, {}, {});
  const double margin = global.config().found_margin, drop = global.config().found_max_refined_drop;
  // {pose, search score, refined pose, refined score}, best (by refined score) first.
  auto hyp = [](double search, double refined) { return localizer::Hypothesis{{}, search, {}, refined}; };
  CHECK_FALSE(global.evidence_conflicts({}));
  CHECK_FALSE(global.evidence_conflicts({hyp(0.90, 0.93), hyp(0.88, 0.89)}));
  // A rival the search put clearly ahead: the refinement reversed the search's order.
  CHECK(global.evidence_conflicts({hyp(0.90, 0.93), hyp(0.90 + margin + 0.005, 0.89)}));
  // Within the margin the lattice cannot tell them apart: the refinement decides.
  CHECK_FALSE(global.evidence_conflicts({hyp(0.90, 0.93), hyp(0.90 + margin - 0.005, 0.89)}));
  // The best's scan, refined alone, scores far below the search's score of the cloud there.
  CHECK(global.evidence_conflicts({hyp(0.82, 0.82 - drop - 0.01)}));
  CHECK_FALSE(global.evidence_conflicts({hyp(0.82, 0.82 - drop + 0.01)}));
}

TEST_CASE("a scan in the bare corridor is ambiguous, with hypotheses along its axis", "[global]") {
  sim::LidarDef def = noiseless();
  def.range_max_m = 8.0;  // the ends of the 70 m corridor out of reach: only the two walls are seen
  test::Bench bench("worlds/corridor70_bare.yaml", def);
  const localizer::GlobalLocalizer global(bench.grid, {}, {});
  const Pose2 truth{35.0, 0.0, 0.0};
  const localizer::LaserScan scan = bench.scan(truth);
  const localizer::GlobalResult r = global.locate(cloud_of(scan), &scan);
  CHECK(r.verdict == GlobalVerdict::kAmbiguous);
  REQUIRE(r.hypotheses.size() >= 2);
  double spread_x = 0.0;
  for (const localizer::Hypothesis& h : r.hypotheses) {
    CHECK(std::abs(h.pose.y) < 0.3);  // on the corridor's centre line ...
    spread_x = std::max(spread_x, std::abs(h.pose.x - r.hypotheses.front().pose.x));
    CHECK(h.score >= r.score - global.config().candidate_margin);
  }
  CHECK(spread_x > 1.0);  // ... and apart along it
}

TEST_CASE("a scan that fits nowhere is no fix at all", "[global]") {
  test::Bench bench("worlds/office_loop.yaml", noiseless());
  const localizer::GlobalLocalizer global(bench.grid, {}, {});
  localizer::LaserScan scan = bench.scan({20.0, 2.0, 0.0});
  for (std::size_t b = 0; b < scan.ranges_m.size(); ++b) scan.ranges_m[b] = b % 7 == 0 ? 0.7f : 0.4f;  // clutter
  const localizer::GlobalResult r = global.locate(cloud_of(scan), &scan);
  CHECK(r.verdict != GlobalVerdict::kFound);
  localizer::LaserScan empty = scan;
  for (auto& range : empty.ranges_m) range = float(empty.range_max_m + 1.0);
  CHECK(global.locate(cloud_of(empty), &empty).verdict == GlobalVerdict::kNone);
}

TEST_CASE("search tables beyond the byte limit are refused with the sizes", "[global]") {
  test::Bench bench("worlds/office_loop.yaml", noiseless());
  localizer::GlobalSearchConfig config;
  config.max_table_bytes = 1 << 20;
  CHECK_THROWS_WITH(localizer::GlobalLocalizer(bench.grid, {}, {}, config),
                    Catch::Contains("MiB, above the limit of 1 MiB"));
}

namespace {

harness::Scenario scenario_of(const std::string& yaml) {
  return harness::scenario_from_yaml(YAML::Load(yaml), test::source_path("scenarios/test_kidnap.yaml"));
}

harness::SeedMetrics run_scenario_seed(const harness::Scenario& sc, std::uint64_t seed) {
  const localizer::OccupancyGrid grid = sim::world_map(sc.world, sc.map_resolution_m);
  const localizer::LikelihoodField field = localizer::make_likelihood_field(grid, sc.localizer.field);
  const auto global = harness::make_recovery_search(grid, sc.localizer);
  return harness::score_run(harness::run_simulation(sc, seed, sc.variants, {field, global.get()}));
}

}  // namespace

TEST_CASE("a kidnap into another corridor is detected and recovered, and dead reckoning never notices",
          "[global][kidnap][slow]") {
  const harness::Scenario sc = scenario_of(R"(
world: ../worlds/office_loop.yaml
start: [2.0, 2.0, 0.0]
route: {speed_mps: 0.5, waypoints: [[38.0, 2.0], [38.0, 28.0]]}
kidnap: [{at_s: 10.0, pose: [38.0, 8.0, 90.0], resume_waypoint: 2}]
max_duration_s: 25
localizer: {recovery: {check_every_scans: 12}}
variants: [odometry, csm]
)");
  const harness::SeedMetrics m = run_scenario_seed(sc, 1);
  const harness::VariantMetrics& csm = m.variants.at("csm");
  REQUIRE(csm.kidnap);
  CHECK(csm.kidnap->events == 1.0);
  CHECK(csm.kidnap->detected == 1.0);
  CHECK(csm.kidnap->recovered == 1.0);
  REQUIRE(csm.kidnap->median_recovery_s());
  CHECK(*csm.kidnap->median_recovery_s() < 5.0);  // measured 3.44 s
  CHECK(csm.kidnap->longest_wrong_fix_s == 0.0);
  CHECK(csm.tracking.relocalizations == 1.0);
  const harness::VariantMetrics& odometry = m.variants.at("odometry");
  REQUIRE(odometry.kidnap);
  CHECK(odometry.kidnap->detected == 0.0);
  CHECK(odometry.kidnap->recovered == 0.0);
  CHECK(odometry.kidnap->longest_confident_wrong_s > 10.0);
}

TEST_CASE("a variant started without a pose fixes itself on the first scans and then tracks",
          "[global][unknown][slow]") {
  const harness::Scenario sc = scenario_of(R"(
world: ../worlds/office_loop.yaml
start: [38.0, 8.0, 90.0]
localizer_start: unknown
route: {speed_mps: 0.5, waypoints: [[38.0, 20.0]]}
variants: [csm, csm_info]
)");
  const harness::SeedMetrics m = run_scenario_seed(sc, 1);
  for (const std::string v : {"csm", "csm_info"}) {
    const harness::VariantMetrics& r = m.variants.at(v);
    INFO(v);
    REQUIRE(r.tracking.first_fix_s);
    CHECK(*r.tracking.first_fix_s < 5.0);  // measured 3.0 s: the first searches are ambiguous
    CHECK(r.rmse_translation_m < 0.03);    // from the first fix on
    CHECK(r.tracking.relocalizations >= 1.0);
  }
}

TEST_CASE("the voxel filter keeps one point per cell on both sides of the axes (UBSan: no shift of a negative)",
          "[global]") {
  test::Bench bench("worlds/office_loop.yaml", noiseless());
  const localizer::GlobalLocalizer global(bench.grid, {}, {});
  // Four quadrants, two points in one voxel each (voxel 0.2 m): four kept, in input order.
  const std::vector<Eigen::Vector2d> cloud = {{0.31, 0.31},   {0.33, 0.35},   {-0.31, 0.31}, {-0.33, 0.35},
                                              {-0.31, -0.31}, {-0.35, -0.33}, {0.31, -0.31}, {0.35, -0.33}};
  const auto kept = global.search_points(cloud);
  REQUIRE(kept.size() == 4);
  CHECK(kept[0] == cloud[0]);
  CHECK(kept[1] == cloud[2]);
  CHECK(kept[2] == cloud[4]);
  CHECK(kept[3] == cloud[6]);
}

TEST_CASE("a whole-map search stopped by its work limit says so and does not claim a fix", "[global]") {
  test::Bench bench("worlds/office_loop.yaml", noiseless());
  const Pose2 truth{10.5, 4.0, deg_to_rad(30.0)};
  const localizer::LaserScan scan = bench.scan(truth);
  const localizer::GlobalResult full = localizer::GlobalLocalizer(bench.grid, {}, {}).locate(cloud_of(scan), &scan);
  REQUIRE(full.search_complete);
  REQUIRE(full.verdict == GlobalVerdict::kFound);
  // Limits below the full search's work: each search stops with places left unscored. With no
  // place in hand there is no fix; the places left are a rival unless their bound is clearly below
  // the best, and then the fix is the full search's.
  int left_rival = 0;
  for (const double share : {0.05, 0.5, 0.8, 0.95}) {
    localizer::GlobalSearchConfig limited;
    limited.max_search_nodes = int(std::max(1.0, share * double(full.nodes + full.leaves)));
    const localizer::GlobalResult cut =
        localizer::GlobalLocalizer(bench.grid, {}, {}, limited).locate(cloud_of(scan), &scan);
    INFO("limit " << limited.max_search_nodes << " of " << full.nodes + full.leaves << ", places "
                  << cut.hypotheses.size() << ", left below " << cut.unlisted_bound << ", best " << cut.score);
    CHECK_FALSE(cut.search_complete);
    CHECK(cut.nodes + cut.leaves < full.nodes + full.leaves);
    if (cut.hypotheses.empty()) {
      CHECK(cut.verdict == GlobalVerdict::kNone);
    } else if (cut.unlisted_bound > cut.score - limited.found_margin) {
      ++left_rival;
      CHECK(cut.verdict == GlobalVerdict::kAmbiguous);
    } else {
      CHECK(cut.verdict == full.verdict);
      CHECK(translation_error(cut.pose, full.pose) < 1e-9);
    }
  }
  CHECK(left_rival >= 1);
  // The default limit leaves the full search alone.
  CHECK(full.nodes + full.leaves < localizer::GlobalSearchConfig{}.max_search_nodes);
}
