// The odometry's lies in simulation (sim/disturbances.h, LyingOdometry): reverse and freeze change
// the increments inside their windows only, a jump adds its step once, no lie is the odometry bit
// for bit, and a scenario's lies are read from its `faults:` block and make the run's odometry lie.
#include <catch2/catch.hpp>

#include "harness/simulate/scenario.h"
#include "sim/disturbances.h"
#include "sim/simulation.h"
#include "test_support.h"

using namespace hallway;
using localizer::deg_to_rad;
using localizer::Pose2;

TEST_CASE("the odometry lies: reverse and freeze inside their windows, one jump, none is the odometry itself",
          "[sim][faults]") {
  sim::Faults faults;
  faults.odometry_lie.push_back({{1.0, 1.0}, sim::OdometryLie::Mode::kReverse});  // t in [1, 2)
  faults.odometry_lie.push_back({{3.0, 0.5}, sim::OdometryLie::Mode::kFreeze});   // t in [3, 3.5)
  faults.odometry_jump.push_back({4.0, {0.5, 0.0, deg_to_rad(10.0)}});
  sim::LyingOdometry liar(faults), truth_teller(sim::Faults{});
  Pose2 raw{0.3, -0.2, 0.1}, last = liar.report(raw, 0.0);
  const Pose2 step{0.05, 0.0, 0.01};
  for (int k = 1; k <= 60; ++k) {
    const double t = 0.1 * k;
    raw = raw * step;
    CHECK_THAT(truth_teller.report(raw, t), test::pose_near(raw, 0.0, 0.0));
    const Pose2 reported = liar.report(raw, t);
    const Pose2 d = between(last, reported);
    INFO("t = " << t);
    if (t >= 1.0 - 1e-9 && t < 2.0 - 1e-9)
      CHECK_THAT(d, test::pose_near(Pose2{-0.05, 0.0, 0.01}, 1e-9, 1e-12));
    else if (t >= 3.0 - 1e-9 && t < 3.5 - 1e-9)
      CHECK_THAT(d, test::pose_near(Pose2{}, 1e-12, 1e-12));
    else if (k == 40)
      CHECK_THAT(d, test::pose_near(step * Pose2{0.5, 0.0, deg_to_rad(10.0)}, 1e-9, 1e-12));
    else
      CHECK_THAT(d, test::pose_near(step, 1e-9, 1e-12));
    last = reported;
  }
}

TEST_CASE("a scenario's odometry_lie and odometry_jump make the simulated odometry lie, deterministically",
          "[sim][faults]") {
  const harness::Scenario sc = harness::load_scenario(test::source_path("scenarios/corridor70_odometry_lies.yaml"));
  REQUIRE(sc.sim.faults.odometry_lie.size() == 2);
  CHECK(sc.sim.faults.odometry_lie[1].mode == sim::OdometryLie::Mode::kFreeze);
  REQUIRE(sc.sim.faults.odometry_jump.size() == 1);
  CHECK(sc.sim.faults.odometry_jump[0].step.theta == Approx(deg_to_rad(10.0)));
  auto drive = [&](const sim::SimConfig& config) {
    sim::Simulation s(sc.world, config, 7);
    std::vector<Pose2> odom;
    sim::Reading r;
    while (s.next(r) && r.stamp_s < 45.0)
      if (r.kind == sim::Reading::Kind::kScan) odom.push_back(r.odom);
    return odom;
  };
  sim::SimConfig honest = sc.sim;
  honest.faults.odometry_lie.clear();
  honest.faults.odometry_jump.clear();
  const auto lying = drive(sc.sim), again = drive(sc.sim), truth = drive(honest);
  REQUIRE(lying.size() == truth.size());
  REQUIRE(lying.size() > 1000);
  for (std::size_t i = 0; i < lying.size(); ++i) CHECK_THAT(again[i], test::pose_near(lying[i], 0.0, 0.0));
  // Before the reverse at 30 s the odometry is the truth's; after 10 s of reversing at 0.5 m/s it
  // is about 10 m behind.
  CHECK_THAT(lying[lying.size() / 2], test::pose_near(truth[truth.size() / 2], 1e-9, 1e-9));
  CHECK(truth.back().x - lying.back().x == Approx(10.0).margin(0.3));
}
