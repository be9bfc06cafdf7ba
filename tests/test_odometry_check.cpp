// The tracker's order of calls and the odometry check (localizer/tracking.h): an out-of-order
// call is refused, and odometry that reverses makes a variant suspect without losing it.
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
