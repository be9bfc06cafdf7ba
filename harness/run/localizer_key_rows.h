// The bindings of the `localizer:` block's keys (localizer_keys.cpp, localizer_check_keys.cpp): one
// call per key names it, gives an example, its spec (type, unit, range, doc) and the path of members
// it sets. The reader, the getter that records it in metrics.json, the defaults test and (through
// localizer_block()) the docs and schemas all come from that one line. A unit starting with "deg"
// means the struct holds radians and the YAML degrees.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "config/yaml_keys.h"
#include "config/yaml_reader.h"
#include "harness/run/localizer_settings.h"
#include "localizer/environment_measure.h"
#include "localizer/pose2.h"

namespace hallway::harness::key_rows {

using K = config::KeySpec;

inline K num(const char* unit, double lo, double hi, const char* doc) {
  return K::number("", unit, 0.0).in(lo, hi).about(doc);
}
inline K pos(const char* unit, double lo, double hi, const char* doc) {
  return K::number("", unit, 0.0).above(lo, hi).about(doc);
}
inline K whole(double lo, double hi, const char* doc) { return K::integer("", 0.0).in(lo, hi).about(doc); }
inline K flag(const char* doc) { return K::flag("", false).about(doc); }
inline K pick(std::vector<std::string> names, const char* doc) {
  return K::choice("", "", std::move(names)).about(doc);
}

// A value as the YAML gives it, and read from a section's map, by the member's type.
inline SettingValue yaml_value(double v, bool degrees) { return degrees ? localizer::rad_to_deg(v) : v; }
inline SettingValue yaml_value(int v, bool) { return double(v); }
inline SettingValue yaml_value(std::uint32_t v, bool) { return double(v); }
inline SettingValue yaml_value(bool v, bool) { return v; }
inline void read_value(config::YamlMap& m, const std::string& leaf, bool degrees, double& v) {
  v = degrees ? m.degrees(leaf, v) : m.number(leaf, v);
}
inline void read_value(config::YamlMap& m, const std::string& leaf, bool, int& v) { v = m.integer(leaf, v); }
inline void read_value(config::YamlMap& m, const std::string& leaf, bool, std::uint32_t& v) {
  v = std::uint32_t(m.integer(leaf, int(v)));
}
inline void read_value(config::YamlMap& m, const std::string& leaf, bool, bool& v) { v = m.boolean(leaf, v); }
// environment.pairing: "adjacent" or "longest".
inline SettingValue yaml_value(localizer::LinePairing v, bool) {
  return std::string(v == localizer::LinePairing::kAllAdjacent ? "adjacent" : "longest");
}
inline void read_value(config::YamlMap& m, const std::string& leaf, bool, localizer::LinePairing& v) {
  const std::string name = m.choice(leaf, std::get<std::string>(yaml_value(v, false)));
  v = name == "adjacent" ? localizer::LinePairing::kAllAdjacent : localizer::LinePairing::kLongestAndNeighbours;
}

// The key `localizer.<name>` bound to the member reached from the block by `path`.
template <typename... Path>
LocalizerKey bind_block(const char* name, const char* example, K spec, Path... path) {
  LocalizerKey k;
  k.key = std::string("localizer.") + name;
  k.example = example;
  k.spec = std::move(spec);
  const bool degrees = k.spec.unit.rfind("deg", 0) == 0;
  const std::string leaf = k.key.substr(k.key.rfind('.') + 1);
  k.get = [=](const LocalizerBlock& b) { return yaml_value((b.*....*path), degrees); };
  k.read = [=](config::YamlMap& m, LocalizerBlock& b) { read_value(m, leaf, degrees, (b.*....*path)); };
  k.same = [=](const LocalizerBlock& a, const LocalizerBlock& b) { return (a.*....*path) == (b.*....*path); };
  return k;
}

// The same for a member of the LocalizerConfig (the usual case).
template <typename... Path>
LocalizerKey bind(const char* name, const char* example, K spec, Path... path) {
  return bind_block(name, example, std::move(spec), &LocalizerBlock::config, path...);
}

}  // namespace hallway::harness::key_rows
