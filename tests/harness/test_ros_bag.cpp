// ROS 1 bags (harness/formats/ros_bag.h): the shared ACES and Intel bags read as the recordings
// of their .clf files; bags written here with rosbag's own writer pin down the interpolated
// odometry, the /tf mode, the /tf_static mount chain, and every refusal (naming bag, topic, message).
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_msgs/TFMessage.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "cli_support.h"
#include "harness/formats/carmen_log.h"
#include "harness/formats/ros_bag.h"
#include "localizer/pose2.h"
#include "test_support.h"

namespace {

using hallway::harness::BagReaderConfig;
using hallway::harness::CarmenLog;
using hallway::harness::LogError;
using hallway::harness::read_ros_bag;
using hallway::localizer::Pose2;
using hallway::test::pose_near;
using hallway::test::TempDir;

geometry_msgs::Quaternion yaw_rotation(double yaw, double roll = 0.0) {
  geometry_msgs::Quaternion q;
  q.x = std::sin(roll / 2) * std::cos(yaw / 2);
  q.y = std::sin(roll / 2) * std::sin(yaw / 2);
  q.z = std::cos(roll / 2) * std::sin(yaw / 2);
  q.w = std::cos(roll / 2) * std::cos(yaw / 2);
  return q;
}

sensor_msgs::LaserScan scan_at(double t, std::size_t beams = 5, const std::string& frame = "laser") {
  sensor_msgs::LaserScan s;
  s.header.stamp = ros::Time(t);
  s.header.frame_id = frame;
  s.angle_min = -1.0f;
  s.angle_increment = 0.5f;
  s.range_min = 0.1f;
  s.range_max = 30.0f;
  s.ranges.assign(beams, 2.0f);
  return s;
}

nav_msgs::Odometry odom_at(double t, const Pose2& p) {
  nav_msgs::Odometry o;
  o.header.stamp = ros::Time(t);
  o.header.frame_id = "odom";
  o.child_frame_id = "base_footprint";
  o.pose.pose.position.x = p.x;
  o.pose.pose.position.y = p.y;
  o.pose.pose.orientation = yaw_rotation(p.theta);
  return o;
}

geometry_msgs::TransformStamped transform(const std::string& parent, const std::string& child, const Pose2& p,
                                          double t = 0.0, double roll = 0.0) {
  geometry_msgs::TransformStamped tf;
  tf.header.stamp = ros::Time(t);
  tf.header.frame_id = parent;
  tf.child_frame_id = child;
  tf.transform.translation.x = p.x;
  tf.transform.translation.y = p.y;
  tf.transform.rotation = yaw_rotation(p.theta, roll);
  return tf;
}

void write_static(rosbag::Bag& bag, const std::vector<geometry_msgs::TransformStamped>& transforms) {
  tf2_msgs::TFMessage m;
  m.transforms = transforms;
  bag.write("/tf_static", ros::Time(1.0), m);
}

// A bag of odometry at t = 1, 2, 3 (x = 0, 1, 3; heading 0, 0.5, 0.5 rad) and scans at t = 0.5, 1.5,
// 2.25 and 4, the laser mounted through base_footprint -> mount -> laser.
std::string small_bag(const TempDir& dir, double roll = 0.0) {
  const std::string path = (dir.path() / "small.bag").string();
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  write_static(bag, {transform("base_footprint", "mount", {0.2, 0.0, 0.0}),
                     transform("mount", "laser", {0.0, 0.1, M_PI / 2}, 0.0, roll)});
  const std::vector<std::pair<double, Pose2>> odom{{1.0, {0, 0, 0}}, {2.0, {1, 0, 0.5}}, {3.0, {3, 0, 0.5}}};
  for (const auto& [t, p] : odom) bag.write("/odom", ros::Time(t), odom_at(t, p));
  for (const double t : {0.5, 1.5, 2.25, 4.0}) bag.write("/scan", ros::Time(t), scan_at(t));
  return path;
}

}  // namespace

