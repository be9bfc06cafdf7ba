// A YAML document as JSON, the way YAML's core schema types a plain scalar: true/false as
// booleans, numbers as numbers (whole ones as integers), anything else as text. Shared by
// hallway_docs (examples and defaults in the schemas) and the schema test (tests/config/test_yaml_keys.cpp).
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>

namespace hallway::tools {

inline nlohmann::ordered_json yaml_to_json(const YAML::Node& n) {
  if (n.IsMap()) {
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    for (const auto& kv : n) j[kv.first.as<std::string>()] = yaml_to_json(kv.second);
    return j;
  }
  if (n.IsSequence()) {
    nlohmann::ordered_json j = nlohmann::ordered_json::array();
    for (const auto& item : n) j.push_back(yaml_to_json(item));
    return j;
  }
  if (!n.IsScalar()) return nullptr;
  const std::string& s = n.Scalar();
  if (n.Tag() == "!") return s;  // quoted: always text
  if (s == "true" || s == "True") return true;
  if (s == "false" || s == "False") return false;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (!s.empty() && *end == '\0' && std::isfinite(v)) {
    if (v == std::floor(v) && std::abs(v) < 1e15 && s.find_first_of(".eE") == std::string::npos)
      return static_cast<long long>(v);
    return v;
  }
  return s;
}

// The value of a YAML text such as "[0.1, 0, 0]" or "0.4".
inline nlohmann::ordered_json yaml_text_to_json(const std::string& text) { return yaml_to_json(YAML::Load(text)); }

}  // namespace hallway::tools
