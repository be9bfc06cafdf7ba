// CARMEN logs (harness/formats/carmen_log.h): the reader takes every field of FLASER, ODOM,
// ROBOTLASER1 and RAWLASER lines with CARMEN's beam geometry, skips what is not a reading, refuses a
// malformed line naming file, line and problem (or skips and counts it), and reads back exactly what
// the writer wrote. The dataset folder is test_dataset.cpp, the injected faults test_log_faults.cpp.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "carmen_lines.h"
#include "harness/formats/carmen_log.h"
#include "localizer/pose2.h"
#include "test_support.h"

namespace {

using hallway::harness::CarmenLog;
using hallway::harness::CarmenMessage;
using hallway::harness::CarmenReaderConfig;
using hallway::harness::CarmenRecord;
using hallway::harness::LogError;
using hallway::localizer::deg_to_rad;
using hallway::localizer::kPi;
using hallway::localizer::LaserScan;
using hallway::localizer::Pose2;
using hallway::localizer::wrap_angle;
using hallway::test::flaser_line;
using hallway::test::pose_near;
using hallway::test::TempDir;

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
  // Finite but far: 1e300 odometry overflowed the cell indices downstream.
  CHECK(message_of("ODOM 1e300 2 0 0 0 0 1 bag 0") == "x.clf:1: ODOM tokens 2-3: a position beyond ±1e6 m");
  CHECK(message_of("ODOM 1 2 1e300 0 0 0 1 bag 0") == "x.clf:1: ODOM token 4: a heading beyond ±1e4 rad");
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
    CHECK(std::string(e.what()) == path + ": does not exist");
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
        "ODOM 0.000000000 0.250000000 1.000000000 0.000000 0.000000 0.000000 70.100000 hallway 70.100000\n"
        "ROBOTLASER1 0 -0.500000000 0.500000000 0.250000000 20.000 0 0 3 1.000 2.500 20.000 0 "
        "1.000000000 -2.000000000 0.500000000 1.000000000 -2.000000000 0.500000000 0.000000 0.000000 0.000000 "
        "0.000000 0.000000 70.289900 hallway 70.289900\n");
  // Poses with 9 decimals: a θ of 6 decimals moved metricEvaluator's rotation figures in the last
  // digit from metrics.json's.
  std::string fine;
  hallway::harness::write_carmen_odom_line(fine, {0.123456789, 0.0, 1.000000123}, 1.0);
  CHECK_THAT(fine, Catch::StartsWith("ODOM 0.123456789 0.000000000 1.000000123 "));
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

TEST_CASE("scans stamped backward or repeated are counted, kept in file order", "[logs]") {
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
