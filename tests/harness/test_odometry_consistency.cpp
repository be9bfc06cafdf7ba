// The log says what it is (harness/replay/odometry_consistency.h): a synthetic log whose odometry
// reverses is reported inconsistent at the right stamps, a jump beyond reach is found, and a
// consistent log (or one without velocities) is reported as such.
#include <catch2/catch.hpp>
#include <cmath>

#include "harness/formats/carmen_log.h"
#include "harness/replay/odometry_consistency.h"

using hallway::harness::CarmenLog;
using hallway::localizer::Pose2;

namespace {

// 100 ODOM lines and scans 0.1 s apart at 0.2 m/s along +x; tv is reported, and from t = 5 s to
// t = 8 s it has the wrong sign (the pose advances, tv says backwards).
CarmenLog log_with_reverse(bool jump) {
  CarmenLog log;
  for (int i = 0; i < 100; ++i) {
    const double t = 0.1 * i;
    hallway::harness::CarmenOdom o;
    o.pose = {0.02 * i + (jump && i >= 60 ? 1.0 : 0.0), 0.0, 0.0};
    o.tv_mps = t > 5.0 + 1e-9 && t <= 8.0 + 1e-9 ? -0.2 : 0.2;
    o.ipc_stamp_s = 1000.0 + t;
    o.line = std::size_t(2 * i + 1);
    log.odoms.push_back(o);
    hallway::harness::CarmenScan s;
    s.odom = o.pose;
    s.ipc_stamp_s = o.ipc_stamp_s;
    s.scan_index = std::size_t(i);
    s.line = std::size_t(2 * i + 2);
    log.scans.push_back(s);
  }
  return log;
}

}  // namespace

TEST_CASE("a log whose tv contradicts its poses is inconsistent between the right stamps", "[logs][odometry]") {
  const auto c = hallway::harness::check_odometry_consistency(log_with_reverse(false));
  CHECK(c.velocities);
  REQUIRE(c.stretches.size() == 1);
  CHECK(c.stretches[0].kind == "reverse");
  CHECK(c.stretches[0].from_s == Approx(5.0).margin(1e-6));
  CHECK(c.stretches[0].to_s == Approx(8.0).margin(1e-6));
  CHECK(c.stretches[0].marks == 30);
  CHECK(c.inconsistent_s == Approx(3.0).margin(1e-6));
  CHECK(hallway::harness::odometry_consistency_text(c).find("t = 5.00 s and t = 8.00 s (reverse") != std::string::npos);
}

TEST_CASE("an odometry step beyond the robot's reach is a jump, and a consistent log says so", "[logs][odometry]") {
  const auto c = hallway::harness::check_odometry_consistency(log_with_reverse(true));
  REQUIRE(c.stretches.size() == 2);
  CHECK(c.stretches[1].kind == "jump");
  CHECK(c.stretches[1].from_s == Approx(5.9).margin(1e-6));
  CHECK(c.stretches[1].to_s == Approx(6.0).margin(1e-6));
  CarmenLog clean = log_with_reverse(false);
  for (auto& o : clean.odoms) o.tv_mps = 0.2;
  const auto ok = hallway::harness::check_odometry_consistency(clean);
  CHECK(ok.stretches.empty());
  CHECK(ok.inconsistent_s == 0.0);
  CHECK(hallway::harness::odometry_consistency_text(ok) == "the log's odometry is consistent with itself");
  for (auto& o : clean.odoms) o.tv_mps = 0.0;
  CHECK_FALSE(hallway::harness::check_odometry_consistency(clean).velocities);
}
