// A bag's records checked before rosbag reads them (harness/formats/ros_bag_records.h): chunks of
// every compression rosbag writes pass; lengths and positions that lie are refused naming the byte,
// where rosbag would read past a buffer (the fuzz finding in fuzz/regressions/ros_bag/).
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_msgs/TFMessage.h>

#include <catch2/catch.hpp>
#include <cstdint>
#include <cstring>
#include <string>

#include "harness/formats/carmen_log.h"
#include "harness/formats/ros_bag.h"
#include "test_support.h"

namespace {

using hallway::harness::read_ros_bag;
using hallway::test::TempDir;

// Odometry at t = 1..4 and a 5-beam scan at t = 1.5, 2.5, 3.5, the laser mounted on base_link.
std::string write_bag(const std::string& path, rosbag::compression::CompressionType compression) {
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  bag.setCompression(compression);
  tf2_msgs::TFMessage mount;
  mount.transforms.resize(1);
  mount.transforms[0].header.frame_id = "base_link";
  mount.transforms[0].child_frame_id = "laser";
  mount.transforms[0].transform.rotation.w = 1.0;
  bag.write("/tf_static", ros::Time(1.0), mount);
  for (int k = 1; k <= 4; ++k) {
    nav_msgs::Odometry o;
    o.header.stamp = ros::Time(double(k));
    o.header.frame_id = "odom";
    o.child_frame_id = "base_link";
    o.pose.pose.position.x = 0.1 * k;
    o.pose.pose.orientation.w = 1.0;
    bag.write("/odom", o.header.stamp, o);
  }
  for (const double t : {1.5, 2.5, 3.5}) {
    sensor_msgs::LaserScan s;
    s.header.stamp = ros::Time(t);
    s.header.frame_id = "laser";
    s.angle_min = -1.0f;
    s.angle_increment = 0.5f;
    s.range_min = 0.1f;
    s.range_max = 30.0f;
    s.ranges.assign(5, float(t));
    bag.write("/scan", s.header.stamp, s);
  }
  bag.close();
  return path;
}

// The file with the 4 bytes after the first occurrence of `after` (a field's name and '=', or,
// with before = true, the 4 bytes before it: the field's length) set to value.
void patch_u32(const std::string& path, const std::string& after, std::uint32_t value, bool before = false) {
  std::string bytes = hallway::test::read_file(path);
  const std::size_t at = bytes.find(after);
  REQUIRE(at != std::string::npos);
  std::memcpy(&bytes[before ? at - 4 : at + after.size()], &value, 4);
  hallway::test::write_file(path, bytes);
}

}  // namespace

TEST_CASE("a bag's chunks of every compression rosbag writes pass the record check", "[bag]") {
  const TempDir dir("bag_records_compression");
  const auto none = read_ros_bag(write_bag(dir.file("none.bag"), rosbag::compression::Uncompressed));
  for (const auto c : {rosbag::compression::BZ2, rosbag::compression::LZ4}) {
    const auto log = read_ros_bag(write_bag(dir.file("c.bag"), c));
    REQUIRE(log.scans.size() == 3);
    REQUIRE(none.scans.size() == 3);
    for (std::size_t i = 0; i < 3; ++i) CHECK(log.scans[i].scan.ranges_m == none.scans[i].scan.ranges_m);
    CHECK(log.odoms.size() == none.odoms.size());
  }
}

TEST_CASE("a bag whose lengths or positions lie is refused at the byte, before rosbag reads it", "[bag]") {
  const TempDir dir("bag_records_lies");
  const auto refused = [&](const std::string& path, const std::string& says) {
    INFO(says);
    CHECK_THROWS_WITH(read_ros_bag(path),
                      Catch::Contains(path + ": not a readable ROS 1 bag: byte ") && Catch::Contains(says));
  };
  // A header field longer than its header: ros::Header::parse would copy the bytes after it.
  const std::string field = write_bag(dir.file("field.bag"), rosbag::compression::Uncompressed);
  patch_u32(field, "topic=/scan", 0x00ffffff, true);
  refused(field, "runs past its header");
  // The index where no record starts.
  const std::string index = write_bag(dir.file("index.bag"), rosbag::compression::Uncompressed);
  std::string bytes = hallway::test::read_file(index);
  const std::size_t at = bytes.find("index_pos=") + 10;
  std::uint64_t pos = 0;
  std::memcpy(&pos, &bytes[at], 8);
  pos += 3;
  std::memcpy(&bytes[at], &pos, 8);
  hallway::test::write_file(index, bytes);
  refused(index, "index_pos " + std::to_string(pos) + " is not the start of a record");
  // A chunk whose stated size is not what it holds.
  const std::string size = write_bag(dir.file("size.bag"), rosbag::compression::Uncompressed);
  patch_u32(size, "size=", 7);
  refused(size, "the chunk holds");
  // A truncated bag: its last record runs past the file.
  const std::string cut = write_bag(dir.file("cut.bag"), rosbag::compression::Uncompressed);
  bytes = hallway::test::read_file(cut);
  hallway::test::write_file(cut, bytes.substr(0, bytes.size() - 5));
  refused(cut, "runs past its container");
  hallway::test::write_file(cut, "#ROSBAG V1.2\n");
  refused(cut, "does not start with \"#ROSBAG V2.0\"");
}
