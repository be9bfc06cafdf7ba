#include "harness/formats/dataset.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <string_view>
#include <system_error>
#include <utility>

#include "config/input_file.h"
#include "harness/formats/ros_bag.h"

namespace hallway::harness {
namespace {

namespace fs = std::filesystem;
using localizer::Pose2;

[[noreturn]] void fail_at(const std::string& path, std::size_t line, const std::string& what) {
  throw LogError(path + ":" + std::to_string(line) + ": " + what);
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (i < line.size()) {
    while (i < line.size() && space(line[i])) ++i;
    const std::size_t begin = i;
    while (i < line.size() && !space(line[i])) ++i;
    if (i > begin) out.push_back(line.substr(begin, i - begin));
  }
  return out;
}

// A dataset file's text, bounded and checked as every input is (config/input_file.h).
std::string dataset_file_text(const std::string& path) {
  std::string problem;
  std::string text = config::read_input_file(path, config::kMaxInputFileBytes, "a dataset file", problem);
  if (!problem.empty()) throw LogError(problem);
  return text;
}

// Calls `parse(fields, line_no)` for every line of text that is neither blank nor a '#' comment.
template <typename Parse>
void for_each_data_line(std::string_view text, Parse parse) {
  std::size_t line_no = 0, begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    ++line_no;
    const std::vector<std::string_view> fields = split(text.substr(begin, end - begin));
    begin = end + 1;
    if (fields.empty() || fields[0][0] == '#') continue;
    parse(fields, line_no);
  }
}

void expect_fields(const std::vector<std::string_view>& f, std::size_t n, const char* layout, const std::string& path,
                   std::size_t line) {
  if (f.size() != n) {
    fail_at(path, line, "expects " + std::to_string(n) + " fields (" + layout + "), got " + std::to_string(f.size()));
  }
}

double parse_number(std::string_view t, const std::string& path, std::size_t line, std::size_t field) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size()) {
    fail_at(path, line, "field " + std::to_string(field + 1) + " is not a number: '" + std::string(t) + "'");
  }
  if (!std::isfinite(v)) {  // a nan pose or stamp in keyframes or relations could not be scored
    fail_at(path, line, "field " + std::to_string(field + 1) + " is not finite: '" + std::string(t) + "'");
  }
  return v;
}

std::size_t parse_index(std::string_view t, const std::string& path, std::size_t line, std::size_t field) {
  long long v = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size() || v < 0) {
    fail_at(path, line,
            "field " + std::to_string(field + 1) + " is not a non-negative integer: '" + std::string(t) + "'");
  }
  return static_cast<std::size_t>(v);
}

// Decimals of a number as written: digits after the point, less the exponent ("1.25e1" has 1,
// "1234" 0), within [-30, 30] (a double has 17 significant digits; "0e-1667666600" would ask for
// a tolerance of 1e-1667666600 s and a message of 1.6 GB). Half a unit of the last digit is how far
// the written stamp may be from the scan's.
int decimals_written(std::string_view t) {
  const std::size_t e = t.find_first_of("eE");
  const std::string_view mantissa = t.substr(0, e);
  const std::size_t dot = mantissa.find('.');
  int decimals = dot == std::string_view::npos ? 0 : int(mantissa.size() - dot - 1);
  if (e != std::string_view::npos) {
    int exponent = 0;
    std::from_chars(t.data() + e + 1 + (t.size() > e + 1 && t[e + 1] == '+' ? 1 : 0), t.data() + t.size(), exponent);
    decimals -= std::clamp(exponent, -1000, 1000);
  }
  return std::clamp(decimals, -30, 30);
}

// The scans of a log sorted by stamp, for matching reference stamps to scan indices.
class ScanStampIndex {
 public:
  ScanStampIndex(const CarmenLog& log, double tolerance_s) : tolerance_s_(tolerance_s) {
    for (const CarmenScan& s : log.scans) sorted_.emplace_back(s.ipc_stamp_s, s.scan_index);
    std::sort(sorted_.begin(), sorted_.end());
  }

