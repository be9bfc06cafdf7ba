// Fuzz target: a ROS 1 bag, read as `hallway replay --bag` reads it (harness::read_ros_bag), with
// the odometry from its Odometry topic and, when that rejects it, from /tf (the --odom-frame mode),
// so both paths of the reader run. rosbag opens a bag by name only, so each input is written to one
// file of the work folder: the one target that pays a file per input. Rejections are LogErrors
// naming that file (the reader turns rosbag's own exceptions into them).
#include <filesystem>
#include <string>
#include <string_view>

#include "fuzz/fuzz_support.h"
#include "harness/formats/ros_bag.h"

namespace fs = std::filesystem;
using namespace hallway;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string bag = (fuzz::work_dir().path() / "fuzz.bag").string();
  fuzz::write_bytes(bag, std::string_view(reinterpret_cast<const char*>(data), size));
  bool topic_ok = true;
  fuzz::run_one([&] {
    topic_ok = false;
    harness::read_ros_bag(bag);
    topic_ok = true;
  });
  if (topic_ok) return 0;
  harness::BagReaderConfig tf;
  tf.odom_frame = "odom";
  return fuzz::run_one([&] { harness::read_ros_bag(bag, tf); });
}