TEST_CASE("the ACES bag reads as the recording of aces.clf: same scans, stamps, readings", "[real][bag]") {
  const CarmenLog bag = read_ros_bag(hallway::test::dataset_path("bags/aces.orig.bag"));
  const CarmenLog clf = hallway::harness::read_carmen_log(hallway::test::dataset_path("aces/aces.clf"));
  REQUIRE(bag.scans.size() == 7374);
  REQUIRE(clf.scans.size() == bag.scans.size());
  CHECK(bag.odoms.size() == 7375);
  std::size_t same_odom = 0, near_odom = 0;
  for (std::size_t i = 0; i < bag.scans.size(); ++i) {
    const auto& b = bag.scans[i];
    const auto& c = clf.scans[i];
    REQUIRE(b.ipc_stamp_s == Approx(c.ipc_stamp_s).margin(1e-6));  // ns in the bag, µs in the .clf
    REQUIRE(b.scan.ranges_m == c.scan.ranges_m);
    same_odom += b.has_odom && hallway::localizer::within(b.odom, c.odom, 1e-6, 1e-5) ? 1 : 0;
    near_odom += b.has_odom && hallway::localizer::within(b.odom, c.odom, 0.05, 0.05) ? 1 : 0;
    CHECK_THAT(b.scan.T_base_laser, pose_near(Pose2{}, 0.0, 0.0));
  }
  // The bag's geometry as it states it: 180 beams over 180 deg (π/179 apart), where CARMEN's
  // FLASER convention puts them 1 deg apart; a no-return at the stated range_max of 50 m.
  CHECK(bag.scans[0].scan.angle_increment_rad == Approx(M_PI / 179).epsilon(1e-6));
  CHECK(clf.scans[0].scan.angle_increment_rad == Approx(M_PI / 180).epsilon(1e-12));
  CHECK(bag.scans[0].scan.range_max_m == 50.0);
  CHECK(bag.scans[0].scan.range_min_m == Approx(0.3));
  // The latest odometry at or before each scan's stamp is the .clf's FLASER odometry at 98 % of the
  // scans (measured 7215 of 7374, 7248 within 5 cm and 0.05 rad): the .clf's odometry was taken by
  // CARMEN from the same ODOM stream, at 159 scans from a reading the bag stamps after the scan.
  CHECK(same_odom > 7100);
  CHECK(near_odom > 7200);
  CHECK(bag.backward_stamps == 0);
}

TEST_CASE("the Intel bag is in the order of its stamps, its .clf in the order it was logged", "[real][bag]") {
  const CarmenLog bag = read_ros_bag(hallway::test::dataset_path("bags/intel.orig.bag"));
  const CarmenLog clf = hallway::harness::read_carmen_log(hallway::test::dataset_path("intel/intel.clf"));
  REQUIRE(bag.scans.size() == clf.scans.size());
  CHECK(clf.backward_stamps == 631);
  CHECK(bag.backward_stamps < 10);  // rosbag's View orders by receipt time, which these bags set to the stamp
  std::vector<double> a, b;
  for (const auto& s : bag.scans) a.push_back(s.ipc_stamp_s);
  for (const auto& s : clf.scans) b.push_back(s.ipc_stamp_s);
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  for (std::size_t i = 0; i < a.size(); ++i) REQUIRE(a[i] == Approx(b[i]).margin(1e-6));
}

TEST_CASE("a bag's odometry is the latest reading or interpolated at each scan, its mount from /tf_static", "[bag]") {
  const TempDir dir("bag_small");
  const CarmenLog latest = read_ros_bag(small_bag(dir));
  REQUIRE(latest.scans.size() == 4);
  CHECK_FALSE(latest.scans[0].has_odom);
  CHECK_THAT(latest.scans[1].odom, pose_near(Pose2{0.0, 0.0, 0.0}, 1e-9, 1e-9));
  CHECK_THAT(latest.scans[2].odom, pose_near(Pose2{1.0, 0.0, 0.5}, 1e-9, 1e-9));
  CHECK_THAT(latest.scans[3].odom, pose_near(Pose2{3.0, 0.0, 0.5}, 1e-9, 1e-9));
  BagReaderConfig interpolate;
  interpolate.odometry_sample = hallway::harness::OdometrySample::kInterpolate;
  const CarmenLog log = read_ros_bag(small_bag(dir), interpolate);
  REQUIRE(log.scans.size() == 4);
  CHECK(log.odoms.size() == 3);
  CHECK_FALSE(log.scans[0].has_odom);  // before the first reading
  REQUIRE(log.scans[1].has_odom);
  CHECK_THAT(log.scans[1].odom, pose_near(Pose2{0.5, 0.0, 0.25}, 1e-9, 1e-9));
  CHECK_THAT(log.scans[2].odom, pose_near(Pose2{1.5, 0.0, 0.5}, 1e-9, 1e-9));
  CHECK_THAT(log.scans[3].odom, pose_near(Pose2{3.0, 0.0, 0.5}, 1e-9, 1e-9));  // after the last: held
  CHECK_THAT(log.scans[1].scan.T_base_laser, pose_near(Pose2{0.2, 0.1, M_PI / 2}, 1e-6, 1e-6));
  const auto& s = log.scans[1].scan;
  CHECK(s.stamp_s == Approx(1.5));
  CHECK(s.angle_min_rad == Approx(-1.0));
  CHECK(s.angle_increment_rad == Approx(0.5));
  CHECK(s.range_min_m == Approx(0.1));
  CHECK(s.range_max_m == Approx(30.0));
  CHECK(log.records.size() == 7);
}

