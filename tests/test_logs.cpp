// Tests of the real-log input layer: the CARMEN reader and writer, the dataset loader and the
// trajectory metrics (relation metric of Kümmerle et al. 2009, APE of eqs 11-12).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "harness/eval/relation_metric.h"
#include "harness/formats/carmen_log.h"
#include "harness/formats/dataset.h"
#include "localizer/pose2.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;
using hallway::harness::CarmenLog;
using hallway::harness::CarmenMessage;
using hallway::harness::CarmenReaderConfig;
using hallway::harness::CarmenRecord;
using hallway::harness::LogError;
using hallway::localizer::deg_to_rad;
using hallway::localizer::kPi;
using hallway::localizer::LaserScan;
using hallway::localizer::Pose2;

// The message of the LogError that loading the dataset folder throws, or "no exception".
std::string load_error_of(const std::string& folder) {
  try {
    hallway::harness::load_dataset(folder);
  } catch (const LogError& e) {
    return std::string(e.what());
  }
  return std::string("no exception");
}
using hallway::localizer::wrap_angle;

using hallway::test::pose_near;
using hallway::test::TempDir;

std::string join(const std::vector<std::string>& tokens) {
  std::string s;
  for (const std::string& t : tokens) s += (s.empty() ? "" : " ") + t;
  return s;
}

std::string fixed(double v, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}

// A FLASER line with `n` ranges 0.50, 0.51, ... (the last `no_returns` of them = 50.00), the
// estimate triple `est` and the odometry `odom`.
std::string flaser_line(int n, const Pose2& est, const Pose2& odom, const std::string& stamp, int no_returns = 0) {
  std::vector<std::string> t{"FLASER", std::to_string(n)};
  for (int i = 0; i < n; ++i) t.push_back(i >= n - no_returns ? "50.00" : fixed(0.5 + 0.01 * i, 2));
  for (const Pose2& p : {est, odom}) {
    t.push_back(fixed(p.x, 6));
    t.push_back(fixed(p.y, 6));
    t.push_back(fixed(p.theta, 6));
  }
  t.push_back(stamp);
  t.push_back("bag");
  t.push_back("0");
  return join(t);
}

const std::string kSourceDir = HALLWAY_SOURCE_DIR;

}  // namespace

TEST_CASE("FLASER: every field of a 180-beam line is read", "[carmen]") {
  const Pose2 est{1.5, -2.25, 0.75}, odom{-0.000602, 0.012727, -1.570796};
  const std::string text = flaser_line(180, est, odom, "976052857.337530") + "\n";
  const CarmenLog log = hallway::harness::parse_carmen_log(text, "inline.clf");

  REQUIRE(log.scans.size() == 1);
  const auto& s = log.scans[0];
  CHECK(s.type == CarmenMessage::kFlaser);
  REQUIRE(s.scan.ranges_m.size() == 180);
  for (int i = 0; i < 180; ++i) CHECK(s.scan.ranges_m[i] == Approx(0.5 + 0.01 * i).margin(1e-6));
  CHECK_THAT(s.estimate, pose_near(est, 1e-9, 1e-9));
  CHECK_THAT(s.odom, pose_near(odom, 1e-9, 1e-9));
  CHECK(std::abs(s.ipc_stamp_s - 976052857.337530) < 1e-6);
  CHECK(s.scan.stamp_s == s.ipc_stamp_s);
  CHECK(s.ipc_stamp_s == 976052857.337530);  // the same decimal string gives the same double
  CHECK(s.logger_stamp_s == 0.0);
  CHECK(s.scan_index == 0);
  CHECK(s.line == 1);
  CHECK(s.scan.angle_min_rad == Approx(deg_to_rad(-90.0)).margin(1e-12));
  CHECK(s.scan.angle_increment_rad == Approx(deg_to_rad(1.0)).margin(1e-12));
  CHECK(s.scan.bearing(179) == Approx(deg_to_rad(89.0)).margin(1e-12));
  CHECK(s.scan.range_min_m == 0.0);
  CHECK_THAT(s.scan.T_base_laser, pose_near(Pose2{}, 0.0, 0.0));
  // 0.5 ... 2.29: the maximum occurs once in 180 readings (0.56 % >= 0.1 %), so it is detected as
  // the no-return value; a lone maximum in a larger file would not be (see below).
  CHECK(log.no_return_m == Approx(2.29).margin(1e-6));
  CHECK_FALSE(s.scan.valid(179));
  CHECK(s.scan.valid(178));
}