  // max(stated tolerance, half a unit of the last written digit), plus a few units in the last
  // place of the stamp so that a stamp rounded exactly half a unit away still matches.
  double tolerance_s(double stamp_s, int decimals) const {
    const double half_unit = 0.5 * std::pow(10.0, -double(decimals));
    const double ulp = std::nextafter(std::abs(stamp_s), HUGE_VAL) - std::abs(stamp_s);
    return std::max(tolerance_s_, half_unit) + 2.0 * ulp;
  }

  struct Match {
    std::optional<std::size_t> scan;  // the match, when there is exactly one
    int near = 0;                     // scans within the tolerance
    double tolerance_s = 0.0;
  };

  // The scan with exactly this stamp (the first in file order if several), else the only scan
  // within the tolerance.
  Match find(double stamp_s, int decimals) const {
    Match m;
    m.tolerance_s = tolerance_s(stamp_s, decimals);
    const auto it = std::lower_bound(sorted_.begin(), sorted_.end(), std::make_pair(stamp_s, std::size_t{0}));
    if (it != sorted_.end() && it->first == stamp_s) {
      m.scan = it->second;
      m.near = 1;
      return m;
    }
    std::optional<std::size_t> found;
    for (auto c = it; c != sorted_.end() && c->first - stamp_s <= m.tolerance_s; ++c, ++m.near) found = c->second;
    for (auto c = it; c != sorted_.begin() && stamp_s - std::prev(c)->first <= m.tolerance_s; --c, ++m.near)
      found = std::prev(c)->second;
    if (m.near == 1) m.scan = found;
    return m;
  }

 private:
  double tolerance_s_;
  std::vector<std::pair<double, std::size_t>> sorted_;
};

std::size_t match_stamp(const ScanStampIndex& stamps, double stamp_s, int decimals, const std::string& path,
                        std::size_t line, const char* which) {
  const ScanStampIndex::Match m = stamps.find(stamp_s, decimals);
  if (!m.scan) {
    char buffer[200];
    if (m.near == 0) {
      std::snprintf(buffer, sizeof buffer, "%s %.*f matches no scan of the log", which, std::clamp(decimals, 0, 17),
                    stamp_s);
    } else {
      std::snprintf(buffer, sizeof buffer, "%s %.*f matches %d scans of the log within %.2g s; write more decimals",
                    which, std::clamp(decimals, 0, 17), stamp_s, m.near, m.tolerance_s);
    }
    fail_at(path, line, buffer);
  }
  return *m.scan;
}

std::vector<Relation> resolve_relations(const std::vector<RelationLine>& lines, const ScanStampIndex& stamps,
                                        const std::string& path) {
  std::vector<Relation> out;
  out.reserve(lines.size());
  for (const RelationLine& l : lines) {
    Relation r;
    r.from_scan = match_stamp(stamps, l.stamp1_s, l.stamp1_decimals, path, l.line, "timestamp1");
    r.to_scan = match_stamp(stamps, l.stamp2_s, l.stamp2_decimals, path, l.line, "timestamp2");
    r.T_from_to = l.T_1_2;
    r.from_stamp_s = l.stamp1_s;
    r.to_stamp_s = l.stamp2_s;
    out.push_back(r);
  }
  return out;
}

