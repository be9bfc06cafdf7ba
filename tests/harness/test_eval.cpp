// The evaluation module (harness/eval/) as a specification: eqs 11-13 per pose, the one bound
// comparison for runs and replays, the report writer's sections, length mismatches refused, and the
// relation metric (Kümmerle et al. 2009) and APE that score real logs.
#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "harness/eval/bounds.h"
#include "harness/eval/metrics.h"
#include "harness/eval/relation_metric.h"
#include "harness/eval/report_writer.h"
#include "harness/eval/trajectory_error.h"
#include "harness/formats/trajectory_io.h"
#include "harness/run/run_record.h"
#include "localizer/pose2.h"

using namespace hallway;
using harness::Check;
using localizer::deg_to_rad;
using localizer::kPi;
using localizer::Pose2;
using localizer::wrap_angle;

TEST_CASE("eqs 11-12: per-pose translation and wrapped rotation errors, and their RMSE", "[eval]") {
  const std::vector<Pose2> estimate = {{3.0, 4.0, deg_to_rad(179.0)}, {1.0, 1.0, deg_to_rad(10.0)}};
  const std::vector<Pose2> truth = {{0.0, 0.0, deg_to_rad(-179.0)}, {1.0, 1.0, deg_to_rad(4.0)}};
  const harness::PoseErrors e = harness::pose_errors(estimate, truth);
  REQUIRE(e.translation_m.size() == 2);
  CHECK(e.translation_m[0] == Approx(5.0));
  CHECK(e.translation_m[1] == Approx(0.0).margin(1e-12));
  CHECK(e.rotation_deg[0] == Approx(2.0));  // across ±180 deg: 2, not 358
  CHECK(e.rotation_deg[1] == Approx(6.0));
  CHECK(harness::rmse(e.translation_m) == Approx(std::sqrt(12.5)));
  CHECK(harness::rmse({}) == 0.0);
}

TEST_CASE("eqs 11-12 refuse lists of different lengths instead of truncating", "[eval]") {
  const std::vector<Pose2> two(2), three(3);
  CHECK_THROWS_AS(harness::pose_errors(two, three), std::invalid_argument);
  CHECK_THROWS_AS(harness::pose_errors(three, two), std::invalid_argument);
  CHECK_THROWS_AS(harness::tum_text({0.0, 0.1}, three), std::invalid_argument);
}

TEST_CASE("eq 13: a variant's summed errors over the baseline's, none over a zero baseline", "[eval]") {
  harness::PoseErrors variant, baseline;
  variant.translation_m = {1.0, 2.0};
  variant.rotation_deg = {1.0, 1.0};
  baseline.translation_m = {2.0, 2.0};
  baseline.rotation_deg = {0.0, 0.0};
  const harness::Eq13Percent p = harness::eq13_percent(variant, baseline);
  REQUIRE(p.translation);
  CHECK(*p.translation == Approx(75.0));
  CHECK_FALSE(p.rotation);
}

TEST_CASE("one comparison for every bound: at most, at least, skipped without a value", "[eval]") {
  CHECK(harness::check_bound("a", 0.05, 0.05).passed);
  CHECK_FALSE(harness::check_bound("a", 0.051, 0.05).passed);
  CHECK(harness::check_bound("b", 1277.0, 1277.0, false).passed);
  CHECK_FALSE(harness::check_bound("b", 1276.0, 1277.0, false).passed);
  const Check skipped = harness::check_bound("c", std::nullopt, 0.05);
  CHECK_FALSE(skipped.ran);
  CHECK(skipped.passed);
  CHECK(harness::outcome_passed({skipped}, {}));
  CHECK_FALSE(harness::outcome_passed({skipped}, {{"mine", "crashed"}}));
  CHECK_FALSE(harness::outcome_passed({skipped, harness::check_bound("a", 1.0, 0.5)}, {}));
}

