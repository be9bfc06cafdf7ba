// A validator for the subset of JSON Schema draft-07 that hallway's schemas use (type,
// properties, required, additionalProperties: false, enum, minimum, exclusiveMinimum, maximum,
// items, minItems, maxItems, if/then/else), so the tests can check the example files against
// docs/*.schema.json without a validator package. Returns the first few problems, with paths.
#pragma once

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hallway::test {

using SchemaJson = nlohmann::ordered_json;

inline bool type_is(const SchemaJson& v, const std::string& type) {
  if (type == "object") return v.is_object();
  if (type == "array") return v.is_array();
  if (type == "number") return v.is_number();
  if (type == "integer")
    return v.is_number_integer() || (v.is_number_float() && v.get<double>() == double(v.get<long long>()));
  if (type == "string") return v.is_string();
  if (type == "boolean") return v.is_boolean();
  return false;
}

inline void validate(const SchemaJson& s, const SchemaJson& v, const std::string& path,
                     std::vector<std::string>& problems) {
  const auto fail = [&](const std::string& what) { problems.push_back(path + ": " + what); };
  if (s.contains("type") && !type_is(v, s["type"])) return fail("not of type " + s["type"].get<std::string>());
  if (s.contains("enum") && std::find(s["enum"].begin(), s["enum"].end(), v) == s["enum"].end())
    fail(v.dump() + " not one of " + s["enum"].dump());
  if (v.is_number()) {
    const double x = v.get<double>();
    if (s.contains("minimum") && x < s["minimum"].get<double>()) fail("below minimum");
    if (s.contains("exclusiveMinimum") && x <= s["exclusiveMinimum"].get<double>()) fail("not above exclusiveMinimum");
    if (s.contains("maximum") && x > s["maximum"].get<double>()) fail("above maximum");
  }
  if (v.is_array()) {
    if (s.contains("minItems") && v.size() < s["minItems"].get<std::size_t>()) fail("too few items");
    if (s.contains("maxItems") && v.size() > s["maxItems"].get<std::size_t>()) fail("too many items");
    if (s.contains("items"))
      for (std::size_t i = 0; i < v.size(); ++i)
        validate(s["items"], v[i], path + "[" + std::to_string(i) + "]", problems);
  }
  if (v.is_object()) {
    for (const auto& r : s.value("required", SchemaJson::array()))
      if (!v.contains(r.get<std::string>())) fail("missing required " + r.get<std::string>());
    const SchemaJson props = s.value("properties", SchemaJson::object());
    for (auto it = v.begin(); it != v.end(); ++it) {
      if (props.contains(it.key()))
        validate(props[it.key()], it.value(), path + "." + it.key(), problems);
      else if (s.contains("additionalProperties") && s["additionalProperties"] == false)
        fail("unknown key " + it.key());
    }
  }
  if (s.contains("if")) {
    std::vector<std::string> probe;
    validate(s["if"], v, path, probe);
    const char* branch = probe.empty() ? "then" : "else";
    if (s.contains(branch)) validate(s[branch], v, path, problems);
  }
}

inline std::vector<std::string> validate(const SchemaJson& schema, const SchemaJson& value) {
  std::vector<std::string> problems;
  validate(schema, value, "$", problems);
  return problems;
}

}  // namespace hallway::test
