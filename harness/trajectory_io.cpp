#include "harness/trajectory_io.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "harness/metrics.h"
#include "harness/staged_dir.h"

namespace hallway::harness {

std::string tum_text(const std::vector<double>& stamps_s, const std::vector<localizer::Pose2>& poses) {
  std::string out = "# t x y z qx qy qz qw\n";
  std::vector<std::size_t> order(std::min(poses.size(), stamps_s.size()));
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return stamps_s[a] < stamps_s[b]; });
  char line[256];
  for (const std::size_t i : order) {
    const auto& p = poses[i];
    std::snprintf(line, sizeof line, "%.6f %.6f %.6f 0 0 0 %.9f %.9f\n", stamps_s[i], p.x, p.y, std::sin(0.5 * p.theta),
                  std::cos(0.5 * p.theta));
    out += line;
  }
  return out;
}

void read_tum(const std::filesystem::path& path, std::vector<double>& stamps_s, std::vector<localizer::Pose2>& poses) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open file");
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    double t, x, y, z, qx, qy, qz, qw;
    if (!(s >> t >> x >> y >> z >> qx >> qy >> qz >> qw))
      throw std::runtime_error(path.string() + ":" + std::to_string(number) +
                               ": expected 8 numbers (t x y z qx qy qz qw)");
    stamps_s.push_back(t);
    poses.push_back({x, y, 2.0 * std::atan2(qz, qw)});
    poses.back().theta = localizer::wrap_angle(poses.back().theta);
  }
}

void write_map(const std::filesystem::path& dir, const localizer::OccupancyGrid& grid) {
  std::string pgm = "P5\n" + std::to_string(grid.width) + " " + std::to_string(grid.height) + "\n255\n";
  pgm.reserve(pgm.size() + grid.cells.size());
  for (int iy = grid.height - 1; iy >= 0; --iy) {
    for (int ix = 0; ix < grid.width; ++ix) {
      const auto c = grid.at(ix, iy);
      pgm += char(c == localizer::kOccupied ? 0 : c == localizer::kFree ? 254 : 205);
    }
  }
  write_text_file(dir / "map.pgm", pgm);
  char yaml[512];
  std::snprintf(yaml, sizeof yaml,
                "image: map.pgm\nresolution: %.6f\norigin: [%.6f, %.6f, 0.0]\nnegate: 0\n"
                "occupied_thresh: 0.65\nfree_thresh: 0.196\n",
                grid.resolution_m, grid.origin_m.x(), grid.origin_m.y());
  write_text_file(dir / "map.yaml", yaml);
}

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

}  // namespace hallway::harness

namespace hallway::harness {

std::string kidnaps_csv(const RunRecord& run, const std::vector<KidnapEvent>& kidnaps) {
  std::string out = "event,at_s,x,y,theta_deg";
  std::vector<KidnapMetrics> per_variant;
  for (const VariantTrack& v : run.variants) {
    out += "," + v.name + ".detected_at_s," + v.name + ".recovered_at_s";
    per_variant.push_back(kidnap_metrics(run, v));
  }
  out += "\n";
  char buf[160];
  auto cell = [&](double t) {
    if (!std::isfinite(t)) return std::string(",");
    std::snprintf(buf, sizeof buf, ",%.3f", t);
    return std::string(buf);
  };
  for (std::size_t e = 0; e < kidnaps.size(); ++e) {
    std::snprintf(buf, sizeof buf, "%zu,%.3f,%.4f,%.4f,%.3f", e + 1, kidnaps[e].at_s, kidnaps[e].pose.x,
                  kidnaps[e].pose.y, localizer::rad_to_deg(kidnaps[e].pose.theta));
    out += buf;
    for (const KidnapMetrics& k : per_variant) {
      out += cell(e < k.event_detected_at_s.size() ? k.event_detected_at_s[e] : NAN);
      out += cell(e < k.event_recovered_at_s.size() ? k.event_recovered_at_s[e] : NAN);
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

namespace hallway::harness {

std::string keyframes_csv(const std::vector<Keyframe>& keyframes) {
  std::string out = "keyframe,scan_index,stamp_s,x,y,theta,use\n";
  char buf[256];
  for (std::size_t k = 0; k < keyframes.size(); ++k) {
    const Keyframe& f = keyframes[k];
    std::snprintf(buf, sizeof buf, "%zu,%zu,%.6f,%.6f,%.6f,%.6f,%s\n", k, f.scan_index, f.stamp_s, f.pose.x, f.pose.y,
                  f.pose.theta, k % 2 == 0 ? "map" : "score");
    out += buf;
  }
  return out;
}

std::vector<Keyframe> read_keyframes_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open file");
  std::vector<Keyframe> out;
  std::string line;
  std::getline(in, line);
  for (std::size_t number = 2; std::getline(in, line); ++number) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream s(line);
    std::size_t k = 0;
    Keyframe f;
    std::string use;
    if (!(s >> k >> f.scan_index >> f.stamp_s >> f.pose.x >> f.pose.y >> f.pose.theta >> use) || k != out.size())
      throw std::runtime_error(
          path.string() + ":" + std::to_string(number) +
          ": expected keyframe,scan_index,stamp_s,x,y,theta,use with keyframes numbered 0, 1, ...");
    f.odom_columns = f.pose;
    f.line = number;
    out.push_back(f);
  }
  return out;
}

}  // namespace hallway::harness
