// The committed docs/yaml-reference.md and docs/*.schema.json against the key table: every key
// documented and in the schema with the table's default, range and names; and the example files
// (scenarios/*.yaml, worlds/*.yaml) valid by the schemas. (CTest's docs_up_to_date also checks
// that the files are exactly what hallway_docs prints.)
#include <yaml-cpp/yaml.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "config/config_error.h"
#include "harness/eval/replay_expect.h"
#include "harness/simulate/scenario_keys.h"
#include "json_schema_lite.h"
#include "sim/world_keys.h"
#include "sim/world_loader.h"
#include "tools/yaml_json.h"
#include "yaml_key_fixtures.h"

using namespace hallway;
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using config::KeySpec;
using config::KeyType;

namespace {

const fs::path kSource = HALLWAY_SOURCE_DIR;

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Json read_json(const fs::path& p) { return Json::parse(read_text(p)); }

Json yaml_file_json(const fs::path& p) { return tools::yaml_to_json(YAML::LoadFile(p.string())); }

Json number_json(double v) { return tools::yaml_text_to_json(config::number_text(v)); }

void check_key_schema(const KeySpec& k, const Json& s, const std::string& where);

// The object schema of a block: its properties are the block's keys, in order, and nothing else.
void check_block_schema(const config::KeyBlock& b, const Json& s, const std::string& where) {
  INFO(where << " (block " << b.id << ")");
  REQUIRE(s.contains("properties"));
  std::vector<std::string> props, names, required, wanted;
  for (auto it = s["properties"].begin(); it != s["properties"].end(); ++it) props.push_back(it.key());
  for (const KeySpec& k : b.keys) {
    names.push_back(k.name);
    if (k.required) wanted.push_back(k.name);
  }
  CHECK(props == names);
  CHECK(s.value("additionalProperties", true) == false);
  for (const auto& r : s.value("required", Json::array())) required.push_back(r.get<std::string>());
  CHECK(required == wanted);
  for (const KeySpec& k : b.keys)
    if (s["properties"].contains(k.name)) check_key_schema(k, s["properties"][k.name], where + "." + k.name);
}

void check_key_schema(const KeySpec& k, const Json& s, const std::string& where) {
  INFO(where);
  const std::string d = k.default_text_or_empty();
  CHECK(s.contains("default") == !d.empty());
  if (!d.empty()) CHECK(s["default"] == tools::yaml_text_to_json(d));
  if (k.has_range) {  // a list's range holds for each of its numbers
    const Json& r = k.type == KeyType::kNumbers ? s["items"] : k.type == KeyType::kPoints ? s["items"]["items"] : s;
    CHECK(r.value(k.lo_open ? "exclusiveMinimum" : "minimum", Json()) == number_json(k.lo));
    CHECK(r.value("maximum", Json()) == number_json(k.hi));
  }
  if (k.type == KeyType::kChoice) CHECK(s.value("enum", Json()) == Json(k.names));
  if (k.type == KeyType::kNames) CHECK(s["items"].value("enum", Json()) == Json(k.names));
  if (k.type == KeyType::kMap) check_block_schema(*k.block, s, where);
  if (k.type == KeyType::kMaps) check_block_schema(*k.block, s["items"], where + "[]");
}

void blocks_of(const config::KeyBlock& b, std::vector<const config::KeyBlock*>& out) {
  if (std::find(out.begin(), out.end(), &b) != out.end()) return;
  out.push_back(&b);
  for (const KeySpec& k : b.keys)
    if (k.block) blocks_of(*k.block, out);
}

std::vector<std::string> problems_of(const Json& schema, const Json& value) { return test::validate(schema, value); }

}  // namespace

TEST_CASE("the committed JSON Schemas hold every key with the table's default range and names", "[keys][docs]") {
  const Json scenario = read_json(kSource / "docs/hallway-scenario.schema.json");
  CHECK(scenario["$schema"] == "http://json-schema.org/draft-07/schema#");
  check_block_schema(harness::scenario_keys(), scenario, "scenario");
  const Json world = read_json(kSource / "docs/hallway-world.schema.json");
  check_block_schema(sim::world_map_server_keys(), world["then"], "world (map_server)");
  check_block_schema(sim::world_keys(), world["else"], "world");
  const Json expect = read_json(kSource / "docs/hallway-replay-expect.schema.json");
  check_block_schema(harness::replay_expect_keys(), expect, "replay expect");
}

