#include "harness/replay/odometry_consistency.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hallway::harness {
namespace {

struct Mark {
  double from_s, to_s;
  std::size_t line;
};

// Marks of one kind merged into stretches (gap ≤ merge_gap_s).
void add_stretches(std::vector<Mark> marks, const std::string& kind, double gap_s, std::vector<OdometryStretch>& out) {
  std::sort(marks.begin(), marks.end(), [](const Mark& a, const Mark& b) { return a.from_s < b.from_s; });
  for (const Mark& m : marks) {
    if (!out.empty() && out.back().kind == kind && m.from_s <= out.back().to_s + gap_s) {
      out.back().to_s = std::max(out.back().to_s, m.to_s);
      ++out.back().marks;
      continue;
    }
    out.push_back({m.from_s, m.to_s, kind, m.line, 1});
  }
}

std::vector<Mark> reverse_marks(const CarmenLog& log, double t0, const OdometryConsistencyConfig& c, bool& velocities) {
  std::vector<Mark> marks;
  for (std::size_t i = 1; i < log.odoms.size(); ++i) {
    const CarmenOdom &a = log.odoms[i - 1], &b = log.odoms[i];
    velocities = velocities || b.tv_mps != 0.0 || a.tv_mps != 0.0;
    const double forward =
        std::cos(a.pose.theta) * (b.pose.x - a.pose.x) + std::sin(a.pose.theta) * (b.pose.y - a.pose.y);
    if (std::abs(b.tv_mps) < c.min_tv_mps || std::abs(forward) < c.min_motion_m) continue;
    if ((b.tv_mps > 0.0) != (forward > 0.0)) marks.push_back({a.ipc_stamp_s - t0, b.ipc_stamp_s - t0, b.line});
  }
  return marks;
}

std::vector<Mark> jump_marks(const CarmenLog& log, double t0, const OdometryConsistencyConfig& c) {
  std::vector<Mark> marks;
  localizer::ReachCheck reach(c.reach);
  const CarmenScan* prev = nullptr;
  for (const CarmenScan& s : log.scans) {
    if (!s.has_odom) continue;
    if (prev != nullptr && reach.out_of_reach(between(prev->odom, s.odom), s.ipc_stamp_s))
      marks.push_back({prev->ipc_stamp_s - t0, s.ipc_stamp_s - t0, s.line});
    reach.saw(s.ipc_stamp_s);
    prev = &s;
  }
  return marks;
}

}  // namespace

std::vector<OdometryStretch> OdometryConsistency::worst(std::size_t n) const {
  std::vector<OdometryStretch> w = stretches;
  std::stable_sort(w.begin(), w.end(), [](const OdometryStretch& a, const OdometryStretch& b) {
    return a.to_s - a.from_s > b.to_s - b.from_s;
  });
  if (w.size() > n) w.resize(n);
  return w;
}

OdometryConsistency check_odometry_consistency(const CarmenLog& log, const OdometryConsistencyConfig& config) {
  OdometryConsistency out;
  if (log.scans.empty()) return out;
  const double t0 = log.scans.front().ipc_stamp_s;
  add_stretches(reverse_marks(log, t0, config, out.velocities), "reverse", config.merge_gap_s, out.stretches);
  add_stretches(jump_marks(log, t0, config), "jump", config.merge_gap_s, out.stretches);
  std::stable_sort(out.stretches.begin(), out.stretches.end(),
                   [](const OdometryStretch& a, const OdometryStretch& b) { return a.from_s < b.from_s; });
  for (const OdometryStretch& s : out.stretches) out.inconsistent_s += std::max(0.0, s.to_s - s.from_s);
  return out;
}

void add_odometry_consistency_json(Json& log_json, const OdometryConsistency& c) {
  log_json["odometry_velocities"] = c.velocities;
  log_json["odometry_inconsistent_s"] = c.inconsistent_s;
  Json list = Json::array();
  for (const OdometryStretch& s : c.worst(5)) {
    Json j = Json::object();
    j["from_s"] = s.from_s;
    j["to_s"] = s.to_s;
    j["kind"] = s.kind;
    j["line"] = s.line;
    j["marks"] = s.marks;
    list.push_back(j);
  }
  log_json["odometry_inconsistent_stretches"] = list;
}

std::string odometry_consistency_text(const OdometryConsistency& c) {
  std::string text = c.velocities ? "" : " (the log carries no velocities: only jumps are checked)";
  if (c.stretches.empty()) return "the log's odometry is consistent with itself" + text;
  char buf[160];
  std::snprintf(buf, sizeof buf, "the log's odometry lies for %.3g s in %zu stretches", c.inconsistent_s,
                c.stretches.size());
  std::string out = buf;
  const char* sep = ", the longest between ";
  for (const OdometryStretch& s : c.worst(3)) {
    std::snprintf(buf, sizeof buf, "%st = %.2f s and t = %.2f s (%s, line %zu)", sep, s.from_s, s.to_s, s.kind.c_str(),
                  s.line);
    out += buf;
    sep = "; ";
  }
  return out + text;
}

}  // namespace hallway::harness
