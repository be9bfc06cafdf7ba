// What a replay without a reference can say about accuracy: how far the variants' tracks are apart.
// Two localizers that agree to a centimetre over a log are not proof that either is right (both
// can follow the same wrong odometry), but two that disagree by a metre show that one is wrong, and
// where (per_scan.csv). Reported by every replay (metrics.json `variants.<v>.agreement`), the only
// accuracy figure of a replay with --map and no reference.
#pragma once

#include <cstddef>
#include <map>
#include <string>

#include "harness/run/run_record.h"

namespace hallway::harness {

// Two variants' estimates compared at the scans where both hold a pose: neither is lost, and,
// without a start pose, both have had their first fix (metrics.h first_scored_scan).
struct TrackAgreement {
  std::size_t scans = 0;
  double rms_translation_m = 0.0;
  double max_translation_m = 0.0;
  double rms_rotation_deg = 0.0;
};

// Every ordered pair of the run's variants but `odometry` (dead reckoning disagrees by its drift,
// which the APE of a referenced replay already shows): result[a][b] == result[b][a].
std::map<std::string, std::map<std::string, TrackAgreement>> track_agreement(const RunRecord& run);

}  // namespace hallway::harness
