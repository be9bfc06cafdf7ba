#include "harness/replay/keyframe_map.h"

namespace hallway::harness {

localizer::OccupancyGrid keyframe_map(const CarmenLog& log, const std::vector<Keyframe>& keyframes,
                                      const KeyframeMapConfig& config) {
  std::vector<mapping::ScanAtPose> scans;
  for (const Keyframe& k : keyframes) scans.push_back({&log.scans.at(k.scan_index).scan, k.pose});
  return mapping::build_from_scans(scans, config.resolution_m, config.log_odds, config.margin_m);
}

}  // namespace hallway::harness
