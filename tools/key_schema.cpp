// JSON Schema draft-07: the dialect yaml-language-server (redhat.vscode-yaml) and most editors
// support best. Sub-maps are inlined, not $ref'd, since draft-07 ignores a $ref's sibling
// `description` and editors then show no help on the key.
#include <algorithm>

#include "harness/eval/replay_expect.h"
#include "harness/simulate/scenario_keys.h"
#include "sim/world_keys.h"
#include "tools/key_docs.h"
#include "tools/yaml_json.h"

namespace hallway::tools {
namespace {

using Json = nlohmann::ordered_json;
using config::KeySpec;
using config::KeyType;

constexpr const char* kDialect = "http://json-schema.org/draft-07/schema#";

// The doc line with the unit and any further constraint, as editors show it on hover.
std::string description(const KeySpec& k) {
  std::string d = k.doc;
  if (!k.unit.empty()) d += " [" + k.unit + "]";
  if (!k.note.empty()) d += ". Also: " + k.note;
  return d;
}

Json number_schema(const KeySpec& k) {
  Json j{{"type", k.type == KeyType::kInteger ? "integer" : "number"}};
  if (k.has_range) {
    j[k.lo_open ? "exclusiveMinimum" : "minimum"] = yaml_text_to_json(config::number_text(k.lo));
    j["maximum"] = yaml_text_to_json(config::number_text(k.hi));
  }
  if (!k.only.empty()) {
    j["enum"] = Json::array();
    for (double v : k.only) j["enum"].push_back(yaml_text_to_json(config::number_text(v)));
  }
  return j;
}

// A list of count numbers, each within the row's range when it has one.
Json numbers_schema(std::size_t count, const KeySpec* range = nullptr) {
  Json item{{"type", "number"}};
  if (range && range->has_range) {
    item[range->lo_open ? "exclusiveMinimum" : "minimum"] = yaml_text_to_json(config::number_text(range->lo));
    item["maximum"] = yaml_text_to_json(config::number_text(range->hi));
  }
  return {{"type", "array"}, {"items", item}, {"minItems", count}, {"maxItems", count}};
}

Json names_schema(const std::vector<std::string>& names) { return {{"type", "string"}, {"enum", names}}; }

Json value_schema(const KeySpec& k) {
  switch (k.type) {
    case KeyType::kNumber:
    case KeyType::kInteger:
      return number_schema(k);
    case KeyType::kBoolean:
      return {{"type", "boolean"}};
    case KeyType::kText:
      return {{"type", "string"}};
    case KeyType::kChoice:
      return names_schema(k.names);
    case KeyType::kNumbers:
      return numbers_schema(k.count, &k);
    case KeyType::kPoints:
      return {{"type", "array"}, {"minItems", 1}, {"items", numbers_schema(2, &k)}};
    case KeyType::kNames:
      return {{"type", "array"}, {"minItems", 1}, {"items", names_schema(k.names)}};
    case KeyType::kMap:
      return block_schema(*k.block);
    case KeyType::kMaps:
      return {{"type", "array"}, {"items", block_schema(*k.block)}};
  }
  return Json::object();
}

Json key_schema(const KeySpec& k) {
  Json j{{"description", description(k)}};
  j.update(value_schema(k));
  j["description"] = description(k);  // a sub-map's own title yields to the key's line
  if (!k.default_text_or_empty().empty()) j["default"] = yaml_text_to_json(k.default_text_or_empty());
  if (!k.example.empty()) j["examples"] = Json::array({yaml_text_to_json(k.example)});
  return j;
}

}  // namespace

Json block_schema(const config::KeyBlock& block) {
  Json props = Json::object();
  Json required = Json::array();
  for (const KeySpec& k : block.keys) {
    props[k.name] = key_schema(k);
    if (k.required) required.push_back(k.name);
  }
  Json j{{"type", "object"}, {"description", block.title}, {"properties", props}};
  if (!required.empty()) j["required"] = required;
  j["additionalProperties"] = false;  // the loaders reject unknown keys (yaml_reader.h)
  return j;
}

Json scenario_schema() {
  Json j{{"$schema", kDialect},
         {"$id", "https://hallway.invalid/docs/hallway-scenario.schema.json"},
         {"title", "hallway scenario"}};
  j.update(block_schema(harness::scenario_keys()));
  return j;
}

Json replay_expect_schema() {
  Json j{{"$schema", kDialect},
         {"$id", "https://hallway.invalid/docs/hallway-replay-expect.schema.json"},
         {"title", "hallway replay bounds"}};
  j.update(block_schema(harness::replay_expect_keys()));
  return j;
}

// A world is either primitives or a map_server map: `image:` decides which keys are allowed.
Json world_schema() {
  return {{"$schema", kDialect},
          {"$id", "https://hallway.invalid/docs/hallway-world.schema.json"},
          {"title", "hallway world"},
          {"description", "A world of primitives, or (with image:) a ROS map_server map"},
          {"type", "object"},
          {"if", {{"required", {"image"}}}},
          {"then", block_schema(sim::world_map_server_keys())},
          {"else", block_schema(sim::world_keys())}};
}

std::vector<const config::KeyBlock*> blocks_under(const config::KeyBlock& root) {
  std::vector<const config::KeyBlock*> out{&root};
  for (std::size_t i = 0; i < out.size(); ++i) {
    std::vector<const config::KeyBlock*> children;
    for (const KeySpec& k : out[i]->keys)
      if (k.block && std::find(out.begin(), out.end(), k.block) == out.end() &&
          std::find(children.begin(), children.end(), k.block) == children.end())
        children.push_back(k.block);
    out.insert(out.begin() + std::ptrdiff_t(i) + 1, children.begin(), children.end());
  }
  return out;
}

}  // namespace hallway::tools