TEST_CASE("a scenario's and a replay's bounds are checked alike", "[eval]") {
  std::map<std::string, harness::VariantMetrics> run;
  run["csm"].rmse_translation_m = 0.04;
  run["csm_linefit"].rmse_translation_m = 0.06;
  harness::Expectations expect;
  harness::VariantBound csm, icp;
  csm.variant = "csm";
  csm.max_rmse_translation_m = 0.05;
  csm.max_kidnap_unrecovered = 0.0;  // no kidnaps: the bound has nothing to hold on
  icp.variant = "icp_ransac";        // did not run
  icp.max_rmse_translation_m = 0.05;
  expect.variants = {csm, icp};
  expect.ratios.push_back({"csm_linefit", "csm", 1.4, std::nullopt});
  const std::vector<Check> checks = harness::check_expectations(expect, run);
  REQUIRE(checks.size() == 4);
  CHECK(checks[0].what == "csm rmse_translation_m");
  CHECK(checks[0].passed);
  CHECK(checks[1].what == "csm kidnap_unrecovered");
  CHECK_FALSE(checks[1].measured);  // not measured, so failed: a bound must not hold on nothing
  CHECK_FALSE(checks[1].passed);
  CHECK_FALSE(checks[2].ran);
  CHECK(checks[3].what == "csm_linefit/csm rmse_translation ratio");
  CHECK(checks[3].value == Approx(1.5));
  CHECK_FALSE(checks[3].passed);

  std::map<std::string, harness::ReplayVariantMetrics> replay;
  replay["csm"].relations.count = 1276;
  replay["csm"].keyframes_scored = 10;
  harness::ReplayExpectations rexpect;
  rexpect.bounds = {{"csm", "relations_count", false, 1277.0},
                    {"csm", "eq13_translation_percent", true, 90.0},
                    {"csm", "agreement_rms_translation_m", true, 0.05},
                    {"csm", "tracking_first_fix_s", true, 1.0}};
  const std::vector<Check> rchecks = harness::check_replay(rexpect, replay);
  REQUIRE(rchecks.size() == 4);
  CHECK(rchecks[0].what == "csm relations_count >=");
  CHECK_FALSE(rchecks[0].passed);
  CHECK_FALSE(rchecks[1].ran);  // csm has no eq 13 against itself
  // csm ran, but no other variant shared a scan with it and it never had a fix: not measured, failed.
  for (std::size_t i : {2u, 3u}) {
    INFO(rchecks[i].what);
    CHECK(rchecks[i].ran);
    CHECK_FALSE(rchecks[i].measured);
    CHECK_FALSE(rchecks[i].passed);
  }
}

TEST_CASE("the report writer lays out the sections a source has, in one order", "[eval]") {
  harness::ReportContent c;
  c.title = "t";
  c.accuracy_heading = "Accuracy";
  c.translation_column = "T";
  c.rotation_column = "R";
  c.accuracy = {{"csm", 0.05, 0.5, std::nullopt, std::nullopt, 0.25}, {"csm_linefit", 0.04, 0.4, 80.0, 120.0, 0.25}};
  c.cost = {{"csm", 1.0, 0.9, 0.95}};
  c.accuracy_note = "NOTE-A";
  c.cost_note = "NOTE-C";
  std::string md = harness::report_markdown(c);
  CHECK(md.find("| csm | 0.0500 | 0.500 | - | - | 25.0 % |") != std::string::npos);
  CHECK(md.find("`csm_linefit` is better than `csm` in translation") != std::string::npos);
  CHECK(md.find("worse than `csm` in rotation") != std::string::npos);
  {  // a variant listed twice gives two rows but the paper's claim once
    harness::ReportContent twice = c;
    twice.accuracy.push_back(twice.accuracy.back());
    const std::string claim = "`csm_linefit` is better than `csm` in translation";
    const std::string text = harness::report_markdown(twice);
    const std::size_t first = text.find(claim);
    REQUIRE(first != std::string::npos);
    CHECK(text.find(claim, first + 1) == std::string::npos);
  }
  CHECK(md.find("## Expectations") == std::string::npos);  // no checks: no section
  CHECK(md.find("FAILED") == std::string::npos);
  CHECK(md.find("## Figures") == std::string::npos);

  c.source_sections = "## Relation metric\n\n";
  c.checks = {harness::check_bound("csm rmse_translation_m", 0.05, 0.04)};
  c.passed = false;
  c.external_failures = {{"mine", "exited at scan 3"}};
  c.figures = {"trajectory.png"};
  md = harness::report_markdown(c);
  const std::vector<std::string> order = {"# t",
                                          "## Accuracy",
                                          "NOTE-A",
                                          "## Relation",
                                          "## Cost",
                                          "NOTE-C",
                                          "## Expectations (FAILED)",
                                          "## External localizers that FAILED",
                                          "## Figures"};
  std::size_t at = 0;
  for (const std::string& part : order) {
    const std::size_t found = md.find(part, at);
    INFO(part);
    REQUIRE(found != std::string::npos);
    at = found;
  }
  CHECK(md.find("| csm rmse_translation_m | 0.0500 | 0.0400 | FAILED |") != std::string::npos);
}

