// Strict YAML reading for the loaders: every map is read through a YamlMap, which knows its file
// and line, converts and range-checks values, and fails on any key that was never asked for
// (a misspelled key is an error, not a silent default). Errors read
//   worlds/corridor70.yaml:12: key 'thickness': expected a number in (0, 5], got -0.2
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "config/config_error.h"
#include "config/yaml_keys.h"
#include "localizer/pose2.h"

namespace hallway::config {

// The largest world or scenario file load_yaml_file reads (16 MiB): yaml-cpp keeps the whole tree,
// at more than 100 bytes per node, so a 50 MB file would take gigabytes.
inline constexpr std::uintmax_t kMaxYamlFileBytes = std::uintmax_t(16) << 20;
// And at most this many nodes (scalars, lists, maps), counted before yaml-cpp builds its tree.
inline constexpr std::size_t kMaxYamlNodes = 500000;

// Parses a file; a syntax error or a missing file is a ConfigError naming the file (and line).
YAML::Node load_yaml_file(const std::string& path);
// The same for text already in memory, with path the name its messages give (the fuzz targets).
YAML::Node load_yaml_text(const std::string& text, const std::string& path);

class YamlMap {
 public:
  // node must be a map; context is the path of the file (and the key path, for messages). With
  // keys (yaml_keys.h), every key asked for must have a row there, sub-maps get the row's block,
  // and the overloads without a range below take range, choices and default from the row.
  YamlMap(YAML::Node node, std::string file, std::string where = "", const KeyBlock* keys = nullptr);
  void use_keys(const KeyBlock& keys) { keys_ = &keys; }
  const KeyBlock* keys() const { return keys_; }

  bool has(const std::string& key) const;
  YAML::Node node(const std::string& key);  // marks the key as used; null node when absent
  bool present(const std::string& key);     // marks the key as used; whether it is there

  double number(const std::string& key, double fallback, double lo, double hi, bool lo_open = false);
  double required_number(const std::string& key, double lo, double hi, bool lo_open = false);
  // An angle given in degrees under key, returned in radians; fallback and result in radians (an
  // absent key returns the fallback as it is).
  double degrees(const std::string& key, double fallback_rad, double lo_deg, double hi_deg, bool lo_open = false);
  int integer(const std::string& key, int fallback, int lo, int hi);
  // The same with the key table's range (and its default when no fallback is given).
  double number(const std::string& key, double fallback);
  double number(const std::string& key);
  double required_number(const std::string& key);
  double degrees(const std::string& key, double fallback_rad);
  double degrees(const std::string& key);
  int integer(const std::string& key, int fallback);
  int integer(const std::string& key);
  std::string choice(const std::string& key, const std::string& fallback);
  std::string choice(const std::string& key);
  const KeySpec& spec(const std::string& key) const;  // the key's row; logic_error without one
  void check_each_in_range(const YAML::Node& n, const std::string& key, const std::vector<double>& v) const;
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key, const std::string& fallback);
  std::string required_string(const std::string& key);
  std::string choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed);
  Eigen::Vector2d vec2(const std::string& key);  // required [x, y]
  // A required [x, y, yaw_deg], yaw returned in radians: every pose has a range, |x|, |y| <=
  // max_abs_m and |yaw| <= 360 deg, before anything (Box2D, a cell index) sees it.
  localizer::Pose2 pose(const std::string& key, double max_abs_m);
  std::vector<double> numbers(const std::string& key, std::size_t count);  // required list
  YamlMap map(const std::string& key);                                     // required sub-map
  std::optional<YamlMap> optional_map(const std::string& key);             // sub-map when present
  std::vector<YamlMap> maps(const std::string& key);                       // optional list of maps (empty when absent)

  // Throws for the first key present in the map but never read. Call after reading everything.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  [[noreturn]] void fail_at(const YAML::Node& at, const std::string& key, const std::string& what) const;
  const std::string& file() const { return file_; }
  int line() const;  // 1-based line of the map

 private:
  std::string key_path(const std::string& key) const;
  void mark(const std::string& key);  // used, after checking the key table has it
  const KeySpec& ranged(const std::string& key) const;
  const KeyBlock* child(const std::string& key) const;
  double to_number(const YAML::Node& n, const std::string& key) const;

  YAML::Node node_;
  std::string file_;
  std::string where_;
  std::set<std::string> used_;
  const KeyBlock* keys_ = nullptr;
};

// A list [x, y] (or a longer fixed-size list) of numbers, with a message naming key on failure.
std::vector<double> read_numbers(const YamlMap& ctx, const YAML::Node& n, const std::string& key, std::size_t count);

}  // namespace hallway::config
