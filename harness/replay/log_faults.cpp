#include "harness/replay/log_faults.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace hallway::harness {
namespace {

using localizer::Pose2;

// Re-integrates the odometry with every increment scaled by 1 + bias.
void bias_odometry(std::vector<CarmenScan>& scans, double bias) {
  const double scale = 1.0 + bias;
  bool have = false;
  Pose2 raw_prev, biased_prev;
  for (CarmenScan& s : scans) {
    if (!s.has_odom) continue;
    const Pose2 raw = s.odom;
    if (have) {
      const Pose2 d = between(raw_prev, raw);
      s.odom = biased_prev * Pose2{scale * d.x, scale * d.y, scale * d.theta};
    }
    have = true;
    raw_prev = raw;
    biased_prev = s.odom;
  }
}

// A uniform draw in [0, 1) from the top 53 bits: the same on every standard library (unlike
// std::uniform_real_distribution, whose algorithm is unspecified).
double uniform01(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }

void fault_readings(localizer::LaserScan& scan, std::size_t source_index, const LogFaults& f) {
  const float no_return =
      std::isfinite(scan.range_max_m) ? float(scan.range_max_m) : std::numeric_limits<float>::infinity();
  if (f.beam_dropout > 0.0) {
    std::seed_seq seq{std::uint32_t(f.fault_seed), std::uint32_t(f.fault_seed >> 32), std::uint32_t(source_index),
                      std::uint32_t(std::uint64_t(source_index) >> 32)};
    std::mt19937_64 rng(seq);
    for (float& r : scan.ranges_m)
      if (uniform01(rng) < f.beam_dropout) r = no_return;
  }
  if (std::isfinite(f.range_max_m))
    for (float& r : scan.ranges_m)
      if (double(r) > f.range_max_m) r = no_return;
}

}  // namespace

bool LogFaults::any() const {
  return every != 1 || beam_dropout != 0.0 || std::isfinite(range_max_m) || odometry_bias != 0.0 ||
         start_offset.x != 0.0 || start_offset.y != 0.0 || start_offset.theta != 0.0;
}

FaultedLog apply_log_faults(const CarmenLog& log, std::size_t start_scan, const Pose2& T_map_start,
                            const LogFaults& faults) {
  FaultedLog out;
  out.log.path = log.path;
  out.log.comment_lines = log.comment_lines;
  out.log.ignored_lines = log.ignored_lines;
  out.log.ignored_types = log.ignored_types;
  out.log.params = log.params;
  out.log.skipped_lines = log.skipped_lines;
  out.log.skipped_messages = log.skipped_messages;
  out.log.no_return_m = log.no_return_m;
  out.log.no_return_readings = log.no_return_readings;
  std::vector<CarmenScan> scans = log.scans;
  if (faults.odometry_bias != 0.0) bias_odometry(scans, faults.odometry_bias);
  const std::size_t every = std::max<std::size_t>(1, faults.every);
  for (std::size_t i = 0; i < scans.size(); ++i) {
    if (i >= start_scan && (i - start_scan) % every != 0) continue;
    CarmenScan s = scans[i];
    fault_readings(s.scan, i, faults);
    s.scan_index = out.log.scans.size();
    out.log.scans.push_back(std::move(s));
    out.source_scan.push_back(i);
  }
  out.start_scan = std::min(start_scan, scans.size());
  out.T_map_start = T_map_start * faults.start_offset;
  return out;
}

std::vector<std::size_t> faulted_index(const FaultedLog& f, std::size_t source_count) {
  std::vector<std::size_t> index(source_count, kDroppedScan);
  for (std::size_t i = 0; i < f.source_scan.size(); ++i)
    if (f.source_scan[i] < source_count) index[f.source_scan[i]] = i;
  return index;
}

Json log_faults_json(const LogFaults& f) {
  Json j = Json::object();
  j["any"] = f.any();
  j["fault_seed"] = static_cast<unsigned long long>(f.fault_seed);
  j["every"] = static_cast<unsigned long long>(f.every);
  j["beam_dropout"] = f.beam_dropout;
  j["range_max_m"] = f.range_max_m;  // null when off (not finite)
  j["odometry_bias"] = f.odometry_bias;
  Json offset = Json::array();
  offset.push_back(f.start_offset.x);
  offset.push_back(f.start_offset.y);
  offset.push_back(localizer::rad_to_deg(f.start_offset.theta));
  j["start_offset"] = offset;  // [dx m, dy m, dθ deg]
  return j;
}

}  // namespace hallway::harness
