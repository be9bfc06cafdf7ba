// Faults injected into a real log before it is replayed (harness/replay/log_faults.h): no fault is
// the log itself; beam dropout, range-max, every N, odometry bias and a start offset each change
// what they say and nothing else, deterministically by seed.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstddef>
#include <vector>

#include "harness/formats/carmen_log.h"
#include "harness/replay/log_faults.h"
#include "localizer/pose2.h"
#include "test_support.h"

namespace {

using hallway::harness::CarmenLog;
using hallway::localizer::deg_to_rad;
using hallway::localizer::kPi;
using hallway::localizer::LaserScan;
using hallway::localizer::Pose2;
using hallway::test::pose_near;

const CarmenLog& aces_log() {
  static const CarmenLog log = hallway::harness::read_carmen_log(hallway::test::dataset_path("aces/aces.clf"));
  return log;
}

using hallway::harness::apply_log_faults;
using hallway::harness::LogFaults;

bool same_readings(const CarmenLog& a, const CarmenLog& b) {
  if (a.scans.size() != b.scans.size()) return false;
  for (std::size_t i = 0; i < a.scans.size(); ++i)
    if (a.scans[i].scan.ranges_m != b.scans[i].scan.ranges_m) return false;
  return true;
}

}  // namespace

TEST_CASE("no fault: the faulted log is the log", "[faults][real]") {
  const LogFaults none;
  CHECK_FALSE(none.any());
  const auto f = apply_log_faults(aces_log(), 136, Pose2{1, 2, 0.5}, none);
  CHECK(same_readings(f.log, aces_log()));
  CHECK(f.start_scan == 136);
  CHECK_THAT(f.T_map_start, pose_near(Pose2{1, 2, 0.5}, 0.0, 0.0));
  REQUIRE(f.source_scan.size() == aces_log().scans.size());
  CHECK(f.source_scan.back() == aces_log().scans.size() - 1);
}

TEST_CASE("beam dropout turns a fraction F of the ACES readings into no-returns, deterministically by seed",
          "[faults][real]") {
  const CarmenLog& log = aces_log();
  LogFaults faults;
  faults.beam_dropout = 0.3;
  const auto f = apply_log_faults(log, 0, {}, faults);
  REQUIRE(f.log.scans.size() == log.scans.size());
  std::size_t valid = 0, dropped = 0, revived = 0, not_no_return = 0;
  for (std::size_t i = 0; i < log.scans.size(); ++i) {
    const LaserScan& a = log.scans[i].scan;
    const LaserScan& b = f.log.scans[i].scan;
    for (std::size_t k = 0; k < a.ranges_m.size(); ++k) {
      if (!a.valid(k)) {
        revived += b.valid(k) ? 1 : 0;
        continue;
      }
      ++valid;
      if (b.valid(k)) continue;
      ++dropped;
      not_no_return += double(b.ranges_m[k]) == a.range_max_m ? 0 : 1;  // the log's own no-return value
    }
  }
  const double fraction = double(dropped) / double(valid);
  INFO(dropped << " of " << valid << " valid readings dropped");
  CHECK(fraction == Approx(0.3).margin(0.005));
  CHECK(revived == 0);
  CHECK(not_no_return == 0);

  // Same seed twice: identical; another seed: different; a scan loses the same beams with --every.
  CHECK(same_readings(apply_log_faults(log, 0, {}, faults).log, f.log));
  LogFaults other = faults;
  other.fault_seed = 2;
  CHECK_FALSE(same_readings(apply_log_faults(log, 0, {}, other).log, f.log));
  LogFaults thinned = faults;
  thinned.every = 4;
  thinned.odometry_bias = 0.05;
  const auto t = apply_log_faults(log, 136, {}, thinned);
  for (std::size_t i = 0; i < t.log.scans.size(); ++i) {
    INFO("scan " << t.source_scan[i]);
    REQUIRE(t.log.scans[i].scan.ranges_m == f.log.scans[t.source_scan[i]].scan.ranges_m);
  }
}

TEST_CASE("range-max leaves no valid reading beyond M and keeps the readings within it", "[faults][real]") {
  const CarmenLog& log = aces_log();
  LogFaults faults;
  faults.range_max_m = 8.0;
  const auto f = apply_log_faults(log, 0, {}, faults);
  std::size_t beyond = 0, changed_within = 0, cut = 0;
  for (std::size_t i = 0; i < log.scans.size(); ++i) {
    const LaserScan& a = log.scans[i].scan;
    const LaserScan& b = f.log.scans[i].scan;
    for (std::size_t k = 0; k < a.ranges_m.size(); ++k) {
      beyond += b.valid(k) && b.ranges_m[k] > 8.0f ? 1 : 0;
      changed_within += a.ranges_m[k] <= 8.0f && a.ranges_m[k] != b.ranges_m[k] ? 1 : 0;
      cut += a.valid(k) && !b.valid(k) ? 1 : 0;
    }
  }
  CHECK(beyond == 0);
  CHECK(changed_within == 0);
  CHECK(cut > 10000);  // ACES's corridors are long: many readings beyond 8 m
}

