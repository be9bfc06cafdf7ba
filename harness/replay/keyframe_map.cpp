#include "harness/replay/keyframe_map.h"

namespace hallway::harness {

KeyframeSplit split_keyframes(const std::vector<Keyframe>& keyframes) {
  KeyframeSplit split;
  for (std::size_t k = 0; k < keyframes.size(); ++k) {
    if (k % 2 == 0) {
      split.map.push_back(keyframes[k]);
    } else {
      split.held_out.push_back(keyframes[k]);
      split.held_out_numbers.push_back(k);
    }
  }
  return split;
}

localizer::OccupancyGrid keyframe_map(const CarmenLog& log, const std::vector<Keyframe>& keyframes,
                                      const KeyframeMapConfig& config) {
  std::vector<localizer::ScanAtPose> scans;
  for (const Keyframe& k : keyframes) scans.push_back({&log.scans.at(k.scan_index).scan, k.pose});
  return localizer::build_from_scans(scans, config.resolution_m, config.log_odds, config.margin_m);
}

}  // namespace hallway::harness