TEST_CASE("the committed reference documents every key of every block with its default and range", "[keys][docs]") {
  const std::string doc = read_text(kSource / "docs/yaml-reference.md");
  std::vector<const config::KeyBlock*> blocks;
  blocks_of(harness::scenario_keys(), blocks);
  blocks_of(sim::world_keys(), blocks);
  blocks_of(sim::world_map_server_keys(), blocks);
  blocks_of(harness::replay_expect_keys(), blocks);
  for (const auto* b : blocks) {
    const std::size_t at = doc.find("### `" + b->id + "`\n");
    INFO("block " << b->id);
    REQUIRE(at != std::string::npos);
    const std::string section = doc.substr(at, doc.find("\n### ", at + 1) - at);
    for (const KeySpec& k : b->keys) {
      const std::size_t row = section.find("| `" + k.name + "` |");
      INFO("key " << k.name);
      REQUIRE(row != std::string::npos);
      const std::string line = section.substr(row, section.find('\n', row) - row);
      if (!k.default_text_or_empty().empty()) CHECK_THAT(line, Catch::Contains("`" + k.default_text_or_empty() + "`"));
      if (k.required) CHECK_THAT(line, Catch::Contains("**required**"));
      CHECK_THAT(line, Catch::Contains(k.allowed_text()));
    }
  }
}

TEST_CASE("the example scenarios worlds and replay bounds are valid by the JSON Schemas", "[keys][docs]") {
  const Json scenario = read_json(kSource / "docs/hallway-scenario.schema.json");
  const Json world = read_json(kSource / "docs/hallway-world.schema.json");
  const Json expect = read_json(kSource / "docs/hallway-replay-expect.schema.json");
  std::size_t files = 0;
  for (const auto& [folder, schema] :
       {std::pair{"scenarios", &scenario}, std::pair{"worlds", &world}, std::pair{"tests/expect", &expect}}) {
    for (const auto& e : fs::directory_iterator(kSource / folder)) {
      if (e.path().extension() != ".yaml") continue;
      const auto problems = problems_of(*schema, yaml_file_json(e.path()));
      INFO(e.path().string() << ": " << (problems.empty() ? "" : problems.front()));
      CHECK(problems.empty());
      ++files;
    }
  }
  CHECK(files >= 14);
  for (const char* f : test::kScenarioFixtures) CHECK(problems_of(scenario, tools::yaml_text_to_json(f)).empty());
  CHECK(problems_of(world, tools::yaml_text_to_json(test::kWorldFixture)).empty());
}

TEST_CASE("the JSON Schemas refuse an unknown key a value out of range and a world mixing image and walls",
          "[keys][docs]") {
  const Json scenario = read_json(kSource / "docs/hallway-scenario.schema.json");
  const Json world = read_json(kSource / "docs/hallway-world.schema.json");
  Json s = yaml_file_json(kSource / "scenarios/corridor70.yaml");
  REQUIRE(problems_of(scenario, s).empty());
  Json typo = s, range = s, missing = s, name = s;
  typo["lidar"] = {{"rate_hertz", 25}};
  CHECK_THAT(problems_of(scenario, typo).at(0), Catch::Contains("unknown key rate_hertz"));
  range["localizer"] = {{"csm", {{"linear_window_m", 9}}}};
  CHECK_THAT(problems_of(scenario, range).at(0), Catch::Contains("$.localizer.csm.linear_window_m: above maximum"));
  missing.erase("world");
  CHECK_THAT(problems_of(scenario, missing).at(0), Catch::Contains("missing required world"));
  name["variants"] = {"csm", "best"};
  CHECK_THAT(problems_of(scenario, name).at(0), Catch::Contains("$.variants[1]"));
  Json w = yaml_file_json(kSource / "worlds/office_loop_map.yaml");
  REQUIRE(problems_of(world, w).empty());
  w["walls"] = Json::array();
  CHECK_THAT(problems_of(world, w).at(0), Catch::Contains("unknown key walls"));
}

TEST_CASE("a world value the loader refuses by its range the world schema refuses too", "[keys][docs]") {
  const Json schema = read_json(kSource / "docs/hallway-world.schema.json");
  const fs::path dir = fs::temp_directory_path() / "hallway_schema_ranges";
  fs::create_directories(dir);
  const std::string wall = "walls: [{from: [0, 0], to: [5, 0]}]\n";
  for (const std::string& text : {
           std::string("walls: [{from: [0, 0], to: [5, 0], thickness: 0.000001}]\n"),
           std::string("walls: [{from: [0, 0], to: [5, 0], openings: [{at: 2, width: 0.001}]}]\n"),
           wall + "boxes: [{center: [1, 1], size: [-1, 1]}]\n",
           wall + "boxes: [{center: [1, 1], size: [0.000000001, 1]}]\n",
           wall + "boxes: [{center: [20000, 1], size: [1, 1]}]\n",
           std::string("walls: [{from: [0, 0], to: [20000, 0]}]\n"),
           wall + "polygons: [{points: [[0, 0], [1, 0], [0.5, 20000]]}]\n",
       }) {
    INFO(text);
    const fs::path file = dir / "w.yaml";
    std::ofstream(file) << text;
    CHECK_THROWS_AS(sim::load_world(file.string()), config::ConfigError);
    CHECK_FALSE(problems_of(schema, yaml_file_json(file)).empty());
  }
  fs::remove_all(dir);
}
