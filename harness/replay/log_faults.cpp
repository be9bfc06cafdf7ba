#include "harness/replay/log_faults.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace hallway::harness {
namespace {

using localizer::Pose2;

bool odometry_faulted(const LogFaults& f) {
  return f.odometry_bias != 0.0 || f.odometry_reverse.on() || f.odometry_freeze.on() || f.odometry_jump.on;
}

// Re-integrates the odometry increment by increment, each changed as the file comment says.
void fault_odometry(std::vector<CarmenScan>& scans, const LogFaults& f) {
  const double scale = 1.0 + f.odometry_bias;
  bool have = false, jumped = false;
  Pose2 raw_prev, faulted_prev;
  const double t_first = scans.empty() ? 0.0 : scans.front().ipc_stamp_s;
  for (CarmenScan& s : scans) {
    if (!s.has_odom) continue;
    const Pose2 raw = s.odom;
    if (have) {
      const Pose2 d = between(raw_prev, raw);
      Pose2 u{scale * d.x, scale * d.y, scale * d.theta};
      const double t = s.ipc_stamp_s - t_first;
      if (f.odometry_reverse.contains(t)) u = {-u.x, -u.y, u.theta};
      if (f.odometry_freeze.contains(t)) u = Pose2{};
      if (f.odometry_jump.on && !jumped && t >= f.odometry_jump.t_s) {
        u = u * f.odometry_jump.step;
        jumped = true;
      }
      s.odom = faulted_prev * u;
    }
    have = true;
    raw_prev = raw;
    faulted_prev = s.odom;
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
  return every != 1 || beam_dropout != 0.0 || std::isfinite(range_max_m) || odometry_faulted(*this) ||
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
  if (odometry_faulted(faults)) fault_odometry(scans, faults);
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
  auto window = [](const LogFaults::Window& w) {
    if (!w.on()) return Json();
    Json a = Json::array();
    a.push_back(w.t0_s);
    a.push_back(w.t1_s);
    return a;
  };
  j["odometry_reverse"] = window(f.odometry_reverse);  // [t0 s, t1 s] or null
  j["odometry_freeze"] = window(f.odometry_freeze);
  Json jump;
  if (f.odometry_jump.on) {
    jump = Json::array();
    jump.push_back(f.odometry_jump.t_s);
    jump.push_back(f.odometry_jump.step.x);
    jump.push_back(f.odometry_jump.step.y);
    jump.push_back(localizer::rad_to_deg(f.odometry_jump.step.theta));
  }
  j["odometry_jump"] = jump;  // [t s, dx m, dy m, dθ deg] or null
  return j;
}

}  // namespace hallway::harness
