#include "harness/replay/keyframe_map.h"

#include <stdexcept>

#include "sim/world_limits.h"

namespace hallway::harness {

localizer::OccupancyGrid keyframe_map(const CarmenLog& log, const std::vector<Keyframe>& keyframes,
                                      const KeyframeMapConfig& config, const std::string& keyframes_file) {
  std::vector<mapping::ScanAtPose> scans;
  for (const Keyframe& k : keyframes) scans.push_back({&log.scans.at(k.scan_index).scan, k.pose});
  try {
    return mapping::build_from_scans(scans, config.resolution_m, config.log_odds, config.margin_m, sim::kMaxMapCells);
  } catch (const std::length_error& e) {
    throw LogError(keyframes_file + ": the map keyframes' " + e.what() + " (a keyframe far from the others?)");
  }
}

}  // namespace hallway::harness