TEST_CASE("a bag's odometry can come from /tf, odom frame to base frame", "[bag]") {
  const TempDir dir("bag_tf");
  const std::string path = (dir.path() / "tf.bag").string();
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    write_static(bag, {transform("base_link", "laser", {0.1, 0.0, 0.0})});
    for (const double t : {1.0, 2.0}) {
      tf2_msgs::TFMessage m;
      m.transforms = {transform("odom", "base_link", {t, 2.0 * t, 0.0}, t), transform("map", "odom", {9, 9, 0}, t)};
      bag.write("/tf", ros::Time(t), m);
    }
    bag.write("/scan", ros::Time(1.5), scan_at(1.5));
  }
  BagReaderConfig config;
  config.odom_frame = "odom";
  const CarmenLog log = read_ros_bag(path, config);
  REQUIRE(log.scans.size() == 1);
  CHECK(log.odoms.size() == 2);
  CHECK_THAT(log.scans[0].odom, pose_near(Pose2{1.0, 2.0, 0.0}, 1e-9, 1e-9));  // the latest, at t = 1
  CHECK_THAT(log.scans[0].scan.T_base_laser, pose_near(Pose2{0.1, 0.0, 0.0}, 1e-9, 1e-9));
  config.base_frame = "base_footprint";
  CHECK_THROWS_WITH(read_ros_bag(path, config), Catch::Contains("no transform odom -> base_footprint on /tf"));
}

TEST_CASE("a bag that cannot be replayed is refused, naming the bag, the topic and the message", "[bag]") {
  const TempDir dir("bag_bad");
  const std::string text = (dir.path() / "text.bag").string();
  hallway::test::write_file(text, "PARAM robot_x 0\n");
  CHECK_THROWS_WITH(read_ros_bag(text), Catch::Contains(text + ": not a readable ROS 1 bag"));
  CHECK_THROWS_WITH(read_ros_bag((dir.path() / "missing.bag").string()), Catch::Contains("not a readable ROS 1 bag"));

  const std::string good = small_bag(dir);
  BagReaderConfig other;
  other.scan_topic = "/base_scan";
  CHECK_THROWS_WITH(read_ros_bag(good, other), Catch::Contains("/base_scan: no sensor_msgs/LaserScan message") &&
                                                   Catch::Contains("/scan (sensor_msgs/LaserScan)") &&
                                                   Catch::Contains("/odom (nav_msgs/Odometry)"));
  other.scan_topic = "/odom";
  CHECK_THROWS_WITH(read_ros_bag(good, other),
                    Catch::Contains("/odom: is nav_msgs/Odometry, expected sensor_msgs/LaserScan"));
  other = {};
  other.base_frame = "chassis";
  CHECK_THROWS_WITH(read_ros_bag(good, other),
                    Catch::Contains("no chain of static transforms from chassis to the scans' frame 'laser'") &&
                        Catch::Contains("mount->laser"));
  CHECK_THROWS_WITH(read_ros_bag(small_bag(dir, M_PI)), Catch::Contains("tilts the scan plane"));

  const auto one_scan_bag = [&](const sensor_msgs::LaserScan& scan, const Pose2& odom) {
    const std::string path = (dir.path() / "one.bag").string();
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    bag.write("/odom", ros::Time(1.0), odom_at(1.0, odom));
    bag.write("/scan", ros::Time(1.0), scan);
    bag.close();
    return path;
  };
  sensor_msgs::LaserScan scan = scan_at(1.0, 5, "base_footprint");  // the base frame itself: no mount needed
  CHECK(read_ros_bag(one_scan_bag(scan, {})).scans.size() == 1);
  CHECK_THROWS_WITH(read_ros_bag(one_scan_bag(scan, {2e6, 0, 0})),
                    Catch::Contains("/odom message 1: a position beyond ±1e6 m"));
  CHECK_THROWS_WITH(read_ros_bag(one_scan_bag(scan, {NAN, 0, 0})),
                    Catch::Contains("/odom message 1: a pose that is not finite"));
  scan.angle_increment = 0.0f;
  CHECK_THROWS_WITH(read_ros_bag(one_scan_bag(scan, {})), Catch::Contains("/scan message 1: angle_increment 0"));
  scan = scan_at(1.0, 0, "base_footprint");
  CHECK_THROWS_WITH(read_ros_bag(one_scan_bag(scan, {})), Catch::Contains("/scan message 1: no readings"));
  scan = scan_at(1.0, 5, "base_footprint");
  scan.range_max = NAN;
  CHECK_THROWS_WITH(read_ros_bag(one_scan_bag(scan, {})), Catch::Contains("need 0 <= range_min < range_max"));
}

