// The tracker's order of calls and the odometry check (localizer/tracking.h): an out-of-order
// call is refused, an increment out of reach and a scan that fits as usual only away from the
// prediction make the odometry suspect, and a scan that fits poorly everywhere does not.
#include <catch2/catch.hpp>
#include <stdexcept>

#include "localizer/tracking.h"
#include "localizer/variants.h"
#include "test_support.h"
#include "test_world.h"

using namespace hallway;
using localizer::deg_to_rad;
using localizer::Pose2;

TEST_CASE("the tracker refuses calls out of order: predict, match_options, gate, then accept or reject",
          "[tracking][state]") {
  localizer::Tracker t({}, {});
  t.reset({}, {}, Eigen::Matrix3d::Identity() * 1e-4);
  localizer::MatchEvidence good{true, {}, 0.9, 0.9, Eigen::Matrix3d::Identity() * 1e-4};
  CHECK_THROWS_AS(t.gate(good), std::logic_error);  // no prediction yet
  CHECK_THROWS_AS(t.match_options(), std::logic_error);
  CHECK_THROWS_AS(t.reject(), std::logic_error);
  t.predict({});
  CHECK_THROWS_AS(t.predict({}), std::logic_error);  // twice
  CHECK_THROWS_AS(t.accept({}), std::logic_error);   // accept without a gate
  CHECK_NOTHROW(t.match_options());
  REQUIRE(t.gate(good).accepted);
  CHECK_THROWS_AS(t.gate(good), std::logic_error);  // gated twice
  CHECK_NOTHROW(t.accept_map(good.pose, good.covariance));
  t.predict({});
  localizer::MatchEvidence bad = good;
  bad.score = 0.0;
  REQUIRE_FALSE(t.gate(bad).accepted);
  CHECK_THROWS_AS(t.accept({}), std::logic_error);  // accept after a gate that rejected
  CHECK_NOTHROW(t.reject());
  CHECK(t.state() == localizer::TrackState::kRejected);
}

TEST_CASE("an increment out of the robot's reach makes the odometry suspect at once", "[tracking][odometry_check]") {
  localizer::Tracker t({}, {});
  t.reset({}, {}, Eigen::Matrix3d::Identity() * 1e-4);
  localizer::MatchEvidence m{true, {}, 0.9, 0.9, Eigen::Matrix3d::Identity() * 1e-4};
  double stamp = 0.0;
  for (int k = 1; k <= 5; ++k) {  // 0.1 m per 0.1 s: 1 m/s, within reach
    m.pose = {0.1 * k, 0.0, 0.0};
    t.predict({0.1 * k, 0.0, 0.0}, stamp += 0.1);
    REQUIRE(t.gate(m).accepted);
    t.accept_map(m.pose, m.covariance);
    CHECK_FALSE(t.odometry_suspect());
  }
  t.predict({1.5, 0.0, 0.0}, stamp += 0.1);  // 1 m in 0.1 s
  CHECK(t.odometry_suspect());
  CHECK(t.state() == localizer::TrackState::kOdometrySuspect);
  // The widening: the prediction's σ covers the increment's own size.
  CHECK(localizer::max_translation_sigma(t.predicted().covariance) > 0.5);
}

namespace {
// Tracks 10 scans at 0.1 m each with matches that fit at `rate` (180 endpoints): the fit norm.
localizer::MatchEvidence settle(localizer::Tracker& t, double rate, double& x) {
  t.reset({}, {}, Eigen::Matrix3d::Identity() * 1e-4);
  localizer::MatchEvidence m{true, {}, 0.9, rate, Eigen::Matrix3d::Identity() * 1e-4};
  m.endpoints = 180;
  for (int k = 0; k < 10; ++k) {
    x += 0.1;
    m.pose = {x, 0.0, 0.0};
    t.predict({x, 0.0, 0.0});
    REQUIRE(t.gate(m).accepted);
    t.accept_map(m.pose, m.covariance);
  }
  REQUIRE_FALSE(t.odometry_suspect());
  return m;
}

// The next scan: the odometry says +0.1 m and the prior held the MAP match there, where the scan
// fits at `rate`; the match of the likelihood alone is 0.2 m back and fits at `elsewhere_rate`.
localizer::MatchEvidence held_at_prediction(localizer::Tracker& t, localizer::MatchEvidence m, double& x, double rate,
                                            double elsewhere_rate) {
  x += 0.1;
  t.predict({x, 0.0, 0.0});
  m.pose = {x, 0.0, 0.0};
  m.matching_rate = rate;
  REQUIRE(t.wants_likelihood_match(m));
  m.likelihood = {true, {x - 0.2, 0.0, 0.0}, Eigen::Matrix3d::Identity() * 1e-4, elsewhere_rate};
  return m;
}
}  // namespace

TEST_CASE("a scan that fits as usual only away from the prediction makes the odometry suspect at once",
          "[tracking][odometry_check]") {
  localizer::Tracker t({}, {});
  double x = 0.0;
  // A drop from 0.98 to 0.90 is over 4 binomial σ (0.0104 at 0.98, n 180); the robot went back,
  // and there the scan fits as usual.
  const localizer::MatchEvidence m = held_at_prediction(t, settle(t, 0.98, x), x, 0.90, 0.98);
  REQUIRE(t.gate(m).accepted);
  CHECK(t.fits_elsewhere());
  t.accept_map(m.pose, m.covariance);
  CHECK(t.odometry_suspect());
  CHECK(t.belief().pose.x == Approx(x - 0.2));  // the scan's answer, not the held MAP match
}

TEST_CASE("a scan that fits poorly everywhere leaves the odometry trusted", "[tracking][odometry_check]") {
  localizer::Tracker t({}, {});
  double x = 0.0;
  // 0.80: people in the way, glass: the place, not the odometry.
  const double elsewhere = GENERATE(0.82,   // no better by 4 σ
                                    0.95);  // better, but not as usual
  const localizer::MatchEvidence m = held_at_prediction(t, settle(t, 0.98, x), x, 0.80, elsewhere);
  REQUIRE(t.gate(m).accepted);
  CHECK_FALSE(t.fits_elsewhere());
  t.accept_map(m.pose, m.covariance);
  CHECK_FALSE(t.odometry_suspect());
  CHECK(t.belief().pose.x == Approx(x).margin(1e-3));
}

TEST_CASE("a good fit far from the prediction is proof alone, a poor far fit counts once",
          "[tracking][odometry_check]") {
  localizer::Tracker t({}, {});
  double x = 0.0;
  localizer::MatchEvidence m = settle(t, 0.98, x);
  x += 0.1;
  t.predict({x, 0.0, 0.0});
  // 3.5 (Mahalanobis, σ 0.1 m) from the prediction: beyond the check's 3, within the gate's 5.
  m.pose = {x - 0.35, 0.0, 0.0};
  m.covariance = Eigen::Matrix3d::Identity() * 0.01;
  const bool good = GENERATE(true, false);
  m.matching_rate = good ? 0.98 : 0.5;
  REQUIRE(t.gate(m).accepted);
  t.accept_map(m.pose, m.covariance);
  CHECK(t.odometry_suspect() == good);
}
