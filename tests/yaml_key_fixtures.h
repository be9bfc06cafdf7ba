// Fixtures of the key table tests: files that hold every block of the key table at least once,
// each one loadable as it is, and the walk that finds each block's first place in them.
#pragma once

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <variant>
#include <vector>

#include "config/yaml_keys.h"

namespace hallway::test {

// Scenarios (as if in scenarios/): every scenario block; the second drives by commands, since a
// route has waypoints or commands, not both.
inline const char* const kScenarioFixtures[] = {
    R"(description: every block
world: ../worlds/corridor70.yaml
seed: 3
seeds: 2
robot: {max_speed_mps: 0.7}
encoders: {scale_sigma: 0.002}
gyro: {bias_deg_s: 0}
odometry_heading: gyro
lidar: {fov_deg: 270, mount: [0.1, 0, 0]}
start: [2.0, 0.0, 0.0]
route: {speed_mps: 0.5, waypoints: [[68.5, 0.0], [1.5, 0.0]]}
max_duration_s: 600
localizer_start: known
kidnap: [{at_s: 30, pose: [40, 0, 0], resume_waypoint: 1}]
people: [{from: [20, -0.5], to: [30, -0.5]}]
faults:
  lidar_blind: [{at_s: 10, duration_s: 1}]
  dust: [{at_s: 20, duration_s: 1}]
  wheel_slip: [{at_s: 30, duration_s: 1}]
  push: [{at_s: 40, duration_s: 1}]
  odometry_lie: [{at_s: 45, duration_s: 1}]
  odometry_jump: [{at_s: 50, step: [0.1, 0, 1]}]
  beam_dropout: 0.01
clutter:
  walls: [{from: [4, 0.5], to: [7, 0.5], side: left, openings: [{at: 1.5, width: 0.3}]}]
  boxes: [{center: [12.5, -0.65], size: [0.5, 0.5]}]
  cylinders: [{center: [27.5, 0.8], radius: 0.15}]
  polygons: [{points: [[50, 0.6], [51, 0.6], [50.5, 0.9]]}]
map: {source: mapping_drive}
localizer: {map_resolution_m: 0.05, csm: {}, segmentation: {}, linefit: {}, environment: {}, fusion: {},
            ransac: {}, icp: {}, gate: {}, odometry_check: {}, recovery: {}}
variants: [odometry, csm, csm_linefit]
expect:
  margin: none
  ratios: [{variant: csm_linefit, over: csm, max_translation: 2}]
  csm: {max_rmse_translation_m: 1}
  externals: [{variant: mine, max_rmse_translation_m: 1}]
)",
    R"(world: ../worlds/corridor70.yaml
start: [1.0, 0.0, 0.0]
route: {commands: [{duration_s: 2, v_mps: 0.2}]}
)"};

// A world of primitives and a map_server world; load_world reads files, so the tests write them.
inline const char* const kWorldFixture = R"(name: fixture
walls: [{from: [0, -1], to: [10, -1], side: right, openings: [{at: 5, width: 1}]},
        {from: [0, 1], to: [10, 1]}]
boxes: [{center: [2, 0], size: [0.5, 0.5]}]
cylinders: [{center: [3, 0.5], radius: 0.2}]
polygons: [{points: [[6, 0], [7, 0], [6.5, 0.5]]}]
)";
inline std::string map_server_fixture(const std::string& image) {
  return "name: map\nimage: " + image +
         "\nresolution: 0.05\norigin: [-0.225, -0.225, 0.0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: "
         "0\nmode: trinary\n";
}

// Where a block sits in a document: keys and list indices from the root.
using Step = std::variant<std::string, int>;
struct Place {
  const config::KeyBlock* block;
  std::vector<Step> steps;
  std::size_t fixture;  // which document
};

inline YAML::Node node_at(YAML::Node root, const std::vector<Step>& steps) {
  YAML::Node n = root;
  for (const Step& s : steps) {
    if (const std::string* k = std::get_if<std::string>(&s))
      n.reset(n[*k]);
    else
      n.reset(n[std::get<int>(s)]);
  }
  return n;
}

// "faults.dust[0].fraction": the key path a loader's message names.
inline std::string key_path(const std::vector<Step>& steps, const std::string& key) {
  std::string p;
  for (const Step& s : steps) {
    if (const std::string* k = std::get_if<std::string>(&s))
      p += (p.empty() ? "" : ".") + *k;
    else
      p += "[" + std::to_string(std::get<int>(s)) + "]";
  }
  return p.empty() ? key : p + "." + key;
}

// The first place of every block in the documents (block by block, depth first).
inline void find_places(const config::KeyBlock& block, const YAML::Node& node, std::vector<Step> steps,
                        std::size_t fixture, std::vector<Place>& out) {
  // A block seen before keeps its first place, but its sub-maps may be new here (route.commands).
  bool seen = false;
  for (const Place& p : out) seen = seen || p.block == &block;
  if (!seen) out.push_back({&block, steps, fixture});
  for (const config::KeySpec& k : block.keys) {
    if (!k.block || !node[k.name]) continue;
    std::vector<Step> next = steps;
    next.emplace_back(k.name);
    if (k.type == config::KeyType::kMaps) {
      if (node[k.name].size() == 0) continue;
      next.emplace_back(0);
      find_places(*k.block, node[k.name][0], next, fixture, out);
    } else {
      find_places(*k.block, node[k.name], next, fixture, out);
    }
  }
}

// Every block reachable from root in the table.
inline void table_blocks(const config::KeyBlock& root, std::set<const config::KeyBlock*>& out) {
  if (!out.insert(&root).second) return;
  for (const config::KeySpec& k : root.keys)
    if (k.block) table_blocks(*k.block, out);
}

}  // namespace hallway::test