TEST_CASE("kidnap scoring refuses a track and a truth of different lengths", "[eval]") {
  harness::RunRecord run;
  run.stamps_s = {0.0, 0.1, 0.2};
  run.truth.resize(3);
  run.kidnap_times_s = {0.1};
  harness::VariantTrack track;
  track.name = "csm";
  track.scans.resize(2);
  CHECK_THROWS_AS(harness::kidnap_metrics(run, track), std::invalid_argument);
  track.scans.resize(3);
  CHECK(harness::kidnap_metrics(run, track).events == 1.0);
}

TEST_CASE("kidnap scoring times the whole-map search's ambiguity from its first answer to the fix", "[eval]") {
  // Scans every 0.1 s for 8 s, kidnaps at 1 s and 5 s; the truth and the track stay at the origin.
  harness::RunRecord run;
  harness::VariantTrack track;
  track.name = "csm";
  for (int i = 0; i < 80; ++i) run.stamps_s.push_back(0.1 * i);
  run.truth.resize(80);
  track.scans.resize(80);
  run.kidnap_times_s = {1.0, 5.0};
  auto at = [&](double t) -> localizer::Estimate& { return track.scans[std::size_t(std::lround(t / 0.1))].estimate; };
  at(0.5).ambiguous = true;  // before the first kidnap: not counted
  at(1.5).ambiguous = true;  // first event: ambiguous from 1.5 s, told apart by the fix at 2.3 s
  at(1.9).ambiguous = true;
  at(2.3).relocalized = true;
  at(3.0).ambiguous = true;  // after the fix: the challenge of a variant tracking in a twin corridor
  at(6.0).ambiguous = true;  // second event: ambiguous from 6.0 s to its last scan (7.9 s), no fix
  harness::KidnapMetrics k = harness::kidnap_metrics(run, track);
  REQUIRE(k.ambiguous_s.size() == 2);
  CHECK(k.ambiguous_events == 2.0);
  CHECK(k.ambiguous_s[0] == Approx(0.8));
  CHECK(k.ambiguous_s[1] == Approx(1.9));
  at(6.0).ambiguous = false;  // never ambiguous: 0 s, not an ambiguous event
  k = harness::kidnap_metrics(run, track);
  CHECK(k.ambiguous_events == 1.0);
  CHECK(k.ambiguous_s[1] == 0.0);
  CHECK(*k.median_ambiguous_s() == Approx(0.4));
}

TEST_CASE("relation metric returns a constant per-step error", "[metric]") {
  // Truth: a wiggly path. Estimate: every relative step of the truth composed with a fixed
  // error e. Relations between consecutive scans then each err by exactly e.
  const Pose2 e{0.03, -0.04, deg_to_rad(0.5)};
  std::vector<Pose2> truth{{1.0, 2.0, 0.3}}, estimate{{-4.0, 0.5, 2.0}};
  std::vector<hallway::harness::Relation> relations;
  for (std::size_t i = 1; i < 200; ++i) {
    const Pose2 step{0.2 + 0.01 * double(i % 5), 0.02 * std::sin(0.1 * double(i)),
                     deg_to_rad(5.0 * std::cos(0.05 * double(i)))};
    truth.push_back(truth.back() * step);
    estimate.push_back(estimate.back() * step * e);
    relations.push_back({i - 1, i, hallway::localizer::between(truth[i - 1], truth[i])});
  }
  const auto m = hallway::harness::relation_metric(estimate, relations);
  CHECK(m.count == 199);
  CHECK(m.translation_mean_m == Approx(0.05).margin(1e-9));
  CHECK(m.translation_std_m == Approx(0.0).margin(1e-9));
  CHECK(m.translation_sq_mean_m2 == Approx(0.0025).margin(1e-9));
  CHECK(m.translation_sq_std_m2 == Approx(0.0).margin(1e-9));
  CHECK(m.rotation_mean_deg == Approx(0.5).margin(1e-9));
  CHECK(m.rotation_std_deg == Approx(0.0).margin(1e-9));
  CHECK(m.rotation_sq_mean_deg2 == Approx(0.25).margin(1e-9));
  REQUIRE(m.translation_errors_m.size() == 199);
  CHECK(m.translation_errors_m[100] == Approx(0.05).margin(1e-9));

  // The truth itself scores zero.
  const auto zero = hallway::harness::relation_metric(truth, relations);
  CHECK(zero.translation_mean_m == Approx(0.0).margin(1e-12));
  CHECK(zero.rotation_mean_deg == Approx(0.0).margin(1e-9));
}