TEST_CASE("every N keeps the start scan and every N-th after it, each with its own odometry", "[faults][real]") {
  const CarmenLog& log = aces_log();
  LogFaults faults;
  faults.every = 4;
  const auto f = apply_log_faults(log, 136, {}, faults);
  const std::size_t replayed = (log.scans.size() - 136 + 3) / 4;
  REQUIRE(f.log.scans.size() == 136 + replayed);
  CHECK(f.start_scan == 136);
  for (std::size_t i = 0; i < f.log.scans.size(); ++i) {
    const std::size_t source = i < 136 ? i : 136 + 4 * (i - 136);
    REQUIRE(f.source_scan[i] == source);
    CHECK(f.log.scans[i].scan_index == i);
    CHECK_THAT(f.log.scans[i].odom, pose_near(log.scans[source].odom, 0.0, 0.0));
    CHECK(f.log.scans[i].ipc_stamp_s == log.scans[source].ipc_stamp_s);
  }
  const auto index = hallway::harness::faulted_index(f, log.scans.size());
  CHECK(index[136] == 136);
  CHECK(index[140] == 137);
  CHECK(index[137] == hallway::harness::kDroppedScan);
}

TEST_CASE("odometry bias scales every increment's translation and rotation by 1 + F", "[faults]") {
  CarmenLog log;
  Pose2 odom{1.0, -2.0, 0.3};
  for (std::size_t i = 0; i < 20; ++i) {
    hallway::harness::CarmenScan s;
    s.scan_index = i;
    s.odom = odom;
    s.has_odom = i != 7;  // a scan without odometry is skipped by the re-integration
    log.scans.push_back(s);
    odom = odom * Pose2{0.1, 0.0, i < 10 ? 0.0 : 0.02};  // straight, then a left turn
  }
  LogFaults faults;
  faults.odometry_bias = 0.05;
  const auto f = apply_log_faults(log, 0, {}, faults);
  CHECK_THAT(f.log.scans[0].odom, pose_near(log.scans[0].odom, 0.0, 0.0));  // the first pose stays
  for (std::size_t i = 1; i < 20; ++i) {
    if (i == 7 || i == 8) continue;
    INFO("scan " << i);
    const Pose2 d = hallway::localizer::between(f.log.scans[i - 1].odom, f.log.scans[i].odom);
    CHECK_THAT(d, pose_near(Pose2{0.105, 0.0, i <= 10 ? 0.0 : 0.021}, 1e-12, 1e-12));
  }
  // Across the scan without odometry: two increments, each scaled.
  const Pose2 d = hallway::localizer::between(f.log.scans[6].odom, f.log.scans[8].odom);
  CHECK_THAT(d, pose_near(Pose2{0.21, 0.0, 0.0}, 1e-12, 1e-12));
}

TEST_CASE("the start offset composes with the start pose in the robot frame", "[faults]") {
  CarmenLog log;
  log.scans.resize(3);
  LogFaults faults;
  faults.start_offset = {0.3, -0.3, deg_to_rad(5.0)};
  const auto f = apply_log_faults(log, 1, Pose2{1.0, 2.0, kPi / 2}, faults);
  // Facing +y: forward 0.3 is +y, right 0.3 is +x.
  CHECK_THAT(f.T_map_start, pose_near(Pose2{1.3, 2.3, kPi / 2 + deg_to_rad(5.0)}, 1e-12, 1e-12));
  CHECK(f.start_scan == 1);
}

namespace {

// 40 scans 0.1 s apart driving 0.1 m straight and turning 0.01 rad each, stamps from 100 s.
CarmenLog drive_log() {
  CarmenLog log;
  Pose2 odom{1.0, -2.0, 0.3};
  for (std::size_t i = 0; i < 40; ++i) {
    hallway::harness::CarmenScan s;
    s.scan_index = i;
    s.odom = odom;
    s.ipc_stamp_s = 100.0 + 0.1 * double(i);
    log.scans.push_back(s);
    odom = odom * Pose2{0.1, 0.0, 0.01};
  }
  return log;
}

Pose2 increment(const CarmenLog& log, std::size_t i) {
  return hallway::localizer::between(log.scans[i - 1].odom, log.scans[i].odom);
}

}  // namespace

TEST_CASE("odometry reverse, freeze and jump change the increments inside their windows only, deterministically",
          "[faults]") {
  const CarmenLog log = drive_log();
  LogFaults faults;
  faults.odometry_reverse = {1.0, 2.0};                              // scans 10-19 (t from the first scan)
  faults.odometry_freeze = {2.5, 3.0};                               // scans 25-29
  faults.odometry_jump = {true, 3.5, {0.5, 0.0, deg_to_rad(10.0)}};  // at scan 35
  const auto f = apply_log_faults(log, 0, {}, faults);
  for (std::size_t i = 1; i < 40; ++i) {
    INFO("scan " << i);
    const Pose2 d = increment(f.log, i);
    if (i >= 10 && i < 20)
      CHECK_THAT(d, pose_near(Pose2{-0.1, 0.0, 0.01}, 1e-9, 1e-12));  // translation's sign wrong
    else if (i >= 25 && i < 30)
      CHECK_THAT(d, pose_near(Pose2{}, 1e-12, 1e-12));  // no motion reported
    else if (i == 35)
      CHECK_THAT(d, pose_near(Pose2{0.1, 0.0, 0.01} * Pose2{0.5, 0.0, deg_to_rad(10.0)}, 1e-9, 1e-12));
    else
      CHECK_THAT(d, pose_near(increment(log, i), 1e-9, 1e-12));
  }
  const auto again = apply_log_faults(log, 0, {}, faults);
  for (std::size_t i = 0; i < 40; ++i) CHECK_THAT(again.log.scans[i].odom, pose_near(f.log.scans[i].odom, 0.0, 0.0));
  CHECK(faults.any());
  const auto json = hallway::harness::log_faults_json(faults);
  CHECK(json["odometry_reverse"][0] == 1.0);
  CHECK(json["odometry_freeze"][1] == 3.0);
  CHECK(json["odometry_jump"][0] == 3.5);
  CHECK(hallway::harness::log_faults_json(LogFaults{})["odometry_jump"].is_null());
}