TEST_CASE("FLASER beam geometry follows CARMEN's convention", "[carmen]") {
  using hallway::harness::flaser_beam_geometry;
  for (std::size_t n : {180u, 181u}) {
    const auto g = flaser_beam_geometry(n);
    CHECK(g.angle_min_rad == Approx(-kPi / 2).margin(1e-12));
    CHECK(g.angle_increment_rad == Approx(deg_to_rad(1.0)).margin(1e-12));
  }
  for (std::size_t n : {360u, 361u}) {
    const auto g = flaser_beam_geometry(n);
    CHECK(g.angle_min_rad == Approx(-kPi / 2).margin(1e-12));
    CHECK(g.angle_increment_rad == Approx(deg_to_rad(0.5)).margin(1e-12));
  }
  // 181 beams end at +90 deg, 361 too; 180 and 360 one step short of it.
  CHECK(-kPi / 2 + 180 * flaser_beam_geometry(181).angle_increment_rad == Approx(kPi / 2));
  CHECK(-kPi / 2 + 359 * flaser_beam_geometry(360).angle_increment_rad == Approx(deg_to_rad(89.5)));
  // Other counts are spread evenly from -90 to +90 deg.
  const auto g100 = flaser_beam_geometry(100);
  CHECK(g100.angle_min_rad == Approx(-kPi / 2).margin(1e-12));
  CHECK(g100.angle_increment_rad == Approx(kPi / 99).margin(1e-12));
  CHECK(flaser_beam_geometry(1).angle_increment_rad == 0.0);
}

TEST_CASE("FLASER lines with 181 and 361 beams get 1 deg and 0.5 deg spacing", "[carmen]") {
  const std::string text = flaser_line(181, {}, {}, "1.0") + "\n" + flaser_line(361, {}, {}, "2.0");
  const CarmenLog log = hallway::harness::parse_carmen_log(text, "geometry.clf");
  REQUIRE(log.scans.size() == 2);
  CHECK(log.scans[0].scan.ranges_m.size() == 181);
  CHECK(log.scans[0].scan.angle_increment_rad == Approx(deg_to_rad(1.0)));
  CHECK(log.scans[1].scan.ranges_m.size() == 361);
  CHECK(log.scans[1].scan.angle_increment_rad == Approx(deg_to_rad(0.5)));
  CHECK(log.scans[1].scan_index == 1);
  CHECK(log.scans[1].line == 2);
}

TEST_CASE("ODOM: every field is read", "[carmen]") {
  const CarmenLog log = hallway::harness::parse_carmen_log(
      "ODOM -0.000602 0.012727 -1.570796 0.250000 -0.125000 0.500000 70.179699 bag 70.5\n", "odom.clf");
  REQUIRE(log.odoms.size() == 1);
  const auto& o = log.odoms[0];
  CHECK_THAT(o.pose, pose_near(Pose2{-0.000602, 0.012727, -1.570796}, 1e-12, 1e-12));
  CHECK(o.tv_mps == 0.25);
  CHECK(o.rv_radps == -0.125);
  CHECK(o.accel_mps2 == 0.5);
  CHECK(std::abs(o.ipc_stamp_s - 70.179699) < 1e-9);
  CHECK(o.logger_stamp_s == 70.5);
  CHECK(o.line == 1);
  CHECK(log.scans.empty());
}

TEST_CASE("comments, blank lines and other message types are skipped, file order is kept", "[carmen]") {
  const std::string text =
      "# a comment\n"
      "\n"
      "ODOM 1 0 0 0 0 0 10.0 bag 0\n"
      "PARAM robot_front_laser_max 50.0 bag 0\n" +
      flaser_line(180, {}, {1, 0, 0}, "10.5") + "\r\n" +
      "   \n"
      "TRUEPOS 1 2 3 4 5 6 10.6 bag 0\n"
      "ODOM 2 0 0 0 0 0 9.0 bag 0\n" +  // an earlier stamp: order is still file order
      flaser_line(180, {}, {2, 0, 0}, "9.5") +
      "\n" + "SYNC 1 2\n";
  const CarmenLog log = hallway::harness::parse_carmen_log(text, "mixed.clf");
  CHECK(log.comment_lines == 3);
  CHECK(log.ignored_lines == 3);
  CHECK(log.ignored_types.at("PARAM") == 1);
  CHECK(log.ignored_types.at("TRUEPOS") == 1);
  CHECK(log.ignored_types.at("SYNC") == 1);
  CHECK(log.params.at("robot_front_laser_max") == "50.0");
  REQUIRE(log.records.size() == 4);
  CHECK(log.records[0].kind == CarmenRecord::Kind::kOdom);
  CHECK(log.records[1].kind == CarmenRecord::Kind::kScan);
  CHECK(log.records[2].kind == CarmenRecord::Kind::kOdom);
  CHECK(log.records[3].kind == CarmenRecord::Kind::kScan);
  CHECK(log.records[3].index == 1);
  REQUIRE(log.scans.size() == 2);
  CHECK(log.scans[0].ipc_stamp_s == 10.5);
  CHECK(log.scans[1].ipc_stamp_s == 9.5);
  CHECK(log.scans[1].odom.x == 2.0);
  CHECK(log.scans[1].line == 9);
  CHECK(log.odoms[1].ipc_stamp_s == 9.0);
}