// Keyframes must be in log order: strictly increasing scan_index (the replay starts at the first
// keyframe's scan, so reversed or shuffled keyframes would replay only the log's last few scans).
// Their stamps are not required to increase: they follow the log's, and a real log's stamps step
// back in time (a keyframe may sit on such a step). A log read in another order than the
// keyframes' (a bag in time order; by_stamp) only needs one keyframe per scan: the replay still
// starts at the first keyframe, and a held-out keyframe before it is not scored.
void check_keyframes(const std::vector<Keyframe>& keyframes, const ScanStampIndex& stamps, const std::string& path,
                     bool by_stamp) {
  std::map<std::size_t, std::size_t> line_of_scan;
  for (const Keyframe& k : keyframes)
    if (by_stamp && !line_of_scan.emplace(k.scan_index, k.line).second)
      fail_at(path, k.line,
              "the stamp is that of scan " + std::to_string(k.scan_index) + ", as is the keyframe of line " +
                  std::to_string(line_of_scan[k.scan_index]));
  for (std::size_t i = 1; i < keyframes.size() && !by_stamp; ++i) {
    const Keyframe& prev = keyframes[i - 1];
    const Keyframe& k = keyframes[i];
    if (k.scan_index <= prev.scan_index)
      fail_at(path, k.line,
              "scan_index " + std::to_string(k.scan_index) + " does not increase (the keyframe of line " +
                  std::to_string(prev.line) + " has " + std::to_string(prev.scan_index) +
                  "); keyframes must be in log order");
  }
  for (const Keyframe& k : keyframes) {
    // The map spans the keyframes: one at x = 1e6 would ask for 25 GB.
    if (std::abs(k.pose.x) > 10000.0 || std::abs(k.pose.y) > 10000.0)
      fail_at(path, k.line,
              "pose (" + std::to_string(k.pose.x) + ", " + std::to_string(k.pose.y) +
                  ") is beyond ±10000 m, the extent a map may span");
    const std::size_t scan = match_stamp(stamps, k.stamp_s, k.stamp_decimals, path, k.line, "ipc_timestamp");
    if (scan != k.scan_index) {
      fail_at(path, k.line,
              "scan_index " + std::to_string(k.scan_index) + " but the stamp is that of scan " + std::to_string(scan));
    }
  }
}

// The one regular file in `folder` whose name ends with `suffix`.
std::string find_one(const fs::path& folder, const std::string& suffix) {
  std::vector<std::string> found;
  for (const fs::directory_entry& e : fs::directory_iterator(folder)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && name.size() > suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      found.push_back(e.path().string());
    }
  }
  std::sort(found.begin(), found.end());
  if (found.empty()) throw LogError(folder.string() + ": no *" + suffix + " file");
  if (found.size() > 1) {
    std::string names;
    for (const std::string& f : found) names += " " + fs::path(f).filename().string();
    throw LogError(folder.string() + ": more than one *" + suffix + " file:" + names);
  }
  return found.front();
}

// How many files of one kind (suffix) the folder holds.
std::size_t count_files(const fs::path& folder, const std::string& suffix) {
  std::size_t n = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(folder)) {
    const std::string name = e.path().filename().string();
    n += e.is_regular_file() && name.size() > suffix.size() &&
         name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  }
  return n;
}

std::string folder_name(const fs::path& folder) {
  const fs::path p = fs::absolute(folder).lexically_normal();
  return p.has_filename() ? p.filename().string() : p.parent_path().filename().string();
}

}  // namespace

std::vector<RelationLine> read_relations(const std::string& path) {
  return parse_relations(dataset_file_text(path), path);
}

std::vector<RelationLine> parse_relations(std::string_view text, const std::string& path) {
  std::vector<RelationLine> out;
  for_each_data_line(text, [&](const std::vector<std::string_view>& f, std::size_t line) {
    expect_fields(f, 8, "t1 t2 x y z roll pitch yaw", path, line);
    double v[8];
    for (std::size_t i = 0; i < 8; ++i) v[i] = parse_number(f[i], path, line, i);
    RelationLine r;
    r.stamp1_s = v[0];
    r.stamp2_s = v[1];
    r.stamp1_decimals = decimals_written(f[0]);
    r.stamp2_decimals = decimals_written(f[1]);
    r.T_1_2 = Pose2{v[2], v[3], v[7]};
    r.line = line;
    out.push_back(r);
  });
  return out;
}

std::string relations_text(const std::vector<Relation>& relations) {
  std::string out;
  char line[256];
  for (const Relation& r : relations) {
    std::snprintf(line, sizeof line, "%.6f %.6f %.6f %.6f 0.000000 0.000000 0.000000 %.6f\n", r.from_stamp_s,
                  r.to_stamp_s, r.T_from_to.x, r.T_from_to.y, r.T_from_to.theta);
    out += line;
  }
  return out;
}

std::vector<Keyframe> read_keyframes(const std::string& path) { return parse_keyframes(dataset_file_text(path), path); }

