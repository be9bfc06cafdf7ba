#include "harness/formats/trajectory_io.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "config/input_file.h"
#include "harness/formats/csv.h"
#include "harness/formats/staged_dir.h"
#include "sim/map_server.h"

namespace hallway::harness {

std::string tum_text(const std::vector<double>& stamps_s, const std::vector<localizer::Pose2>& poses) {
  if (poses.size() != stamps_s.size())
    throw std::invalid_argument("tum_text: " + std::to_string(poses.size()) + " poses for " +
                                std::to_string(stamps_s.size()) + " stamps");
  std::string out = "# t x y z qx qy qz qw\n";
  std::vector<std::size_t> order(poses.size());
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
  std::string problem;
  std::istringstream in(config::read_input_file(path, config::kMaxInputFileBytes, "a TUM file", problem));
  if (!problem.empty()) throw std::runtime_error(problem);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    std::vector<double> v;
    for (std::string field; s >> field;) {
      const std::optional<double> n = whole_number(field);
      if (!n)
        throw std::runtime_error(path.string() + ":" + std::to_string(number) + ": field " +
                                 std::to_string(v.size() + 1) + " is '" + field.substr(0, 40) + "', not a number");
      v.push_back(*n);
    }
    if (v.size() != 8)
      throw std::runtime_error(path.string() + ":" + std::to_string(number) +
                               ": expected 8 numbers (t x y z qx qy qz qw), got " + std::to_string(v.size()));
    const double t = v[0], x = v[1], y = v[2], qz = v[6], qw = v[7];
    stamps_s.push_back(t);
    poses.push_back({x, y, 2.0 * std::atan2(qz, qw)});
    poses.back().theta = localizer::wrap_angle(poses.back().theta);
  }
}

void write_map(const std::filesystem::path& dir, const localizer::OccupancyGrid& grid) {
  write_text_file(dir / "map.pgm", sim::map_server_pgm(grid));
  write_text_file(dir / "map.yaml", sim::map_server_yaml(grid, "map.pgm"));
}

namespace {

// The offset of a per-variant column in kPerScanVariantColumns.
std::size_t per_scan_field(const std::string& name) {
  for (std::size_t k = 0; k < kPerScanVariantFields; ++k)
    if (name == kPerScanVariantColumns[k]) return k;
  throw std::logic_error("per_scan.csv has no per-variant column " + name);
}

}  // namespace

PerScan read_per_scan(const std::filesystem::path& path) {
  const CsvTable t = read_csv(path);
  const std::size_t fields = kPerScanVariantFields;
  if (t.columns.size() < 2 || t.columns[0] != "index" || t.columns[1] != "stamp_s" ||
      (t.columns.size() - 2) % fields != 0)
    throw std::runtime_error(path.string() + ":1: expected the header index,stamp_s and " + std::to_string(fields) +
                             " columns per variant (<variant>.x, <variant>.y, ...)");
  PerScan table;
  for (std::size_t c = 2; c < t.columns.size(); c += fields) {
    const std::string name = t.columns[c].substr(0, t.columns[c].rfind('.'));
    for (std::size_t k = 0; k < fields; ++k) {
      const std::string expected = name + "." + kPerScanVariantColumns[k];
      if (t.columns[c + k] != expected)
        throw std::runtime_error(path.string() + ":1: column " + std::to_string(c + k + 1) + " is '" +
                                 t.columns[c + k] + "', expected '" + expected + "'");
    }
    table.variants.push_back(name);
  }
  const std::size_t x = per_scan_field("x"), straight = per_scan_field("long_straight"),
                    state = per_scan_field("state");
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const double index = csv_number(t, r, 0);
    if (index < 0.0 || index != std::floor(index))
      throw std::runtime_error(path.string() + ":" + std::to_string(t.line_of(r)) +
                               ": column 1 (index): expected a scan index (0, 1, ...), got '" + t.rows[r][0] + "'");
    table.index.push_back(std::size_t(index));
    for (std::size_t k = 0; k < table.variants.size(); ++k) {
      const std::size_t c = 2 + k * fields;
      table.poses[table.variants[k]].push_back(
          {csv_number(t, r, c + x), csv_number(t, r, c + x + 1), csv_number(t, r, c + x + 2)});
      table.long_straight[table.variants[k]].push_back(csv_number(t, r, c + straight) != 0.0 ? 1 : 0);
      const std::string& st = t.rows[r][c + state];
      if (st != "tracking" && st != "odometry_suspect" && st != "rejected" && st != "lost")
        throw std::runtime_error(path.string() + ":" + std::to_string(t.line_of(r)) + ": column " +
                                 std::to_string(c + state + 1) + " (" + t.columns[c + state] +
                                 "): expected tracking, odometry_suspect, rejected or lost, got '" + st + "'");
      table.lost[table.variants[k]].push_back(st == "lost" ? 1 : 0);
    }
  }
  return table;
}

namespace {

// keyframes.csv's columns, for its writer and its reader.
const std::vector<std::string>& keyframes_columns() {
  static const std::vector<std::string> c{"keyframe", "scan_index", "stamp_s", "x", "y", "theta", "use"};
  return c;
}

}  // namespace

std::string keyframes_csv(const std::vector<Keyframe>& keyframes) {
  std::string out;
  for (const std::string& c : keyframes_columns()) out += (out.empty() ? "" : ",") + c;
  out += "\n";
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
  const CsvTable t = read_csv(path);
  if (t.columns != keyframes_columns())
    throw std::runtime_error(path.string() + ":1: expected the header keyframe,scan_index,stamp_s,x,y,theta,use");
  std::vector<Keyframe> out;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const double k = csv_number(t, r, 0), scan = csv_number(t, r, 1);
    if (k != double(out.size()) || scan < 0.0 || scan != std::floor(scan) || t.rows[r][6].empty())
      throw std::runtime_error(path.string() + ":" + std::to_string(t.line_of(r)) +
                               ": expected keyframes numbered 0, 1, ..., a scan index and a use");
    Keyframe f;
    f.scan_index = std::size_t(scan);
    f.stamp_s = csv_number(t, r, 2);
    f.pose = {csv_number(t, r, 3), csv_number(t, r, 4), csv_number(t, r, 5)};
    f.odom_columns = f.pose;
    f.line = t.line_of(r);
    out.push_back(f);
  }
  return out;
}

}  // namespace hallway::harness
