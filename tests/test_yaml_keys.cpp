// The key table (config/yaml_keys.h) against the loaders: every row is accepted at its default, its
// example and its range edges, refused just outside its range with the key named, and every
// block's "allowed here:" list is exactly its rows. The fixtures hold every block of the table.
// And one home per default: a block given empty is its default-constructed struct, field by field.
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

// The names after "allowed here: " in the message.
std::vector<std::string> allowed_list(const std::string& message) {
  const std::string marker = "allowed here: ";
  const std::size_t at = message.find(marker);
  if (at == std::string::npos) return {};
  std::vector<std::string> out;
  std::stringstream s(message.substr(at + marker.size()));
  for (std::string k; std::getline(s, k, ',');) out.push_back(k.substr(k.find_first_not_of(' ')));
  return out;
}

void check_allowed(const Loader& l, const Place& p) {
  const std::string error = try_value(l, p, "no_such_key", "1");
  INFO(l.name << " block " << p.block->id << ": " << error);
  CHECK(error.find("key '" + test::key_path(p.steps, "no_such_key") + "': unknown key; allowed here: ") !=
        std::string::npos);
  CHECK(allowed_list(error) == p.block->names());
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

// One home per default (issue 14, item 2): a block given empty takes every field from its struct's
// default-constructed member, never from a value retyped in the loader or the key table.
namespace {

// The scenario with every block that has struct defaults given empty (the route and the people
// need their required keys).
YAML::Node empty_blocks_scenario(bool empty_localizer_sections) {
  YAML::Node root = YAML::Load(R"(world: ../worlds/corridor70.yaml
start: [1.0, 0.0, 0.0]
robot: {}
encoders: {}
gyro: {}
lidar: {}
route: {waypoints: [[68.5, 0.0]]}
people: [{from: [20, 0.5], to: [30, 0.5]}]
faults:
  dust: [{at_s: 20, duration_s: 1}]
  wheel_slip: [{at_s: 30, duration_s: 1}]
  push: [{at_s: 40, duration_s: 1}]
clutter:
  walls: [{from: [4, 0.5], to: [7, 0.5], openings: [{at: 1.5}]}]
map: {source: mapping_drive}
localizer: {}
)");
  if (empty_localizer_sections)
    for (const char* s :
         {"csm", "segmentation", "linefit", "environment", "fusion", "ransac", "icp", "gate", "recovery"})
      root["localizer"][s] = YAML::Node(YAML::NodeType::Map);
  return root;
}

#define SAME(field) CHECK(got.field == def.field)

void check_sim_defaults(const sim::SimConfig& got) {
  const sim::SimConfig def;
  SAME(robot.wheel_separation_m);
  SAME(robot.wheel_radius_m);
  SAME(robot.body_radius_m);
  SAME(robot.mass_kg);
  SAME(robot.max_speed_mps);
  SAME(robot.max_turn_rate_rad_s);
  SAME(robot.max_accel_mps2);
  SAME(robot.max_turn_accel_rad_s2);
  SAME(encoders.ticks_per_revolution);
  SAME(encoders.scale_sigma);
  SAME(encoders.slip_sigma_sqrt_m);
  SAME(gyro.noise_sigma_rad_s);
  SAME(gyro.bias_rad_s);
  SAME(gyro.bias_sigma_rad_s);
  SAME(heading);
  SAME(lidar.fov_rad);
  SAME(lidar.resolution_rad);
  SAME(lidar.rate_hz);
  SAME(lidar.range_min_m);
  SAME(lidar.range_max_m);
  SAME(lidar.range_sigma_m);
  SAME(lidar.bearing_sigma_rad);
  SAME(lidar.systematic_m);
  SAME(lidar.T_base_laser.x);
  SAME(lidar.T_base_laser.y);
  SAME(lidar.T_base_laser.theta);
  SAME(tracker.cruise_speed_mps);
  SAME(tracker.turn_rate_rad_s);
  SAME(tracker.reach_tolerance_m);
  SAME(tracker.turn_in_place_above_rad);
  SAME(tracker.heading_gain);
  SAME(tracker.slow_down_m);
  SAME(physics_rate_hz);
  SAME(odometry_rate_hz);
  SAME(max_duration_s);
  SAME(people_stop_distance_m);
  CHECK(got.kidnaps.empty());
  CHECK(got.commands.empty());
  CHECK(got.faults.lidar_blind.empty());
  SAME(faults.beam_dropout);
}

void check_disturbance_defaults(const sim::SimConfig& s) {
  REQUIRE(s.people.size() == 1);
  {
    const sim::Pedestrian def, &got = s.people[0];
    SAME(speed_mps);
    SAME(radius_m);
    SAME(start_s);
    SAME(pause_s);
    SAME(mass_kg);
  }
  REQUIRE(s.faults.dust.size() == 1);
  {
    const sim::DustBurst def, &got = s.faults.dust[0];
    SAME(fraction);
    SAME(max_range_m);
  }
  REQUIRE(s.faults.wheel_slip.size() == 1);
  {
    const sim::WheelSlip def, &got = s.faults.wheel_slip[0];
    SAME(slip);
  }
  REQUIRE(s.faults.push.size() == 1);
  {
    const sim::Push def, &got = s.faults.push[0];
    SAME(v_mps);
    SAME(w_rad_s);
  }
  // The wall and its opening: the geometry of WallDef's and OpeningDef's own defaults.
  sim::WallDef wall;
  wall.from = {4.0, 0.5};
  wall.to = {7.0, 0.5};
  sim::OpeningDef opening;
  opening.at_m = 1.5;
  wall.openings.push_back(opening);
  localizer::Geometry expected;
  sim::add_wall(wall, expected);
  REQUIRE(s.clutter.polygons.size() == expected.polygons.size());
  for (std::size_t i = 0; i < expected.polygons.size(); ++i) {
    REQUIRE(s.clutter.polygons[i].vertices.size() == expected.polygons[i].vertices.size());
    for (std::size_t j = 0; j < expected.polygons[i].vertices.size(); ++j)
      CHECK(s.clutter.polygons[i].vertices[j] == expected.polygons[i].vertices[j]);
  }
}

void check_mapping_drive_defaults(const harness::Scenario& sc) {
  REQUIRE(sc.mapping_drive);
  const sim::MappingDrive def, &got = *sc.mapping_drive;
  SAME(speed_mps);
  SAME(seed);
  SAME(scan_spacing_m);
  SAME(translation_sigma_m);
  SAME(rotation_sigma_rad);
  SAME(correlation_m);
}

// The matching half of the localizer block: the field, CSM, the scan's lines, the environment.
void check_matching_defaults(const localizer::LocalizerConfig& got) {
  const localizer::LocalizerConfig def;
  SAME(field.sigma_m);
  SAME(csm.linear_window_m);
  SAME(csm.angular_window_rad);
  SAME(csm.angular_step_rad);
  SAME(csm.min_angular_step_rad);
  SAME(csm.max_angular_step_rad);
  SAME(csm.coarse_cells);
  SAME(csm.rotation_group);
  SAME(csm.score_to_log_likelihood);
  SAME(csm.covariance_points);
  SAME(csm.prior_weight);
  SAME(csm.refine);
  SAME(segmentation.max_missing_beams);
  SAME(segmentation.breakpoint_lambda_rad);
  SAME(segmentation.breakpoint_sigma_m);
  SAME(segmentation.split_distance_m);
  SAME(segmentation.min_points);
  SAME(segmentation.min_length_m);
  SAME(linefit.range_sigma_m);
  SAME(linefit.bearing_sigma_rad);
  SAME(linefit.max_iterations);
  SAME(linefit.tolerance_rad);
  SAME(ransac.max_trials);
  SAME(ransac.inlier_distance_m);
  SAME(ransac.min_inliers);
  SAME(ransac.max_point_gap_m);
  SAME(ransac.min_length_m);
  SAME(ransac.max_lines);
  SAME(ransac.seed);
  SAME(environment.varsigma);
  SAME(environment.d_m);
  SAME(environment.max_range_m);
  SAME(environment.pairing);
}

// The tracking half: fusion, ICP and the gate.
void check_tracking_defaults(const localizer::LocalizerConfig& got) {
  const localizer::LocalizerConfig def;
  SAME(fusion.p);
  SAME(fusion.odometry.translation_sigma_per_sqrt_m);
  SAME(fusion.odometry.rotation_sigma_per_sqrt_m);
  SAME(fusion.odometry.rotation_sigma_per_sqrt_rad);
  SAME(fusion.odometry.translation_floor_m);
  SAME(fusion.odometry.rotation_floor_rad);
  SAME(fusion.csm_covariance_scale);
  SAME(fusion.csm_translation_floor_m);
  SAME(fusion.csm_rotation_floor_rad);
  SAME(fusion.initial_translation_sigma_m);
  SAME(fusion.initial_rotation_sigma_rad);
  SAME(icp.max_iterations);
  SAME(icp.max_correspondence_m);
  SAME(icp.translation_tolerance_m);
  SAME(icp.rotation_tolerance_rad);
  SAME(icp.degenerate_ratio);
  SAME(icp.normal_radius_m);
  SAME(icp.max_flatness);
  SAME(icp.min_inliers);
  SAME(icp.measurement_sigma_m);
  SAME(icp.measurement_sigma_rad);
  SAME(icp.prior_point_sigma_m);
  SAME(gate.min_score);
  SAME(gate.min_matching_rate);
  SAME(gate.max_translation_sigma_m);
  SAME(gate.max_mahalanobis);
  SAME(gate.lost_after_rejections);
  SAME(gate.lost_translation_sigma_m);
  SAME(gate.lost_linear_window_m);
  SAME(gate.lost_angular_window_rad);
  SAME(gate.found_margin);
  SAME(gate.found_after_scans);
  SAME(gate.found_agreement_m);
  SAME(gate.found_agreement_rad);
}

// Relocalization: recovery and the whole-map search.
void check_relocalization_defaults(const localizer::LocalizerConfig& got) {
  const localizer::LocalizerConfig def;
  SAME(recovery.enabled);
  SAME(recovery.history_scans);
  SAME(recovery.every_scans);
  SAME(recovery.check_every_scans);
  SAME(recovery.confirm_m);
  SAME(recovery.confirm_rad);
  SAME(recovery.fix_translation_sigma_m);
  SAME(recovery.fix_rotation_sigma_rad);
  SAME(global.resolution_m);
  SAME(global.sigma_m);
  SAME(global.step_range_m);
  SAME(global.max_range_m);
  SAME(global.voxel_m);
  SAME(global.max_points);
  SAME(global.rotation_group);
  SAME(global.top_level);
  SAME(global.candidate_margin);
  SAME(global.found_margin);
  SAME(global.found_misfit_ratio);
  SAME(global.found_misfit_beams);
  SAME(global.min_score);
  SAME(global.distinct_m);
  SAME(global.distinct_rad);
  SAME(global.max_hypotheses);
  SAME(global.free_space_only);
  SAME(global.refine_window_m);
  SAME(global.refine_window_rad);
  SAME(global.refine_min_step_rad);
  SAME(global.max_table_bytes);
}

#undef SAME

}  // namespace

TEST_CASE("empty blocks take every field from the default-constructed structs", "[keys]") {
  for (const bool sections : {false, true}) {
    INFO((sections ? "localizer: every section given empty" : "localizer: {}"));
    const harness::Scenario sc = harness::scenario_from_yaml(empty_blocks_scenario(sections), kScenarioPath);
    check_sim_defaults(sc.sim);
    check_disturbance_defaults(sc.sim);
    check_mapping_drive_defaults(sc);
    CHECK(sc.map_resolution_m == harness::LocalizerBlock{}.map_resolution_m);
    CHECK(sc.map_resolution_m == harness::Scenario{}.map_resolution_m);
    check_matching_defaults(sc.localizer);
    check_tracking_defaults(sc.localizer);
    check_relocalization_defaults(sc.localizer);
    CHECK(!sc.unknown_start);
  }
}

TEST_CASE("the key table's defaults are the structs' own in the YAML's units", "[keys]") {
  const auto row = [](const config::KeyBlock& b, const std::string& name) {
    const KeySpec* k = b.find(name);
    REQUIRE(k);
    REQUIRE(k->default_number);
    return *k->default_number;
  };
  const sim::SimConfig def;
  const config::KeyBlock& top = harness::scenario_keys();
  CHECK(row(top, "max_duration_s") == def.max_duration_s);
  // Given as rounded radians, printed as round degrees.
  CHECK(row(*top.find("robot")->block, "max_turn_rate_deg_s") == localizer::rad_to_deg(def.robot.max_turn_rate_rad_s));
  CHECK(config::number_text(row(*top.find("robot")->block, "max_turn_rate_deg_s")) == "180");
  CHECK(row(*top.find("route")->block, "turn_rate_deg_s") == 57.3);
  CHECK(localizer::deg_to_rad(row(*top.find("route")->block, "turn_rate_deg_s")) == def.tracker.turn_rate_rad_s);
  CHECK(row(*top.find("lidar")->block, "fov_deg") == 270.0);
  CHECK(localizer::deg_to_rad(row(*top.find("lidar")->block, "fov_deg")) == def.lidar.fov_rad);
  CHECK(row(*top.find("lidar")->block, "resolution_deg") == localizer::rad_to_deg(def.lidar.resolution_rad));
  CHECK(config::number_text(row(*top.find("lidar")->block, "resolution_deg")) == "0.5");
  CHECK(def.lidar.beams() == 541);
}
