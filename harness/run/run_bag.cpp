#include "harness/run/run_bag.h"

namespace hallway::harness {

void write_bag_mount(BagWriter& bag, double stamp_s, const localizer::Pose2& T_base_laser) {
  bag.static_transform(stamp_s, kBagBaseFrame, kBagLaserFrame, T_base_laser);
}

void write_bag_scan(BagWriter& bag, const localizer::LaserScan& scan) { bag.scan("/scan", scan, kBagLaserFrame); }

void write_bag_odometry(BagWriter& bag, double stamp_s, const localizer::Pose2& odom, double tv_mps, double rv_radps) {
  bag.odometry("/odom", stamp_s, odom, kBagOdomFrame, kBagBaseFrame, tv_mps, rv_radps);
}

void write_bag_estimates(BagWriter& bag, const RunRecord& run, const std::vector<localizer::Pose2>& dead_reckoning) {
  const auto track = [&](const std::string& topic, const std::vector<localizer::Pose2>& poses) {
    for (std::size_t i = 0; i < poses.size() && i < run.stamps_s.size(); ++i)
      bag.pose(topic, run.stamps_s[i], poses[i], kBagMapFrame);
  };
  if (!run.truth.empty()) track("/ground_truth", run.truth);
  track("/estimate/odometry", dead_reckoning);
  for (const VariantTrack& t : run.variants) {
    if (t.name == "odometry") continue;
    std::vector<localizer::Pose2> poses;
    for (const ScanRecord& s : t.scans) poses.push_back(s.estimate.pose);
    track("/estimate/" + t.name, poses);
  }
}

}  // namespace hallway::harness
