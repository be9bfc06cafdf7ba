// The reference and the JSON Schemas of the YAML a user writes, printed from the key table
// (config/yaml_keys.h). tools/gen_docs.cpp writes them to docs/ or checks the committed copies.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "config/yaml_keys.h"

namespace hallway::tools {

// Every block reachable from root, root first, each once (depth first, in key order).
std::vector<const config::KeyBlock*> blocks_under(const config::KeyBlock& root);

// docs/yaml-reference.md.
std::string reference_markdown();

// docs/hallway-scenario.schema.json and docs/hallway-world.schema.json (JSON Schema draft-07).
nlohmann::ordered_json scenario_schema();
nlohmann::ordered_json world_schema();
nlohmann::ordered_json replay_expect_schema();                       // docs/hallway-replay-expect.schema.json
nlohmann::ordered_json block_schema(const config::KeyBlock& block);  // one map's object schema

}  // namespace hallway::tools