TEST_CASE("relation metric: population std and wrapped rotation errors", "[metric]") {
  // Scan 0 at the origin; scans 1 and 2 err from the relations by 1 m / 3 m and by -170 / +179
  // degrees, wrapped to 170 and 179... the latter measured across ±180.
  const std::vector<Pose2> poses{{0, 0, 0}, {1, 0, deg_to_rad(10.0)}, {3, 0, deg_to_rad(-179.0)}};
  const std::vector<hallway::harness::Relation> relations{
      {0, 1, {0, 0, deg_to_rad(180.0)}},  // 1 m; rotation 10 - 180 = -170 -> 170 deg
      {0, 2, {0, 0, deg_to_rad(179.0)}},  // 3 m; rotation -179 - 179 = -358 -> 2 deg
  };
  const auto m = hallway::harness::relation_metric(poses, relations);
  CHECK(m.count == 2);
  CHECK(m.translation_mean_m == Approx(2.0));
  CHECK(m.translation_std_m == Approx(1.0));  // population: sqrt(((1-2)^2 + (3-2)^2) / 2)
  CHECK(m.translation_sq_mean_m2 == Approx(5.0));
  CHECK(m.translation_sq_std_m2 == Approx(4.0));
  CHECK(m.rotation_errors_deg[0] == Approx(170.0));
  CHECK(m.rotation_errors_deg[1] == Approx(2.0));
  CHECK(m.rotation_mean_deg == Approx(86.0));
  CHECK(m.rotation_std_deg == Approx(84.0));
  CHECK(m.rotation_sq_mean_deg2 == Approx((170.0 * 170.0 + 4.0) / 2));
  CHECK_THROWS_AS(hallway::harness::relation_metric(poses, {{0, 3, {}}}), std::invalid_argument);
  CHECK(hallway::harness::relation_metric(poses, {}).count == 0);
}

TEST_CASE("APE of a trajectory with a constant offset is that offset", "[metric]") {
  std::vector<Pose2> truth, estimate;
  for (int i = 0; i < 100; ++i) {
    const Pose2 g{0.1 * i, std::sin(0.2 * i), wrap_angle(kPi - 0.01 + 0.0002 * i)};  // near ±180
    truth.push_back(g);
    estimate.push_back({g.x + 0.3, g.y - 0.4, wrap_angle(g.theta + deg_to_rad(2.0))});
  }
  const auto ape = hallway::harness::absolute_pose_error(estimate, truth);
  CHECK(ape.count == 100);
  CHECK(ape.rmse_translation_m == Approx(0.5).margin(1e-12));
  CHECK(ape.rmse_rotation_deg == Approx(2.0).margin(1e-9));
  CHECK(hallway::harness::absolute_pose_error(truth, truth).rmse_translation_m == 0.0);
  CHECK_THROWS_AS(hallway::harness::absolute_pose_error(estimate, {}), std::invalid_argument);
}

TEST_CASE("eq 11-13: RMSE with wrapped angles and the error-sum ratio against the baseline", "[harness][metrics]") {
  harness::RunRecord run;
  using localizer::Pose2;
  for (int i = 0; i < 4; ++i) {
    run.stamps_s.push_back(i);
    run.truth.push_back({double(i), 0.0, localizer::kPi - 0.01});
  }
  harness::VariantTrack a{"csm", {}, {}, 0.0}, b{"better", {}, {}, 0.0};
  for (int i = 0; i < 4; ++i) {
    harness::ScanRecord r;
    r.estimate.pose = {double(i) + 0.3, 0.4, -localizer::kPi + 0.01};  // 0.5 m off, 0.02 rad across ±pi
    r.ms = i + 1.0;
    a.scans.push_back(r);
    r.estimate.pose = {double(i) + 0.15, 0.2, localizer::kPi - 0.01};  // 0.25 m off, no rotation error
    b.scans.push_back(r);
  }
  run.variants = {a, b};
  const harness::SeedMetrics m = harness::score_run(run);
  CHECK(m.variants.at("csm").rmse_translation_m == Approx(0.5));
  CHECK(m.variants.at("csm").rmse_rotation_deg == Approx(localizer::rad_to_deg(0.02)));
  CHECK(m.variants.at("csm").median_ms_per_scan == Approx(2.5));
  CHECK(*m.variants.at("better").eq13_translation_percent == Approx(50.0));
  CHECK(*m.variants.at("better").eq13_rotation_percent == Approx(0.0).margin(1e-9));
  harness::Expectations e;
  e.ratios.push_back({"better", "csm", 0.49, std::nullopt});
  const auto checks = harness::check_expectations(e, harness::mean_over_seeds({m}, {"csm", "better"}));
  REQUIRE(checks.size() == 1);
  CHECK_FALSE(checks[0].passed);
  CHECK(checks[0].value == Approx(0.5));
}
