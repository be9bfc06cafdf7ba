#include "harness/run/run_files.h"

#include <cstdio>

#include "harness/formats/trajectory_io.h"

namespace hallway::harness {

std::string per_scan_csv(const RunRecord& run) {
  std::string out = "index,stamp_s";
  for (const auto& v : run.variants)
    for (const char* f : kPerScanVariantColumns) out += "," + v.name + "." + f;
  out += "\n";
  char buf[128];
  for (std::size_t i = 0; i < run.stamps_s.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%zu,%.6f", run.first_scan + i, run.stamps_s[i]);
    out += buf;
    for (const auto& v : run.variants) {
      const ScanRecord& r = v.scans[i];
      const auto& e = r.estimate;
      std::snprintf(buf, sizeof buf, ",%.6f,%.6f,%.6f,%.4f,%d,%.5f,%.5f,%s", e.pose.x, e.pose.y, e.pose.theta,
                    r.matching_rate, e.long_straight ? 1 : 0, e.env_measure, e.env_distance_m,
                    localizer::track_state_name(e.state));
      out += buf;
    }
    out += "\n";
  }
  return out;
}

std::string timing_csv(const RunRecord& run) {
  std::string out = "index";
  for (const auto& v : run.variants) out += "," + v.name + ".ms";
  out += "\n";
  char buf[64];
  for (std::size_t i = 0; i < run.stamps_s.size(); ++i) {
    out += std::to_string(run.first_scan + i);
    for (const auto& v : run.variants) {
      std::snprintf(buf, sizeof buf, ",%.4f", v.scans[i].ms);
      out += buf;
    }
    out += "\n";
  }
  return out;
}

}  // namespace hallway::harness
