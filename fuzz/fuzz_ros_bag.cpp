// Fuzz target: a ROS 1 bag, read as `hallway replay --bag` reads it (harness::read_ros_bag), with
// the odometry from its Odometry topic and, when that rejects it, from /tf (the --odom-frame mode),
// so both paths of the reader run. rosbag opens a bag by name only, so each input is written to one
// file of the work folder: the one target that pays a file per input. Rejections are LogErrors
// naming that file (the reader turns rosbag's own exceptions into them).
#include <dlfcn.h>

#include <filesystem>
#include <string>
#include <string_view>

#include "fuzz/fuzz_support.h"
#include "harness/formats/ros_bag.h"

namespace fs = std::filesystem;
using namespace hallway;

// rosbag::Bag's constructor loads its encryptor plugin through pluginlib, which dlopens the plugin
// library and dlcloses it when the Bag goes: mapping and relocating it took most of this target's
// time. Held open once here (RTLD_NODELETE), those calls only count references. The path is
// Debian's (librosbag-storage4d); elsewhere the handle is null and the target is only slower.
static void* const kEncryptorPlugins =
    dlopen("/usr/lib/x86_64-linux-gnu/ros/librosbag_default_encryption_plugins.so", RTLD_NOW | RTLD_NODELETE);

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
