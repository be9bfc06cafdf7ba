// A scenario: what is simulated (world, robot, sensors), how the robot drives, which localizer
// variants run with which settings, and the bounds CI asserts (`expect:`).
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "config/yaml_reader.h"
#include "harness/eval/bounds.h"
#include "localizer/variants.h"
#include "sim/mapping_drive.h"
#include "sim/simulation.h"
#include "sim/world.h"
#include "sim/world_loader.h"

namespace hallway::harness {

struct Scenario {
  std::string name;  // file name without .yaml
  std::string file;
  std::string description;
  sim::WorldDef world;
  sim::SimConfig sim;
  std::vector<std::uint64_t> seeds;  // default seeds, --seed/--seeds override
  double map_resolution_m = 0.05;
  localizer::LocalizerConfig localizer;
  std::vector<std::string> variants = {"odometry", "csm"};  // the localizer variants run
  Expectations expect;
  bool unknown_start = false;  // `localizer_start: unknown`: the variants begin without a pose
  // `map: {source: mapping_drive, ...}`: the localizer's map is made by a simulated mapping drive
  // (sim/mapping_drive.h) instead of from the world's geometry.
  std::optional<sim::MappingDrive> mapping_drive;
};

// The localizer's map of a scenario: the world's (sim::world_map) or its mapping drive's.
localizer::OccupancyGrid scenario_map(const Scenario& scenario);

// Throws config::ConfigError naming file, line and key on any bad input. Paths in the file (the
// world) are relative to the scenario's folder.
Scenario load_scenario(const std::string& path);
// How a scenario gets its world from the world file's path: sim::load_world, or a WorldMemo.
using WorldSource = std::function<sim::WorldDef(const std::string& path)>;

// Reads each world file once and hands out copies: a sweep's combinations and the fuzz target's
// inputs name the same few worlds. A refusal is remembered too (its message, thrown again as the
// same config::ConfigError). At most `capacity` files are kept; past that it reads afresh.
class WorldMemo {
 public:
  explicit WorldMemo(std::size_t capacity = 16) : capacity_(capacity) {}
  sim::WorldDef operator()(const std::string& path);

 private:
  struct Entry {
    std::optional<sim::WorldDef> world;
    std::string refusal;  // the ConfigError's message when world is empty
  };
  static sim::WorldDef world_of(Entry entry);  // the world, or its refusal thrown again
  std::size_t capacity_;
  std::map<std::string, Entry> entries_;
};

// The same from an already parsed document (e.g. a sweep's modified copy); path names the file
// in messages and anchors relative paths; worlds come from `world`.
Scenario scenario_from_yaml(const YAML::Node& root, const std::string& path,
                            const WorldSource& world = sim::load_world);

}  // namespace hallway::harness