TEST_CASE("a bag whose length fields lie is refused before anything that size is allocated", "[bag]") {
  const TempDir dir("bag_lies");
  const std::string path = (dir.path() / "lie.bag").string();
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    bag.write("/odom", ros::Time(1.0), odom_at(1.0, {}));
    sensor_msgs::LaserScan scan = scan_at(1.0, 3, "base_footprint");
    scan.ranges = {7.25f, 7.5f, 7.75f};
    bag.write("/scan", ros::Time(1.0), scan);
  }
  std::string bytes = hallway::test::read_file(path);
  // The serialized `ranges`: its length 3, then the three floats.
  std::string ranges(16, '\0');
  const std::uint32_t three = 3;
  const float values[3] = {7.25f, 7.5f, 7.75f};
  std::memcpy(ranges.data(), &three, 4);
  std::memcpy(ranges.data() + 4, values, 12);
  const std::size_t at = bytes.find(ranges);
  REQUIRE(at != std::string::npos);
  const std::uint32_t huge = 0x3fffffff;  // 4 GB of floats: rosbag alone allocated them (4.3 GB resident)
  std::memcpy(bytes.data() + at, &huge, 4);
  hallway::test::write_file(path, bytes);
  CHECK_THROWS_WITH(read_ros_bag(path), Catch::Contains("/scan message 1: a length field asks for more bytes"));
}

TEST_CASE("replay --bag: its options need --bag, one dataset folder, one odometry source", "[bag]") {
  const std::string aces = hallway::test::dataset_path("aces");
  const std::string bag = hallway::test::dataset_path("bags/aces.orig.bag");
  auto [code, err] = hallway::test::cli({"replay", aces, "--scan-topic", "/scan"});
  CHECK(code == 2);
  CHECK(err.find("--scan-topic is an option of --bag") != std::string::npos);
  std::tie(code, err) = hallway::test::cli({"replay", aces, hallway::test::dataset_path("intel"), "--bag", bag});
  CHECK(code == 2);
  CHECK(err.find("--bag: give exactly one DATASET_DIR") != std::string::npos);
  std::tie(code, err) =
      hallway::test::cli({"replay", aces, "--bag", bag, "--odom-topic", "/odom", "--odom-frame", "odom"});
  CHECK(code == 2);
  CHECK(err.find("give one") != std::string::npos);
  std::tie(code, err) = hallway::test::cli({"replay", aces, "--bag", bag, "--skip-bad-lines"});
  CHECK(code == 2);
  std::tie(code, err) = hallway::test::cli({"replay", aces, "--bag", aces + "/aces.clf"});
  CHECK(code == 2);
  CHECK(err.find("aces.clf: not a readable ROS 1 bag") != std::string::npos);
}
