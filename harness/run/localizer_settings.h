// The settings of a scenario's `localizer:` block from the command line, and the record of them in
// the output files.
//
// `--set localizer.csm.linear_window_m=0.4` (hallway replay, hallway bench keyframes) becomes the
// one-key YAML document {csm: {linear_window_m: 0.4}} and is read by the scenario loader's own
// reader (read_localizer, localizer_reader.cpp), so ranges, units (degrees for *_deg keys) and the
// unknown-key error are those of a scenario file. The --set options apply in the order given, each
// on top of the previous result, so a repeated key takes its last value.
//
// localizer_keys() is the one table of the block's keys: the writer of `localizer_config` in
// metrics.json and the bench JSON lists exactly its rows, the reader (read_localizer) takes each
// key's range from its row through localizer_block(), and docs/yaml-reference.md and the JSON
// Schemas are printed from it (tools/gen_docs.cpp). A test checks that every row is accepted by
// --set and reads back what was set, and that every key the reader accepts has a row.
#pragma once

#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "config/yaml_keys.h"
#include "config/yaml_reader.h"
#include "harness/formats/json.h"
#include "localizer/variants.h"

namespace hallway::harness {

// What the `localizer:` block configures: the localizer and the map's cell size.
struct LocalizerBlock {
  double map_resolution_m = 0.05;  // `localizer.map_resolution_m`; a replay's --resolution
  localizer::LocalizerConfig config;
};

// A key's value in the units of the YAML: degrees for *_deg keys, a name for a choice.
using SettingValue = std::variant<bool, double, std::string>;

// One key of the block, bound to the member it sets (localizer_key_rows.h).
struct LocalizerKey {
  std::string key;       // full dotted name, e.g. "localizer.csm.linear_window_m"
  std::string example;   // a legal value unlike the default (for the round-trip test)
  config::KeySpec spec;  // type, unit, range and doc; its name and default come from key and get
  std::function<SettingValue(const LocalizerBlock&)> get;                  // the value as YAML would give it
  std::function<void(config::YamlMap&, LocalizerBlock&)> read;             // from its section's map, if given
  std::function<bool(const LocalizerBlock&, const LocalizerBlock&)> same;  // the member equal in both
};

// Every key of the block, in the order of the YAML reader.
const std::vector<LocalizerKey>& localizer_keys();
// The rows of the odometry_check section (localizer_check_keys.cpp).
std::vector<LocalizerKey> odometry_check_rows();

// The rows as the key table's blocks: `localizer` (its keys and one map per section) and
// `localizer.csm`, `localizer.gate`, ... Defaults are get(LocalizerBlock{}), the structs' own.
const config::KeyBlock& localizer_block();

// Applies "KEY=VALUE" settings in order. Throws config::ConfigError with one message naming the
// option, the key and what is allowed ("option --set localizer.csm.x=1: key 'localizer.csm.x':
// unknown key; allowed here: ...").
LocalizerBlock apply_localizer_settings(const std::vector<std::string>& sets, LocalizerBlock base);

// {"localizer.csm.linear_window_m": 0.3, ...}: every row of localizer_keys(), in table order.
Json localizer_config_json(const LocalizerBlock& b);

std::string setting_text(const SettingValue& v);  // "0.3", "true", "adjacent"

// Reads a `localizer:` block (a scenario's, or a --set document). A key
// that is absent keeps the value already in map_resolution_m or config, so the block applies on
// top of any base; throws config::ConfigError naming the key on a bad value or an unknown key.
void read_localizer(config::YamlMap y, double& map_resolution_m, localizer::LocalizerConfig& config);

// Empty when the tracking and lost search windows stay within localizer::kMaxCsmWindowPoses poses
// at the map's resolution (a wide window on a fine map is hours per scan);
// otherwise the message, naming the keys. read_localizer and the replay's --resolution check it.
std::string search_work_problem(double map_resolution_m, const localizer::LocalizerConfig& config);

}  // namespace hallway::harness
