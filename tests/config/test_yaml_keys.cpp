// The key table (config/yaml_keys.h) against the loaders: every row is accepted at its default, its
// example and its range edges, refused just outside its range with the key named, and every
// block's "allowed here:" list is exactly its rows. The fixtures hold every block of the table.
// One home per default (a block given empty is its struct's defaults) is test_yaml_defaults.cpp.
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>

#include "config/config_error.h"
#include "harness/eval/replay_expect.h"
#include "harness/run/localizer_settings.h"
#include "harness/simulate/scenario.h"
#include "harness/simulate/scenario_keys.h"
#include "localizer/pose2.h"
#include "sim/map_server.h"
#include "sim/world_keys.h"
#include "sim/world_loader.h"
#include "test_support.h"
#include "yaml_key_fixtures.h"

using namespace hallway;
namespace fs = std::filesystem;
using config::KeySpec;
using config::KeyType;
using test::Place;

namespace {

const std::string kScenarioPath = std::string(HALLWAY_SOURCE_DIR) + "/scenarios/key_table_fixture.yaml";

// A loader over one document kind: the fixtures, and the error of loading a (modified) copy.
struct Loader {
  std::string name;
  std::vector<YAML::Node> fixtures;
  std::function<std::string(const YAML::Node&)> error;  // empty when it loads
};

template <typename Load>
std::string error_of(Load load) {
  try {
    load();
  } catch (const config::ConfigError& e) {
    return e.what();
  } catch (const std::logic_error& e) {  // a key the table lacks: a bug, reported as such
    return std::string("LOGIC ERROR ") + e.what();
  }
  return "";
}

Loader scenario_loader() {
  Loader l{"scenario", {}, [](const YAML::Node& root) {
             return error_of([&] { harness::scenario_from_yaml(root, kScenarioPath); });
           }};
  for (const char* f : test::kScenarioFixtures) l.fixtures.push_back(YAML::Load(f));
  return l;
}

// One folder per process (CTest may run the test cases of this file side by side), removed at exit.
const fs::path& temp_dir() {
  static const test::TempDir dir("key_table");
  return dir.path();
}

std::string write_temp(const std::string& name, const YAML::Node& root) {
  fs::create_directories(temp_dir());
  const fs::path path = temp_dir() / name;
  std::ofstream(path) << YAML::Dump(root) << "\n";
  return path.string();
}

Loader world_loader() {
  const std::string image = std::string(HALLWAY_SOURCE_DIR) + "/worlds/office_loop_map.pgm";
  return {"world",
          {YAML::Load(test::kWorldFixture), YAML::Load(test::map_server_fixture(image))},
          [](const YAML::Node& root) { return error_of([&] { sim::load_world(write_temp("world.yaml", root)); }); }};
}

Loader map_server_loader() {
  YAML::Node root =
      YAML::Load(test::map_server_fixture(std::string(HALLWAY_SOURCE_DIR) + "/worlds/office_loop_map.pgm"));
  root.remove("name");
  return {"map_server", {root}, [](const YAML::Node& r) {
            return error_of([&] { sim::load_ros_map(write_temp("map.yaml", r)); });
          }};
}

Loader replay_expect_loader() {
  return {
      "replay expect",
      {YAML::Load("dataset: aces\nmargin: m\ncsm: {max_ape_rmse_translation_m: 1}\n")},
      [](const YAML::Node& r) { return error_of([&] { harness::load_replay_expect(write_temp("expect.yaml", r)); }); }};
}

std::vector<Place> places(const Loader& l, const std::vector<const config::KeyBlock*>& roots) {
  std::vector<Place> out;
  for (std::size_t i = 0; i < l.fixtures.size(); ++i) test::find_places(*roots[i], l.fixtures[i], {}, i, out);
  return out;
}

// The error of the fixture with key set to text (or removed, for an empty text).
std::string try_value(const Loader& l, const Place& p, const std::string& key, const std::string& text) {
  YAML::Node root = YAML::Clone(l.fixtures[p.fixture]);
  YAML::Node at = test::node_at(root, p.steps);
  if (text.empty())
    at.remove(key);
  else
    at[key] = YAML::Load(text);
  return l.error(root);
}

std::string text(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// Just outside [lo, hi]: by one for whole numbers, by a millionth (relative) otherwise.
double outside(double edge, double direction, bool whole) {
  return edge + direction * (whole ? 1.0 : std::max(1e-6, std::abs(edge) * 1e-6));
}

void check_accepted(const Loader& l, const Place& p, const KeySpec& k, const std::string& value, bool strict) {
  const std::string path = test::key_path(p.steps, k.name);
  const std::string error = try_value(l, p, k.name, value);
  INFO(path << " = " << value << ": " << error);
  if (strict)
    CHECK(error.empty());
  else  // an edge may meet another check (range_min_m below range_max_m), never its own range
    CHECK(
        (error.find("key '" + path + "': expected") == std::string::npos && error.find("LOGIC") == std::string::npos));
}

void check_refused(const Loader& l, const Place& p, const KeySpec& k, const std::string& value) {
  const std::string path = test::key_path(p.steps, k.name);
  const std::string error = try_value(l, p, k.name, value);
  INFO(path << " = " << value << " must be refused naming the key; got: " << error);
  CHECK(error.find("key '" + path + "'") != std::string::npos);
}

void check_range(const Loader& l, const Place& p, const KeySpec& k) {
  const bool whole = k.type == KeyType::kInteger;
  if (!k.narrowed) {
    check_accepted(l, p, k, text(k.hi), false);
    check_accepted(l, p, k, text(k.lo_open ? (whole ? k.lo + 1 : k.lo + std::max(1e-9, k.hi * 1e-9)) : k.lo), false);
  }
  check_refused(l, p, k, text(outside(k.hi, 1, whole)));
  check_refused(l, p, k, text(k.lo_open ? k.lo : outside(k.lo, -1, whole)));
  if (whole && k.hi > k.lo + 1) check_refused(l, p, k, text(k.lo + 1.5));
  for (double v : k.only) check_accepted(l, p, k, text(v), true);
  if (k.only.size() >= 2) check_refused(l, p, k, text(0.5 * (k.only[0] + k.only[1])));
}

std::string one_too_many(std::size_t count) {  // "[1, 1, 1]" for a list of 2
  std::string s = "[1";
  for (std::size_t i = 0; i < count; ++i) s += ", 1";
  return s + "]";
}

void check_key(const Loader& l, const Place& p, const KeySpec& k) {
  if (!k.default_text_or_empty().empty() && k.type != KeyType::kText)
    check_accepted(l, p, k, k.default_text_or_empty(), true);
  if (k.type != KeyType::kText && !k.block) check_accepted(l, p, k, k.example, true);
  // Removed; but a world without `image:` is a world of primitives, refused for its other keys.
  if (k.required && !(l.name == "world" && k.name == "image")) check_refused(l, p, k, "");
  switch (k.type) {
    case KeyType::kNumber:
    case KeyType::kInteger:
      if (k.has_range)
        check_range(l, p, k);
      else  // any finite number
        check_refused(l, p, k, "not_a_number");
      break;
    case KeyType::kBoolean:
      check_accepted(l, p, k, "true", true);
      check_accepted(l, p, k, "false", true);
      check_refused(l, p, k, "maybe");
      break;
    case KeyType::kChoice:
      for (const auto& n : k.names) check_accepted(l, p, k, n, false);
      check_refused(l, p, k, "no_such_name");
      break;
    case KeyType::kNames:
      check_refused(l, p, k, "[no_such_name]");
      break;
    case KeyType::kNumbers:
      check_refused(l, p, k, one_too_many(k.count));
      break;
    case KeyType::kPoints:
      check_refused(l, p, k, "[[1, 2, 3]]");
      break;
    case KeyType::kMap:
    case KeyType::kMaps:
      check_refused(l, p, k, "5");
      break;
    case KeyType::kText:
      break;
  }
}

void check_allowed(const Loader& l, const Place& p) {
  const std::string error = try_value(l, p, "no_such_key", "1");
  INFO(l.name << " block " << p.block->id << ": " << error);
  CHECK(error.find("key '" + test::key_path(p.steps, "no_such_key") + "': unknown key; allowed here: ") !=
        std::string::npos);
  CHECK(test::allowed_here(error) == p.block->names());
}

struct Case {
  Loader loader;
  std::vector<const config::KeyBlock*> roots;  // per fixture
};

std::vector<Case> cases() {
  return {{scenario_loader(), {&harness::scenario_keys(), &harness::scenario_keys()}},
          {world_loader(), {&sim::world_keys(), &sim::world_map_server_keys()}},
          {map_server_loader(), {&sim::map_server_keys()}},
          {replay_expect_loader(), {&harness::replay_expect_keys()}}};
}

}  // namespace

TEST_CASE("the key table fixtures load and hold every block of the table", "[keys]") {
  for (const Case& c : cases()) {
    std::set<const config::KeyBlock*> table, found;
    for (const auto* root : c.roots) test::table_blocks(*root, table);
    for (const Place& p : places(c.loader, c.roots)) found.insert(p.block);
    for (const auto& f : c.loader.fixtures) CHECK(c.loader.error(f).empty());
    for (const auto* b : table) {
      INFO(c.loader.name << " block " << b->id << " is in no fixture");
      CHECK(found.count(b) == 1);
    }
  }
}

TEST_CASE("every key of the key table is accepted at its default example and range edges", "[keys]") {
  std::size_t keys = 0;
  for (const Case& c : cases())
    for (const Place& p : places(c.loader, c.roots))
      for (const KeySpec& k : p.block->keys) {
        check_key(c.loader, p, k);
        ++keys;
      }
  CHECK(keys > 230);  // 202 scenario keys, 35 of worlds and map_server files, the replay bounds
}

TEST_CASE("every block's allowed here list is exactly the key table's names for it", "[keys]") {
  for (const Case& c : cases())
    for (const Place& p : places(c.loader, c.roots)) check_allowed(c.loader, p);
}

TEST_CASE("a key a loader reads without a row in the table is a logic error not a silent key", "[keys]") {
  config::KeyBlock block{"probe", "a block", {KeySpec::number("known", "m", 1.0).in(0.0, 2.0)}};
  config::YamlMap y(YAML::Load("{known: 1.5}"), "probe.yaml", "", &block);
  CHECK(y.number("known") == 1.5);
  CHECK_THROWS_AS(y.number("unknown", 1.0), std::logic_error);
  CHECK_THROWS_WITH(y.number("known", 0.0, 0.0, 1.0), Catch::Contains("expected a number in [0, 1]"));
  config::YamlMap z(YAML::Load("{known: 3}"), "probe.yaml", "", &block);
  CHECK_THROWS_WITH(z.number("known"), "probe.yaml:1: key 'known': expected a number in [0, 2], got 3");
}