TEST_CASE("a malformed line throws LogError naming file, line and problem", "[carmen]") {
  TempDir dir("malformed");
  const std::string good = flaser_line(180, {}, {}, "1.0");
  std::string short_line = good.substr(0, good.rfind(' '));  // drops logger_timestamp
  const std::string path = dir.write("bad.clf", "# header\n" + good + "\n" + short_line + "\n");
  try {
    hallway::harness::read_carmen_log(path);
    FAIL("no exception");
  } catch (const LogError& e) {
    const std::string what = e.what();
    CHECK(what.find("bad.clf:3:") != std::string::npos);
    CHECK(what.find("FLASER expects 191 tokens for 180 beams, got 190") != std::string::npos);
  }

  const auto message_of = [](const std::string& text) {
    try {
      hallway::harness::parse_carmen_log(text, "x.clf");
    } catch (const LogError& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  std::string bad_number = good;
  bad_number.replace(bad_number.find(" 0.51 "), 6, " 0.5x ");
  CHECK(message_of(bad_number) == "x.clf:1: FLASER token 4 is not a number: '0.5x'");
  std::string wrong_n = good;
  wrong_n.replace(0, 10, "FLASER 179");
  CHECK(message_of(wrong_n) == "x.clf:1: FLASER expects 190 tokens for 179 beams, got 191");
  CHECK(message_of("FLASER -3 1 2 3") == "x.clf:1: FLASER beam count is negative: -3");
  CHECK(message_of("ODOM 1 2 3\n") == "x.clf:1: ODOM expects 10 tokens, got 4");
  CHECK(message_of("\n\nODOM 1 2 nan? 0 0 0 1 bag 0") == "x.clf:3: ODOM token 4 is not a number: 'nan?'");
  CHECK(message_of("RAWLASER1 0 -1.5 3.0 0.5 8.0 x 0 1 1.0 0 5.0 h 0") ==
        "x.clf:1: RAWLASER1 token 7 is not a number: 'x'");
  CHECK(message_of("RAWLASER1 0 -1.5 3.0 0.5 8.0 0 0 1 1.0 2 5.0 h 0") ==
        "x.clf:1: RAWLASER1 expects 16 tokens for 1 readings and 2 remissions, got 14");
  CHECK(message_of("ROBOTLASER1 0 0 0 0 20 0 0 1000 1 2") ==
        "x.clf:1: ROBOTLASER1 expects 1024 tokens for 1000 readings, got 11");
}

TEST_CASE("a missing file is a LogError naming the path", "[carmen]") {
  const std::string path = "/nonexistent/hallway/missing.clf";
  try {
    hallway::harness::read_carmen_log(path);
    FAIL("no exception");
  } catch (const LogError& e) {
    CHECK(std::string(e.what()) == path + ": cannot open file");
  }
}

TEST_CASE("skip_bad_lines skips and counts malformed lines", "[carmen]") {
  const std::string good = flaser_line(180, {}, {}, "1.0");
  const std::string text =
      good + "\nFLASER 180 1 2 3\nODOM a b c 0 0 0 1 bag 0\n" + good + "\nFLASER -1\nODOM 1 0 0 0 0 0 2 bag 0\n";
  CHECK_THROWS_AS(hallway::harness::parse_carmen_log(text, "s.clf"), LogError);
  CarmenReaderConfig config;
  config.skip_bad_lines = true;
  config.max_kept_messages = 2;
  const CarmenLog log = hallway::harness::parse_carmen_log(text, "s.clf", config);
  CHECK(log.skipped_lines == 3);
  REQUIRE(log.skipped_messages.size() == 2);
  CHECK(log.skipped_messages[0] == "s.clf:2: FLASER expects 191 tokens for 180 beams, got 5");
  CHECK(log.skipped_messages[1] == "s.clf:3: ODOM token 2 is not a number: 'a'");
  CHECK(log.scans.size() == 2);
  CHECK(log.scans[1].scan_index == 1);
  CHECK(log.scans[1].line == 4);
  CHECK(log.odoms.size() == 1);
}

TEST_CASE("no-return value: detected, rejected when rare, or configured", "[carmen]") {
  // 10 scans of 180 readings with 2 at 50.00 each: 20 / 1800 = 1.1 % -> detected.
  std::string frequent;
  for (int i = 0; i < 10; ++i) frequent += flaser_line(180, {}, {}, std::to_string(i), 2) + "\n";
  const CarmenLog a = hallway::harness::parse_carmen_log(frequent, "a.clf");
  CHECK(a.no_return_m == Approx(50.0));
  CHECK(a.no_return_readings == 20);
  CHECK(a.scans[3].scan.range_max_m == a.no_return_m);
  CHECK_FALSE(a.scans[3].scan.valid(179));
  CHECK(a.scans[3].scan.valid(177));

  // 10 scans with one 50.00 in all: 1 / 1800 = 0.056 % -> no no-return value.
  std::string rare = flaser_line(180, {}, {}, "0", 1) + "\n";
  for (int i = 1; i < 10; ++i) rare += flaser_line(180, {}, {}, std::to_string(i)) + "\n";
  const CarmenLog b = hallway::harness::parse_carmen_log(rare, "b.clf");
  CHECK(std::isinf(b.no_return_m));
  CHECK(b.no_return_readings == 0);
  CHECK(b.scans[0].scan.valid(179));

  CarmenReaderConfig config;
  config.no_return_m = 2.0;
  const CarmenLog c = hallway::harness::parse_carmen_log(rare, "c.clf", config);
  CHECK(c.no_return_m == Approx(2.0));
  CHECK(c.scans[5].scan.range_max_m == Approx(2.0));
  CHECK(c.no_return_readings == 300);  // 2.00 .. 2.29 (or 50.00) are 30 readings in each scan
}

TEST_CASE("ROBOTLASER1 and ODOM written by the writer read back, the laser mount included", "[carmen]") {
  LaserScan scan;
  scan.stamp_s = 976052857.337530;
  scan.angle_min_rad = deg_to_rad(-135.0);
  scan.angle_increment_rad = deg_to_rad(0.5);
  scan.range_max_m = 20.0;
  for (int i = 0; i < 541; ++i) scan.ranges_m.push_back(i % 7 == 0 ? 20.0f : 0.5f + 0.0123f * i);
  scan.T_base_laser = {0.1, -0.02, deg_to_rad(3.0)};  // written as laser pose = robot pose ⊕ mount
  const Pose2 pose{12.3456789, -0.5, wrap_angle(3.0)};

  std::string text;
  hallway::harness::write_carmen_odom_line(text, {1.0, 2.0, -0.5}, 976052857.2, 0.3, -0.1);
  hallway::harness::write_carmen_robotlaser1_line(text, scan, pose);
  const CarmenLog log = hallway::harness::parse_carmen_log(text, "sensors.clf");

  REQUIRE(log.odoms.size() == 1);
  CHECK_THAT(log.odoms[0].pose, pose_near(Pose2{1.0, 2.0, -0.5}, 1e-9, 1e-9));
  CHECK(log.odoms[0].tv_mps == Approx(0.3));
  CHECK(log.odoms[0].rv_radps == Approx(-0.1));
  CHECK(std::abs(log.odoms[0].ipc_stamp_s - 976052857.2) < 1e-6);

  REQUIRE(log.scans.size() == 1);
  const auto& s = log.scans[0];
  CHECK(s.type == CarmenMessage::kRobotLaser1);
  REQUIRE(s.scan.ranges_m.size() == 541);
  for (std::size_t i = 0; i < 541; ++i) CHECK(s.scan.ranges_m[i] == Approx(scan.ranges_m[i]).margin(6e-4));
  CHECK(s.scan.angle_min_rad == Approx(scan.angle_min_rad).margin(1e-9));
  CHECK(s.scan.angle_increment_rad == Approx(scan.angle_increment_rad).margin(1e-9));
  CHECK(s.scan.range_max_m == 20.0);
  CHECK_FALSE(s.scan.valid(0));
  CHECK(s.scan.valid(1));
  CHECK_THAT(s.odom, pose_near(pose, 1e-6, 1e-6));
  CHECK_THAT(s.estimate, pose_near(pose, 1e-6, 1e-6));
  CHECK_THAT(s.scan.T_base_laser, pose_near(scan.T_base_laser, 2e-6, 2e-6));
  CHECK(std::abs(s.ipc_stamp_s - scan.stamp_s) < 1e-6);
  CHECK(std::abs(s.logger_stamp_s - scan.stamp_s) < 1e-6);
}

TEST_CASE("the writer's lines are exact, deterministic text", "[carmen]") {
  LaserScan scan;
  scan.stamp_s = 70.2899;
  scan.angle_min_rad = -0.5;
  scan.angle_increment_rad = 0.25;
  scan.range_max_m = 20.0;
  scan.ranges_m = {1.0f, 2.5f, std::numeric_limits<float>::infinity()};
  std::string text;
  hallway::harness::write_carmen_odom_line(text, {-0.0, 0.25, 1.0}, 70.1);
  hallway::harness::write_carmen_robotlaser1_line(text, scan, {1.0, -2.0, 0.5});
  CHECK(text ==
        "ODOM 0.000000 0.250000 1.000000 0.000000 0.000000 0.000000 70.100000 hallway 70.100000\n"
        "ROBOTLASER1 0 -0.500000000 0.500000000 0.250000000 20.000 0 0 3 1.000 2.500 20.000 0 "
        "1.000000 -2.000000 0.500000 1.000000 -2.000000 0.500000 0.000000 0.000000 0.000000 "
        "0.000000 0.000000 70.289900 hallway 70.289900\n");
  // A PARAM line as CARMEN's logger writes one, its value read back by name.
  std::string param;
  hallway::harness::write_carmen_param_line(param, "robot_frontlaser_offset", 0.1);
  CHECK(param == "PARAM robot_frontlaser_offset 0.100000 0.000000 hallway 0.000000\n");
  const CarmenLog log = hallway::harness::parse_carmen_log(param + text, "param.clf");
  CHECK(log.params.at("robot_frontlaser_offset") == "0.100000");
  CHECK(log.ignored_types.at("PARAM") == 1);
  REQUIRE(log.scans.size() == 1);
}

TEST_CASE("ROBOTLASER1 laser pose gives the mount, RAWLASER takes the latest ODOM", "[carmen]") {
  const std::string text =
      "RAWLASER1 0 -1.5 3.0 0.5 8.0 0.01 0 3 1.0 2.0 8.0 0 5.0 h 0\n"
      "ODOM 1 2 0.5 0 0 0 5.5 h 0\n"
      "RAWLASER 0 -1.5 3.0 0.5 8.0 0.01 1 3 1.0 2.0 3.0 3 7 8 9 6.0 h 0\n"
      "ROBOTLASER1 0 -1.5 3.0 0.5 0 0.01 0 2 1.0 2.0 0 1.2 0 0 1 0 0 0 0 0 0 0 7.0 h 0\n";
  const CarmenLog log = hallway::harness::parse_carmen_log(text, "raw.clf");
  REQUIRE(log.scans.size() == 3);
  CHECK(log.scans[0].type == CarmenMessage::kRawLaser);
  CHECK_FALSE(log.scans[0].has_odom);
  CHECK(log.scans[0].scan.range_max_m == 8.0);
  CHECK(log.scans[0].scan.angle_min_rad == -1.5);
  CHECK(log.scans[0].scan.angle_increment_rad == 0.5);
  CHECK_FALSE(log.scans[0].scan.valid(2));
  CHECK(log.scans[1].has_odom);
  CHECK_THAT(log.scans[1].odom, pose_near(Pose2{1, 2, 0.5}, 0.0, 0.0));
  CHECK(log.scans[1].ipc_stamp_s == 6.0);
  CHECK(log.scans[1].scan.valid(2));
  // ROBOTLASER1 with maximum_range 0: not stated, so the detected value applies to it: the
  // largest reading of the unstated scans (2.0), 1 of 2 readings.
  CHECK(log.scans[2].type == CarmenMessage::kRobotLaser1);
  CHECK(log.scans[2].scan.range_max_m == 2.0);
  CHECK_THAT(log.scans[2].scan.T_base_laser, pose_near(Pose2{0.2, 0.0, 0.0}, 1e-12, 1e-12));
  CHECK_THAT(log.scans[2].odom, pose_near(Pose2{1, 0, 0}, 0.0, 0.0));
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

TEST_CASE("dataset loader matches stamps and reports what is wrong", "[dataset]") {
  TempDir dir("dataset_ok");
  const std::string log = flaser_line(180, {}, {0, 0, 0}, "976052857.337530") + "\n" +
                          "ODOM 0 0 0 0 0 0 976052857.4 bag 0\n" + flaser_line(180, {}, {1, 0, 0}, "976052857.337536") +
                          "\n" + flaser_line(180, {}, {2, 0, 0}, "976052858.000000") + "\n";
  dir.write("toy.clf", log);
  dir.write("toy.relations",
            "976052857.337530 976052857.337536 1.0 0.0 0 0 0 0.1\n"
            "976052858.000000 976052857.3375305 -2.0 0.0 0 0 0 0\n");  // 0.5 µs off: tolerance
  dir.write("toy.keyframes.txt",
            "# header 1\n# header 2\n"
            "976052857.337536 1 5 6 0.5 5 6 0.5\n");
  const auto d = hallway::harness::load_dataset(dir.path().string() + "/");
  CHECK(d.name == dir.path().filename().string());  // the folder's name, the trailing "/" aside
  CHECK(d.name.rfind("hallway_test_dataset_ok_", 0) == 0);
  CHECK(d.log.scans.size() == 3);
  REQUIRE(d.relations.size() == 2);
  CHECK(d.relations[0].from_scan == 0);
  CHECK(d.relations[0].to_scan == 1);
  CHECK_THAT(d.relations[0].T_from_to, pose_near(Pose2{1.0, 0.0, 0.1}, 0.0, 0.0));
  CHECK(d.relations[1].from_scan == 2);
  CHECK(d.relations[1].to_scan == 0);
  REQUIRE(d.keyframes.size() == 1);
  CHECK(d.keyframes[0].scan_index == 1);
  CHECK(d.keyframes[0].line == 3);
  CHECK_THAT(d.keyframes[0].pose, pose_near(Pose2{5, 6, 0.5}, 0.0, 0.0));
  const auto m =
      hallway::harness::relation_metric({d.log.scans[0].odom, d.log.scans[1].odom, d.log.scans[2].odom}, d.relations);
  CHECK(m.translation_errors_m[0] == Approx(0.0).margin(1e-12));
  CHECK(m.rotation_errors_deg[0] == Approx(hallway::localizer::rad_to_deg(0.1)));

  const auto message_of = [&]() { return load_error_of(dir.path().string()); };
  // The close pair (6 µs apart) with a stamp between them: neither within 1 µs -> no match.
  dir.write("toy.relations", "976052857.337530 976052857.337533 1 0 0 0 0 0\n");
  CHECK(message_of() == dir.path().string() +
                            "/toy.relations:1: timestamp2 976052857.337533 matches no "
                            "scan of the log");
  dir.write("toy.relations", "1 2 3\n");
  CHECK(message_of() == dir.path().string() + "/toy.relations:1: expects 8 fields (t1 t2 x y z roll pitch yaw), got 3");
  dir.write("toy.relations", "976052857.337530 976052857.337536 1.0 0.0 0 0 0 0.1\n");
  dir.write("toy.keyframes.txt", "# h\n# h\n976052857.337536 2 5 6 0.5 5 6 0.5\n");
  CHECK(message_of() == dir.path().string() + "/toy.keyframes.txt:3: scan_index 2 but the stamp is that of scan 1");
  dir.write("toy.keyframes.txt", "# h\n# h\n976052857.337536 x 5 6 0.5 5 6 0.5\n");
  CHECK(message_of() == dir.path().string() + "/toy.keyframes.txt:3: field 2 is not a non-negative integer: 'x'");
  dir.write("other.relations", "");
  CHECK(message_of() == dir.path().string() + ": more than one *.relations file: other.relations toy.relations");
  fs::remove(dir.path() / "other.relations");
  fs::remove(dir.path() / "toy.clf");
  CHECK(message_of() == dir.path().string() + ": no *.clf file");
  CHECK_THROWS_WITH(hallway::harness::load_dataset(dir.path().string() + "/nope"),
                    Catch::Contains("nope: no such dataset folder"));
}

TEST_CASE("the ACES dataset loads with README's counts", "[dataset][real]") {
  const auto d = hallway::harness::load_dataset(hallway::test::dataset_path("aces"));
  CHECK(d.name == "aces");
  CHECK(d.log.scans.size() == 7374);
  CHECK(d.log.odoms.size() == 7375);
  CHECK(d.log.records.size() == 7374 + 7375);
  CHECK(d.log.comment_lines == 2);
  CHECK(d.log.ignored_lines == 0);
  CHECK(d.log.no_return_m == Approx(50.0).margin(1e-5));
  CHECK(d.log.no_return_readings == 11139);
  CHECK(d.relations.size() == 1279);
  REQUIRE(d.keyframes.size() == 440);
  CHECK(d.keyframes.front().scan_index == 136);
  CHECK(d.keyframes.back().scan_index == 7185);
  const auto& first = d.log.scans.front();
  CHECK(std::abs(first.ipc_stamp_s - 70.289900) < 1e-6);
  CHECK(first.scan.ranges_m.size() == 180);
  CHECK(first.scan.ranges_m[0] == Approx(46.56).margin(1e-5));
  CHECK_THAT(first.odom, pose_near(Pose2{-0.000602, 0.012727, -1.570796}, 1e-9, 1e-9));
  CHECK(std::abs(d.log.scans.back().ipc_stamp_s - 1435.809999) < 1e-6);
  // The first keyframe's raw odometry (README: about (-0.14, -0.90, -2.05)).
  CHECK_THAT(d.log.scans[136].odom, pose_near(Pose2{-0.14, -0.90, -2.05}, 0.01, 0.01));
}

TEST_CASE("the Intel dataset loads with README's counts", "[dataset][real]") {
  const auto d = hallway::harness::load_dataset(hallway::test::dataset_path("intel"));
  CHECK(d.name == "intel");
  CHECK(d.log.scans.size() == 13631);
  CHECK(d.log.odoms.size() == 26915);
  CHECK(d.log.no_return_m == Approx(81.83).margin(1e-5));
  CHECK(d.log.no_return_readings == 68313);
  CHECK(d.relations.size() == 2984);
  REQUIRE(d.keyframes.size() == 910);
  // README's prose says scans 168 to 13581; the file's scan_index column (checked against the
  // stamps by the loader) says 169 to 13583.
  CHECK(d.keyframes.front().scan_index == 169);
  CHECK(d.keyframes.back().scan_index == 13583);
  // README's stamp span is the smallest to the largest stamp; the last line is not the latest.
  double min_stamp = d.log.scans.front().ipc_stamp_s, max_stamp = min_stamp;
  for (const auto& s : d.log.scans) {
    min_stamp = std::min(min_stamp, s.ipc_stamp_s);
    max_stamp = std::max(max_stamp, s.ipc_stamp_s);
  }
  CHECK(std::abs(d.log.scans.front().ipc_stamp_s - 976052857.337530) < 1e-6);
  CHECK(min_stamp == d.log.scans.front().ipc_stamp_s);
  CHECK(std::abs(max_stamp - 976055548.633890) < 1e-6);
  CHECK(std::abs(d.log.scans.back().ipc_stamp_s - 976055548.624744) < 1e-6);
  // README: 631 scans carry a stamp earlier than the scan before them (file order is kept).
  int inversions = 0;
  for (std::size_t i = 1; i < d.log.scans.size(); ++i) {
    inversions += d.log.scans[i].ipc_stamp_s < d.log.scans[i - 1].ipc_stamp_s;
  }
  CHECK(inversions == 631);
  CHECK(d.log.backward_stamps == 631);  // the reader's own count, reported by the replay
  CHECK(d.log.repeated_stamps == 0);
  int backwards = 0;
  for (const auto& r : d.relations) backwards += r.from_stamp_s > r.to_stamp_s;
  CHECK(backwards == 6);
}

// ---- Stamps written with fewer decimals (dataset.h) ----

namespace {

// `text` with the first `fields` fields of every data line rewritten with 5 decimals.
std::string rounded_to_5_decimals(const std::string& text, int fields) {
  std::istringstream in(text);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') {
      out += line + "\n";
      continue;
    }
    std::istringstream tokens(line);
    std::vector<std::string> t;
    for (std::string s; tokens >> s;) t.push_back(s);
    for (int i = 0; i < fields && i < int(t.size()); ++i) t[i] = fixed(std::stod(t[i]), 5);
    out += join(t) + "\n";
  }
  return out;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

TEST_CASE("a stamp matches the only scan within half a unit of its last written digit", "[dataset]") {
  TempDir dir("dataset_decimals");
  dir.write("toy.clf", flaser_line(180, {}, {0, 0, 0}, "976052857.337530") + "\n" +
                           flaser_line(180, {}, {1, 0, 0}, "976052857.337536") + "\n" +
                           flaser_line(180, {}, {2, 0, 0}, "976052858.000000") + "\n");
  dir.write("toy.keyframes.txt", "# h\n# h\n976052858.0 2 5 6 0.5 5 6 0.5\n");  // 1 decimal, exact
  const auto message_of = [&]() { return load_error_of(dir.path().string()); };
  // 5 decimals: ±5 µs; .337536 is 4 µs away, .337530 10 µs.
  dir.write("toy.relations", "976052857.33754 976052858.00000 1 0 0 0 0 0\n");
  const auto d = hallway::harness::load_dataset(dir.path().string());
  REQUIRE(d.relations.size() == 1);
  CHECK(d.relations[0].from_scan == 1);
  CHECK(d.relations[0].to_scan == 2);
  // 4 decimals: ±50 µs holds both scans of the close pair: two matches, exit 2 naming the line.
  dir.write("toy.relations", "976052857.3375 976052858.00000 1 0 0 0 0 0\n");
  CHECK(message_of() == dir.path().string() +
                            "/toy.relations:1: timestamp1 976052857.3375 matches 2 scans of the log within "
                            "5e-05 s; write more decimals");
  // 6 decimals: the stated 1 µs tolerance; 3 µs from either scan is none.
  dir.write("toy.relations", "976052857.337533 976052858.00000 1 0 0 0 0 0\n");
  CHECK_THAT(message_of(), Catch::Contains("timestamp1 976052857.337533 matches no scan of the log"));
}

TEST_CASE("ACES relations and keyframes rounded to 5 decimals resolve to the same scans", "[dataset][real]") {
  const std::string aces = hallway::test::dataset_path("aces");
  TempDir dir("dataset_aces_5_decimals");
  fs::create_symlink(fs::absolute(aces + "/aces.clf"), dir.path() / "aces.clf");
  const std::string relations = read_text(aces + "/aces.relations");
  const std::string keyframes = read_text(aces + "/aces.keyframes.txt");
  dir.write("aces.relations", rounded_to_5_decimals(relations, 2));
  dir.write("aces.keyframes.txt", rounded_to_5_decimals(keyframes, 1));
  REQUIRE(read_text(dir.path().string() + "/aces.relations") != relations);  // the copy did lose digits

  const auto original = hallway::harness::load_dataset(aces);
  const auto rounded = hallway::harness::load_dataset(dir.path().string());
  REQUIRE(rounded.relations.size() == original.relations.size());
  for (std::size_t i = 0; i < original.relations.size(); ++i) {
    INFO("relation " << i);
    CHECK(rounded.relations[i].from_scan == original.relations[i].from_scan);
    CHECK(rounded.relations[i].to_scan == original.relations[i].to_scan);
  }
  REQUIRE(rounded.keyframes.size() == original.keyframes.size());
  for (std::size_t i = 0; i < original.keyframes.size(); ++i)
    CHECK(rounded.keyframes[i].scan_index == original.keyframes[i].scan_index);
}

TEST_CASE("nan and inf in a log line are malformed: exit 2 naming file and line, or skipped with --skip-bad-lines",
          "[carmen]") {
  TempDir dir("nonfinite");
  const std::string good = flaser_line(180, {}, {0, 0, 0}, "976052857.337530");
  for (const std::string& bad : {flaser_line(180, {}, {0, 0, 0}, "nan"), flaser_line(180, {}, {0, 0, 0}, "inf")}) {
    dir.write("toy.clf", good + "\n" + bad + "\n");
    try {
      hallway::harness::read_carmen_log(dir.path().string() + "/toy.clf");
      FAIL("no error");
    } catch (const LogError& e) {
      INFO(e.what());
      CHECK(std::string(e.what()).find("toy.clf:2") != std::string::npos);
      CHECK(std::string(e.what()).find("not finite") != std::string::npos);
    }
    CarmenReaderConfig skip;
    skip.skip_bad_lines = true;
    const CarmenLog log = hallway::harness::read_carmen_log(dir.path().string() + "/toy.clf", skip);
    CHECK(log.scans.size() == 1);
    CHECK(log.skipped_lines == 1);
  }
}

TEST_CASE("a nan or inf pose in a keyframes file is exit 2 naming file, line and field", "[dataset]") {
  TempDir dir("nonfinite_keyframes");
  dir.write("toy.clf", flaser_line(180, {}, {0, 0, 0}, "976052857.337530") + "\n" +
                           flaser_line(180, {}, {1, 0, 0}, "976052858.000000") + "\n");
  dir.write("toy.relations", "976052857.337530 976052858.000000 1 0 0 0 0 0\n");
  for (const char* bad : {"nan", "inf"}) {
    dir.write("toy.keyframes.txt", std::string("# h\n# h\n976052858.0 1 ") + bad + " 6 0.5 5 6 0.5\n");
    const std::string message = load_error_of(dir.path().string());
    INFO(message);
    CHECK(message.find("toy.keyframes.txt:3") != std::string::npos);
    CHECK(message.find("not finite") != std::string::npos);
  }
}

TEST_CASE("keyframes out of log order are refused naming the line, a log with no scan is named itself", "[dataset]") {
  TempDir dir("keyframe_order");
  dir.write("toy.clf", flaser_line(180, {}, {0, 0, 0}, "976052857.000000") + "\n" +
                           flaser_line(180, {}, {1, 0, 0}, "976052858.000000") + "\n" +
                           flaser_line(180, {}, {2, 0, 0}, "976052859.000000") + "\n");
  dir.write("toy.relations", "976052857.000000 976052858.000000 1 0 0 0 0 0\n");
  dir.write("toy.keyframes.txt", "976052857.0 0 0 0 0 0 0 0\n976052859.0 2 2 0 0 2 0 0\n976052858.0 1 1 0 0 1 0 0\n");
  std::string message = load_error_of(dir.path().string());
  INFO(message);
  CHECK(message.find("toy.keyframes.txt:3") != std::string::npos);
  CHECK(message.find("does not increase") != std::string::npos);
  // The same keyframe twice is refused the same way.
  dir.write("toy.keyframes.txt", "976052857.0 0 0 0 0 0 0 0\n976052857.0 0 0 0 0 0 0 0\n");
  CHECK(load_error_of(dir.path().string()).find("toy.keyframes.txt:2") != std::string::npos);
  // A .clf of binary garbage is reported against the log, not against the relations.
  dir.write("toy.clf", std::string("\x01\x02\xff\xfe garbage \x7f\n", 15));
  message = load_error_of(dir.path().string());
  CHECK(message.find("toy.clf") != std::string::npos);
  CHECK(message.find("toy.relations") == std::string::npos);
}

TEST_CASE("0- and 1-beam FLASER lines, ROBOTLASER1 without readings and negative readings are malformed lines",
          "[carmen][robust]") {
  auto message_of = [](const std::string& text) -> std::string {
    try {
      hallway::harness::parse_carmen_log(text, "s.clf");
    } catch (const LogError& e) {
      return e.what();
    }
    return "";
  };
  for (int n : {0, 1}) {
    const std::string m = message_of(flaser_line(n, {}, {}, "976052857.337530") + "\n");
    INFO(m);
    CHECK(m.find("s.clf:1") != std::string::npos);
    CHECK(m.find("at least 2 beams") != std::string::npos);
  }
  CHECK(message_of(flaser_line(2, {}, {}, "976052857.337530") + "\n").empty());
  std::string negative = flaser_line(180, {}, {}, "976052857.337530");
  negative.replace(negative.find(" 0.50 "), 6, " -0.50 ");
  CHECK(message_of(negative + "\n").find("reading 1 is negative") != std::string::npos);
  const std::string robotlaser =
      "ROBOTLASER1 0 -1.5708 3.14159 0.0174533 50 0.01 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 976052857.3 h 0\n";
  CHECK(message_of(robotlaser).find("num_readings 0") != std::string::npos);
}

TEST_CASE("a keyframe beyond ±10000 m and a log without a single return are refused by name", "[dataset]") {
  TempDir dir("far_keyframe");
  dir.write("toy.clf", flaser_line(180, {}, {0, 0, 0}, "976052857.000000") + "\n" +
                           flaser_line(180, {}, {1, 0, 0}, "976052858.000000") + "\n");
  dir.write("toy.relations", "976052857.000000 976052858.000000 1 0 0 0 0 0\n");
  dir.write("toy.keyframes.txt", "976052857.0 0 0 0 0 0 0 0\n976052858.0 1 1000000 0 0 1 0 0\n");
  std::string message = load_error_of(dir.path().string());
  INFO(message);
  CHECK(message.find("toy.keyframes.txt:2") != std::string::npos);
  CHECK(message.find("10000 m") != std::string::npos);
  // Every reading 0: nothing to match.
  auto zeros = [](const std::string& odom_x, const std::string& stamp) {
    std::string line = "FLASER 180";
    for (int i = 0; i < 180; ++i) line += " 0.00";
    return line + " 0 0 0 " + odom_x + " 0 0 " + stamp + " bag 0";
  };
  const std::string zeros1 = zeros("0", "976052857.000000"), zeros2 = zeros("1", "976052858.000000");
  dir.write("toy.clf", zeros1 + "\n" + zeros2 + "\n");
  dir.write("toy.keyframes.txt", "976052857.0 0 0 0 0 0 0 0\n976052858.0 1 1 0 0 1 0 0\n");
  message = load_error_of(dir.path().string());
  CHECK(message.find("toy.clf") != std::string::npos);
  CHECK(message.find("no reading in the file is a return") != std::string::npos);
}

TEST_CASE("scans stamped backward or repeated are counted, kept in file order (issue 12, item 7)", "[logs]") {
  std::string text;
  for (const char* stamp : {"1.0", "2.0", "1.5", "1.5", "3.0"})
    text += std::string("FLASER 3 1.0 1.1 1.2 0 0 0 0 0 0 ") + stamp + " host " + stamp + "\n";
  const CarmenLog log = hallway::harness::parse_carmen_log(text, "stamps.clf");
  REQUIRE(log.scans.size() == 5);
  CHECK(log.backward_stamps == 1);  // 2.0 -> 1.5
  CHECK(log.repeated_stamps == 1);  // 1.5 -> 1.5
  CHECK(log.scans[2].ipc_stamp_s == 1.5);
  CHECK(log.scans[4].ipc_stamp_s == 3.0);
}