std::vector<Keyframe> parse_keyframes(std::string_view text, const std::string& path) {
  std::vector<Keyframe> out;
  for_each_data_line(text, [&](const std::vector<std::string_view>& f, std::size_t line) {
    expect_fields(f, 8, "ipc_timestamp scan_index x y theta odom_x odom_y odom_theta", path, line);
    double v[8] = {};
    for (std::size_t i = 0; i < 8; ++i) {
      if (i != 1) v[i] = parse_number(f[i], path, line, i);
    }
    Keyframe k;
    k.stamp_s = v[0];
    k.stamp_decimals = decimals_written(f[0]);
    k.scan_index = parse_index(f[1], path, line, 1);
    k.pose = {v[2], v[3], v[4]};
    k.odom_columns = {v[5], v[6], v[7]};
    k.line = line;
    out.push_back(k);
  });
  return out;
}

namespace {

// The folder's name and files, the .clf too when with_clf (first, so its absence is named first).
Dataset dataset_files(const std::string& folder, bool with_clf) {
  const fs::path dir(folder);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw LogError(folder + ": no such dataset folder");
  Dataset d;
  d.folder = folder;
  d.name = folder_name(dir);
  if (with_clf) d.log_path = find_one(dir, ".clf");
  d.relations_path = find_one(dir, ".relations");
  d.keyframes_path = find_one(dir, ".keyframes.txt");
  return d;
}

}  // namespace

Dataset load_dataset(const std::string& folder, const DatasetConfig& config) {
  // The folder's log is its one *.clf or, when it has none, its one *.bag (design: a dataset
  // folder holds one log), read with the bag reader's defaults (ros_bag.h).
  std::error_code ec;
  if (fs::is_directory(folder, ec) && count_files(folder, ".bag") > 0) {
    if (count_files(folder, ".clf") > 0)
      throw LogError(folder +
                     ": holds a *.clf and a *.bag; a dataset folder holds one log (replay a bag of the "
                     "same recording with --bag FILE.bag)");
    const std::string bag = find_one(folder, ".bag");
    return load_dataset_with_log(folder, read_ros_bag(bag), bag, config);
  }
  Dataset d = dataset_files(folder, true);
  d.log = read_carmen_log(d.log_path, config.log);
  resolve_dataset(d, read_relations(d.relations_path), read_keyframes(d.keyframes_path), config);
  return d;
}

Dataset load_dataset_with_log(const std::string& folder, CarmenLog log, const std::string& log_path,
                              DatasetConfig config) {
  Dataset d = dataset_files(folder, false);
  d.log_path = log_path;
  d.log = std::move(log);
  config.keyframe_index_from_stamp = true;
  resolve_dataset(d, read_relations(d.relations_path), read_keyframes(d.keyframes_path), config);
  return d;
}

void resolve_dataset(Dataset& d, const std::vector<RelationLine>& relations, std::vector<Keyframe> keyframes,
                     const DatasetConfig& config) {
  if (d.log.scans.empty())
    throw LogError(d.log_path + ": no laser scan in the file (expected FLASER, ROBOTLASER1 or RAWLASER lines)");
  // A log whose every reading is 0 or a no-return has nothing to match: an error, not a run.
  const bool any_return = std::any_of(d.log.scans.begin(), d.log.scans.end(), [](const CarmenScan& s) {
    for (std::size_t i = 0; i < s.scan.ranges_m.size(); ++i)
      if (s.scan.ranges_m[i] > 0.0f && s.scan.valid(i)) return true;
    return false;
  });
  if (!any_return) throw LogError(d.log_path + ": no reading in the file is a return (every one is 0 or a no-return)");
  const ScanStampIndex stamps(d.log, config.stamp_tolerance_s);
  d.relations = resolve_relations(relations, stamps, d.relations_path);
  d.keyframes = std::move(keyframes);
  if (config.keyframe_index_from_stamp)
    for (Keyframe& k : d.keyframes)
      k.scan_index = match_stamp(stamps, k.stamp_s, k.stamp_decimals, d.keyframes_path, k.line, "ipc_timestamp");
  check_keyframes(d.keyframes, stamps, d.keyframes_path, config.keyframe_index_from_stamp);
}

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

}  // namespace hallway::harness
