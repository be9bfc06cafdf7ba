#include "harness/run/localizer_settings.h"

#include <cstdio>
#include <sstream>

#include "config/config_error.h"
#include "config/yaml_reader.h"

namespace hallway::harness {
namespace {

constexpr const char* kPrefix = "localizer.";
constexpr const char* kSetFile = "--set";  // the YamlMap "file" of a --set document (stripped from messages)

// {parts[i]: {parts[i+1]: ... value}}: the nested maps of a dotted path.
YAML::Node nest(const std::vector<std::string>& parts, std::size_t i, const YAML::Node& value) {
  if (i == parts.size()) return value;
  YAML::Node m(YAML::NodeType::Map);
  m[parts[i]] = nest(parts, i + 1, value);
  return m;
}

std::vector<std::string> split_dots(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream s(path);
  for (std::string p; std::getline(s, p, '.');) parts.push_back(p);
  if (!path.empty() && path.back() == '.') parts.emplace_back();
  return parts;
}

// The reader's message without the "--set:<line>: " of the synthetic document.
std::string reader_message(const std::string& what) {
  const std::string head = std::string(kSetFile) + ":";
  if (what.rfind(head, 0) != 0) return what;
  const std::size_t colon = what.find(": ", head.size());
  return colon == std::string::npos ? what : what.substr(colon + 2);
}

void apply_one(const std::string& set, LocalizerBlock& b) {
  const std::string option = "option --set " + set + ": ";
  const std::size_t eq = set.find('=');
  if (eq == std::string::npos)
    throw config::ConfigError(option + "expected KEY=VALUE, e.g. localizer.csm.linear_window_m=0.4");
  const std::string key = set.substr(0, eq), text = set.substr(eq + 1);
  if (key.rfind(kPrefix, 0) != 0)
    throw config::ConfigError(option + "key '" + key +
                              "': keys are the dotted names of a scenario's localizer: block and start with "
                              "'localizer.' (e.g. localizer.csm.linear_window_m)");
  const std::vector<std::string> parts = split_dots(key.substr(std::string(kPrefix).size()));
  for (const auto& p : parts)
    if (p.empty()) throw config::ConfigError(option + "key '" + key + "': empty name between dots");
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw config::ConfigError(option + "key '" + key + "': the value is not YAML: " + e.msg);
  }
  try {
    read_localizer(config::YamlMap(nest(parts, 0, value), kSetFile, "localizer"), b.map_resolution_m, b.config);
  } catch (const config::ConfigError& e) {
    throw config::ConfigError(option + reader_message(e.what()));
  }
}

}  // namespace

LocalizerBlock apply_localizer_settings(const std::vector<std::string>& sets, LocalizerBlock base) {
  for (const std::string& set : sets) apply_one(set, base);
  return base;
}

std::string setting_text(const SettingValue& v) {
  if (const bool* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (const std::string* s = std::get_if<std::string>(&v)) return *s;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", std::get<double>(v));
  return buf;
}

Json localizer_config_json(const LocalizerBlock& b) {
  Json j = Json::object();
  for (const LocalizerKey& k : localizer_keys()) {
    const SettingValue v = k.get(b);
    if (const bool* x = std::get_if<bool>(&v)) j[k.key] = *x;
    if (const double* x = std::get_if<double>(&v)) j[k.key] = *x;
    if (const std::string* x = std::get_if<std::string>(&v)) j[k.key] = *x;
  }
  return j;
}

}  // namespace hallway::harness
